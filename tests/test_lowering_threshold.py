"""The lowering threshold from rest: the ramped path, the measuring time, the threshold's reading
and the claim's verdict and control."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from replicate.chain_scenes import kink_records, touchdown
from replicate.chain_scenes import lowering_threshold as lt
from replicate.tasks import lowering_threshold as task


def _smootherstep(u):
    return 6 * u**5 - 15 * u**4 + 10 * u**3


@pytest.mark.parametrize("t", [0.0, 0.3, 1.0, 1.7, 2.0, 2.5, 4.0])
def test_ramped_path_against_a_quadrature_of_the_ramped_speed(t):
    h0, v, ramp = 3.0, 0.8, 2.0
    drop = quad(lambda s: v * _smootherstep(min(s / ramp, 1.0)), 0.0, t, points=[ramp] if t > ramp else None)[0]
    y = lt.ramped_path(2.0, h0, v, ramp)(np.array([t]))
    assert y[0, 0] == 2.0
    assert y[0, 1] == pytest.approx(h0 - drop, abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(above=st.floats(0.1, 10.0), v=st.floats(0.05, 2.0), ramp=st.floats(0.1, 5.0))
def test_the_ramp_starts_at_rest_and_ends_at_speed(above, v, ramp):
    h0 = above + 2 * v * ramp  # the fairlead stays above the floor up to t = 2 ramp
    path = lt.ramped_path(0.0, h0, v, ramp)
    eps = 1e-6 * ramp
    y = path(np.array([0.0, eps, ramp - eps, ramp, ramp + eps]))[:, 1]
    assert y[0] == h0
    assert (h0 - y[1]) / eps < 1e-9 * v + 1e-12  # at rest: the speed grows as t^3
    assert (y[2] - y[4]) / (2 * eps) == pytest.approx(v, rel=1e-5)  # the speed V, continuously, at the ramp's end
    assert np.all(np.diff(path(np.linspace(0, 2 * ramp, 50))[:, 1]) <= 0)


def test_measuring_time_is_when_the_fairlead_passes_the_height():
    t = lt.measuring_time(3.0, 0.9, 2.0, 1.0, 0.1)
    assert t == pytest.approx(2.0 / 0.9 + 1.0)
    assert lt.ramped_path(2.0, 3.0, 0.9, 2.0)(np.array([t]))[0, 1] == pytest.approx(1.0, abs=1e-12)


def test_a_ramp_that_ends_inside_the_band_is_refused():
    with pytest.raises(touchdown.TouchdownError, match="ramp_time"):
        lt.measuring_time(1.6, 1.0, 1.2, 1.0, 0.1)  # still ramping at h = 1.0
    with pytest.raises(touchdown.TouchdownError, match="ramp_time"):
        lt.ramped_path(0.0, 1.0, 0.5, 0.0)


def test_rising_crossing_is_linear_between_grid_points():
    assert lt.rising_crossing([0.7, 0.8, 0.9], [0.0, 0.25, 0.75], 0.5) == pytest.approx(0.85)
    assert lt.rising_crossing([0.7, 0.8, 0.9], [0.6, 0.2, 0.4], 0.5) is None  # starts above, never rises through
    assert lt.rising_crossing([0.7, 0.8, 0.9, 1.0], [0.0, None, 0.2, 1.0], 0.5) == pytest.approx(0.9375)


def test_relative_spread():
    assert lt.relative_spread([0.9, 1.0, 1.05], 1.0) == pytest.approx(0.1)
    assert lt.relative_spread([0.9, None], 1.0) is None
    assert lt.relative_spread([0.9], None) is None


def test_tally_of_reads_the_fractions_of_the_taut_records():
    s = {"force": np.array([0.05, 0.0, 0.0, 0.05, 0.0, 0.3, np.nan]),
         "criterion": np.array([2.0, 2.0, 3.0, 0.5, 0.5, np.inf, np.nan]),
         "sigma": np.array([1.0, 1.0, 1.0, 1.0, 1.0, 0.0, np.nan])}
    t = lt.tally_of(s, np.ones(7, bool), 0.02, 0.05)
    ref = kink_records.tally(s["force"], s["criterion"], s["sigma"], 0.02, 0.05)
    assert {k: t[k] for k in ref} == ref
    assert (t["taut"], t["slack"], t["no_contact"]) == (5, 1, 1)
    assert t["kinked_fraction"] == pytest.approx(2 / 5)  # two of five taut records with a reaction
    assert t["criterion_fraction"] == pytest.approx(3 / 5)  # three above the criterion


def test_the_surge_period_against_a_finite_difference_of_the_catenary():
    """The laid part's surge: the tension at the touchdown against the laid end's position at a
    fixed fairlead, by differences of the span and length of catenaries (an independent route)."""
    h, length = 1.0, 4.5

    def laid_end(a):  # the laid part's end, the fairlead at x = 0
        return -a * math.acosh(1 + h / a) - (length - math.sqrt(h * h + 2 * a * h))

    da = 1e-6
    stiffness = 2 * da / (laid_end(1 - da) - laid_end(1 + da))  # mu g da / dx, restoring
    mass = length - math.sqrt(3.0)
    assert lt.surge_period(h, length) == pytest.approx(2 * math.pi * math.sqrt(mass / stiffness), rel=1e-8)
    assert lt.surge_period(h, length) == pytest.approx(4.22, abs=0.01)


def test_the_quasi_static_estimate_at_a_over_h_1_is_root_3_over_2():
    assert lt.quasi_static_threshold(1.0) == pytest.approx(math.sqrt(3) / 2, rel=1e-14)


def test_the_catenary_at_rest_is_an_equilibrium_of_the_chain():
    """The start of every run: the static catenary at rest with the tensioner H = 1; run with the
    fairlead held (a ramp too slow to move it), its nodes stay at rest."""
    line = touchdown.Line(length=4.5, height=3.0, fairlead=2.0, window=0.05)
    path = lt.ramped_path(2.0, 3.0, 1e-9, 1.0)
    r = touchdown.run(line, path, 90, 2e-3, 1.0, record_dt=0.05)
    x0 = touchdown.catenary_line(90, 4.5, 3.0, 2.0)
    sigma = r["series"]["sigma"]
    assert np.max(np.abs(sigma - 1.0)) < 0.05  # the bottom's tension stays H
    assert np.max(np.abs(r["frames"]["y"][-1] - x0[:, 1])) < 5e-3


def _catenary_touchdown(n, a, window=0.05):
    x = touchdown.catenary_line(n, 6.0, 1.5, 3.0, a=a)
    node = int(np.nonzero(x[:, 1] > 1e-12)[0][0]) - 1
    return x, node


@pytest.mark.parametrize("a", [0.5, 1.0, 2.0])
def test_the_contact_curvature_of_a_catenary_is_one_over_a(a):
    from replicate.chain_scenes import contact_points

    x, node = _catenary_touchdown(3000, a)
    k = contact_points.contact_curvature(x, node, 1, 0.05, 6.0 / 3000)
    assert k == pytest.approx(1.0 / a, rel=0.02)
    flat = x.copy()
    flat[:, 1] = 0.0
    assert contact_points.contact_curvature(flat, node, 1, 0.05, 6.0 / 3000) == pytest.approx(0.0, abs=1e-9)


def test_a_touchdown_at_rest_balances_its_weight_by_its_curvature():
    """smooth_touchdown_balance at rest: kappa sigma- = mu g on the held line's records (sigma- = H,
    kappa = 1/a); with the momentum flux's sign flipped the balance still reads 1 only because the
    line is at rest, so the moving case is checked on a synthetic state."""
    line = touchdown.Line(length=4.5, height=3.0, fairlead=2.0, window=0.1)
    r = touchdown.run(line, lt.ramped_path(2.0, 3.0, 1e-9, 1.0), 450, 2e-3, 0.5, record_dt=0.05)
    s = r["series"]
    b = lt.smooth_touchdown_balance(s["curvature"], s["sigma"], np.zeros_like(s["sigma"]))
    assert np.all(np.abs(b - 1.0) < 0.05)
    # sigma- = mu s0'^2 + mu g / kappa: the balance is 1 for any speed below the wave speed
    assert lt.smooth_touchdown_balance(2.0, 0.36 + 0.5, 0.6) == pytest.approx(1.0)
    assert lt.smooth_touchdown_balance(2.0, 0.36 + 0.5, 0.0) != pytest.approx(1.0)


def test_the_band_state_reads_one_slope_and_the_median_tension():
    t = np.linspace(0.0, 0.2, 21)
    s = {"t": t, "touchdown_s": 1.0 + 0.7 * t + 0.004 * (np.arange(21) % 2), "sigma": np.full(21, 0.49)}
    s["sigma"][3] = 5.0  # a spike: the median ignores it
    st = lt.band_state(s, np.ones(21, bool), 0.05)
    assert st["touchdown_speed"] == pytest.approx(0.7, abs=0.01)
    assert st["sigma"] == pytest.approx(0.49)
    assert st["criterion"] == pytest.approx(st["touchdown_speed"] / 0.7)
    slack = {**s, "sigma": np.full(21, 0.01)}
    assert lt.band_state(slack, np.ones(21, bool), 0.05)["criterion"] is None
    assert lt.band_state(slack, np.ones(21, bool), 0.05)["slack"] is True
    assert st["slack"] is False
    few = lt.band_state(s, np.arange(21) < 2, 0.05)
    assert few["criterion"] is None
    assert few["slack"] is None
    assert few["records"] == 2


def _states(*cs):
    """Band states from criteria: a number, "slack", or None (no state)."""
    return [{"criterion": None, "slack": None} if c is None else {"criterion": None, "slack": True} if c == "slack"
            else {"criterion": c, "slack": False} for c in cs]


def test_the_lock_onset_is_where_the_criterion_first_rises_through_the_level():
    got = lt.lock_onset([0.4, 0.5, 0.6, 0.7], _states(0.5, 0.2, 0.9, 0.75), 0.8)  # a dip on the plateau
    assert got["onset"] == pytest.approx(0.5 + 0.1 * 0.6 / 0.7)
    assert got["bracket"] == [0.5, 0.6]
    assert got["rise"] == pytest.approx(0.7)
    broken = lt.lock_onset([0.4, 0.5, 0.6, 0.7], _states(0.5, "slack", 0.9, 0.95), 0.8)  # slack breaks the grid
    assert broken["onset"] is None
    late = lt.lock_onset([0.4, 0.5, 0.6, 0.7], _states(0.5, None, 0.6, 0.9), 0.8)
    assert late["onset"] == pytest.approx(0.6 + 0.1 * 0.2 / 0.3)
    for cs, words in (((0.85, 0.5, 0.9), "slowest"), ((0.5, 0.6, 0.7), "rises"), ((0.5, "slack", "slack"), "rises")):
        got = lt.lock_onset([0.4, 0.5, 0.6], _states(*cs), 0.8)
        assert got["onset"] is None
        assert words in got["reason"]
    with pytest.raises(touchdown.TouchdownError, match="level"):
        lt.lock_onset([0.4], _states(0.5), 0.0)
    with pytest.raises(touchdown.TouchdownError, match="rise"):
        lt.lock_onset([0.5, 0.4], _states(0.5, 0.9), 0.8)


@settings(max_examples=60, deadline=None)
@given(speeds=st.lists(st.floats(0.01, 5.0), min_size=1, max_size=12, unique=True),
       crits=st.lists(st.one_of(st.none(), st.just("slack"), st.floats(0.0, 3.0)), min_size=12, max_size=12),
       level=st.floats(0.05, 0.99))
def test_the_lock_onset_is_inside_its_bracket_or_none_with_a_reason(speeds, crits, level):
    xs = sorted(speeds)
    got = lt.lock_onset(xs, _states(*crits[:len(xs)]), level)
    if got["onset"] is None:
        assert got["reason"]
    else:
        lo, hi = got["bracket"]
        assert lo <= got["onset"] <= hi
        assert got["rise"] > 0


@pytest.mark.parametrize(("speeds", "states", "words"), [
    ([0.5, float("nan")], _states(0.5, 0.9), "finite"),
    ([0.5, 0.6], _states(0.5), "one band state"),
    ([[0.5, 0.6]], _states(0.5), "one band state"),
    (["a", "b"], _states(0.5, 0.9), "speeds"),
    ([0.5, 0.6], [{"slack": False}, {"slack": False}], "criterion"),
    ([0.5, 0.6], _states(0.5, float("inf")), "finite or None"),
])
def test_a_lock_onset_of_bad_inputs_is_refused_by_name(speeds, states, words):
    with pytest.raises(touchdown.TouchdownError, match=words):
        lt.lock_onset(speeds, states, 0.8)


def test_a_band_state_of_bad_series_is_refused_by_name():
    t = np.linspace(0.0, 0.2, 21)
    s = {"t": t, "touchdown_s": 0.7 * t, "sigma": np.full(21, 0.49)}
    with pytest.raises(touchdown.TouchdownError, match="mask"):
        lt.band_state(s, np.ones(20, bool), 0.05)
    with pytest.raises(touchdown.TouchdownError, match="mask"):
        lt.band_state(s, np.ones(21), 0.05)  # not boolean
    with pytest.raises(touchdown.TouchdownError, match="sigma"):
        lt.band_state({**s, "sigma": ["x"] * 21}, np.ones(21, bool), 0.05)
    with pytest.raises(touchdown.TouchdownError, match="slack_tension"):
        lt.band_state(s, np.ones(21, bool), -1.0)
    clustered = {**s, "t": np.full(21, 0.1)}
    with pytest.raises(touchdown.TouchdownError, match="touchdown speed"):
        lt.band_state(clustered, np.ones(21, bool), 0.05)


@settings(max_examples=60, deadline=None)
@given(kappa=st.floats(1e-3, 1e3), speed=st.floats(-10.0, 10.0), g_over=st.floats(1e-3, 1e3))
def test_the_balance_is_one_on_every_smooth_state(kappa, speed, g_over):
    sigma = speed**2 + 1.0 / kappa  # (sigma - s0'^2) kappa = 1 (mu = g = 1)
    assert lt.smooth_touchdown_balance(kappa, sigma, speed) == pytest.approx(1.0, rel=1e-6, abs=1e-9 * speed**2 * kappa)
    assert np.isfinite(lt.smooth_touchdown_balance(kappa, g_over, speed))


LAID_OK = {"laid": 0.003, "massless": 0.3, "quasi_static": 0.25}


def _summary(below_rate, above_rate, spreads, found=True, floor_ok=True, laid=LAID_OK):
    rec = {"reaction_given_below": below_rate, "reaction_given_above": above_rate}
    t = {"finest": 0.9 if found else None, "N": 450, "dt": 2e-3, "spread": spreads}
    return {"threshold": t, "criterion_threshold": {"finest": 0.93, "spread": spreads},
            "slack_threshold": {"finest": 1.05, "spread": spreads}, "quasi_static_threshold": 0.866,
            "records": {"band": rec}, "noise_floor": {"max": 0.01, "below_reaction_min": floor_ok},
            "control": {"speed": 0.3, "reaction_given_below": 0.0, "reaction_given_above": None},
            "lock_onset": {"finest": 0.6 if found else None, "spread": spreads, "resolution": 0.01,
                           "resolution_with_grid": 0.04},
            "criterion_locked": {"finest": 0.95, "by_n": {}, "spread": spreads},
            "balance": {"smooth": {"median": 1.0}, "locked": {"median": 0.0}},
            "laid_part": {"smooth": {k: {"error": {"p50": e}} for k, e in laid.items()}},
            "quasi_static_onset": {"by_length": {"4.5": 0.80}, "spread": 0.07}}


TH = {"reaction_min": 0.02, "slack_tension": 0.05, "kinked_level": 0.5, "lock_level": 0.8, "locked_slack_max": 0.05}
CLAIM = {"independence_rel": 0.02, "violation_max": 0.05, "laid_balance_max": 0.02}
SPREAD_OK = {"initial_height": 0.01, "length": 0.015, "ramp_time": 0.0}


def test_the_claim_is_reproduced_only_with_an_independent_threshold_and_reactions_following_the_criterion():
    c = task.threshold_claims(_summary(0.01, 0.6, SPREAD_OK), TH, CLAIM, [])["lowering-threshold"]
    assert c["call"] == "reproduced"
    assert c["control"]["call"] == "not reproduced"  # the slowly lowered line: no record above 1
    moved = task.threshold_claims(_summary(0.01, 0.6, {**SPREAD_OK, "length": 0.11}), TH, CLAIM, [])
    assert moved["lowering-threshold"]["call"] == "partly"
    none = task.threshold_claims(_summary(0.01, 0.6, SPREAD_OK, found=False), TH, CLAIM, [])
    assert none["lowering-threshold"]["call"] == "partly"
    noisy = task.threshold_claims(_summary(0.01, 0.6, SPREAD_OK, floor_ok=False), TH, CLAIM, [])
    assert noisy["lowering-threshold"]["call"] == "partly"  # a reaction cut inside the noise decides nothing
    broken = task.threshold_claims(_summary(0.2, 0.6, SPREAD_OK), TH, CLAIM, [])
    assert broken["lowering-threshold"]["call"] == "not reproduced"  # reactions below the criterion
    flat = task.threshold_claims(_summary(0.03, 0.02, SPREAD_OK), TH, CLAIM, [])  # no more often above than below
    assert flat["lowering-threshold"]["call"] == "not reproduced"
    assert c["measured"]["start_enters_through_laid_part"] is True
    for off in ({"laid": 0.05}, {"massless": 0.01}, {"laid": None}):  # the balance misses; the control agrees too
        m = task.threshold_claims(_summary(0.01, 0.6, SPREAD_OK, laid={**LAID_OK, **off}), TH, CLAIM, [])
        assert m["lowering-threshold"]["measured"]["start_enters_through_laid_part"] is False
    assert set(c["thresholds"]) == {"claims.lowering_threshold.independence_rel",
                                    "claims.lowering_threshold.violation_max",
                                    "claims.lowering_threshold.laid_balance_max",
                                    "lowering_threshold.thresholds.reaction_min",
                                    "lowering_threshold.thresholds.slack_tension",
                                    "lowering_threshold.thresholds.kinked_level",
                                    "lowering_threshold.thresholds.lock_level",
                                    "lowering_threshold.thresholds.locked_slack_max"}


def test_the_sweep_is_the_n_and_dt_series_and_one_series_per_protocol_axis():
    p = {"n_values": [225, 450, 900], "n_fixed": 450, "dt_values": [4e-3, 2e-3, 1e-3], "dt_fixed": 2e-3,
         "initial_height": {"values": [2.6, 3.0, 3.4], "fixed": 3.0}, "length": {"values": [4.5, 5.0], "fixed": 4.5},
         "ramp_time": {"values": [1.5, 2.0, 3.0], "fixed": 2.0}}
    runs = task.sweep(p).runs()
    assert len(runs) == 1 + 2 + 2 + 2 + 1 + 2  # the fixed line, and the others of each series
    assert task.tag(runs[0]).startswith("N")
    assert {task.tag(r) for r in runs} >= {"N450_dt0.002_h3_L4.5_T2", "N900_dt0.002_h3_L4.5_T2",
                                           "N450_dt0.002_h3_L5_T2", "N450_dt0.002_h3_L4.5_T1.5"}


def _fake_line(run, crit, slack):
    counts = {"above_with_reaction": 3, "above_without_reaction": 7, "below_with_reaction": 0,
              "below_without_reaction": 10, "slack": 2, "no_contact": 0, "taut": 20,
              "kinked_fraction": 0.15, "criterion_fraction": 0.5}
    fixed = (run["initial_height"], run["length"], run["ramp_time"]) == (3.0, 4.5, 2.0)
    state = {"touchdown_speed": 0.7, "sigma": 0.5, "criterion": 0.99, "slack": False, "records": 20}
    laid = {"sigma_laid": 0.45, "laid_ratio": 0.9, "massless_ratio": 2.0, "quasi_static_ratio": 2.4}
    speeds = [{"speed": 0.9, "control": False, "wall_time_s": 0.1, "band": counts, "all": counts,
               "jump_deg_median": 70.0, "sigma_median": 0.0, "band_state": state, "balance": 0.05, **laid}]
    if fixed:
        quiet = {**counts, "above_with_reaction": 0, "above_without_reaction": 0, "below_with_reaction": 0,
                 "below_without_reaction": 20}
        speeds.append({"speed": 0.3, "control": True, "wall_time_s": 0.1, "band": quiet, "all": quiet,
                       "noise_floor": 0.01, "band_state": {**state, "criterion": 0.4}, "balance": 0.98,
                       **laid, "laid_ratio": 1.004, "massless_ratio": 1.3})
    return {**run, "speeds": speeds, "wall_time_s": 0.2, "threshold": None, "criterion_threshold": crit,
            "slack_threshold": slack, "kinked_fraction_max": 0.15, "noise_floor": 0.01 if fixed else None,
            "sigma_median": 0.7, "surge_period_at_measuring_height": 4.2, "surge_period_at_start": 3.6,
            **task._lock([speeds[0]], speeds, 0.8, 0.2), "lock_onset": 0.6 * (1.1 if run["length"] == 5.0 else 1.0)}


def test_the_summary_reads_each_axis_against_the_fixed_line(tmp_path):
    from replicate.infra.provenance import read_csv, read_json, write_json

    p = {"n_values": [225, 450, 900], "n_fixed": 450, "dt_values": [4e-3, 2e-3, 1e-3], "dt_fixed": 2e-3,
         "initial_height": {"values": [2.6, 3.0, 3.4], "fixed": 3.0}, "length": {"values": [4.5, 5.0], "fixed": 4.5},
         "ramp_time": {"values": [1.5, 2.0], "fixed": 2.0}, "measure_height": 1.0, "band": 0.1, "slow_speed": 0.3,
         "surge": {"kick": 0.05, "duration": 40.0},
         "thresholds": TH, "refinement": {"order_min": 0.3, "order_max": 10.0, "error_fraction": 0.5}}
    lines = []
    for run in task.sweep(p).runs():
        crit = 0.9 * (1.1 if run["length"] == 5.0 else 1.0) * (1.0 + 0.01 * (run["N"] == 900))
        lines.append(_fake_line(run, crit, None if run["ramp_time"] == 1.5 else 1.05))
    write_json(tmp_path / "lines.json", {"lines": lines}, {"config": p})
    s = task.threshold_summary(tmp_path / "lines.json", p, tmp_path / "t.csv", tmp_path / "tally.csv",
                               tmp_path / "s.json", CLAIM)
    c = s["criterion_threshold"]
    assert c["N"] == 900  # the finest of the N series
    assert c["finest"] == pytest.approx(0.909)
    assert c["spread"]["length"] == pytest.approx(0.1)  # against the fixed line (N = 450), not the finest N
    assert c["spread"]["initial_height"] == pytest.approx(0.0)
    assert s["slack_threshold"]["spread"]["ramp_time"] is None  # a line without a threshold
    assert s["records"]["band"]["reaction_given_below"] == 0.0
    assert s["records"]["band"]["reaction_given_above"] == pytest.approx(0.3)
    assert s["noise_floor"]["below_reaction_min"] is True
    assert s["fixed_line"]["ramp_over_surge_period"] == pytest.approx(2.0 / 3.6)
    assert s["fixed_line"]["fastest"] == {"speed": 0.9, "jump_deg_median": 70.0, "sigma_median": 0.0,
                                          "slack_fraction": pytest.approx(2 / 22)}
    claim = read_json(tmp_path / "s.json")["claims"]["lowering-threshold"]
    assert claim["call"] == "partly"  # reactions follow the criterion; the lock onset moves with the length
    assert claim["measured"]["lock_onset_spread"]["length"] == pytest.approx(0.1)
    assert claim["control"]["call"] == "not reproduced"
    cols, units, _ = read_csv(tmp_path / "t.csv")
    assert {"initial_height", "length", "ramp_time", "N", "dt", "threshold"} <= set(cols)
    assert units["threshold"].startswith("sqrt(g a)")
    tally = read_csv(tmp_path / "tally.csv")[0]
    assert len(tally["speed"]) == 2 * sum(len(x["speeds"]) for x in lines)
    assert tally["band_criterion"][0] == pytest.approx(0.99)
    assert math.isnan(tally["band_criterion"][1])  # band rows only
    lock = task._lock([lines[0]["speeds"][0]], lines[0]["speeds"], 0.8, 0.2)
    assert lock["lock_onset"] is None  # above the level at the one grid speed: not measured
    assert "slowest" in lock["lock_reason"]
    assert s["fixed_line"]["locked_speeds"] == []
    assert s["balance"]["smooth"]["bands"]["count"] == 5  # the slow control of each line through the fixed protocol
    assert s["fixed_line"]["balance_smooth"] == pytest.approx(0.98)  # the slow control, below the level
    assert s["balance"]["locked"]["median"] is None  # no locked band
    assert s["laid_part"]["smooth"]["laid"]["error"]["p50"] == pytest.approx(0.004)  # the slow controls' bands
    assert s["laid_part"]["smooth"]["massless"]["ratio"]["p50"] == pytest.approx(1.3)
    assert s["laid_part"]["locked"]["laid"]["ratio"]["count"] == 0
    qs = s["quasi_static_onset"]
    assert qs["by_length"]["4.5"] == pytest.approx(lt.quasi_static_onset(0.8, 1.0, 4.5))
    assert qs["spread"] == pytest.approx(qs["by_length"]["5"] / qs["by_length"]["4.5"] - 1)
    assert qs["massless"] == pytest.approx(0.8 * math.sqrt(3) / 2)
    assert tally["band_sigma_laid"][0] == pytest.approx(0.45)
    assert s["laid_part"]["locked_turn_deg"]["needed"]["count"] == 0  # no locked band
    assert s["surge"]["period"] == {}  # no surge runs in this study
    assert s["fixed_line"]["descent_time_at_lock"] == pytest.approx(2.0 / 0.6 + 1.0)  # (h0 - h)/V + T/2
    assert s["fixed_line"]["descent_over_surge_period"] == pytest.approx((2.0 / 0.6 + 1.0) / 4.2)


def test_the_turn_the_jump_condition_needs_carries_the_measured_shortfall():
    c, theta = 0.9, math.radians(40.0)
    ratio = math.cos(theta) + c * c * (1 - math.cos(theta))  # momentum_jump_modified, P vertical
    p = {"laid_ratio": ratio, "band_state": {"criterion": c}}
    assert task._turn_needed(p) == pytest.approx(40.0)
    assert task._turn_needed({**p, "laid_ratio": 1.0}) == pytest.approx(0.0)
    assert task._turn_needed({**p, "laid_ratio": 1.01}) is None  # more than sigma-: no turn gives it
    assert task._turn_needed({**p, "band_state": {"criterion": 1.2}}) is None
    assert task._turn_needed({**p, "laid_ratio": None}) is None


# The laid part's balance --------------------------------------------------------------------------

@pytest.mark.parametrize("cubic", [0.0, 0.7])
def test_the_laid_tension_reads_the_floor_end_acceleration_exactly_on_a_cubic(cubic):
    t = np.arange(0.0, 1.0, 0.01)
    x0 = 3.0 + 0.5 * t - 0.35 * t**2 + cubic * t**3  # x0'' = -0.7 + 6 cubic t
    s0 = 2.0 + 0.3 * t
    got = lt.laid_part_tension(t, x0, s0, hold=1.0, half=5)
    assert np.all(np.isnan(got[:5]))
    assert np.all(np.isnan(got[-5:]))
    assert np.allclose(got[5:-5], (1.0 + s0 * (-0.7 + 6 * cubic * t))[5:-5], atol=1e-9)


def test_the_laid_tension_refuses_what_it_cannot_read():
    t = np.arange(0.0, 1.0, 0.01)
    x = np.zeros_like(t)
    for args, match in [((t**2, x, x), "even steps"), ((t, x[:-1], x), "one length"), ((t[:5], x[:5], x[:5]), "fit"),
                        ((t, np.where(t > 0.5, np.nan, x), x), "finite")]:
        with pytest.raises(touchdown.TouchdownError, match=match):
            lt.laid_part_tension(*args)
    with pytest.raises(touchdown.TouchdownError, match="half"):
        lt.laid_part_tension(t, x, x, half=0)
    for hold in (float("inf"), [1.0], "1"):
        with pytest.raises(touchdown.TouchdownError, match="hold"):
            lt.laid_part_tension(t, x, x, hold=hold)
    for laid in (np.full_like(t, np.inf), np.full_like(t, -1.0)):
        with pytest.raises(touchdown.TouchdownError, match="laid_length"):
            lt.laid_part_tension(t, x, laid)
    with pytest.raises(touchdown.TouchdownError, match="not representable"):  # a step whose square underflows
        lt.laid_part_tension(np.arange(100) * 1e-200, np.arange(100.0) ** 2, np.ones(100))
    gap = lt.laid_part_tension(t, x, np.where(t > 0.5, np.nan, 1.0))  # no touchdown there: NaN, not an error
    assert np.all(np.isnan(gap[t > 0.5]))
    assert np.all(np.isfinite(gap[5:50]))
    late = 1e12 + t  # far from t = 0 the spacing's roundoff is not unevenness
    assert np.allclose(lt.laid_part_tension(late, x, np.ones_like(t))[5:-5], 1.0)


@settings(max_examples=40, deadline=None)
@given(amp=st.floats(-1.0, 1.0), omega=st.floats(0.1, 5.0), laid=st.floats(0.0, 10.0), hold=st.floats(-5.0, 5.0))
def test_the_laid_tension_is_finite_and_second_order_in_the_record_step(amp, omega, laid, hold):
    t = np.arange(0.0, 2.0, 0.01)
    got = lt.laid_part_tension(t, amp * np.sin(omega * t), np.full_like(t, laid), hold=hold)[5:-5]
    exact = hold - laid * amp * omega**2 * np.sin(omega * t[5:-5])
    assert np.all(np.isfinite(got))
    assert np.max(np.abs(got - exact)) <= 0.01 * laid * abs(amp) * omega**4 + 1e-9


def _laid_speed(height, speed=1.0):
    """The laid part's x velocity (node 0) of touchdown.lowering_velocity: an independent route."""
    return float(touchdown.lowering_velocity(40, 8.0, height, speed)[0, 0])


@pytest.mark.parametrize("height", [0.3, 1.0, 2.5])
def test_the_quasi_static_laid_tension_is_the_laid_part_slowing_along_the_path(height):
    v, length, dh = 0.6, 8.0, 1e-5
    slope = (_laid_speed(height + dh) - _laid_speed(height - dh)) / (2 * dh)  # du/dh per unit V (u < 0)
    laid = length - math.sqrt(height * (height + 2))
    # u = V f(h), dh/dt = -V: du/dt = -V^2 f'(h), and the laid part's balance sigma- = H + mu laid du/dt
    assert lt.quasi_static_laid_tension(height, v, length) == pytest.approx(1.0 - laid * v * v * slope, rel=1e-8)
    assert lt.quasi_static_laid_tension(height, v, length) > 1.0  # slowing: it pulls back on the touchdown


@settings(max_examples=40, deadline=None)
@given(level=st.floats(0.1, 2.0), height=st.floats(0.05, 5.0), extra=st.floats(0.01, 10.0))
def test_the_quasi_static_onset_meets_its_level(level, height, extra):
    length = math.sqrt(height * (height + 2)) + extra
    v = lt.quasi_static_onset(level, height, length)
    k = (height + 1) / math.sqrt(height * (height + 2))
    if v is None:  # the laid part's pull keeps up with the touchdown's speed: no onset at any speed
        slope = 1 / ((height + 2) ** 2 * math.sqrt(height / (height + 2)))  # d/dh (h/L_s)
        assert k * k <= level * level * extra * slope * (1 + 1e-12)
    else:
        assert v * k / math.sqrt(lt.quasi_static_laid_tension(height, v, length)) == pytest.approx(level, rel=1e-9)
        assert v >= level / k  # the laid part's inertia raises sigma-: a later onset than the massless one


@settings(max_examples=60, deadline=None)
@given(height=st.floats(5e-324, 1e4), extra=st.floats(1e-9, 1e4), level=st.floats(1e-3, 10.0),
       speed=st.floats(1e-3, 1e3))
def test_the_quasi_static_estimates_are_finite_over_their_domain(height, extra, level, speed):
    length = math.sqrt(height) * math.sqrt(height + 2) + extra
    if length > touchdown.MAX_SPAN:
        with pytest.raises(touchdown.TouchdownError, match="length"):
            lt.quasi_static_onset(level, height, length)
        return
    v = lt.quasi_static_onset(level, height, length)
    assert v is None or (math.isfinite(v) and v > 0)
    assert math.isfinite(lt.quasi_static_laid_tension(height, speed, length))


def test_the_quasi_static_estimates_refuse_a_line_that_cannot_reach_the_floor():
    with pytest.raises(touchdown.TouchdownError, match="cannot reach"):
        lt.quasi_static_onset(0.8, 1.0, 1.5)
    with pytest.raises(touchdown.TouchdownError, match="speed"):
        lt.quasi_static_laid_tension(1.0, 0.0, 4.5)
    with pytest.raises(touchdown.TouchdownError, match="speed"):
        lt.quasi_static_laid_tension(1.0, 1e160, 4.5)  # beyond floating point
    with pytest.raises(touchdown.TouchdownError, match="height"):
        lt.quasi_static_onset(0.8, 2e154, 3e154)


def test_the_surge_is_slower_than_its_lower_bound_and_undamped():
    line = touchdown.Line(length=4.5, height=1.0, fairlead=2.0, window=0.05)
    r = lt.surge(line, 90, 4e-3, 30.0, 0.05)
    assert r["reason"] is None
    assert r["crossings"] >= 5
    assert r["estimate"] < r["period"] < 2 * r["estimate"]  # the estimate leaves out the suspended part's inertia
    assert 0.9 < r["decay"] <= 1.05  # nothing on a smooth floor damps it
    short = lt.surge(line, 90, 4e-3, 2.0, 0.05)
    assert short["period"] is None
    assert "too few" in short["reason"]
    with pytest.raises(touchdown.TouchdownError, match="kick"):
        lt.surge(line, 90, 4e-3, 2.0, 0.0)
