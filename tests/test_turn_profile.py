"""The turn's plateau and width read from the tangent profile, against profiles known exactly."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from replicate.chain_scenes import turn_profile as tp
from replicate.chain_scenes.contact_points import ContactError
from replicate.continuum import moving_string as ms


def _chain(angles, h):
    """Nodes of a chain with the given link angles, from the origin."""
    steps = h * np.column_stack([np.cos(angles), np.sin(angles)])
    return np.vstack([[0.0, 0.0], np.cumsum(steps, axis=0)])


def _airborne(psi, h, n_floor=20):
    """A chain on the floor for n_floor links, then links whose angles are psi at their midpoints
    (s from the contact node); both as the impact side (+1) and mirrored, the pick-up side (-1)."""
    x = _chain(np.r_[np.zeros(n_floor), psi], h)
    xm = x[::-1].copy()
    xm[:, 0] *= -1
    return (x, n_floor, 1), (xm, len(psi), -1)


@pytest.mark.parametrize("theta", [0.2, 0.7, 1.3])
@pytest.mark.parametrize("h", [1e-2, 2.5e-3])
def test_a_straight_kink_reads_its_angle_and_a_width_of_0_4_h(theta, h):
    for x, contact, direction in _airborne(np.full(200, theta), h):
        s, a = tp.tangent_profile(x, contact, direction, h, 0.4)
        m = tp.measure_turn(s, a, (0.1, 0.3))
        assert m["plateau"] == pytest.approx(theta, abs=1e-12)
        assert m["width"] == pytest.approx(0.4 * h, rel=1e-9)  # 10 % at 0.05 h, 90 % at 0.45 h
        assert m["deficit_width"] == pytest.approx(h / 4, rel=1e-9)


@pytest.mark.parametrize(("radius", "theta"), [(0.05, 0.8), (0.2, 0.4)])
def test_a_circular_arc_reads_0_8_of_its_arclength(radius, theta):
    h = 1e-3
    s_mid = (np.arange(800) + 0.5) * h
    psi = np.minimum(s_mid / radius, theta)  # an arc of radius R out to the angle theta, then straight
    arc = radius * theta
    for x, contact, direction in _airborne(psi, h):
        s, a = tp.tangent_profile(x, contact, direction, h, 0.79)
        m = tp.measure_turn(s, a, (arc + 0.2, 0.75))
        assert m["plateau"] == pytest.approx(theta, abs=1e-12)
        assert m["width"] == pytest.approx(0.8 * arc, rel=1e-9)
        assert m["deficit_width"] == pytest.approx(arc / 2, rel=2e-3)


@pytest.mark.parametrize("ell", [0.005, 0.02])
def test_the_exponential_layer_reads_ell_ln_9(ell):
    h, theta = ell / 50, 0.6
    s_mid = (np.arange(1500) + 0.5) * h
    psi = ms.point_turn_angle(s_mid, 2 * theta, ell)  # one side of the layer: theta (1 - exp(-s/ell))
    for x, contact, direction in _airborne(psi, h):
        s, a = tp.tangent_profile(x, contact, direction, h, 30 * ell)
        m = tp.measure_turn(s, a, (15 * ell, 29 * ell))
        assert m["plateau"] == pytest.approx(theta, rel=1e-6)
        assert m["width"] == pytest.approx(ell * math.log(9.0), rel=1e-4)
        assert m["deficit_width"] == pytest.approx(ell, rel=1e-3)


@settings(max_examples=40, deadline=None)
@given(theta=st.floats(0.1, 1.4), kappa=st.floats(-2.0, 2.0), n=st.integers(100, 2000))
def test_a_kink_on_a_curved_arch_reads_the_angle_at_the_contact(theta, kappa, n):
    """The plateau is the airborne side's line extrapolated to the contact: on a side that curves
    at kappa beyond a kink, the kink's own angle; the width, read against that line, 0.4 h."""
    assume(theta - kappa * 0.3 > 0.05)  # the side stays a turn up to the band's far end
    h = 1.0 / n
    s_mid = (np.arange(round(0.3 / h)) + 0.5) * h
    for x, contact, direction in _airborne(theta - kappa * s_mid, h):
        s, a = tp.tangent_profile(x, contact, direction, h, 0.3)
        m = tp.measure_turn(s, a, (0.1, 0.25))
        assert m["plateau"] == pytest.approx(theta, abs=1e-9)
        assert m["width"] == pytest.approx(0.4 * h, rel=1e-9)


def test_a_band_inside_the_turn_and_a_flat_chain_are_refused():
    h = 1e-3
    s_mid = (np.arange(500) + 0.5) * h
    (x, c, d), _ = _airborne(np.minimum(s_mid / 0.1, 0.5), h)  # the turn ends at s = 0.05
    s, a = tp.tangent_profile(x, c, d, h, 0.4)
    with pytest.raises(ContactError, match="band does not lie beyond the turn"):
        tp.measure_turn(s, a, (0.03, 0.3))
    assert tp.measure_or_none(s, a, (0.03, 0.3)) is None
    (x, c, d), _ = _airborne(np.full(300, 1e-3), h)
    s, a = tp.tangent_profile(x, c, d, h, 0.2)
    with pytest.raises(ContactError, match="no turn"):
        tp.measure_turn(s, a, (0.05, 0.15))


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"direction": 0}, "direction"), ({"h": -1.0}, "h"), ({"extent": 0.0}, "extent"),
    ({"contact": 99}, "contact"), ({"extent": 1e-4}, "fewer than two links"),
])
def test_bad_arguments_are_named(kwargs, match):
    (x, c, d), _ = _airborne(np.full(30, 0.5), 1e-2)
    args = {"x": x, "contact": c, "direction": d, "h": 1e-2, "extent": 0.2, **kwargs}
    with pytest.raises(ContactError, match=match):
        tp.tangent_profile(**args)


@pytest.mark.parametrize("band", [(0.2, 0.1), (0.0, 0.1), (0.1,), (math.nan, 0.2)])
def test_a_bad_band_is_refused(band):
    (x, c, d), _ = _airborne(np.full(30, 0.5), 1e-2)
    s, a = tp.tangent_profile(x, c, d, 1e-2, 0.25)
    with pytest.raises(ContactError, match="band"):
        tp.measure_turn(s, a, band)
