"""The bubble and touchdown scenes: their set-ups against closed forms, and a cheap run of each."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.chain import simulate
from replicate.chain_scenes import bubble as bb
from replicate.chain_scenes import touchdown as td
from replicate.tasks import bubble as scene_bubble


# ------------------------------------------------------------------------------------------
# the bubble
# ------------------------------------------------------------------------------------------
def test_the_flank_angle_and_the_blade_path():
    sc = bb.BubbleScene()
    assert math.degrees(sc.flank_angle) == pytest.approx(36.86989764584401, abs=1e-12)  # acos(0.8)
    c = sc.blade_centre(np.array([0.0, sc.rise_time, 0.5 * (sc.rise_time + sc.t_withdraw), sc.t_end]))
    top = c[:, 1] + sc.blade_radius
    assert top[0] < 0
    assert top[-1] < 0
    assert top[1] == pytest.approx(sc.blade_protrusion)
    assert top[2] == pytest.approx(sc.blade_protrusion)


def test_a_coarse_bubble_kinks_at_the_blade_and_at_impact_once_free():
    sc = bb.BubbleScene()
    r = bb.run(sc, 250, 1e-3)
    ph = bb.phase_summary(sc, r["series"])
    assert ph["blade"]["pickup_jump_deg"] > 15  # the blade holds a pick-up kink
    assert ph["free"]["impact_jump_deg"] > 30  # a kink at impact once free
    assert ph["blade"]["impact_jump_deg"] < ph["free"]["impact_jump_deg"] / 3
    # the floor gives the pick-up next to no reaction (1.2e-3 here, against 0.3 at the free impact)
    assert abs(ph["blade"]["pickup_force"]) < 0.03 * ph["free"]["impact_force"]
    assert r["length_error"] < 1e-10


@pytest.mark.parametrize(
    ("kw", "words"),
    [
        ({"back_tension": 1.2}, "back_tension"),
        ({"blade_protrusion": 0.03}, "protrusion"),
        ({"t_withdraw": 5.0}, "withdraw"),
        ({"free_window": (2.0, 9.0)}, "free_window"),
        ({"length": 2.0}, "longer"),
        ({"window": -1.0}, "window"),
    ],
)
def test_an_inadmissible_bubble_is_refused(kw, words):
    with pytest.raises(bb.BubbleError, match=words):
        bb.BubbleScene(**kw)


# ------------------------------------------------------------------------------------------
# the touchdown
# ------------------------------------------------------------------------------------------
def test_the_catenary_line_has_its_links_and_reaches_the_fairlead():
    x = td.catenary_line(400, 4.0, 1.0, 3.0)
    ell = np.hypot(*np.diff(x, axis=0).T)
    assert ell.max() <= 0.01 * (1 + 1e-12)  # chords of the catenary a hair short
    assert ell.min() > 0.01 * (1 - 1e-4)
    assert x[-1] == pytest.approx([3.0, 1.0], abs=1e-12)
    assert np.all(x[:, 1] >= 0)


def test_the_lowering_velocity_is_the_derivative_of_the_family_of_lines():
    """An independent route: finite differences in h of the lines themselves."""
    n, length, h, dh = 300, 3.0, 1.2, 1e-6
    v = td.lowering_velocity(n, length, h, 1.0)
    up, down = (td.catenary_line(n, length, hh, 2.0) for hh in (h + dh, h - dh))
    assert np.max(np.abs(v - (-(up - down) / (2 * dh)))) < 1e-6
    assert v[-1] == pytest.approx([0.0, -1.0], abs=1e-12)  # the fairlead goes straight down


def test_a_static_line_holds_its_tension_and_curvature_at_touchdown():
    line = td.Line(length=4.0, height=1.0, fairlead=3.0, window=0.05)
    path = td.lowering_path(3.0, 1.0, 1e-9)  # (all but) at rest
    r = td.run(line, path, 400, 1e-3, 0.5)
    s = r["series"]
    assert np.allclose(s["sigma"], 1.0, atol=2e-3)  # sigma- = H = mu g a
    assert np.allclose(s["jump"], 0.05 / 2, atol=5e-3)  # kappa w / 2, kappa = 1/a at the touchdown
    assert np.abs(s["force"]).max() < 0.01


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda: td.catenary_line(10, 1.0, 2.0, 0.0), "cannot reach"),
        (lambda: td.catenary_line(10, 5.0, -1.0, 0.0), "height"),
        (lambda: td.lowering_path(1.0, 0.5, 1.0)(np.array([0.0, 1.0])), "reach the floor"),
    ],
)
def test_an_inadmissible_line_is_refused(call, words):
    with pytest.raises(td.TouchdownError, match=words):
        call()


@settings(max_examples=40, deadline=None)
@given(height=st.floats(1e-3, 50.0), a=st.floats(1e-2, 50.0))
def test_catenary_line_domain(height, a):
    length = math.sqrt(height**2 + 2 * height * a) * 1.5
    x = td.catenary_line(50, length, height, 0.0, a)
    assert np.all(np.isfinite(x))
    assert x[-1, 1] == pytest.approx(height, rel=1e-9)


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda: td.vibration_path(0.0, 1.0, 1.5, 2.0, 1.0), "into the floor"),
        (lambda: td.vibration_path(0.0, 1.0, 0.3, float("nan"), 1.0), "omega"),
        (lambda: td.lowering_path(0.0, 1.0, 0.0), "speed"),
    ],
)
def test_an_inadmissible_motion_is_refused(call, words):
    with pytest.raises(td.TouchdownError, match=words):
        call()


@pytest.mark.parametrize("n_links", [56, 112])
def test_the_blade_holds_a_chain_whose_links_are_longer_than_its_radius(n_links):
    # L/N = 4 r and 2 r: the blade's top could pass between two nodes; it touches the links instead
    scene = bb.BubbleScene()
    m = bb.model(scene, n_links)
    assert m.h > scene.blade_radius
    s0 = m.state(np.column_stack([scene.chain_start + np.arange(n_links + 1) * m.h, np.zeros(n_links + 1)]))
    r = simulate(m, s0, 1.5, 2.5e-4, record_every=40)
    assert r.success
    c = scene.blade_centre(r.t)
    a, d = r.x[:, :-1], r.x[:, 1:] - r.x[:, :-1]
    s = np.clip(np.einsum("rki,rki->rk", c[:, None] - a, d) / np.einsum("rki,rki->rk", d, d), 0, 1)
    gap = np.hypot(*(a + s[..., None] * d - c[:, None]).transpose(2, 0, 1)) - scene.blade_radius
    assert gap.min() > -1e-4 * scene.blade_radius  # measured -5.5e-6 and -1.7e-5
    assert r.x[:, :, 1].max() > scene.blade_protrusion  # lifted over the blade


def _bubble_summary(blade, free, wave, finest=1800):
    ns = ("450", "900", str(finest))
    return {"finest": {"N": finest},
            "phases": {"blade": {"pickup_jump_deg": {"by_n": dict(zip(ns, blade, strict=True))}},
                       "free": {"pickup_jump_deg": {"by_n": dict(zip(ns, free, strict=True))},
                                "pickup_criterion": {"by_n": dict(zip(ns, wave, strict=True))}}}}


@pytest.mark.parametrize(
    ("free", "wave", "carried"),
    [
        ((9.9, 23.0, 31.6), (0.81, 0.84, 0.92), True),  # the ci bubble: the blade's kink, kept
        ((9.9, 23.0, 24.0), (0.81, 0.84, 0.92), False),  # a jump that fell a quarter short of the blade's
        ((9.9, 23.0, 31.6), (0.81, 0.84, 0.70), False),  # a pick-up slower than the wave speed
        ((9.9, 23.0, 36.0), (0.81, 0.84, 1.10), True),  # 1.125 and 1.10: within 0.15
    ],
)
def test_the_free_pickup_carries_the_blades_kink_only_if_both_readings_are_near_one(free, wave, carried):
    s = _bubble_summary((22.4, 28.7, 32.0), free, wave)
    out = scene_bubble.carried_kink(s, 0.15)
    assert out["free_pickup_carries_blade_kink"] is carried
    assert out["free_pickup_jump_over_blade_by_n"]["1800"] == pytest.approx(free[-1] / 32.0, rel=1e-12)
    assert out["free_pickup_jump_over_blade_by_n"]["450"] == pytest.approx(9.9 / 22.4, rel=1e-12)
