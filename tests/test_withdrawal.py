"""The withdrawal study: the chain's Airy width against a lattice solved step by step, the Airy
step's width against quadrature, the calls and the window summary against cases known exactly."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.chain_scenes import bubble, turn_profile
from replicate.chain_scenes import withdrawal as wd
from replicate.continuum import moving_string as ms
from replicate.reporting import claims as cl
from replicate.tasks import withdrawal as task
from replicate.tasks import withdrawal_summary as summary

TH = {"smooth_deg": 5.0, "kink_deg": 15.0, "smooth_narrowing": 0.25}


def test_the_lattice_dispersion_is_minus_a_h2_over_24():
    """omega = (2a/h) sin(kh/2) expanded by sympy: a k - a h^2 k^3/24, the links' beta."""
    k, a, h = sp.symbols("k a h", positive=True)
    series = sp.series(2 * a / h * sp.sin(k * h / 2), k, 0, 5).removeO()
    assert sp.simplify(series - (a * k - a * h**2 * k**3 / 24)) == 0
    assert ms.chain_dispersion(0.0, 0.7, 0.01) == pytest.approx(-0.7 * 1e-4 / 24, rel=1e-12)


@settings(max_examples=30, deadline=None)
@given(a=st.floats(0.1, 2.0), h=st.floats(1e-4, 1e-2))
def test_bending_cancels_the_links_at_mu_a2_h2_over_12(a, h):
    b = a * a * h * h / 12
    assert ms.chain_dispersion(b, a, h) == pytest.approx(0.0, abs=1e-9 * a * h * h)
    assert ms.chain_dispersion(2 * b, a, h) == pytest.approx(a * h * h / 24, rel=1e-9)  # bending wins: ripples ahead


def test_no_airy_width_where_the_dispersions_cancel():
    with pytest.raises(ms.MovingStringError, match="cancel"):
        ms.chain_dispersive_width(1.0 / 12, 1.0, 1.0, 1.0)


def test_without_links_the_chain_width_is_the_string_width():
    assert ms.chain_dispersive_width(1e-4, 0.8, 0.0, 0.3) == pytest.approx(ms.dispersive_width(1e-4, 0.8, 0.3),
                                                                           rel=1e-12)


def test_the_airy_step_width_against_quadrature():
    """The 10-90 % width of int_{-inf}^x Ai on its monotone side, from a fine grid of quad
    integrals, not from scipy's itairy."""
    from scipy.integrate import quad
    from scipy.special import airy

    x = np.linspace(-2.3381, 4.0, 4001)
    right = np.array([quad(lambda w: airy(w)[0], xi, 40.0, limit=200)[0] for xi in x[::40]])
    f = 1.0 - np.interp(x, x[::40], right)  # int_{-inf}^x Ai = 1 - int_x^inf Ai
    width = np.interp(0.9, f, x) - np.interp(0.1, f, x)
    assert ms.airy_step_width() == pytest.approx(width, rel=2e-3)


def test_a_kink_on_a_lattice_spreads_to_the_airy_width_of_its_links():
    """A slope kink riding a linear lattice string (y_i'' = a^2 (y_i+1 - 2 y_i + y_i-1)/h^2, leapfrog at
    a dt/h = 0.1) for a time t: its 10-90 % width against airy_step_width (a h^2 t/8)^(1/3)."""
    a, h, t_end, dt = 1.0, 1.0, 1500.0, 0.1
    n = 3000
    x = np.arange(n) * h
    x0 = 800.0
    y = -np.maximum(x0 - x, 0.0)  # slope 1 behind (x < x0), 0 ahead: moving right at a
    v = -a * np.gradient(y, h)  # y_t = -a y_x
    y_prev = y - dt * v
    lap = np.zeros(n)
    for _ in range(round(t_end / dt)):
        lap[1:-1] = (y[2:] - 2 * y[1:-1] + y[:-2]) / h**2
        y, y_prev = 2 * y - y_prev + (a * dt) ** 2 * lap, y
    slope = np.diff(y) / h  # 1 behind, 0 ahead
    mid = x[:-1] + h / 2
    front = x0 + a * t_end
    ahead = mid > front - 200
    s = front + 100 - mid[ahead][::-1]  # arclength from well ahead of the kink, going back into it
    w = turn_profile.crossing(s, slope[ahead][::-1], 0.9) - turn_profile.crossing(s, slope[ahead][::-1], 0.1)
    predicted = ms.airy_step_width() * ms.chain_dispersive_width(0.0, a, h, t_end)
    assert w == pytest.approx(predicted, rel=0.05)


def test_calls_and_verdicts():
    assert summary.call({"450": 40.0, "900": 42.0}, [0.6], TH) == "kinked"
    assert summary.call({"450": 40.0, "900": 42.0}, [0.05], TH) == "smooth"  # the width keeps its length
    assert summary.call({"450": 8.0, "900": 3.0}, [0.9], TH) == "smooth"
    assert summary.call({"450": 10.0, "900": 10.0}, [0.9], TH) == "unclear"
    assert summary.call({"900": 40.0}, None, TH) == "unclear"
    # a lock's least width, reached: the width the chain allows at any N, not a kink
    assert summary.call({"450": 40.0, "900": 42.0}, [0.6], TH, width=0.015, least=0.014) == "smooth"
    assert summary.call({"450": 40.0, "900": 42.0}, [0.6], TH, width=0.010, least=0.014) == "kinked"
    assert summary._verdict(["smooth", "smooth"], "smooth") == cl.REPRODUCED
    assert summary._verdict(["kinked", "kinked"], "smooth") == cl.NOT
    assert summary._verdict(["kinked", "smooth"], "smooth") == cl.PARTLY
    assert summary._verdict(["kinked", "unclear"], "smooth") == cl.PARTLY


def _record(since, plateau_deg, width, criterion=0.9, sigma=0.25, speed=0.45):
    n = len(since)
    return {"since": np.asarray(since, float), "plateau": np.radians(plateau_deg), "width": np.asarray(width, float),
            "deficit_width": np.asarray(width, float) / 2, "criterion": np.full(n, criterion),
            "sigma": np.full(n, sigma), "speed": np.full(n, speed)}


def test_the_window_summary_and_the_time_to_smooth():
    since = np.arange(-0.3, 0.45, 0.01)
    plateau = np.where(since < 0.2, 40.0, 3.0)  # flat from 0.2 on
    width = np.full(since.size, 0.01)
    width[since < 0] = np.nan
    s = wd.summary(_record(since, plateau, width), (0.1, 0.4), 5.0, 0.03)
    assert s["smooth_after"] == pytest.approx(0.2, abs=1e-9)
    assert s["plateau_deg"] == pytest.approx(3.0)  # 20 of the 31 records flat
    assert s["turn_width"] == pytest.approx(0.01)
    assert s["effective_tension"] == pytest.approx(0.25 - 0.45**2)
    assert s["read_fraction"] == 1.0
    blade = wd.summary(_record(since, plateau, width), (-0.3, -0.01), 5.0, 0.03)
    assert blade["turn_width"] is None
    assert blade["read_fraction"] == 0.0
    wide = wd.summary(_record(since, np.full(since.size, 40.0), np.where(since > 0.305, 0.05, 0.01)), (0.1, 0.4),
                      5.0, 0.03)
    assert wide["smooth_after"] == pytest.approx(0.31, abs=1e-9)
    never = wd.summary(_record(since, np.full(since.size, 40.0), np.full(since.size, 0.01)), (0.1, 0.4), 5.0, 0.03)
    assert never["smooth_after"] is None
    with pytest.raises(wd.WithdrawalError, match="window"):
        wd.summary(_record(since, plateau, width), (0.4, 0.1), 5.0, 0.03)


def test_the_scene_of_a_withdrawal_and_bad_settings():
    w = wd.Withdrawal()
    sc = wd.scene_for(bubble.BubbleScene(), 0.2, w)
    assert sc.withdraw_time == 0.2
    assert sc.t_end == pytest.approx(1.5 + 0.2 + w.after)
    assert sc.free_window == pytest.approx((1.7 + w.window[0], 1.7 + w.window[1]))
    for kwargs, match in (({"after": -1.0}, "after"), ({"window": (0.3, 0.1)}, "window"),
                          ({"band": (0.0, 0.1)}, "band"), ({"window": (0.1, 0.9)}, "within the run")):
        with pytest.raises(wd.WithdrawalError, match=match):
            wd.Withdrawal(**kwargs)
    with pytest.raises(wd.WithdrawalError, match="withdraw_time"):
        wd.scene_for(bubble.BubbleScene(), 0.0, w)
    with pytest.raises(wd.WithdrawalError, match="bending_stiffness"):
        wd.model(sc, 100, bending_stiffness=-1.0)
    m = wd.model(sc, 100, 1e-5, math.radians(30))
    assert m.bending_stiffness == 1e-5
    assert m.lock_angle == pytest.approx(math.radians(30))
    assert task.lock_angle(0.0, 900, 4.5) is None
    assert task.lock_angle(0.01, 900, 4.5) == pytest.approx(0.5)  # h / R


def test_the_predictions_of_a_run():
    row = {"wave_speed": 0.45, "effective_tension": 0.0287, "h": 0.005, "bending_stiffness": 1e-5,
           "window": [0.1, 0.4], "lock_radius": None, "plateau_deg": 20.0, "lock_angle_deg": None}
    p = summary.predictions(row)["width"]
    assert p["layer"] == pytest.approx(math.log(9) * ms.discrete_layer_length(1e-5, 0.0287, 0.005))
    assert p["dispersive"] == pytest.approx(ms.airy_step_width() * ms.chain_dispersive_width(1e-5, 0.45, 0.005, 0.25))
    assert p["lock"] is None
    locked = summary.predictions({**row, "bending_stiffness": 0.0, "lock_radius": 0.01, "lock_angle_deg": 28.6,
                               "effective_tension": -0.01})
    assert locked["width"]["layer"] is None
    assert "B = 0" in locked["why_not"]["layer"]
    assert locked["width"]["lock"] == pytest.approx(0.8 * 0.005)  # 20 deg within one link of 28.6


def _params():
    return {"n_values": [100, 200, 400], "n_fixed": 200, "dt_fixed": 2.5e-4, "dt_values": [1e-3, 5e-4, 2.5e-4],
            "withdraw_times": [0.01, 0.05], "withdraw_time_fixed": 0.05, "cross_withdraw_times": True,
            "stiff_n_values": [100, 200], "stiff_cases": [{"bending_stiffness": 1e-5, "lock_radius": 0.0}],
            "record_dt": 0.01, "max_halvings": 3,
            "thresholds": {**TH, "smooth_width": 0.03, "keeps_fraction": 0.5},
            "refinement": {"order_min": 0.3, "order_max": 10.0, "error_fraction": 0.5}}


def _run_file(tmp_path, run, length=4.5):
    """A run file as bubble_withdrawal_run writes it: the ideal chain's turn a kink (width 0.4 h, so it
    narrows at order 1), a stiff chain's a ramp of width 0.04 at every N; the blade's a kink."""
    from replicate.infra.provenance import provenance, write_json

    h = length / run["N"]
    since = np.round(np.arange(-0.4, 0.45, 0.01), 10)
    stiff = run["bending_stiffness"] > 0
    width = np.where(since < 0, 0.4 * h, 0.04 if stiff else 0.4 * h)
    plateau = np.radians(np.where(since < 0, 38.0, 30.0 if stiff else 44.0 + 5.0 * since))
    series = {"since": since, "plateau": plateau, "width": width, "deficit_width": width / 2,
              "criterion": np.full(since.size, 0.95), "sigma": np.full(since.size, 0.2),
              "speed": np.full(since.size, 0.95 * math.sqrt(0.2))}
    out = {**run, "lock_radius": run["lock_radius"] or None, "lock_angle_deg": None, "h": h, "window": [0.1, 0.4],
           "blade_window": [-0.35, -0.05], "series": series,
           "cost": {"steps": 1, "length_error": 0.0, "engine_wall_time_s": 0.1, "wall_time_s": 0.1}}
    path = tmp_path / f"tau{run['withdraw_time']:g}_N{run['N']}_dt{run['dt']:g}_B{run['bending_stiffness']:g}.json"
    write_json(path, out, provenance({}, 0.1))
    return path


def test_the_claims_of_a_kink_and_of_a_ramp_and_their_controls_differ(tmp_path):
    from replicate.infra.config import withdrawal_runs
    from replicate.infra.provenance import read_csv

    p = _params()
    runs = withdrawal_runs(p)
    assert len(runs) == 2 * 3 + 2 + 2  # the N series at both withdrawal times, the dt series, the stiff series
    files = [_run_file(tmp_path, r) for r in runs]
    out = summary.summarize(files, p, tmp_path / "withdrawal.csv", tmp_path / "withdrawal.json")
    assert out["fixed"]["turn_width"]["narrowing"] == pytest.approx([1.0, 1.0])
    assert out["digest"]["calls"] == {"tau = 0.01": "kinked", "tau = 0.05": "kinked"}
    assert out["digest"]["stiff_calls"] == {"B = 1e-05": "smooth"}
    ideal, stiff = out["claims"]["bubble-free-pickup"], out["claims"]["bubble-free-pickup-stiff"]
    assert (ideal["call"], ideal["control"]["call"]) == (cl.NOT, cl.REPRODUCED)
    assert (stiff["call"], stiff["control"]["call"]) == (cl.REPRODUCED, cl.NOT)
    assert ideal["measured"]["blade_in_place"]["call"] == "kinked"
    assert out["gravity"]["plateau_rate_deg"] == pytest.approx(5.0)  # the plateau rises: gravity does not smooth
    assert out["gravity"]["gravity_smooths"] is False
    assert out["digest"]["stiff_smooth_after"]["B = 1e-05"]["N = 200"] == pytest.approx(0.0)  # 0.04 > 0.03 at once
    cols, units, _ = read_csv(tmp_path / "withdrawal.csv")
    assert {"withdraw_time", "N", "dt", "bending_stiffness", "lock_angle_deg", "plateau_deg", "turn_width",
            "contact_speed_over_wave_speed"} <= set(cols)
    assert len(cols["N"]) == len(runs)
    assert units["turn_width"].startswith("c^2/g")
