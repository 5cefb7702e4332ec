"""Contact-point measurements against shapes whose answers are known exactly."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from replicate.chain_scenes import contact_points as cp


def _chain(angles, h):
    """Nodes of a chain with the given link angles, from the origin."""
    steps = h * np.column_stack([np.cos(angles), np.sin(angles)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


@pytest.mark.parametrize("theta", [0.2, 0.7, 1.3])
def test_a_kink_reads_its_angle_on_both_sides(theta):
    h, n_floor, n_air = 0.01, 30, 30
    # floor, then a straight airborne run rising at theta (impact side: airborne toward +s)
    x = _chain(np.r_[np.zeros(n_floor), np.full(n_air, theta)], h)
    assert cp.contact_angle(x, n_floor, 1, 0.1, h) == pytest.approx(theta, abs=1e-12)
    # mirrored: the airborne run before the floor (pick-up side: airborne toward -s)
    xm = x[::-1].copy()
    xm[:, 0] *= -1
    assert cp.contact_angle(xm, n_air, -1, 0.1, h) == pytest.approx(theta, abs=1e-12)


def test_a_smooth_contact_reads_kappa_w_over_2():
    h, kappa, w = 1e-4, 2.0, 0.02
    s = (np.arange(400) + 0.5) * h
    angles = np.r_[np.zeros(100), kappa * s]  # curvature kappa from the contact node on
    x = _chain(angles, h)
    assert cp.contact_angle(x, 100, 1, w, h) == pytest.approx(kappa * w / 2, rel=1e-3)


@pytest.mark.parametrize("h", [2e-3, 1e-3, 5e-4])
@pytest.mark.parametrize(("theta", "kappa"), [(0.4, 0.0), (0.4, 5.0), (1.1, -3.0), (-0.5, 2.0)])
def test_a_kink_bends_within_its_first_link_at_any_curvature(theta, kappa, h):
    w = 0.02
    s = (np.arange(200) + 0.5) * h
    x = _chain(np.r_[np.zeros(100), theta + kappa * s], h)  # a kink theta, then curvature kappa
    # it turns within the first link (angle theta + kappa h/2): at h/4 of the angle beyond over its
    beyond, first = theta + kappa * 1.5 * w, theta + kappa * h / 2
    assert cp.bend_length(x, 100, 1, w, h) == pytest.approx(h / 4 * beyond / first, rel=1e-9)
    xm = x[::-1].copy()  # mirrored: the pick-up side, airborne toward -s
    xm[:, 0] *= -1
    assert cp.bend_length(xm, 200, -1, w, h) == pytest.approx(h / 4 * beyond / first, rel=1e-9)


@pytest.mark.parametrize("h", [1e-3, 5e-4, 2.5e-4])
def test_a_chain_wrapped_on_a_circle_bends_over_three_quarters_of_the_window_at_any_n(h):
    # nodes on a circle of radius r touching the floor at the contact: smooth, so the window's mean
    # angle reads w / (2 r) and the bend length 3 w / 4 (to O(h)), however fine the links
    r, w = 0.1, 0.02
    phi = np.arange(1, round(3 * w / h)) * h / r
    arc = np.column_stack([r * np.sin(phi), r * (1 - np.cos(phi))])
    x = np.vstack([np.column_stack([np.arange(-50, 1) * h, np.zeros(51)]), arc])
    assert cp.contact_angle(x, 50, 1, w, h) == pytest.approx(w / (2 * r), rel=2e-2)
    assert cp.bend_length(x, 50, 1, w, h) == pytest.approx(0.75 * w, abs=h)


def test_a_flat_chain_has_no_bend_to_read():
    x = _chain(np.zeros(100), 1e-3)
    with pytest.raises(cp.ContactError, match="no bend"):
        cp.bend_length(x, 10, 1, 0.02, 1e-3)
    assert math.isnan(cp.bend_length_or_nan(x, 10, 1, 0.02, 1e-3))
    with pytest.raises(cp.ContactError, match="beyond the window"):
        cp.bend_length(_chain(np.full(15, 0.3), 1e-3), 0, 1, 0.02, 1e-3)


def test_airborne_runs_and_the_contact_nodes():
    y = np.array([0, 0, 1e-3, 2e-3, 0, 0, 5e-10, 0, 1.0, 1.0])
    assert cp.airborne_runs(y) == [(2, 3), (8, 9)]


def test_floor_reaction_subtracts_the_weight_it_rests_under():
    weight = np.full(20, 0.5)
    impulse = weight * 0.1  # resting: weight times the interval
    impulse[10] += 0.3  # a concentrated impulse at the contact node
    assert cp.floor_reaction(impulse, 0.1, 10, 1, 0.05, 0.01, weight) == pytest.approx(3.0)
    assert cp.floor_reaction(impulse, 0.1, 3, 1, 0.05, 0.01, weight) == pytest.approx(0.0, abs=1e-15)


def test_airborne_tension_extrapolates_a_linear_profile_to_the_contact():
    tension = 1.0 + 0.5 * (np.arange(50) + 0.5) * 0.01  # linear in arclength
    assert cp.airborne_tension(tension, 0, 1, 0.1, 0.01) == pytest.approx(1.0, rel=1e-12)


def test_material_speed_of_a_staircase():
    t = np.linspace(0, 1, 101)
    s0 = np.floor(0.37 * t / 0.01) * 0.01  # a contact moving node by node at 0.37
    assert np.median(cp.material_speed(t, s0, span=5)) == pytest.approx(0.37, rel=0.05)


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda: cp.contact_angle(np.zeros((5, 2)), 2, 0, 0.1, 0.01), "direction"),
        (lambda: cp.contact_angle(np.zeros((3, 2)), 2, 1, 0.1, 0.01), "fewer than two links"),
        (lambda: cp.floor_reaction(np.zeros(5), 0.0, 2, 1, 0.1, 0.01, np.ones(5)), "interval"),
        (lambda: cp.material_speed(np.arange(3.0), np.arange(3.0), 2), "too few"),
    ],
)
def test_what_cannot_be_measured_is_refused(call, words):
    with pytest.raises(cp.ContactError, match=words):
        call()


@settings(max_examples=40, deadline=None)
@given(theta=st.floats(-1.5, 1.5), w=st.floats(0.02, 0.2), h=st.sampled_from([0.001, 0.005, 0.01]))
def test_contact_angle_is_finite_and_exact_on_straight_runs(theta, w, h):
    x = _chain(np.r_[np.zeros(40), np.full(400, theta)], h)
    got = cp.contact_angle(x, 40, 1, w, h)
    assert math.isfinite(got)
    assert got == pytest.approx(theta, abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(theta=st.floats(-1.2, 1.2), kappa=st.floats(-5.0, 5.0), w=st.floats(0.02, 0.2),
       h=st.sampled_from([0.001, 0.005]), direction=st.sampled_from([1, -1]))
def test_contact_curvature_reads_a_constant_turning_rate_on_either_side(theta, kappa, w, h, direction):
    s = (np.arange(300) + 0.5) * h
    x = _chain(np.r_[np.zeros(40), theta + kappa * s], h)  # a kink theta, then curvature kappa
    if direction == -1:  # mirrored: the airborne side before the floor
        x = x[::-1].copy()
        x[:, 0] *= -1
    node = 40 if direction == 1 else 300
    got = cp.contact_curvature(x, node, direction, w, h)
    assert math.isfinite(got)
    assert got == pytest.approx(kappa, abs=1e-6)
    with pytest.raises(cp.ContactError, match="fewer than two links"):
        cp.contact_curvature(x[:3], 2, 1, w, h)


def test_a_window_fit_reads_the_speed_of_a_staircase_that_local_slopes_squared_read_high():
    # a contact point stepping from node to node (s0 = h floor(s(t)/h)) at a decelerating speed,
    # after a stretch of 8 h landed at once just before the window: one fit over the window's own
    # records gets the mean s'^2 to 2 %; local slopes over 7 records reach back over the jump and,
    # squared, read it high
    h, t = 0.005, np.arange(-0.05, 0.3, 0.01)
    s = 0.8 * t - 0.5 * t**2 + 8 * h * (t > -0.005)
    stair = h * np.floor(s / h + 0.37)
    window = t >= -1e-12
    exact = (0.8 - t[window]) ** 2
    fitted = cp.window_speed(t[window], stair[window]) ** 2
    local = cp.material_speed(t, stair, span=3)[window] ** 2
    assert np.mean(fitted) == pytest.approx(np.mean(exact), rel=0.02)
    assert np.mean(local) > 1.2 * np.mean(exact)
    with pytest.raises(cp.ContactError, match="exist on every record"):
        cp.window_speed(t, np.where(t > 0.2, np.nan, stair))
    with pytest.raises(cp.ContactError, match="at least 4 records"):
        cp.window_speed(t[:3], stair[:3])
    far = t.copy()
    far[0] = -6.2e13  # hypothesis found it: the other times cluster, and the fit is ill-conditioned
    with pytest.raises(cp.ContactError, match="ill-conditioned"):
        cp.window_speed(far, stair)


def test_narrowing_reads_order_one_for_a_kink_and_zero_for_a_smooth_bend():
    from replicate.tasks.contacts import narrowing

    ns = [450, 900, 1800]
    assert narrowing(ns, [4.5 / n / 4 for n in ns]) == pytest.approx([1.0, 1.0], abs=1e-12)  # h/4
    assert narrowing(ns, [0.015, 0.015, 0.015]) == pytest.approx([0.0, 0.0], abs=1e-12)
    assert narrowing(ns, [0.0176, 0.0106, 0.0066]) == pytest.approx([0.7316, 0.6835], abs=1e-4)
    assert narrowing(ns, [0.01, None, 0.005]) is None
    assert narrowing([450], [0.01]) is None


@pytest.mark.parametrize(
    ("jumps", "orders", "call"),
    [
        ((9.0, 7.0, 4.0), None, "smooth"),  # below the smooth threshold at the finest N
        ((8.9, 7.8, 6.0), [-0.6, -0.8], "smooth"),  # between the thresholds, its bend widening
        ((8.9, 7.8, 6.0), [0.9, 0.2], "smooth"),  # its bend kept to within order 0.25
        ((8.9, 7.8, 6.0), [0.9, 0.6], "unclear"),  # between the thresholds, its bend narrowing
        ((8.9, 7.8, 6.0), None, "unclear"),
        ((22.0, 29.0, 32.0), [0.8, 0.5], "kinked"),
        ((22.0, 29.0, 32.0), [-0.2, -0.1], "kinked"),  # above the kink threshold, not falling
        ((40.0, 30.0, 20.0), None, "unclear"),  # above the kink threshold but falling with N
        ((40.0, 30.0, 25.0), None, "kinked"),  # falling less than the ratio 0.8 asks
    ],
)
def test_a_contact_is_called_from_its_jump_and_its_bend(jumps, orders, call):
    from replicate.tasks.contacts import classify, contact_call

    by_n = dict(zip(("450", "900", "1800"), jumps, strict=True))
    out = classify(by_n, 5.0, 15.0, orders, 0.25, falling_ratio=0.8)
    assert out["call"] == call
    th = {"smooth_deg": 5.0, "kink_deg": 15.0, "smooth_narrowing": 0.25, "falling_ratio": 0.8}
    assert contact_call(by_n, th, orders) == out
    # the ratio decides: 20 deg after 30 falls at 0.8, not at 0.6
    assert classify({"900": 30.0, "1800": 20.0}, 5.0, 15.0, falling_ratio=0.6)["call"] == "kinked"


@settings(max_examples=40, deadline=None)
@given(theta=st.floats(-1.5, 1.5), w=st.floats(0.02, 0.2), h=st.sampled_from([0.001, 0.005, 0.01]))
def test_bend_length_is_a_quarter_link_on_straight_runs_or_refused_where_flat(theta, w, h):
    assume(abs(abs(theta) - 0.035) > 1e-9)  # at the threshold itself, the mean's roundoff decides
    x = _chain(np.r_[np.zeros(40), np.full(600, theta)], h)
    if abs(theta) < 0.035:
        with pytest.raises(cp.ContactError, match="no bend"):
            cp.bend_length(x, 40, 1, w, h)
    else:
        assert cp.bend_length(x, 40, 1, w, h) == pytest.approx(h / 4, rel=1e-9)


def test_finite_median_leaves_out_what_is_not_finite_and_an_outlier_does_not_move_it():
    assert cp.finite_median(np.array([4e-4, 5e-4, np.nan, 2e-2, 4.5e-4])) == pytest.approx(4.75e-4)
    assert cp.finite_median(np.array([np.nan, np.inf])) is None
