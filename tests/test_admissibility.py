"""Section VI: kinematics, admissibility maps and the kink criterion, claim by claim."""

import numpy as np
import pytest

from replicate.continuum import admissibility as ad
from replicate.continuum import steady_arch
from replicate.tasks.admissibility import kinematics_check


def test_kinematics_satisfy_the_jump_conditions():
    out = kinematics_check(n=500)
    for kind in ("impact", "pickup"):
        assert out[kind]["samples"] == 500
        assert out[kind]["velocity_constraint_max"] < 1e-13
        assert out[kind]["shock_speed_max"] < 1e-13
        assert out[kind]["velocity_compatibility_max"] < 1e-13
    k = ad.impact_kinematics(2.0, 0.5)
    assert k["T1"] == 2.5
    assert k["sdot"] == -2.5
    k = ad.pickup_kinematics(2.0, 0.5)
    assert k["T2"] == 2.5
    assert k["sdot"] == -2.5
    with pytest.raises(ad.InadmissibleState):
        ad.impact_kinematics(-1.0, 0.0)


def test_symbolic_kinematics_in_the_audit(audit):
    assert audit["prose:impact_kinematics"].verdict == "holds-if"
    assert audit["prose:pickup_kinematics"].verdict == "holds-if"
    assert audit["prose:impact_speed_in_kink_criterion"].verdict == "fails"


@pytest.mark.parametrize("kind", ["impact", "pickup"])
def test_sign_map(kind):
    _a, proj, allowed = ad.sign_map(kind, 181)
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
    assert abs(lariat["p"]) < 1e-15
    assert abs(lariat["E"]) < 1e-15


def test_kink_criterion_matches_projection_momentum():
    # P.N = -(sigma- - mu s0'^2) sin theta: positive exactly when |s0'| > sqrt(sigma-/mu)
    th = np.linspace(0.1, 3.0, 30)
    for r in (0.5, 0.99, 1.01, 2.0):
        s = ad.supplies("impact", th, r)
        assert np.allclose(s["p"], -(1.0 - r**2) * np.sin(th), atol=1e-14)
        assert np.all((s["p"] > 0) == (r > 1))


def test_closed_form_criterion_on_arches_and_its_domain():
    fr, th = np.meshgrid(np.geomspace(1.01, 1e3, 50), np.linspace(0, 1.5, 20), indexing="ij")
    ok = fr * np.cos(th) > 1
    ratio = ad.catenary_arch_criterion(fr[ok], th[ok])
    assert np.all(ratio > 1)
    # no arch of a string where sigma- would be compressive: refused, not NaN
    with pytest.raises(ad.InadmissibleState, match="no steady arch"):
        ad.catenary_arch_criterion(0.5, 0.0)
    for bad in ((float("nan"), 0.1), (2.0, float("nan")), (2.0, 1.6), (-1.0, 0.1)):
        with pytest.raises(ad.InadmissibleState, match="froude"):
            ad.catenary_arch_criterion(*bad)


@pytest.mark.parametrize("height", [0.003, 0.1, 0.5, 2.0])
def test_steady_arch_from_the_bulk_equation(height):
    arch = steady_arch.solve_arch(height, tol=1e-10)
    a = steady_arch.catenary_parameter(height)
    # the boundary-value solution is the catenary, without having been told so
    assert arch.catenary_error < 1e-9
    assert arch.tau_minus == pytest.approx(-(a + height), rel=1e-9)
    assert np.tan(arch.contact_angle) == pytest.approx(np.sinh(0.5 / a), rel=1e-8)
    # at every flow speed with a string arch the criterion holds at the touchdown, and it agrees
    # with the closed form of catenary_arch_criterion
    c_min = steady_arch.minimum_flow_speed(arch)
    for c in c_min * np.array([1.0001, 1.1, 2.0, 30.0]):
        ratio = steady_arch.criterion_ratio(arch, c)
        assert ratio > 1
        assert ratio == pytest.approx(float(ad.catenary_arch_criterion(c * c / a, arch.contact_angle)), rel=1e-7)
    with pytest.raises(steady_arch.ArchError, match="tensile"):
        steady_arch.criterion_ratio(arch, 0.999 * c_min)


def test_steady_arch_fails_when_the_bulk_equation_is_broken(monkeypatch):
    # flip the sign of gravity in the tangential balance: the solve no longer gives the catenary
    real = steady_arch.solve_bvp

    def flipped(rhs, bc, x, y, p, **kw):
        kw["max_nodes"] = 5000
        return real(lambda xi, st, pp: rhs(xi, st, pp) * np.array([[1], [-1], [1], [1]]), bc, x, y, p=p, **kw)

    monkeypatch.setattr(steady_arch, "solve_bvp", flipped)
    # refused, whether collocation fails or converges to a curve that is not the catenary
    with pytest.raises(steady_arch.ArchError, match=r"off the catenary|solve_bvp failed"):
        steady_arch.solve_arch(0.5)


def test_a_converged_arch_that_misses_its_tol_is_refused(monkeypatch):
    # a collocation that reports success on a shape 1e-4 off: success must mean the answer meets tol
    real = steady_arch.solve_bvp

    def off(*args, **kw):
        sol = real(*args, **kw)
        sol.y[3] *= 1 + 1e-4
        return sol

    assert steady_arch.solve_arch(0.5, tol=1e-6).catenary_error <= 1e-6
    monkeypatch.setattr(steady_arch, "solve_bvp", off)
    with pytest.raises(steady_arch.ArchError, match="off the catenary, more than tol"):
        steady_arch.solve_arch(0.5, tol=1e-6)
    assert steady_arch.solve_arch(0.5, tol=1e-2).catenary_error <= 1e-2  # 1e-4 off meets a tol of 1e-2


@pytest.mark.parametrize(
    ("kw", "name"),
    [({"height": 0.0}, "height"), ({"height": float("nan")}, "height"), ({"height": True}, "height"),
     ({"height": 0.5, "tol": -1.0}, "tol"), ({"height": 0.5, "nodes": 2.5}, "nodes"),
     ({"height": 1.0, "tol": 10.0}, "tol"), ({"height": 1.0, "tol": 1e-20}, "tol"),
     ({"height": 1.0, "nodes": 10**6}, "nodes must")],
)
def test_steady_arch_bad_input(kw, name):
    with pytest.raises(steady_arch.ArchError, match=name):
        steady_arch.solve_arch(**kw)


def test_lowering_outcome_is_computed_not_chosen():
    from replicate.tasks.admissibility import lowering

    c = ad.lowering_critical_speed(1.0)
    assert c == pytest.approx(np.sqrt(3) / 2, rel=1e-15)
    p = {"a_over_h_min": 0.1, "a_over_h_max": 10.0, "n_a_over_h": 5, "lowering_a_over_h": [1.0],
         "lowering_speeds": [0.5, 0.86, 0.87, 1.5]}
    _, low = lowering(p)
    assert [e["kink"] for e in low["examples"]] == [False, False, True, True]
    assert low["closed_form_vs_geometry_rel_error_max"] < 1e-8
    with pytest.raises(ad.InadmissibleState, match="a_over_h"):
        ad.lowering_critical_speed(float("nan"))


def test_bad_states_are_refused():
    with pytest.raises(ad.InadmissibleState, match="compression"):
        ad.supplies("impact", 1.0, 1.0, sigma_free=-1.0)
    with pytest.raises(ad.InadmissibleState):
        ad.supplies("impact", 4.0, 1.0)
    with pytest.raises(ad.InadmissibleState, match="kind"):
        ad.tangents("slide", 1.0)


def test_the_sagging_control_fails_where_the_arch_holds():
    """The arches' control: the same touchdown with the curvature term's sign flipped has
    sigma- = mu c^2 - tau- > mu c^2, so mu c^2/sigma- - 1 = q/(1 - q) with q = tau-/c^2 < 0."""
    from replicate.tasks.admissibility import sagging_margin

    assert sagging_margin(-0.5, 1.0) == pytest.approx(1.0 / 1.5 - 1.0)
    assert sagging_margin(-2.0, 10.0) == pytest.approx(1.0 / 1.02 - 1.0)
    assert sagging_margin(-1e-300, 1e-100) < 0 < 1  # no overflow of c^2


def test_the_arches_control_is_the_claims_test_on_sagging_lines():
    from replicate.tasks import admissibility as task

    p = {"arch_height_min": 0.1, "arch_height_max": 1.0, "n_arch_height": 2, "arch_speed_min": 1.0,
         "arch_speed_max": 3.0, "n_arch_speed": 2, "arch_tol": 1e-8}
    _rows, s = task.catenary(p)
    assert s["criterion_holds_everywhere"] is True
    assert s["sagging_criterion_holds_everywhere"] is False
    assert s["sagging_max_margin"] < 0
