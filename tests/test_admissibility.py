"""Section VI: kinematics, admissibility maps and the kink criterion, claim by claim."""

import numpy as np
import pytest

from replicate import admissibility as ad
from replicate.scenes.admissibility import kinematics_check


def test_kinematics_satisfy_the_jump_conditions():
    out = kinematics_check(n=500)
    for kind in ("impact", "pickup"):
        assert out[kind]["samples"] == 500
        assert out[kind]["velocity_constraint_max"] < 1e-13
        assert out[kind]["shock_speed_max"] < 1e-13
        assert out[kind]["velocity_compatibility_max"] < 1e-13
    k = ad.impact_kinematics(2.0, 0.5)
    assert k["T1"] == 2.5 and k["sdot"] == -2.5
    k = ad.pickup_kinematics(2.0, 0.5)
    assert k["T2"] == 2.5 and k["sdot"] == -2.5
    with pytest.raises(ad.InadmissibleState):
        ad.impact_kinematics(-1.0, 0.0)


def test_symbolic_kinematics_in_the_audit(audit):
    assert audit["prose:impact_kinematics"].verdict == "holds-if"
    assert audit["prose:pickup_kinematics"].verdict == "holds-if"
    assert audit["prose:impact_speed_in_kink_criterion"].verdict == "fails"


@pytest.mark.parametrize("kind", ["impact", "pickup"])
def test_sign_map(kind):
    a, proj, allowed = ad.sign_map(kind, 181)
    assert allowed.any()
    if kind == "impact":  # every allowed pair has P.{t} <= 0
        assert np.all(proj[allowed] <= 1e-12)
    else:  # every allowed pair has P.{t} >= 0, zero only without a kink or along the plane
        assert np.all(proj[allowed] >= -1e-12)
        assert np.mean(proj[allowed] > 1e-12) > 0.9


def test_impact_admissible_wherever_a_reaction_exists():
    th, r = np.meshgrid(np.linspace(0.01, np.pi - 0.01, 60), np.linspace(0, 3, 61), indexing="ij")
    s = ad.supplies("impact", th, r)
    cls = ad.classify(s)
    assert np.all(cls[s["p"] > 1e-12] == ad.ADMISSIBLE)
    assert np.all(s["E"][cls == ad.ADMISSIBLE] <= 0)
    assert np.all(s["jump_sigma"][cls == ad.ADMISSIBLE] >= 0)  # tension cannot decrease
    assert np.allclose(s["E"], s["E_compatibility"], atol=1e-13)
    assert np.all(s["P_tangential"] == 0)


def test_pickup_never_admissible_unless_P_vanishes():
    th, r = np.meshgrid(np.linspace(0.01, np.pi - 0.01, 60), np.linspace(0, 3, 61), indexing="ij")
    s = ad.supplies("pickup", th, r)
    cls = ad.classify(s)
    assert not np.any(cls == ad.ADMISSIBLE)
    assert np.all(s["E"][s["p"] > 1e-12] > 0)
    lariat = ad.supplies("pickup", 1.0, 1.0)  # sigma = mu s0'^2: P = 0, E = 0
    assert abs(lariat["p"]) < 1e-15 and abs(lariat["E"]) < 1e-15


def test_kink_criterion_matches_projection_momentum():
    # P.N = -(sigma- - mu s0'^2) sin theta: positive exactly when |s0'| > sqrt(sigma-/mu)
    th = np.linspace(0.1, 3.0, 30)
    for r in (0.5, 0.99, 1.01, 2.0):
        s = ad.supplies("impact", th, r)
        assert np.allclose(s["p"], -(1.0 - r**2) * np.sin(th), atol=1e-14)
        assert np.all((s["p"] > 0) == (r > 1))


def test_criterion_holds_on_every_steady_arch():
    fr, th = np.meshgrid(np.geomspace(0.1, 1e3, 200), np.linspace(0, 1.5, 100), indexing="ij")
    ratio = ad.catenary_arch_criterion(fr, th)
    exists = np.isfinite(ratio)
    assert exists.any() and (~exists).any()
    assert np.all(ratio[exists] > 1)
    # no arch of a string where sigma- would be compressive
    assert np.all(fr[~exists] * np.cos(th[~exists]) <= 1 + 1e-12)


def test_transient_counter_example():
    c = ad.lowering_critical_speed(1.0)
    assert c == pytest.approx(np.sqrt(3) / 2, rel=1e-15)
    # slow lowering: |s0'| = h'(h + a)/L_s below sqrt(H/mu): the criterion fails
    h, a = 1.0, 1.0
    Ls = np.sqrt(h * h + 2 * h * a)
    slow = 0.5 * c
    assert slow * (h + a) / Ls < np.sqrt(a)


def test_bad_states_are_refused():
    with pytest.raises(ad.InadmissibleState, match="compression"):
        ad.supplies("impact", 1.0, 1.0, sigma_free=-1.0)
    with pytest.raises(ad.InadmissibleState):
        ad.supplies("impact", 4.0, 1.0)
    with pytest.raises(ValueError):
        ad.tangents("slide", 1.0)
