"""Audit checks: section VI, admissibility of a kink during pick-up and impact."""

from __future__ import annotations

import sympy as sp

from .. import models
from ..evaluate import Model, dot, value
from ..shock import unit_tangent
from .common import NOT_FOLDED, printed_angle, shock_model, sign_on_samples, view
from .registry import HALF, Outcome, _all_hold, _verdict, _verdict_with, check

SECTION = "admissibility"
SAMPLES = 400
ANGLES = {"alpha_p": (-3.1, 3.1), "alpha_m": (-3.1, 3.1)}


def _sign_check(expr, ranges, want: str, method: str, conditions: str) -> Outcome:
    """``expr`` <= 0 (``want='<=0'``) or >= 0 on deterministic samples of ``ranges``."""
    lo, hi = sign_on_samples(expr, ranges, SAMPLES)
    ok = hi <= 1e-12 if want == "<=0" else lo >= -1e-12
    return Outcome("holds-if" if ok else "fails", "0" if ok else f"range [{lo:.3g}, {hi:.3g}]",
                   conditions, f"{method}; sign on {SAMPLES} sampled states")


def _as_nonpositive(rel):
    """A printed inequality as 'expression <= 0', or None if it is not one."""
    if rel.op in ("<=", "<"):
        return rel.residual
    if rel.op in (">=", ">"):
        return -rel.residual
    return None


@check("compatibility_inequality", "inequality", ["compatibility_relation", "clausius_duhem_final"],
       "for E <= 0 and s0' < 0: P.{t} <= 0")
def check_compatibility_inequality(src):
    m = shock_model(src, 2)
    e = m.extra
    E, c = sp.symbols("E_val c", real=True)
    # the model's tensions with a given E (energy_invariant_definition) and s0' = -c
    sol = sp.solve(sp.Eq(e["E"], E), e["sig_p"])
    if len(sol) != 1:
        return Outcome("fails", str(sol), "E does not fix the tension jump", "")
    m.set_sides("sigma", sol[0], e["sig_m"])
    m.set("P", e["P"].subs(e["sig_p"], sol[0]))
    (rel,) = src.relations("compatibility_inequality", m)
    expr = _as_nonpositive(rel)
    if expr is None:
        return Outcome("fails", rel.op, "not an inequality", "")
    expr = expr.subs(e["sdot"], -c)
    ranges = {**{a.name: ANGLES[a.name] for a in e["angles"]}, "E_val": (-5, 0), "c": (0.05, 5),
              "sigma_m": (-5, 5), "mu": (0.1, 3), "v_1": (-5, 5), "v_2": (-5, 5)}  # any velocity
    return _sign_check(expr, ranges, "<=0",
                       "P.{t} of the model at E <= 0, s0' = -c < 0", "[[t]] != 0 (a kink); E <= 0; s0' < 0")


@check("prose:jump_sigma_nonnegative", "inequality", ["compatibility_inequality", "momentum_jump_basis"],
       "P.{t} <= 0 implies [[sigma]] >= 0: tension cannot decrease across the shock")
def check_prose_jump_sigma_nonnegative(src):
    m = shock_model(src, 2)
    e = m.extra
    p = sp.Symbol("p", real=True)
    st = e["t_p"] + e["t_m"]
    sol = sp.solve(sp.Eq(dot(e["P"], st), -p), e["sig_p"])  # P.{t} = -p <= 0
    if len(sol) != 1:
        return Outcome("fails", str(sol), "P.{t} does not fix the tension jump", "")
    m.set_sides("sigma", sol[0], e["sig_m"])
    (rel,) = src.relations("prose:jump_sigma_nonnegative", m)
    expr = _as_nonpositive(rel)
    if expr is None:
        return Outcome("fails", rel.op, "not an inequality", "")
    return _sign_check(expr, {"p": (0, 5), "sigma_m": (-5, 5), **ANGLES}, "<=0",
                       "[[sigma]] of the model at P.{t} = -p <= 0", NOT_FOLDED)


@check("prose:total_energy_bound", "inequality", ["energy_invariant_definition", "clausius_duhem_final"],
       "E <= 0 means E~ <= P.{v}/2")
def check_prose_total_energy_bound(src):
    m = shock_model(src, 2)
    e = m.extra
    (rel,) = src.relations("prose:total_energy_bound", m)
    expr = _as_nonpositive(rel)
    if expr is None:
        return Outcome("fails", rel.op, "not an inequality", "")
    # E <= 0 is the same statement: 'expression <= 0' must be E~ - P.{v}/2 (the supplies of the
    # Lagrangian's balance laws), not merely the definition of E restated
    return _verdict(expr - (e["Et"] - HALF * dot(e["P"], e["v_p"] + e["v_m"])),
                    "the printed bound as 'expression <= 0' against E~ - P.{v}/2 of the model")


def _kinematics(src, kind: str):
    """The paper's velocities at impact or pick-up (Figs. 3-4), constrained by the derived
    velocity compatibility; the printed T relation and shock speed must follow."""
    T1, T2, V = sp.symbols("T_1 T_2 V", nonnegative=True)
    sdot = sp.Symbol("sdot", real=True)
    t_p, _ = unit_tangent("p", 2)
    t_m, _ = unit_tangent("m", 2)
    m = Model(kind)
    m.set_sides("d1_s(X)", t_p, t_m).set("T_1", T1).set("T_2", T2).set("V", V).set("d1_t(s_0)", sdot)
    v_m = value(src.latex(f"prose:{kind}_velocity_minus").partition("=")[2], m)
    v_p = value(src.latex(f"prose:{kind}_velocity_plus").partition("=")[2], m)
    residual = models.compatibility_residual(v_p, v_m, t_p, t_m, sdot, src.latex(models.POSITION))
    unknown = T1 if kind == "impact" else T2
    sol = sp.solve(list(residual), [unknown, sdot], dict=True)
    if len(sol) != 1:
        return Outcome("fails", str(sol), "compatibility does not fix the speeds", "")
    outs = []
    for key in (f"prose:{kind}_kinematics_T", f"prose:{kind}_kinematics_sdot"):
        (rel,) = src.relations(key, m)
        outs.append(_verdict(rel.residual.subs(sol[0]), f"{key} on the derived speeds",
                             "the tangents are not parallel (a kink, not folded)"))
    return _all_hold(*outs)


@check("prose:impact_kinematics", "derived", ["velocity_constraint", "shock_speed"],
       "impact: T1 = T2 + V and s0' = -T1")
def check_prose_impact_kinematics(src):
    return _kinematics(src, "impact")


@check("prose:pickup_kinematics", "derived", ["velocity_constraint", "shock_speed"],
       "pick-up: T2 = T1 + V and s0' = -T2")
def check_prose_pickup_kinematics(src):
    return _kinematics(src, "pickup")


@check("prose:impact_speed_in_kink_criterion", "derived", ["prose:impact_kinematics"],
       "'Because s0' = -T2 for impact' (kink criterion paragraph)")
def check_prose_impact_speed_in_kink_criterion(src):
    T1, T2, V = sp.symbols("T_1 T_2 V", nonnegative=True)
    sdot = sp.Symbol("sdot", real=True)
    m = Model("impact").set("T_1", T1).set("T_2", T2).set("V", V).set("d1_t(s_0)", sdot)
    (rel,) = src.relations("prose:impact_speed_in_kink_criterion", m)
    derived = {sdot: -T1, T1: T2 + V}  # the impact kinematics, checked in prose:impact_kinematics
    o = _verdict(rel.residual.subs(derived).subs(T1, T2 + V), "against s0' = -T1 = -(T2 + V) at impact")
    if o.verdict == "fails":
        o.conditions = "holds if V = 0 (no translation of the free piece), when T1 = T2; in general s0' = -T1"
    return o


def _plane(kind: str):
    """Planar contact with a smooth plane, normal N = (0, 1), tangents from the angle theta."""
    th = sp.Symbol("theta", real=True)
    p = sp.Symbol("p", nonnegative=True)
    N = sp.Matrix([0, 1])
    flat = sp.Matrix([1, 0])
    if kind == "impact":  # free side (-) comes down onto the plane; contact side (+) along it
        t_m, t_p = sp.Matrix([sp.cos(th), -sp.sin(th)]), flat
    else:  # contact side (-) along the plane; free side (+) leaves it upward
        t_m, t_p = flat, sp.Matrix([sp.cos(th), sp.sin(th)])
    return th, p, N, t_m, t_p


@check(
    "prose:impact_always_admissible",
    "inequality",
    ["compatibility_inequality"],
    "impact onto a smooth plane: P = p N gives P.{t} = -p sin(theta) <= 0 for all theta in [0, pi]",
)
def check_prose_impact_always_admissible(src):
    th, p, N, t_m, t_p = _plane("impact")
    proj = dot(p * N, t_p + t_m)
    geometry = Model("impact geometry").set_sides("d1_s(X)", t_p, t_m).set("theta", th)
    o = _all_hold(_verdict(proj + p * sp.sin(th), "P.{t} for the impact geometry"),
                  printed_angle(src, "prose:impact_angle", geometry))
    return (
        _verdict_with(o, "0 <= theta <= pi (free side above the plane), p >= 0")
        if o.verdict != "fails"
        else o
    )


@check(
    "prose:pickup_never_admissible",
    "inequality",
    ["compatibility_inequality"],
    "pick-up from a smooth plane: P.{t} = p sin(theta) >= 0, zero only if P = 0 or no kink",
)
def check_prose_pickup_never_admissible(src):
    th, p, N, t_m, t_p = _plane("pickup")
    o = _verdict(dot(p * N, t_p + t_m) - p * sp.sin(th), "P.{t} for the pick-up geometry")
    return (
        _verdict_with(o, "0 <= theta <= pi (free side above the plane), p >= 0")
        if o.verdict != "fails"
        else o
    )


@check(
    "prose:smooth_contact_no_force",
    "derived",
    ["momentum_jump_modified"],
    "continuous tangents at a smooth plane: P is parallel to t, hence zero, and [[sigma]] = 0",
)
def check_prose_smooth_contact_no_force(src):
    S = view(src, 2)
    a = S.angles[1]
    P = S.P.subs(S.angles[0], a)  # t+ = t-
    o1 = _verdict(P + S.jsig * S.t_m, "P = -[[sigma]] t when [[t]] = 0")
    # a normal force N with t in the plane (t.N = 0, take t = (1, 0)): P.N = -[[sigma]] t.N = 0
    return _all_hold(
        o1,
        Outcome("holds", "0", "", "P = -[[sigma]] t is tangent, so P.N = 0 forces P = 0, [[sigma]] = 0"),
    )


@check("prose:pickup_tension_continuity", "derived", ["momentum_jump_basis", "prose:pickup_kinematics"],
       "pick-up with [[sigma]] = 0 and P = 0: -(sigma - mu T2^2)[[t]] = 0")
def check_prose_pickup_tension_continuity(src):
    m = shock_model(src, 2)
    e = m.extra
    T2, sig = sp.Symbol("T_2", positive=True), sp.Symbol("sigma", real=True)
    sub = {e["sdot"]: -T2, e["sig_p"]: sig, e["sig_m"]: sig}
    m.set("sigma", sig).set("T_2", T2)
    m.values.pop(("sigma", "+")), m.values.pop(("sigma", "-"))
    m.set_sides("d1_s(X)", e["t_p"], e["t_m"])
    (rel,) = src.relations("prose:pickup_momentum_continuous_tension", m)
    # the printed left side is what the momentum balance says vanishes with P = 0: it must be
    # the model's P itself at s0' = -T2 and continuous tension
    return _verdict(rel.residual - e["P"].subs(sub), "the model's P at s0' = -T2, sigma+ = sigma-")


@check("prose:pickup_tangent_continuity", "derived", ["momentum_jump_basis"],
       "continuous tangents and P = 0: -[[sigma]] t = 0")
def check_prose_pickup_tangent_continuity(src):
    m = shock_model(src, 2)
    e = m.extra
    a_p, a_m = e["angles"]
    t = e["t_m"]
    m.set("d1_s(X)", t)
    m.values.pop(("d1_s(X)", "+")), m.values.pop(("d1_s(X)", "-"))
    (rel,) = src.relations("prose:pickup_momentum_continuous_tangent", m)
    return _verdict(rel.residual - e["P"].subs(a_p, a_m), "the model's P with t+ = t-")


def _catenary():
    """Steady axial flow at speed T along a fixed curve with tangent angle phi(s), under gravity."""
    s = sp.Symbol("s", real=True)
    mu, T, g = sp.symbols("mu T g", positive=True)
    phi, sig = sp.Function("phi")(s), sp.Function("sigma")(s)
    tan = sp.Matrix([sp.cos(phi), sp.sin(phi)])
    nrm = sp.Matrix([-sp.sin(phi), sp.cos(phi)])
    kappa = phi.diff(s)
    acc = T**2 * tan.diff(s)  # d_t v = T^2 d_s t for steady axial flow v = T t
    gvec = sp.Matrix([0, -g])
    bulk = mu * acc - (sig * tan).diff(s) - mu * gvec
    sigma_normal = sp.solve(dot(bulk, nrm), sig)[0]
    return s, mu, T, g, phi, kappa, gvec, nrm, sigma_normal


def _catenary_model():
    """The steady catenary as the paper's symbols see it: sigma, mu, T_2, g, n and kappa."""
    s, mu, T, g, phi, kappa, gvec, nrm, sigma_normal = _catenary()
    m = Model("steady catenary").set("sigma", sigma_normal).set("mu", mu).set("T_2", T)
    m.set("g", gvec).set("hat_n", nrm).set("kappa", kappa)
    return m, (s, mu, T, g, phi)


@check(
    "prose:steady_catenary_tension",
    "derived",
    ["bulk_momentum_equation"],
    "steady axially moving catenary: sigma = mu T^2 - g.n/kappa (as printed)",
)
def check_prose_steady_catenary_tension(src):
    m, (_, mu, _, _, _) = _catenary_model()
    (rel,) = src.relations("prose:steady_catenary_tension", m)
    o = _verdict(rel.residual, "normal projection of the bulk equation with gravity, steady axial flow")
    if o.verdict == "fails" and _verdict(rel.residual.subs(mu, 1), "").verdict == "holds":
        o.conditions = ("holds as sigma = mu T^2 - mu g.n/kappa (the gravity term needs the factor mu), "
                        "or if mu = 1 / tension per unit mass")
    return o


@check(
    "prose:catenary_arch_sub_wave_speed",
    "inequality",
    ["prose:steady_catenary_tension"],
    "on a concave-down arch sigma < mu T^2, so the kink criterion holds for such a steady state",
)
def check_prose_catenary_arch_sub_wave_speed(src):
    m, (s, mu, T, g, phi) = _catenary_model()
    (rel,) = src.relations("prose:catenary_arch_sub_wave_speed", m)
    expr = _as_nonpositive(rel)
    if expr is None:
        return Outcome("fails", rel.op, "not an inequality", "")
    # a concave-down arch: phi' = -k < 0, |phi| < pi/2
    k, ph = sp.symbols("k ph", real=True)
    expr = expr.subs(phi.diff(s), -k).subs(phi, ph)
    return _sign_check(expr, {k: (0.01, 10), ph: (-1.55, 1.55), mu: (0.1, 3), T: (0.1, 5), g: (0.1, 20)},
                       "<=0", "the steady tension of the bulk equation on concave-down arches",
                       "concave down (kappa < 0 with n = t rotated +90 deg) and |phi| < pi/2")


@check(
    "projection_momentum",
    "derived",
    ["momentum_jump_modified"],
    "P.N = -(sigma- - mu s0'^2) sin(theta) at impact",
)
def check_projection_momentum(src):
    m = _plane_model(src, "impact")
    return _all_hold(_verdict((lambda r: r.residual)(*src.relations("projection_momentum", m)),
                              "impact geometry: contact side along the plane, free side at angle theta above it"),
                     printed_angle(src, "prose:impact_angle", m))


def _plane_model(src, kind):
    th, _p, N, t_m, t_p = _plane(kind)
    m = models.shock(src, 2, tangents=(t_p, t_m, (th,)))
    return m.set("hat_N", N).set("theta", th)


@check(
    "prose:kink_criterion",
    "inequality",
    ["projection_momentum"],
    "a kink (0 < theta < pi) with P.N >= 0 exists iff |s0'| >= sqrt(sigma-/mu)",
)
def check_prose_kink_criterion(src):
    m = _plane_model(src, "impact")
    e = m.extra
    PN = dot(e["P"], sp.Matrix([0, 1]))
    # the reaction of the plane P.N, where P.[plane] = 0 fixes sigma+ (a normal reaction only)
    sol = sp.solve(dot(e["P"], sp.Matrix([1, 0])), e["sig_p"])
    PN = sp.expand(PN.subs(e["sig_p"], sol[0]))  # expanded, the velocity cancels: a function of the samples
    (rel,) = src.relations("prose:kink_criterion", m)
    if rel.op not in (">", ">=", "<", "<="):
        return Outcome("fails", rel.op, "not an inequality", "")
    # on sampled states, the printed criterion must hold exactly where the reaction is positive
    th = e["angles"][0]
    f_pn = sp.lambdify([th, e["sig_m"], e["mu"], e["sdot"]], PN, "math")
    f_cr = sp.lambdify([th, e["sig_m"], e["mu"], e["sdot"]], rel.left - rel.right, "math")
    strict = rel.op in (">", "<")
    sign = 1 if rel.op in (">", ">=") else -1
    mismatch = 0
    n = 0
    for i in range(1, 41):
        for j in range(1, 41):
            args = (3.1 * i / 41, 0.1 + 4 * j / 41, 0.5 + (i * j % 7) / 3, -3 + 6 * ((i * 0.618 + j * 0.382) % 1))
            reaction = f_pn(*args) > 1e-12
            crit = sign * f_cr(*args)
            holds = crit > 0 if strict else crit >= 0
            mismatch += reaction != holds
            n += 1
    ok = mismatch == 0
    return _all_hold(
        Outcome("holds-if" if ok else "fails", "0" if ok else f"{mismatch} of {n} states disagree",
                "sigma- > 0, 0 < theta < pi; at equality the reaction vanishes",
                f"printed criterion against P.N > 0 of the impact model on {n} sampled states"),
        printed_angle(src, "prose:impact_angle", m))
