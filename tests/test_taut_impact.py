"""The taut impact (replicate.chain_scenes.taut_impact): the floor load that sets sigma-, the
steady state it starts from, the scene's checks, and the per-record classification."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.chain_scenes import taut_impact as ti


@given(st.floats(0.01, 0.99), st.floats(0.01, 1.5))
def test_the_floor_load_satisfies_the_jump_conditions(r, theta):
    """sigma+ = H, sigma- = r mu c^2: the tangential balance sigma+ - mu c^2 = (sigma- - mu c^2) cos theta."""
    h = ti.floor_load(r, theta)
    assert h - 1.0 == pytest.approx((r - 1.0) * math.cos(theta), abs=1e-12)
    assert r * math.cos(theta) <= h <= 1.0  # between the static and the flux-only loads


def test_the_start_is_the_steady_state():
    sc = ti.Scene(tension_ratio=0.5, angle_deg=30.0, airborne=0.6, t_end=0.4)
    x, v, vd = ti.initial_state(sc, 100)
    links = np.hypot(*np.diff(x, axis=0).T)
    assert links == pytest.approx(np.full(100, 0.01))
    assert x[:41, 1] == pytest.approx(0.0)
    # the airborne side translates so that the contact runs along the floor at c = 1
    t_hat = np.array([math.cos(math.pi / 6), math.sin(math.pi / 6)])
    assert vd == pytest.approx(np.array([1.0, 0.0]) - t_hat)
    assert v[-1] == pytest.approx(vd)
    assert v[0] == pytest.approx([0.0, 0.0])


@pytest.mark.parametrize(("kw", "match"), [
    ({"tension_ratio": 1.0}, "supersonic"), ({"tension_ratio": 0.0}, "tension_ratio"),
    ({"angle_deg": 90.0}, "angle_deg"), ({"airborne": 1.2}, "airborne"), ({"gravity": -1.0}, "gravity"),
    ({"gravity": math.nan}, "gravity"), ({"t_end": 0.69}, "before the contact"), ({"window": math.inf}, "window"),
])
def test_a_bad_scene_is_refused_by_name(kw, match):
    with pytest.raises(ti.TautImpactError, match=match):
        ti.Scene(**kw)


def test_classify_counts_taut_kinked_records_and_their_ratio():
    t = np.linspace(0.0, 1.0, 11)
    theta = math.radians(30.0)
    series = {"t": t, "s0": 0.5 * t, "jump": np.array([theta] * 6 + [0.0] * 5),
              "sigma": np.array([0.0] * 3 + [0.1] * 3 + [0.2] * 5),
              "force": np.array([0.125] * 3 + [0.075] * 3 + [0.0] * 5)}
    c = ti.classify(series, 0.0, 15.0, 0.01)
    assert c["speed"] == pytest.approx(0.5)
    assert c["slack_fraction"] == pytest.approx(3 / 11)
    assert c["kinked_fraction"] == pytest.approx(6 / 11)
    assert c["taut_kinked_fraction"] == pytest.approx(3 / 11)
    # on the taut kinked records: (mu s0'^2 - sigma-) sin theta = (0.25 - 0.1) / 2 = 0.075, the reaction
    assert c["taut_kinked"]["force_over_predicted"] == pytest.approx(1.0)
    assert c["taut_kinked"]["force_over_flux_term"] == pytest.approx(0.6)
    assert c["taut_kinked"]["sigma_over_mu_speed_squared"] == pytest.approx(0.4)
    with pytest.raises(ti.TautImpactError, match="records"):
        ti.classify(series, 0.9, 15.0, 0.01)
    none = ti.classify({**series, "sigma": np.zeros(11)}, 0.0, 15.0, 0.01)
    assert none["taut_kinked"]["force_over_predicted"] is None


def test_the_summary_says_whether_the_tension_term_is_tested():
    from replicate.tasks import taut_impact as task

    params = {"n_values": [200, 400], "n_fixed": 200, "dt_fixed": 1e-4, "dt_values": [2e-4, 1e-4],
              "tension_ratios": [0.2, 0.5], "r_fixed": 0.5, "thresholds": {"taut_kinked_min": 0.5},
              "refinement": {"order_min": 0.3, "order_max": 10.0, "error_fraction": 0.5}}
    rows = []
    for run in task.sweep(params).runs():
        frac = 0.6 if run["N"] == 400 else 0.1
        rows.append({**run, "taut_kinked_fraction": frac, "slack_fraction": 0.3, "kinked_fraction": 0.7,
                     "taut_kinked_sigma_over_mu_speed_squared": 0.45, "force_over_predicted": 1.0,
                     "taut_kinked_force_over_predicted": 0.98})
    s = task.summary(rows, params)
    assert s["finest"] == {"N": 400, "dt": 1e-4, "tension_ratio": 0.5}
    assert s["taut_kinked_fraction"]["by_n"] == {"200": 0.1, "400": 0.6}
    assert s["tension_term_tested"] is True
    assert s["taut_kinked_force_over_predicted"] == 0.98
    assert set(s["taut_kinked_fraction_by_r"]) == {"0.2", "0.5"}
    for r in rows:
        r["taut_kinked_fraction"] = 0.03
    s = task.summary(rows, params)
    assert s["tension_term_tested"] is False
    assert s["taut_kinked_force_over_predicted"] is None  # not reported where it is not tested
