"""Audit checks: appendix B, the falling folded chain."""

from __future__ import annotations

import sympy as sp

from ..evaluate import Model, dot, value
from ..shock import READABLE
from .common import folded_view, in_kink_angle, linear_root, proportional, range_is, shock_model, view
from .registry import HALF, Outcome, _all_hold, _verdict, check, definition, equalities_hold

SECTION = "falling"

definition("jump_prescription", "assumption", "constitutive prescription [[sigma]] = -2 f mu |s0'| s0'",
           section=SECTION)
F = sp.Symbol("f", nonnegative=True)


def _prescribed(src, m):
    """The model with sigma+ fixed by the printed jump_prescription."""
    e = m.extra
    m.set("f", F)
    (rel,) = src.relations("jump_prescription", m)
    sol = sp.solve(rel.residual, e["sig_p"])
    if len(sol) != 1:
        raise RuntimeError("jump_prescription does not fix the tension jump")
    m.set_sides("sigma", sol[0], e["sig_m"])
    m.set("E", e["E"].subs(e["sig_p"], sol[0]))
    return m


@check("energy_prescription_1", "derived", ["jump_prescription", "energy_measure_final"],
       "E = -f mu |s0'| s0'^2 |[[t]]|^2 / 2")
def check_energy_prescription_1(src):
    return equalities_hold(src.relations("energy_prescription_1", _prescribed(src, shock_model(src, 3))),
                           "E of the model with the prescribed tension jump, 3-D")


@check("energy_prescription", "derived", ["energy_prescription_1", "velocity_compatibility"],
       "E = -f mu |s0'| |[[v]]|^2 / 2")
def check_energy_prescription(src):
    return equalities_hold(src.relations("energy_prescription", _prescribed(src, shock_model(src, 3))),
                           "E of the model with the prescribed tension jump, compatible velocities")


def _folded_model(src):
    S = folded_view(src)
    return S, S.model


@check("prose:folded_E_reduction", "derived", ["energy_measure_final"],
       "folded chain: |[[t]]|^2 = 4 and E = s0'[[sigma]] (Calkin & March eq. 12)")
def check_prose_folded_E_reduction(src):
    _, m = _folded_model(src)
    return _all_hold(equalities_hold(src.relations("prose:folded_norm", m), "t+ = -t-"),
                     equalities_hold(src.relations("prose:folded_E_reduction", m), "folded shock model"))


@check("prose:calkin_march_xdot", "derived", [], "x' = 2 s0' with the tip drop x measured from release")
def check_prose_calkin_march_xdot(src):
    S, _ = _folded_model(src)
    t, l = sp.symbols("t l", positive=True)
    s0 = sp.Function("s_0")(t)
    # the tip, at arclength l on the falling side: X(s0) + (l - s0) t+, with X(s0) = s0 t- from the
    # support; its drop is measured along t- from where it starts (s0 = l/2, level with the support)
    tip = s0 * S.t_m + (l - s0) * S.t_p
    drop = dot(tip, S.t_m) - dot(tip, S.t_m).subs(s0, l / 2)
    m = Model("tip", variables={"t": t}).set("x", sp.simplify(drop)).set("s_0", s0)
    return equalities_hold(src.relations("prose:calkin_march_xdot", m), "tip of the folded chain")


@check("prose:folded_compatibility_identity", "derived", ["compatibility_relation"],
       "folded chain: both sides of the compatibility relation vanish for any E")
def check_prose_folded_compatibility_identity(src):
    _, m = _folded_model(src)
    m.set("E", sp.Symbol("E_any", real=True))
    m.set("P", sp.Matrix(sp.symbols("P_x P_y", real=True)))  # any supply
    rels = src.relations("compatibility_relation", m)
    return _all_hold(*(_all_hold(_verdict(r.left, "left side, any E"), _verdict(r.right, "right side, any P"))
                       for r in rels))


def _falling_side(m, S):
    m2 = m.copy()
    m2.set("d1_t(X)", S.v_p).set("d1_s(X)", S.t_p)
    for key in ("d1_t(X)", "d1_s(X)"):
        m2.values.pop((key, "+")), m2.values.pop((key, "-"))
    return m2


@check("prose:folded_falling_velocity", "derived", ["velocity_compatibility"],
       "falling side of the folded chain: v = -2 s0' t+")
def check_prose_folded_falling_velocity(src):
    S, m = _folded_model(src)
    return equalities_hold(src.relations("prose:folded_falling_velocity", _falling_side(m, S)),
                           "fixed side at rest, t+ = -t-, derived compatibility")


def _fall():
    """The vertical folded chain: support at the origin, fixed side (-) down, falling side (+) up;
    s0(t) a function of time, the bulk equation with gravity projected on each side."""
    t = sp.Symbol("t", real=True)
    s, l, g, mu = sp.symbols("s l g mu", positive=True)
    s0 = sp.Function("s_0")(t)
    t_p, t_m, gvec = sp.Matrix([0, 1]), sp.Matrix([0, -1]), sp.Matrix([0, -g])
    sig = sp.Function("sigma")(s)
    # falling side: v = -2 s0' t+ (prose:folded_falling_velocity), a = -2 s0'' t+
    acc = -2 * s0.diff(t, 2) * t_p
    bulk_p = mu * acc - sig.diff(s) * t_p - mu * gvec  # mu a = d_s(sigma t) + mu g, straight side
    sol_p = sp.dsolve(sp.Eq(dot(bulk_p, t_p), 0), sig, ics={sig.subs(s, l): 0}).rhs
    return dict(t=t, s=s, l=l, g=g, mu=mu, s0=s0, t_p=t_p, t_m=t_m, gvec=gvec, sig=sig, falling=sol_p,
                bulk_p=dot(bulk_p, t_p))


def _fold_tensions(src):
    """sigma+- at the fold: P = 0 in the folded model and the printed jump_prescription."""
    S, m = _folded_model(src)
    m.set("f", F)
    (rel,) = src.relations("jump_prescription", m)
    sol = sp.solve([rel.residual, *list(S.P)], [S.sig_p, S.sig_m], dict=True)
    if len(sol) != 1:
        raise RuntimeError("P = 0 and the prescription do not fix the tensions")
    return S, m, sol[0]


@check("falling_chain_sigma", "derived", ["sigma", "energy_prescription_1"],
       "sigma+- = mu s0'(s0' -+ f|s0'|) at the fold, with P = 0")
def check_falling_chain_sigma(src):
    _S, m, sol = _fold_tensions(src)
    rels = src.relations("falling_chain_sigma", m)
    outs = []
    for r in rels:  # the upper reading is sigma+, the lower sigma-: substitute the derived tensions
        outs.append(_verdict(r.residual.subs(sol), "P = 0 and the prescription in the folded model"))
    return _all_hold(*outs)


def _fall_model(src, side_solution):
    d = _fall()
    t = d["t"]
    m = Model("folded fall", variables={"t": t, "s": d["s"]})
    m.set("mu", d["mu"]).set("l", d["l"]).set("s", d["s"]).set("g", d["gvec"]).set("f", F)
    m.set("s_0", d["s0"]).set("d1_t(s_0)", d["s0"].diff(t)).set("d2_t(s_0)", d["s0"].diff(t, 2))
    m.calls["sigma"] = lambda arg, side: side_solution(d, arg)
    return d, m


@check("bulk_solution_falling_part", "derived", ["bulk_momentum_equation", "prose:folded_falling_velocity"],
       "sigma(s) = -mu(|g| - 2 s0'')(l - s) on the falling side, with sigma(l) = 0")
def check_bulk_solution_falling_part(src):
    d, m = _fall_model(src, lambda d, arg: d["falling"].subs(d["s"], arg))
    # the solution is the falling side's: from the fold s0 to the free end l
    return _all_hold(equalities_hold(src.relations("bulk_solution_falling_part", m),
                                     "bulk equation with gravity projected on the falling side, integrated from "
                                     "sigma(l) = 0"),
                     range_is(src.condition("bulk_solution_falling_part", m),
                              [d["s0"] - d["s"], d["s"] - d["l"]], "its range is the falling side, s0 <= s <= l"))


def _u_subs(d):
    """s0' > 0 while the fold descends: |s0'| = s0'."""
    u = d["s0"].diff(d["t"])
    return {sp.Abs(u): u}


@check("shock_governing_equation", "derived", ["bulk_solution_falling_part", "falling_chain_sigma"],
       "s0'(s0' - f|s0'|) + (|g| - 2 s0'')(l - s0) = 0")
def check_shock_governing_equation(src):
    S, _, sol = _fold_tensions(src)
    d, m = _fall_model(src, lambda d, arg: d["falling"].subs(d["s"], arg))
    u = d["s0"].diff(d["t"])
    sigma_plus = sol[S.sig_p].subs({S.sdot: u, S.mu: d["mu"]})
    derived = sigma_plus - d["falling"].subs(d["s"], d["s0"])  # tension continuous into the bulk
    (rel,) = src.relations("shock_governing_equation", m)
    return proportional(rel.residual.subs(_u_subs(d)), derived.subs(_u_subs(d)),
                        "sigma+ of the fold equals the falling side's sigma(s0)", "s0' > 0 (the fold descends)")


@check("falling_chain_dynamic_weight", "derived", ["bulk_momentum_equation", "falling_chain_sigma"],
       "sigma(0) = mu s0'(s0' + f|s0'|) + mu |g| s0")
def check_falling_chain_dynamic_weight(src):
    S, _, sol = _fold_tensions(src)

    def fixed(d, arg):
        u = d["s0"].diff(d["t"])
        sigma_minus = sol[S.sig_m].subs({S.sdot: u, S.mu: d["mu"]})
        # fixed side at rest, hanging down: 0 = d_s(sigma t-) + mu g projected on t-
        eq = sp.Eq(dot(-d["sig"].diff(d["s"]) * d["t_m"] - d["mu"] * d["gvec"], d["t_m"]), 0)
        out = sp.dsolve(eq, d["sig"], ics={d["sig"].subs(d["s"], d["s0"]): sigma_minus}).rhs
        return out.subs(d["s"], arg)

    d, m = _fall_model(src, fixed)
    rels = src.relations("falling_chain_dynamic_weight", m)
    return equalities_hold(rels, "fixed side integrated from the fold", "s0' > 0 (the fold descends)",
                           transform=lambda r: r.subs(_u_subs(d)))


@check("prose:folded_projected_bulk", "derived", ["bulk_momentum_equation", "prose:folded_falling_velocity"],
       "falling side: -2 mu s0'' = d_s sigma - mu |g|")
def check_prose_folded_projected_bulk(src):
    d, m = _fall_model(src, lambda d, arg: d["sig"])
    m.set("d1_s(sigma)", d["sig"].diff(d["s"]))
    (rel,) = src.relations("prose:folded_projected_bulk", m)
    return proportional(rel.residual, d["bulk_p"], "the bulk equation projected on t+", "")


@check("prose:folded_falling_acceleration", "derived", ["prose:folded_falling_velocity"],
       "falling side: d_t^2 X = -2 s0'' t+")
def check_prose_folded_falling_acceleration(src):
    d, m = _fall_model(src, lambda d, arg: d["sig"])
    v = -2 * d["s0"].diff(d["t"]) * d["t_p"]  # velocity of a material point on the straight falling side
    m.set("d2_t(X)", v.diff(d["t"])).set("d1_s(X)", d["t_p"])
    return equalities_hold(src.relations("prose:folded_falling_acceleration", m), "d/dt of the falling velocity")


def _falling_symbols():
    t = sp.Symbol("t", real=True)
    s, l, g, mu, f = sp.symbols("s l g mu f", positive=True)
    s0 = sp.Function("s_0")(t)
    return t, s, l, g, mu, f, s0


def _first_integral():
    """u^2 = g (y0^(2-f) y^(f-1) - y)/(2-f), with y = l - s0 the falling length, y0 = l/2."""
    y, y0, g, f = sp.symbols("y y_0 g f", positive=True)
    w = g * (y0 ** (2 - f) * y ** (f - 1) - y) / (2 - f)
    return y, y0, g, f, w


@check(
    "prose:folded_first_integral",
    "derived",
    ["shock_governing_equation"],
    "first integral of shock_governing_equation from rest at s0 = l/2",
    origin="replication",
)
def check_prose_folded_first_integral(src):
    y, y0, g, f, w = _first_integral()
    # with u = s0' >= 0 and y' = -u: d(u^2)/dy = -2 u' = -g - (1 - f) u^2 / y
    ode = sp.diff(w, y) + g + (1 - f) * w / y
    return _all_hold(
        _verdict(ode, "d(u^2)/dy = -g - (1 - f) u^2/y"),
        _verdict(w.subs(y, y0), "u = 0 at y = y0"),
        Outcome("holds-if", "0", "s0' >= 0 (the fold moves down the chain), f != 2", ""),
    )


@check(
    "prose:calkin_march_closed_form",
    "derived",
    ["prose:folded_first_integral", "prose:calkin_march_xdot"],
    "f = 0: tip speed v^2 = g x (2l - x)/(l - x) (Calkin & March 1989)",
    origin="replication",
)
def check_prose_calkin_march_closed_form(src):
    y, y0, g, f, w = _first_integral()
    x, l = sp.symbols("x l", positive=True)
    v2 = 4 * w.subs(f, 0).subs({y: (l - x) / 2, y0: l / 2})
    return _verdict(v2 - g * x * (2 * l - x) / (l - x), "v = x' = 2 s0', y = (l - x)/2")


@check(
    "prose:free_fall_limit",
    "derived",
    ["prose:folded_first_integral", "falling_chain_dynamic_weight"],
    "f = 1: free fall, v^2 = 2 g x, and support force mu g (l + 3x)/2",
    origin="replication",
)
def check_prose_free_fall_limit(src):
    y, y0, g, f, w = _first_integral()
    x, l, mu = sp.symbols("x l mu", positive=True)
    sub = {y: (l - x) / 2, y0: l / 2}
    u2 = w.subs(f, 1).subs(sub)
    s0 = (l + x) / 2
    support = mu * u2 * 2 + mu * g * s0  # mu s0'(s0' + |s0'|) + mu g s0 with s0' >= 0
    return _all_hold(
        _verdict(4 * u2 - 2 * g * x, "v^2 = 4 u^2"),
        _verdict(support - mu * g * (l + 3 * x) / 2, "falling_chain_dynamic_weight at f = 1"),
    )


@check(
    "prose:folded_energy_balance",
    "derived",
    ["shock_governing_equation", "energy_prescription_1"],
    "d(KE + PE)/dt = E = -2 f mu s0'^3 along solutions of shock_governing_equation",
    origin="replication",
)
def check_prose_folded_energy_balance(src):
    t, s, l, g, mu, f, s0 = _falling_symbols()
    u = s0.diff(t)
    ke = HALF * mu * (l - s0) * (2 * u) ** 2
    # depth below the support: z = s on the fixed side, z = 2 s0 - s on the falling side
    pe = -mu * g * (sp.integrate(s, (s, 0, s0)) + sp.integrate(2 * s0 - s, (s, s0, l)))
    acc = sp.solve(sp.Eq(u * (u - f * u) + (g - 2 * s0.diff(t, 2)) * (l - s0), 0), s0.diff(t, 2))[0]
    rate = (ke + pe).diff(t).subs(s0.diff(t, 2), acc)
    return _verdict(
        rate + 2 * f * mu * u**3,
        "s0' > 0; depth-measured potential energy",
        "s0' >= 0 (the fold descends)",
    )




@check("prose:folded_E_equals_Etilde", "derived", ["energy_invariant_definition"],
       "folded chain with no external source P: the invariant E equals the total E~")
def check_prose_folded_E_equals_Etilde(src):
    _, m = _folded_model(src)
    m = m.copy()
    m.set("P", sp.zeros(2, 1))  # 'there is no external source P'
    m.set("E", value(src.latex("energy_invariant_definition").partition("=")[2], m, "energy_invariant_definition"))
    return equalities_hold(src.relations("prose:folded_E_equals_Etilde", m), "the printed definition of E at P = 0")


@check("prose:prescribing_E_folded_only", "derived", ["compatibility_relation", "prose:folded_compatibility_identity"],
       "only where {t} = 0 (the folded chain) is E free to be prescribed: elsewhere compatibility_relation fixes it")
def check_prose_prescribing_E_folded_only(src):
    E_any = sp.Symbol("E_any", real=True)
    S = view(src)
    general = S.model
    general.set("E", E_any)
    # E's root by linearity and the exact reduction, not sympy's solve (whose simplify of the root
    # follows the hash seed and sympy's random generator); shown through cos theta where it can be
    roots = [linear_root(r.residual, E_any) for r in src.relations("compatibility_relation", general)]
    if any(root is None for root in roots):
        return Outcome("fails", "", "compatibility_relation does not fix E where {t} != 0 (E's coefficient "
                       "vanishes, or E enters it nonlinearly)", "")
    shown = in_kink_angle(roots[0], S) if READABLE.get() else None
    _, folded = _folded_model(src)
    folded = folded.copy()
    folded.set("E", E_any)
    free = [sp.diff(r.residual, E_any) for r in src.relations("compatibility_relation", folded)]
    return _all_hold(_verdict(sp.Matrix(free), "folded: the relation does not involve E", "{t} != 0 off the fold"),
                     Outcome("holds-if", "0", "{t} != 0 off the fold",
                             f"general kink: E = {roots[0] if shown is None else shown}"))
