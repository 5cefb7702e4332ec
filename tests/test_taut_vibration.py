"""The taut vibration sweep: the turn width, the records' classes, the width's call along N, the
claim and its control, and one short run of the discrete chain."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.chain_scenes import taut_vibration as tv
from replicate.chain_scenes import touchdown
from replicate.tasks import vibration_sweep as vs


def _arc(kappa, h, n, laid=5):
    """Nodes along the floor, then a circular arc of curvature kappa tangent to it, spacing h."""
    s = np.arange(n + 1) * h
    u = np.maximum(s - laid * h, 0.0)
    x = np.where(s <= laid * h, s, laid * h + np.sin(kappa * u) / kappa)
    y = np.where(s <= laid * h, 0.0, (1 - np.cos(kappa * u)) / kappa)
    return x, y


@pytest.mark.parametrize("h", [0.02, 0.01, 0.005])
def test_a_smooth_turn_reads_angle_over_curvature_at_every_spacing(h):
    kappa, angle = 1.0, math.radians(10.0)
    x, y = _arc(kappa, h, 200)
    w = tv.turn_width(x, y, 5, h, angle)
    assert w == pytest.approx(angle / kappa, rel=1e-9)  # the chord at midpoint s lies at angle kappa s exactly


@given(st.floats(min_value=0.2, max_value=5.0), st.floats(min_value=2.0, max_value=40.0),
       st.integers(min_value=20, max_value=200))
def test_any_circular_turn_reads_its_angle_over_its_curvature_to_a_link(kappa, angle_deg, links_per_radius):
    h, angle = 1.0 / (kappa * links_per_radius), math.radians(angle_deg)
    n = math.ceil(1.5 * angle / (kappa * h)) + 10
    x, y = _arc(kappa, h, n)
    # a chord of a circle lies at the angle of its midpoint: linear interpolation is exact
    assert tv.turn_width(x, y, 5, h, angle) == pytest.approx(angle / kappa, rel=1e-9)


def test_a_kink_turns_within_its_first_link():
    h, theta = 0.01, math.radians(30.0)
    x = np.r_[np.arange(6) * h, 5 * h + np.arange(1, 30) * h * math.cos(theta)]
    y = np.r_[np.zeros(6), np.arange(1, 30) * h * math.sin(theta)]
    # the first chord's midpoint (s = h/2) already lies at 30 deg: 10 deg is reached a third of the way there
    assert tv.turn_width(x, y, 5, h, math.radians(10.0)) == pytest.approx(h / 6, rel=1e-12)


def test_a_side_that_never_turns_that_far_has_no_width():
    x, y = np.arange(20) * 0.1, np.zeros(20)
    assert math.isnan(tv.turn_width(x, y, 3, 0.1, 0.1))


@given(st.one_of(st.floats(max_value=0.0), st.floats(min_value=math.pi / 2, max_value=10.0)))
def test_an_angle_outside_zero_to_a_right_angle_is_refused(angle):
    x, y = _arc(1.0, 0.01, 40)
    with pytest.raises(touchdown.TouchdownError, match="angle"):
        tv.turn_width(x, y, 5, 0.01, angle)


@pytest.mark.parametrize("contact", [-1, 40, 41, 2.5])
def test_a_contact_node_without_a_node_after_it_is_refused(contact):
    x, y = _arc(1.0, 0.01, 40)
    with pytest.raises(touchdown.TouchdownError, match="contact"):
        tv.turn_width(x, y, contact, 0.01, 0.1)


def test_records_split_by_the_touchdown_s_motion_and_slack_never_kinks():
    series = {  # laying kinked, laying taut smooth, laying slack with a large force, pick-up, at rest
        "sigma": np.array([0.5, 0.5, 0.0, 0.5, 0.5]),
        "speed": np.array([1.0, 0.2, 2.0, -0.3, 1e-14]),
        "force": np.array([0.2, 0.0, 3.0, 0.0, 0.2]),
    }
    with np.errstate(divide="ignore"):
        series["criterion"] = np.abs(series["speed"]) / np.sqrt(series["sigma"])
    c = tv.classify(series, reaction_min=0.05, slack_tension=0.05)
    assert c["records"] == 5
    assert c["taut_fraction"] == pytest.approx(4 / 5)
    assert (c["laying"]["above_with_reaction"], c["laying"]["taut"], c["laying"]["slack"]) == (1, 2, 1)
    assert c["laying_kinked_fraction"] == pytest.approx(1 / 2)
    assert (c["pickup"]["taut"], c["pickup"]["above_with_reaction"]) == (1, 0)
    assert c["laying_criterion_median"] == pytest.approx(np.median([1 / math.sqrt(0.5), 0.2 / math.sqrt(0.5)]))


def test_the_laid_part_s_balance_is_exact_for_a_uniformly_accelerated_floor_end():
    t = np.linspace(0.0, 1.0, 11)
    series = {"t": t, "floor_end_x": -0.5 + 0.5 * (-0.3) * t**2, "touchdown_s": np.full(11, 2.0)}
    assert tv.laid_tension(series) == pytest.approx(np.full(11, 1.0 - 2.0 * 0.3), rel=1e-12)
    assert tv.laid_tension(series, tension=0.5) == pytest.approx(np.full(11, 0.5 - 0.6), rel=1e-12)


def test_the_laid_part_s_balance_matches_the_chain_s_touchdown_tension_while_taut():
    """An independent route to sigma-: Newton on the laid chain against the tension the engine's
    constraint solve gives at the touchdown."""
    line = touchdown.Line(length=5.0, height=2.0, fairlead=3.0, window=0.2)
    r = tv.run_point(line, 1.0, 0.3, 60, 4e-3, ramp_periods=0.5, measure_periods=0.5, record_dt=0.04,
                     max_halvings=3, turn_angle=math.radians(10.0))
    s = r["series"]
    balance = tv.laid_tension(s)
    inner = slice(2, -2)  # away from the ends, where the second differences are one-sided
    assert np.median(np.abs(s["sigma"][inner] - balance[inner])) < 0.05
    assert np.ptp(s["sigma"][inner]) > 0.2  # the tension does swing: the agreement is not that of constants


PARAMS = {"thresholds": {"width_rel_tol": 0.1, "reaction_min": 0.05, "slack_tension": 0.05, "kinked_fraction": 0.1,
                         "turn_angle_deg": 10.0, "taut_min": 0.9}}


def _rows(widths, ns=(100, 200, 400), length=5.0, key="pickup_turn_width"):
    return [{"N": n, key: w, "link": length / n} for n, w in zip(ns, widths, strict=True)]


def test_a_width_that_converges_in_n_is_smooth_and_one_that_follows_the_link_is_kinked():
    smooth = vs._width_study(_rows([0.16, 0.147, 0.139]), PARAMS, None)
    assert smooth["call"] == "smooth"
    assert smooth["error_estimate"] == pytest.approx(0.008, rel=1e-9)
    kink = vs._width_study(_rows([0.0125, 0.00625, 0.003125]), PARAMS, None)  # h/4 at every N
    assert kink["call"] == "kinked"
    assert kink["finest_in_links"] == pytest.approx(0.25)
    # still narrowing by more than the tolerance, but many links wide: not a call either way
    assert vs._width_study(_rows([0.4, 0.25, 0.16]), PARAMS, None)["call"] == "unclear"


def test_a_width_that_moves_with_dt_is_not_called_smooth():
    # four N values converging geometrically: the extrapolate's own error estimate is small, and
    # the dt change must still be counted
    rows = _rows([0.17, 0.15, 0.14, 0.135], ns=(50, 100, 200, 400))
    steady = [{"N": 200, "dt": 2e-3, "pickup_turn_width": 0.147}, {"N": 200, "dt": 1e-3, "pickup_turn_width": 0.146}]
    moving = [steady[0], {"N": 200, "dt": 1e-3, "pickup_turn_width": 0.12}]
    held = vs._width_study(rows, PARAMS, None, dt_rows=steady)
    assert held["call"] == "smooth"
    assert held["change_in_dt"] == pytest.approx(0.001, rel=1e-9)
    assert vs._width_study(rows, PARAMS, None, dt_rows=moving)["call"] == "unclear"


def test_the_pickup_call_needs_every_call_smooth_and_one_at_least():
    assert vs._combined(["smooth", "smooth"]) == "smooth"
    assert vs._combined(["smooth", "unclear"]) == "unclear"
    assert vs._combined(["unclear", "kinked"]) == "kinked"
    assert vs._combined([]) == "unclear"


def test_only_the_taut_study_points_decide_the_pickup_call():
    widths = [{"call": "smooth", "taut": True}, {"call": "unclear", "taut": False}]
    assert vs._pickup_call(widths) == "smooth"
    assert vs._pickup_call([{**w, "taut": True} for w in widths]) == "unclear"
    assert vs._pickup_call([{**w, "taut": False} for w in widths]) == "unclear"  # no taut point: no call


def _summary(kinked_speeds, width_call, control_width_call, noise=0.03, control_kinked=False):
    points = [{"peak_speed": v, "down_kinked": v in kinked_speeds, "omega": 1.0} for v in (0.2, 0.4, 0.6, 0.8)]
    widths = [{"call": width_call, "finest": 0.14, "error_estimate": 0.008, "peak_speed": 0.4, "taut": True}]
    return {"points": points, "pickup_widths": widths, "pickup_call": width_call,
            "noise_floor": {"reaction": noise, "reaction_min": 0.05, "above": noise < 0.05},
            "thresholds_by_omega": {}, "taut_fraction_min": 0.5,
            "control": {"omega": 1.25, "amplitude": 0.8, "accel_over_g": 1.25, "taut_fraction": 0.6,
                        "laying_kinked": 0, "down_kinked": control_kinked,
                        "laying_width": {"call": control_width_call, "finest": 0.002, "width": [0.007, 0.004, 0.002]}}}


def test_the_claim_needs_a_threshold_above_the_noise_and_a_smooth_pickup_and_its_control_differs():
    th = PARAMS["thresholds"]
    full = vs.claims(_summary({0.6, 0.8}, "smooth", "kinked"), th, [])["vibrated-touchdown"]
    assert full["call"] == "reproduced"
    assert full["measured"]["down"]["threshold"] == 0.6
    assert full["control"]["call"] == "not reproduced"
    every = vs.claims(_summary({0.2, 0.4, 0.6, 0.8}, "smooth", "kinked"), th, [])["vibrated-touchdown"]
    assert every["call"] == "partly"  # every forcing kinks: no threshold is found
    noisy = vs.claims(_summary({0.6, 0.8}, "smooth", "kinked", noise=0.08), th, [])["vibrated-touchdown"]
    assert noisy["call"] == "partly"  # the reaction threshold does not clear the noise floor
    none = vs.claims(_summary(set(), "smooth", "kinked"), th, [])["vibrated-touchdown"]
    assert none["call"] == "partly"
    assert none["control"]["call"] != none["call"]


def test_a_sweep_point_at_or_beyond_a_omega_squared_g_is_refused(tmp_path):
    p = {"line": {"length": 5.0, "height": 2.0, "fairlead": 3.0, "window": 0.05}, "omegas": [1.2],
         "peak_speeds": [0.9], "thresholds": PARAMS["thresholds"], "n_fixed": 40, "dt_fixed": 4e-3}
    with pytest.raises(touchdown.TouchdownError, match="A omega\\^2"):
        vs.sweep(p, tmp_path / "a.csv", tmp_path / "b.csv", tmp_path / "c.json")


def test_a_slow_forcing_keeps_the_line_taut_and_its_touchdown_below_the_wave_speed():
    line = touchdown.Line(length=5.0, height=2.0, fairlead=3.0, window=0.2)
    r = tv.run_point(line, 1.0, 0.1, 40, 4e-3, ramp_periods=0.5, measure_periods=0.5, record_dt=0.04,
                     max_halvings=3, turn_angle=math.radians(10.0))
    s = r["series"]
    assert s["t"][0] >= 0.5 * r["period"] - 1e-9  # the ramp is forgotten
    c = tv.classify(s, reaction_min=0.05, slack_tension=0.05)
    assert c["taut_fraction"] == 1.0
    assert c["laying"]["above_with_reaction"] == 0
    pick = s["speed"] < -tv.STILL
    # a catenary of parameter a = 1 turns 10 deg within about 10 deg / (1/a) = 0.17 a of its touchdown
    assert np.nanmedian(s["turn_width"][pick]) == pytest.approx(math.radians(10.0), rel=0.35)
