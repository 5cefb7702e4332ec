"""The sympy audit: every displayed equation of the paper, and the relations it states in prose.

Each check builds the quantities it needs from :mod:`replicate.symbolic.shock` (explicit unit
tangents from angles, velocities compatible by construction, supplies defined by the jump
conditions) and compares the paper's printed relation with what follows.  A verdict is

``holds``       the residual simplifies to zero under the paper's standing assumptions;
``holds-if``    it holds under the extra conditions given (never silently assumed);
``fails``       it does not hold as printed; ``conditions`` says when it does;
``definition``  a definition, constitutive prescription or posited law: nothing to check.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from functools import cache

import sympy as sp
from sympy.calculus.euler import euler_equations

from .shock import Shock, add, dot, is_zero, jump, norm2, simplify_residual

HALF = sp.Rational(1, 2)
QUARTER = sp.Rational(1, 4)
VERDICTS = ("holds", "holds-if", "fails", "definition")
KINDS = ("definition", "derived", "assumption", "inequality")


@dataclass
class Outcome:
    verdict: str
    residual: str = "0"
    conditions: str = ""
    method: str = ""


@dataclass
class Record:
    label: str
    kind: str
    verdict: str
    conditions: str
    residual: str
    derived_from: list[str]
    statement: str
    method: str
    number: str = ""
    section: str = ""
    latex: str = ""
    seconds: float = 0.0

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass
class _Check:
    label: str
    kind: str
    derived_from: tuple[str, ...]
    statement: str
    func: Callable[[], Outcome] | None = field(default=None, repr=False)


CHECKS: dict[str, _Check] = {}


def check(label: str, kind: str, derived_from=(), statement: str = ""):
    """Register the check of one equation (by its \\label) or prose relation (``prose:``)."""
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}")

    def register(func):
        CHECKS[label] = _Check(label, kind, tuple(derived_from), statement, func)
        return func

    return register


def definition(label: str, kind: str, statement: str, derived_from=()):
    def func():
        return Outcome("definition", residual="", method="posited by the paper")

    CHECKS[label] = _Check(label, kind, tuple(derived_from), statement, func)


def _verdict(residual, method: str, conditions: str = "", expected_zero=True) -> Outcome:
    """'holds' (or 'holds-if' when conditions are given) if the residual is zero, else 'fails'."""
    residual = simplify_residual(residual)
    if is_zero(residual) == expected_zero:
        return Outcome("holds-if" if conditions else "holds", _fmt(residual), conditions, method)
    return Outcome("fails", _fmt(residual), conditions or "not established", method)


def _fmt(expr) -> str:
    if isinstance(expr, sp.MatrixBase):
        return str(list(expr)) if not is_zero(expr) else "0"
    return str(expr)


def _all_hold(*outcomes: Outcome) -> Outcome:
    """Combine several sub-checks of one relation."""
    bad = [o for o in outcomes if o.verdict == "fails"]
    if bad:
        return bad[0]
    conds = "; ".join(dict.fromkeys(o.conditions for o in outcomes if o.conditions))
    method = "; ".join(dict.fromkeys(o.method for o in outcomes if o.method))
    return Outcome("holds-if" if conds else "holds", "0", conds, method)


@cache
def shock(dim: int = 2) -> Shock:
    return Shock.build(dim)


def _leibniz_supply():
    """The generic jump condition of a balance law, derived with sympy's Leibniz rule.

    For a density q with bulk law d_t q = d_s n, the balance over a material interval
    (s1, s2) that encloses s0(t),  d/dt int q ds = n(s2) - n(s1) + S,  gives in the limit
    S = -[[n + s0' q]].  Returns the sympy residual of that statement (zero if it holds).
    """
    s, t, s1, s2 = sp.symbols("s t s_1 s_2", real=True)
    s0 = sp.Function("s_0")(t)
    qm, qp, nm, np_ = (sp.Function(n) for n in ("q_m", "q_p", "n_m", "n_p"))
    rate = sp.diff(sp.Integral(qm(s, t), (s, s1, s0)) + sp.Integral(qp(s, t), (s, s0, s2)), t)
    bulk = {qm: nm, qp: np_}  # the bulk law d_t q = d_s n, side by side
    rate = rate.replace(
        lambda e: isinstance(e, sp.Derivative) and e.expr.func in bulk and e.variables == (t,),
        lambda e: sp.Derivative(bulk[e.expr.func](*e.expr.args), s),
    ).doit()
    supply = rate - (np_(s2, t) - nm(s1, t))
    expected = -((np_(s0, t) + sp.diff(s0, t) * qp(s0, t)) - (nm(s0, t) + sp.diff(s0, t) * qm(s0, t)))
    return sp.simplify(supply - expected)


LEIBNIZ = "integral balance over a material interval enclosing s0, sympy Leibniz rule"

# --------------------------------------------------------------------------------------------
# Section II: geometry and governing equations
# --------------------------------------------------------------------------------------------
definition("position_compatibility", "assumption", "the curve is continuous across the shock")


@check(
    "velocity_compatibility",
    "derived",
    ["position_compatibility"],
    "total time derivative of [[X(s0(t),t)]] = 0",
)
def _():
    s, t = sp.symbols("s t", real=True)
    s0 = sp.Function("s_0")(t)
    out = []
    for name in ("X_p", "X_m"):
        X = sp.Function(name)
        total = sp.diff(X(s0, t), t)
        material = (sp.Derivative(X(s, t), t) + sp.diff(s0, t) * sp.Derivative(X(s, t), s)).subs(s, s0)
        # compare with s0(t) frozen to a symbol after differentiation, so the Subs objects agree
        frozen = sp.Symbol("s_star", real=True)
        out.append(
            _verdict((total - material).subs(s0, frozen).doit(), "chain rule on X(s0(t), t), each side")
        )
    return _all_hold(*out)


@check(
    "velocity_constraint",
    "derived",
    ["velocity_compatibility"],
    "[[v]].{t} = 0, projection of velocity compatibility on the sum of tangents",
)
def _():
    S = shock(3)
    return _verdict(dot(S.jv, S.st), "3-D unit tangents, compatible velocities")


@check("shock_speed", "derived", ["velocity_compatibility"], "[[v]].[[t]] = -s0' |[[t]]|^2")
def _():
    S = shock(3)
    return _verdict(dot(S.jv, S.jt) + S.sdot * norm2(S.jt), "3-D unit tangents, compatible velocities")


@check("identity", "derived", [], "2[[A.B]] = [[A]].{B} + {A}.[[B]] for any vectors")
def _():
    Ap, Am, Bp, Bm = (sp.Matrix(sp.symbols(f"{n}1:4", real=True)) for n in ("Ap", "Am", "Bp", "Bm"))
    lhs = 2 * jump(dot(Ap, Bp), dot(Am, Bm))
    rhs = dot(jump(Ap, Am), add(Bp, Bm)) + dot(add(Ap, Am), jump(Bp, Bm))
    return _verdict(lhs - rhs, "general 3-vectors")


definition("action", "definition", "action with a time-dependent boundary s0(t), one per side")
definition("lagrangian_density", "definition", "constrained kinetic energy density of the string")


@check(
    "bulk_momentum_equation",
    "derived",
    ["action", "lagrangian_density"],
    "Euler-Lagrange equations of the action in the bulk",
)
def _():
    s, t, mu = sp.symbols("s t mu", real=True)
    x, y, sig = (sp.Function(n)(s, t) for n in ("x", "y", "sigma"))
    L = HALF * (mu * (x.diff(t) ** 2 + y.diff(t) ** 2) - sig * (x.diff(s) ** 2 + y.diff(s) ** 2 - 1))
    eqs = euler_equations(L, [x, y], [s, t])
    paper = [mu * c.diff(t, 2) - (sig * c.diff(s)).diff(s) for c in (x, y)]
    # euler_equations gives dL/dX - d_t dL/dX_t - d_s dL/dX_s = 0, i.e. minus the paper's form
    return _all_hold(
        *(_verdict(e.lhs + p, "sympy euler_equations, planar") for e, p in zip(eqs, paper, strict=True))
    )


@check("momentum_jump", "derived", ["bulk_momentum_equation"], "P + [[sigma t + mu s0' v]] = 0")
def _():
    S = shock(3)
    lemma = _leibniz_supply()
    # density mu v, flux sigma t (bulk_momentum_equation): S = -[[sigma t + s0' mu v]]
    supply = -jump(S.sig_p * S.t_p + S.sdot * S.mu * S.v_p, S.sig_m * S.t_m + S.sdot * S.mu * S.v_m)
    return _all_hold(_verdict(lemma, LEIBNIZ), _verdict(supply - S.P, "density mu v, flux sigma t"))


@check("energy_jump", "derived", ["bulk_momentum_equation"], "E~ + [[sigma t.v + mu s0' v.v/2]] = 0")
def _():
    s, t = sp.symbols("s t", real=True)
    a = sp.Function("a")(s, t)
    tan = sp.Matrix([sp.cos(a), sp.sin(a)])
    # bulk power: d_t(mu v.v/2) = v.d_s(sigma t) = d_s(sigma t.v) - sigma t.d_s v, and
    # t.d_s v = t.d_t t = d_t(t.t)/2 = 0 for an inextensible string
    inext = _verdict(dot(tan, tan.diff(t)), "t.d_t t = 0 for a unit tangent")
    S = shock(3)
    supply = -jump(
        S.sig_p * dot(S.t_p, S.v_p) + S.sdot * HALF * S.mu * norm2(S.v_p),
        S.sig_m * dot(S.t_m, S.v_m) + S.sdot * HALF * S.mu * norm2(S.v_m),
    )
    return _all_hold(
        inext,
        _verdict(_leibniz_supply(), LEIBNIZ),
        _verdict(supply - S.Et, "density mu v.v/2, flux sigma t.v"),
    )


@check(
    "momentum_jump_modified",
    "derived",
    ["momentum_jump", "velocity_compatibility"],
    "P = -[[(sigma - mu s0'^2) t]]",
)
def _():
    S = shock(3)
    rhs = -jump((S.sig_p - S.mu * S.sdot**2) * S.t_p, (S.sig_m - S.mu * S.sdot**2) * S.t_m)
    return _verdict(S.P - rhs, "3-D, compatible velocities")


@check(
    "momentum_jump_basis",
    "derived",
    ["momentum_jump_modified", "identity"],
    "P in the sum-jump basis of the tangents",
)
def _():
    S = shock(3)
    rhs = -HALF * S.jsig * S.st - HALF * (S.ssig - 2 * S.mu * S.sdot**2) * S.jt
    return _verdict(S.P - rhs, "3-D")


# --------------------------------------------------------------------------------------------
# Section III: translational invariance and energy dissipation
# --------------------------------------------------------------------------------------------
@check(
    "energy_rewritten_1",
    "derived",
    ["energy_jump", "identity"],
    "energy jump in terms of sum and jump of velocities",
)
def _():
    S = shock(3)
    flux_jump = jump(S.sig_p * S.t_p + S.mu * S.sdot * S.v_p, S.sig_m * S.t_m + S.mu * S.sdot * S.v_m)
    rhs = S.Et + HALF * dot(flux_jump, S.sv) + HALF * dot(add(S.sig_p * S.t_p, S.sig_m * S.t_m), S.jv)
    return _verdict(rhs, "3-D")


@check(
    "energy_rewritten_2",
    "derived",
    ["energy_rewritten_1", "momentum_jump"],
    "0 = E~ - P.{v}/2 + {sigma t}.[[v]]/2",
)
def _():
    S = shock(3)
    rhs = S.Et - HALF * dot(S.P, S.sv) + HALF * dot(add(S.sig_p * S.t_p, S.sig_m * S.t_m), S.jv)
    return _verdict(rhs, "3-D")


definition(
    "energy_invariant_definition",
    "definition",
    "translation-invariant energy injection E = E~ - P.{v}/2",
)


@check(
    "kinetic_energy_split",
    "derived",
    [],
    "kinetic energy about the centre of mass plus that of the centre of mass",
)
def _():
    n = 3
    m = sp.symbols(f"m1:{n + 1}", positive=True)
    v = [sp.Matrix(sp.symbols(f"v{j}x v{j}y", real=True)) for j in range(1, n + 1)]
    M = sum(m)
    vcom = sum((mj * vj for mj, vj in zip(m, v, strict=True)), sp.zeros(2, 1)) / M
    total = sum(HALF * mj * norm2(vj) for mj, vj in zip(m, v, strict=True))
    split = sum(HALF * mj * norm2(vj - vcom) + HALF * mj * norm2(vcom) for mj, vj in zip(m, v, strict=True))
    return _verdict(total - split, "three particles in the plane")


@check(
    "kinetic_energy_analogy_final",
    "derived",
    ["kinetic_energy_split"],
    "dT/dt = dT~/dt - F_ext.v_com",
)
def _():
    t = sp.Symbol("t", real=True)
    n = 3
    m = sp.symbols(f"m1:{n + 1}", positive=True)
    v = [sp.Matrix([sp.Function(f"v{j}{c}")(t) for c in "xy"]) for j in range(1, n + 1)]
    M = sum(m)
    vcom = sum((mj * vj for mj, vj in zip(m, v, strict=True)), sp.zeros(2, 1)) / M
    Tt = sum(HALF * mj * norm2(vj) for mj, vj in zip(m, v, strict=True))
    T = Tt - HALF * M * norm2(vcom)
    F_ext = M * vcom.diff(t)  # internal forces cancel in pairs: sum of m_j a_j = F_ext
    return _verdict(
        T.diff(t) - (Tt.diff(t) - dot(F_ext, vcom)),
        "three particles, Newton's law for the centre of mass",
    )


definition("kinetic energy change", "definition", "change of kinetic energy in a two-particle collision")


@check("kinetic_energy_change_2", "derived", ["kinetic energy change"], "difference of squares")
def _():
    m1, m2 = sp.symbols("m1 m2", positive=True)
    v = {k: sp.Matrix(sp.symbols(f"{k}x {k}y", real=True)) for k in ("v1i", "v1f", "v2i", "v2f")}
    lhs = HALF * m1 * (norm2(v["v1f"]) - norm2(v["v1i"])) + HALF * m2 * (norm2(v["v2f"]) - norm2(v["v2i"]))
    rhs = HALF * m1 * dot(v["v1f"] - v["v1i"], v["v1f"] + v["v1i"]) + HALF * m2 * dot(
        v["v2f"] - v["v2i"], v["v2f"] + v["v2i"]
    )
    return _verdict(lhs - rhs, "planar")


@check(
    "kinetic_energy_change_final",
    "derived",
    ["kinetic_energy_change_2"],
    "Delta T~ = I.(v_app + v_sep)/2, with I the impulse on particle 2",
)
def _():
    m1, m2 = sp.symbols("m1 m2", positive=True)
    v1i, v2i, imp = (sp.Matrix(sp.symbols(f"{k}x {k}y", real=True)) for k in ("v1i", "v2i", "I"))
    v2f, v1f = v2i + imp / m2, v1i - imp / m1  # I = m2(v2f - v2i) = -m1(v1f - v1i)
    dT = HALF * m1 * (norm2(v1f) - norm2(v1i)) + HALF * m2 * (norm2(v2f) - norm2(v2i))
    rhs = dot(imp, HALF * ((v2i - v1i) + (v2f - v1f)))
    return _verdict(dT - rhs, "planar, impulses equal and opposite")


@check(
    "energy_invariant_raw",
    "derived",
    ["energy_rewritten_2", "energy_invariant_definition"],
    "E = -{sigma t}.[[v]]/2",
)
def _():
    S = shock(3)
    return _verdict(S.E + HALF * dot(add(S.sig_p * S.t_p, S.sig_m * S.t_m), S.jv), "3-D")


@check(
    "energy_measure_velocity_substituted",
    "derived",
    ["energy_invariant_raw", "velocity_compatibility"],
    "E = s0' {sigma t}.[[t]]/2 (the driving traction times the shock speed)",
)
def _():
    S = shock(3)
    return _verdict(S.E - S.sdot * HALF * dot(add(S.sig_p * S.t_p, S.sig_m * S.t_m), S.jt), "3-D")


@check(
    "energy_measure_final",
    "derived",
    ["energy_measure_velocity_substituted", "identity"],
    "E = s0' [[sigma]] |[[t]]|^2 / 4",
)
def _():
    S = shock(3)
    return _verdict(S.E - QUARTER * S.sdot * S.jsig * norm2(S.jt), "3-D unit tangents")


@check(
    "spatial_velocity",
    "derived",
    ["velocity_compatibility"],
    "v0 = v+ + s0' t+ = v- + s0' t- = {v}/2 + s0'{t}/2",
)
def _():
    S = shock(3)
    v0 = S.v_p + S.sdot * S.t_p
    return _all_hold(
        _verdict(v0 - (S.v_m + S.sdot * S.t_m), "3-D"),
        _verdict(v0 - (HALF * S.sv + HALF * S.sdot * S.st), "3-D"),
    )


def _v0(S):
    return HALF * S.sv + HALF * S.sdot * S.st


@check(
    "virga_1",
    "derived",
    ["energy_rewritten_2", "spatial_velocity", "energy_invariant_raw", "energy_measure_final"],
    "energy jump with P paired with the spatial velocity v0 of the shock",
)
def _():
    S = shock(3)
    expr = S.Et - dot(S.P, _v0(S)) + S.sdot * HALF * dot(S.P, S.st) - QUARTER * S.sdot * S.jsig * norm2(S.jt)
    return _verdict(expr, "3-D")


@check(
    "virga_3",
    "derived",
    ["virga_1", "momentum_jump_basis", "prose:tangent_sum_jump_norms"],
    "0 = E~ - P.v0 - s0'[[sigma]] (Virga's eq. 2.25, O'Reilly's eq. 34)",
)
def _():
    S = shock(3)
    return _verdict(S.Et - dot(S.P, _v0(S)) - S.sdot * S.jsig, "3-D")


KINK = "[[t]] != 0 (a kink, theta != 0), for the division by |[[t]]|^2"
MOVING = "s0' != 0 (a moving shock)"


@check("sum_of_tension", "derived", ["momentum_jump_basis"], "{sigma} from P projected on [[t]]")
def _():
    S = shock(2)
    rhs = 2 * S.mu * S.sdot**2 - 2 * dot(S.P, S.jt) / norm2(S.jt)
    return _verdict(S.ssig - rhs, "planar", KINK)


@check("jump_in_tension", "derived", ["energy_measure_final"], "[[sigma]] = 4E/(s0' |[[t]]|^2)")
def _():
    S = shock(2)
    return _verdict(S.jsig - 4 * S.E / (S.sdot * norm2(S.jt)), "planar", f"{KINK}; {MOVING}")


@check(
    "sigma",
    "derived",
    ["sum_of_tension", "jump_in_tension"],
    "the tensions either side of the shock",
)
def _():
    S = shock(2)
    base = S.mu * S.sdot**2 - dot(S.P, S.jt) / norm2(S.jt)
    extra = 2 * S.E / (S.sdot * norm2(S.jt))
    return _all_hold(
        _verdict(S.sig_p - (base + extra), "planar", f"{KINK}; {MOVING}"),
        _verdict(S.sig_m - (base - extra), "planar", f"{KINK}; {MOVING}"),
    )


# --------------------------------------------------------------------------------------------
# Section IV: the compatibility relation
# --------------------------------------------------------------------------------------------
@check(
    "compatibility_relation",
    "derived",
    ["momentum_jump_basis", "energy_measure_final"],
    "E |{t}|^2 = -s0' (P.{t}) |[[t]]|^2 / 2",
)
def _():
    S = shock(3)
    return _verdict(S.E * norm2(S.st) + HALF * S.sdot * dot(S.P, S.st) * norm2(S.jt), "3-D")


@check(
    "prose:P_orthogonal_without_energy",
    "derived",
    ["compatibility_relation"],
    "with [[t]] != 0 and {t} != 0, a momentum supply without energy supply must be orthogonal to {t}",
)
def _():
    S = shock(2)
    # set E = 0 in the compatibility relation and solve for P.{t}
    Pst = sp.Symbol("Pst", real=True)
    sol = sp.solve(sp.Eq(0, -HALF * S.sdot * Pst * norm2(S.jt)), Pst)
    return _verdict(
        sp.Matrix(sol) - sp.Matrix([0]),
        "solve the relation with E = 0 for P.{t}",
        f"{KINK}; {MOVING}",
    )


@check(
    "prose:energy_sign_orientation",
    "inequality",
    ["compatibility_relation"],
    "for s0' < 0, sign E = sign(P.{t}): a positive projection injects energy",
)
def _():
    S = shock(2)
    ratio = sp.simplify(S.E / dot(S.P, S.st))
    c = sp.Symbol("c", positive=True)
    r = sp.simplify(ratio.subs(S.sdot, -c))
    # ratio = -s0' |[[t]]|^2 / (2 |{t}|^2) = c (1 - cos)/(2 (1 + cos)) >= 0
    return _verdict(
        sp.simplify(r - c * (1 - S.cos_theta) / (1 + S.cos_theta) / 2),
        "E/(P.{t}) for s0' = -c < 0",
        "[[t]] != 0 and {t} != 0 (a kink, not folded)",
    )


# --------------------------------------------------------------------------------------------
# Section V: shocks conserving translation-invariant energy
# --------------------------------------------------------------------------------------------
def _E_factorised():
    S = shock(2)
    # |[[t]]|^2 = 2 (1 - cos theta) = 4 sin^2(theta/2): zero only for continuous tangents
    d = S.angles[0] - S.angles[1]
    return S, _verdict(S.E - S.sdot * S.jsig * (1 - sp.cos(d)) / 2, "E = s0' [[sigma]] sin^2(theta/2)")


@check("jump_sigma_zero", "derived", ["energy_measure_final"], "E = 0 implies [[sigma]] = 0 or ...")
def _():
    return _verdict_with(_E_factorised()[1], MOVING)


@check("jump_tangent_zero", "derived", ["energy_measure_final"], "... or [[t]] = 0")
def _():
    return _verdict_with(_E_factorised()[1], MOVING)


def _verdict_with(outcome: Outcome, conditions: str) -> Outcome:
    if outcome.verdict == "fails":
        return outcome
    return Outcome("holds-if", outcome.residual, conditions, outcome.method)


def _compat_factorised():
    S = shock(2)
    d = S.angles[0] - S.angles[1]
    rhs = -HALF * S.sdot * dot(S.P, S.st) * 2 * (1 - sp.cos(d))  # |[[t]]|^2 = 4 sin^2(theta/2)
    return _verdict(S.E * norm2(S.st) - rhs, "E|{t}|^2 = -2 s0' (P.{t}) sin^2(theta/2)")


@check(
    "momentum_jump_zero",
    "derived",
    ["compatibility_relation"],
    "E = 0: P = 0 if {t} != 0 (a special case of momentum_projection_zero)",
)
def _():
    o = _verdict_with(_compat_factorised(), MOVING)
    o.method += "; P = 0 is sufficient, not necessary: it is the special case of P.{t} = 0"
    return o


@check("momentum_projection_zero", "derived", ["compatibility_relation"], "E = 0: P.{t} = 0 if P != 0")
def _():
    return _verdict_with(_compat_factorised(), MOVING)


@check("jump_tangent_zero_2", "derived", ["compatibility_relation"], "E = 0: or [[t]] = 0")
def _():
    return _verdict_with(_compat_factorised(), MOVING)


@check(
    "prose:jump_sigma_iff_projection",
    "derived",
    ["momentum_jump_modified", "momentum_jump_basis"],
    "[[sigma]] = 0 if and only if P.{t} = 0",
)
def _():
    S = shock(2)
    # P.{t} = -[[sigma]] |{t}|^2 / 2 exactly
    return _verdict(
        dot(S.P, S.st) + HALF * S.jsig * norm2(S.st),
        "P.{t} = -[[sigma]]|{t}|^2/2",
        "{t} != 0 (not folded) for the converse",
    )


@check(
    "prose:lariat",
    "derived",
    ["momentum_jump_basis"],
    "P = 0 at a kink requires sigma+ = sigma- = mu s0'^2 (lariats)",
)
def _():
    S = shock(2)
    sol = sp.solve([dot(S.P, S.st), dot(S.P, S.jt)], [S.sig_p, S.sig_m], dict=True)
    want = {S.sig_p: S.mu * S.sdot**2, S.sig_m: S.mu * S.sdot**2}
    ok = len(sol) == 1 and all(sp.simplify(sol[0][k] - v) == 0 for k, v in want.items())
    return Outcome(
        "holds-if" if ok else "fails",
        "0" if ok else str(sol),
        "[[t]] != 0 and {t} != 0 (a kink, not folded)",
        "solve P.{t} = P.[[t]] = 0 for the tensions",
    )


@check(
    "prose:folded_zero_P_dissipates",
    "derived",
    ["compatibility_relation", "jump_prescription"],
    "P = 0 does not imply E = 0 when {t} = 0 (the folded chain)",
)
def _():
    S = _folded()
    f = sp.Symbol("f", positive=True)
    u = S.sdot
    sig_p, sig_m = S.mu * u * (u - f * u), S.mu * u * (u + f * u)
    P = S.P.subs({S.sig_p: sig_p, S.sig_m: sig_m})
    E = S.E.subs({S.sig_p: sig_p, S.sig_m: sig_m})
    resid = sp.Matrix(list(simplify_residual(P)) + [simplify_residual(E + 2 * f * S.mu * u**3)])
    return _verdict(
        resid,
        "folded shock, tensions of falling_chain_sigma (s0' > 0): P = 0, E = -2 f mu s0'^3 != 0",
    )


# --------------------------------------------------------------------------------------------
# Section VI: admissibility of a kink during pick-up and impact
# --------------------------------------------------------------------------------------------
@check(
    "compatibility_inequality",
    "inequality",
    ["compatibility_relation", "clausius_duhem_final"],
    "for E <= 0 and s0' < 0: P.{t} <= 0",
)
def _():
    S = shock(2)
    e = sp.Symbol("e", nonnegative=True)
    c = sp.Symbol("c", positive=True)
    Pst = -2 * S.E * norm2(S.st) / (S.sdot * norm2(S.jt))
    o1 = _verdict(Pst - dot(S.P, S.st), "P.{t} = -2E|{t}|^2/(s0'|[[t]]|^2)", "[[t]] != 0 (a kink)")
    d = S.angles[0] - S.angles[1]
    # |{t}|^2/|[[t]]|^2 = cot^2(theta/2) >= 0;  P.{t} = -2 (-e) cot^2 / (-c)
    r = sp.Symbol("r", nonnegative=True)
    sign_ok = (-2 * (-e) * r / (-c)).is_nonpositive
    o2 = _verdict(
        norm2(S.st) / norm2(S.jt) - (1 + sp.cos(d)) / (1 - sp.cos(d)),
        "|{t}|^2/|[[t]]|^2 = cot^2(theta/2) >= 0",
    )
    if not sign_ok:
        return Outcome("fails", "sign undetermined", "", "sympy sign of -2 E r / s0'")
    return _all_hold(o1, o2, Outcome("holds-if", "0", "[[t]] != 0 (a kink)", "E = -e <= 0, s0' = -c < 0"))


@check(
    "prose:jump_sigma_nonnegative",
    "inequality",
    ["compatibility_inequality", "momentum_jump_basis"],
    "P.{t} <= 0 implies [[sigma]] >= 0: tension cannot decrease across the shock",
)
def _():
    S = shock(2)
    o = _verdict(dot(S.P, S.st) + HALF * S.jsig * norm2(S.st), "P.{t} = -[[sigma]] |{t}|^2 / 2")
    return _verdict_with(o, "{t} != 0 (not folded)")


@check(
    "prose:total_energy_bound",
    "inequality",
    ["energy_invariant_definition", "clausius_duhem_final"],
    "E <= 0 means E~ <= P.{v}/2",
)
def _():
    S = shock(2)
    return _verdict(S.E - (S.Et - HALF * dot(S.P, S.sv)), "definition rearranged")


def _flowing(kind: str):
    """Tangents and velocities of the paper's flowing string at impact or pick-up (Figs. 3-4)."""
    S = shock(
        2,
    )
    T1, T2, V = sp.symbols("T_1 T_2 V", nonnegative=True)
    sdot = sp.Symbol("sdot", real=True)
    if kind == "impact":
        v_m, v_p = T1 * S.t_m - V * S.t_p, T2 * S.t_p
    else:
        v_m, v_p = T1 * S.t_m, T2 * S.t_p - V * S.t_m
    jv = v_p - v_m
    return S, (T1, T2, V, sdot), jv


def _kinematics(kind: str):
    S, (T1, T2, V, sdot), jv = _flowing(kind)
    c = S.cos_theta
    constraint = sp.factor(sp.trigsimp(sp.expand(dot(jv, S.st))))
    speed_eq = sp.trigsimp(sp.expand(dot(jv, S.jt) + sdot * norm2(S.jt)))
    if kind == "impact":
        want_c, want_s, sub = constraint - (T2 + V - T1) * (1 + c), -T1, {T1: T2 + V}
    else:
        want_c, want_s, sub = constraint - (T2 - V - T1) * (1 + c), -T2, {T2: T1 + V}
    sol = sp.solve(speed_eq.subs(sub), sdot)
    return _all_hold(
        _verdict(want_c, "[[v]].{t} = (T2 + V - T1)(1 + cos theta) or (T2 - V - T1)(1 + cos theta)"),
        _verdict(sp.Matrix(sol) - sp.Matrix([want_s.subs(sub)]), "solve shock_speed for s0'"),
        Outcome("holds-if", "0", "cos theta != -1 (not folded)", ""),
    )


@check(
    "prose:impact_kinematics",
    "derived",
    ["velocity_constraint", "shock_speed"],
    "impact: T1 = T2 + V and s0' = -T1",
)
def _():
    return _kinematics("impact")


@check(
    "prose:pickup_kinematics",
    "derived",
    ["velocity_constraint", "shock_speed"],
    "pick-up: T2 = T1 + V and s0' = -T2",
)
def _():
    return _kinematics("pickup")


@check(
    "prose:impact_speed_in_kink_criterion",
    "derived",
    ["prose:impact_kinematics"],
    "'Because s0' = -T2 for impact' (kink criterion paragraph)",
)
def _():
    T1, T2, V = sp.symbols("T_1 T_2 V", nonnegative=True)
    resid = (-T1).subs(T1, T2 + V) - (-T2)
    o = _verdict(resid, "compare with s0' = -T1 = -(T2 + V) from the impact kinematics")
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
def _():
    th, p, N, t_m, t_p = _plane("impact")
    proj = dot(p * N, t_p + t_m)
    o = _verdict(proj + p * sp.sin(th), "P.{t} for the impact geometry")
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
def _():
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
def _():
    S = shock(2)
    a = S.angles[1]
    P = S.P.subs(S.angles[0], a)  # t+ = t-
    o1 = _verdict(P + S.jsig * S.t_m, "P = -[[sigma]] t when [[t]] = 0")
    # a normal force N with t in the plane (t.N = 0, take t = (1, 0)): P.N = -[[sigma]] t.N = 0
    return _all_hold(
        o1,
        Outcome("holds", "0", "", "P = -[[sigma]] t is tangent, so P.N = 0 forces P = 0, [[sigma]] = 0"),
    )


@check(
    "prose:pickup_tension_continuity",
    "derived",
    ["momentum_jump_basis", "prose:pickup_kinematics"],
    "pick-up with [[sigma]] = 0 and P = 0: -(sigma - mu T2^2)[[t]] = 0",
)
def _():
    S = shock(2)
    T2 = sp.Symbol("T_2", positive=True)
    sig = sp.Symbol("sigma", real=True)
    P = S.P.subs({S.sdot: -T2}).subs({S.sig_p: sig, S.sig_m: sig})
    return _verdict(P + (sig - S.mu * T2**2) * S.jt.subs(S.sdot, -T2), "momentum_jump_basis at s0' = -T2")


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


@check(
    "prose:steady_catenary_tension",
    "derived",
    ["bulk_momentum_equation"],
    "steady axially moving catenary: sigma = mu T^2 - g.n/kappa (as printed)",
)
def _():
    s, mu, T, g, phi, kappa, gvec, nrm, sigma_normal = _catenary()
    printed = mu * T**2 - dot(gvec, nrm) / kappa
    corrected = mu * T**2 - mu * dot(gvec, nrm) / kappa
    o_printed = _verdict(sigma_normal - printed, "normal projection of the bulk equation with gravity")
    o_corrected = _verdict(sigma_normal - corrected, "")
    if o_printed.verdict == "fails" and o_corrected.verdict == "holds":
        return Outcome(
            "fails",
            o_printed.residual,
            "holds as sigma = mu T^2 - mu g.n/kappa (the gravity term needs the factor mu), "
            "or if mu = 1 / tension per unit mass",
            o_printed.method,
        )
    return o_printed


@check(
    "prose:catenary_arch_sub_wave_speed",
    "inequality",
    ["prose:steady_catenary_tension"],
    "on a concave-down arch sigma < mu T^2, so the kink criterion holds for such a steady state",
)
def _():
    s, mu, T, g, phi, kappa, gvec, nrm, sigma_normal = _catenary()
    # g.n/kappa = -g cos(phi)/phi' > 0 for phi' < 0 (concave down) and |phi| < pi/2
    k, c = sp.symbols("k c", positive=True)
    excess = sp.simplify(mu * T**2 - sigma_normal)  # = mu g.n / kappa
    val = excess.subs({sp.cos(phi): c}).subs(phi.diff(s), -k)
    ok = sp.simplify(val).is_positive
    o = _verdict(excess - mu * dot(gvec, nrm) / kappa, "mu T^2 - sigma = mu g.n/kappa")
    if not ok:
        return Outcome("fails", str(val), "", "sign of mu g.n/kappa")
    return _verdict_with(o, "concave down (kappa < 0 with n = t rotated +90 deg) and |phi| < pi/2")


@check(
    "projection_momentum",
    "derived",
    ["momentum_jump_modified"],
    "P.N = -(sigma- - mu s0'^2) sin(theta) at impact",
)
def _():
    th, p, N, t_m, t_p = _plane("impact")
    sp_, sm, mu, sdot = sp.symbols("sigma_p sigma_m mu sdot", real=True)
    P = -((sp_ - mu * sdot**2) * t_p - (sm - mu * sdot**2) * t_m)
    return _verdict(
        dot(P, N) + (sm - mu * sdot**2) * sp.sin(th),
        "impact geometry: contact side along the plane, free side at angle theta above it",
    )


@check(
    "prose:kink_criterion",
    "inequality",
    ["projection_momentum"],
    "a kink (0 < theta < pi) with P.N >= 0 exists iff |s0'| >= sqrt(sigma-/mu)",
)
def _():
    sm, mu, sdot = (
        sp.Symbol("sigma_m", positive=True),
        sp.Symbol("mu", positive=True),
        sp.Symbol("sdot", real=True),
    )
    th = sp.Symbol("theta", positive=True)
    PN = -(sm - mu * sdot**2) * sp.sin(th)
    # sin(theta) > 0 on (0, pi): P.N >= 0  <=>  mu s0'^2 >= sigma-
    cond = sp.solve_univariate_inequality(sdot**2 * mu - sm >= 0, sdot, relational=False)
    want = sp.Union(sp.Interval(-sp.oo, -sp.sqrt(sm / mu)), sp.Interval(sp.sqrt(sm / mu), sp.oo))
    ok = sp.simplify(PN.subs(sdot, sp.sqrt(sm / mu))) == 0 and cond == want
    return Outcome(
        "holds-if" if ok else "fails",
        "0" if ok else str(cond),
        "sigma- > 0; strict |s0'| > sqrt(sigma-/mu) for a nonzero impact force",
        "solve mu s0'^2 - sigma- >= 0",
    )


# --------------------------------------------------------------------------------------------
# Identities used in the text
# --------------------------------------------------------------------------------------------
@check("prose:tangent_sum_jump_orthogonal", "derived", [], "[[t]].{t} = 0 for unit tangents")
def _():
    S = shock(3)
    return _verdict(dot(S.jt, S.st), "3-D unit tangents")


@check("prose:tangent_sum_jump_norms", "derived", [], "|{t}|^2 + |[[t]]|^2 = 4 for unit tangents")
def _():
    S = shock(3)
    return _verdict(norm2(S.st) + norm2(S.jt) - 4, "3-D unit tangents")


@check(
    "prose:driving_traction_P_zero",
    "derived",
    ["momentum_jump_modified", "identity"],
    "when P = 0 the driving traction {sigma t}.[[t]]/2 equals [[sigma]] (footnote)",
)
def _():
    # kinked, not folded: P = 0 forces [[sigma]] = 0 (prose:lariat) and the traction vanishes;
    # folded: |[[t]]|^2 = 4 and the traction is [[sigma]]; continuous: P = 0 forces [[sigma]] = 0.
    S = shock(2)
    traction = HALF * dot(add(S.sig_p * S.t_p, S.sig_m * S.t_m), S.jt)
    o1 = _verdict(traction - QUARTER * S.jsig * norm2(S.jt), "traction = [[sigma]] |[[t]]|^2 / 4")
    folded = traction.subs(S.angles[0], S.angles[1] + sp.pi)
    o2 = _verdict(folded - S.jsig, "folded: traction = [[sigma]]")
    return _all_hold(
        o1, o2, Outcome("holds", "0", "", "kinked or smooth with P = 0: [[sigma]] = 0 = traction")
    )


# --------------------------------------------------------------------------------------------
# Appendix A: Clausius-Duhem
# --------------------------------------------------------------------------------------------
definition(
    "clausius_duhem_general",
    "assumption",
    "Clausius-Duhem inequality for a material interval enclosing the shock (no free energy)",
)


@check(
    "clausius_duhem_1",
    "inequality",
    ["clausius_duhem_general"],
    "local form at the shock: -[[sigma t.v + mu s0' v.v/2]] - P.{v}/2 <= 0",
)
def _():
    S = shock(3)
    # after the Leibniz rule (as for energy_jump) the rate of kinetic energy is
    # (sigma t.v)|ends - [[sigma t.v]] - s0' [[mu v.v/2]]; subtract the right side of A1
    end = sp.Symbol("W_ends", real=True)
    lhs = (
        end
        - jump(S.sig_p * dot(S.t_p, S.v_p), S.sig_m * dot(S.t_m, S.v_m))
        - S.sdot * HALF * S.mu * jump(norm2(S.v_p), norm2(S.v_m))
    )
    rhs = end + HALF * dot(S.P, S.sv)
    paper = -jump(
        S.sig_p * dot(S.t_p, S.v_p) + HALF * S.mu * S.sdot * norm2(S.v_p),
        S.sig_m * dot(S.t_m, S.v_m) + HALF * S.mu * S.sdot * norm2(S.v_m),
    ) - HALF * dot(S.P, S.sv)
    return _all_hold(_verdict(_leibniz_supply(), LEIBNIZ), _verdict((lhs - rhs) - paper, "3-D"))


@check(
    "clausius_duhem_final",
    "inequality",
    ["clausius_duhem_1", "energy_jump", "energy_invariant_definition"],
    "E <= 0",
)
def _():
    S = shock(3)
    a2 = -jump(
        S.sig_p * dot(S.t_p, S.v_p) + HALF * S.mu * S.sdot * norm2(S.v_p),
        S.sig_m * dot(S.t_m, S.v_m) + HALF * S.mu * S.sdot * norm2(S.v_m),
    ) - HALF * dot(S.P, S.sv)
    return _verdict(a2 - S.E, "left side of clausius_duhem_1 equals E")


# --------------------------------------------------------------------------------------------
# Appendix B: the falling folded chain
# --------------------------------------------------------------------------------------------
@cache
def _folded() -> Shock:
    """Folded shock: t+ = -t-, fixed side at rest, sdot > 0 (the fold descends the chain)."""
    S = Shock.build(2, sdot=sp.Symbol("u", positive=True))
    a = S.angles[1]
    t_m = S.t_m
    t_p = -t_m
    v_m = sp.zeros(2, 1)
    v_p = v_m + S.sdot * (t_m - t_p)
    return Shock(2, t_p, t_m, v_p, v_m, S.sig_p, S.sig_m, S.mu, S.sdot, (a,))


definition("jump_prescription", "assumption", "constitutive prescription [[sigma]] = -2 f mu |s0'| s0'")


@check(
    "energy_prescription_1",
    "derived",
    ["jump_prescription", "energy_measure_final"],
    "E = -f mu |s0'| s0'^2 |[[t]]|^2 / 2",
)
def _():
    S = shock(3)
    f = sp.Symbol("f", nonnegative=True)
    sub = {S.sig_p: S.sig_m - 2 * f * S.mu * sp.Abs(S.sdot) * S.sdot}
    return _verdict(S.E.subs(sub) + HALF * f * S.mu * sp.Abs(S.sdot) * S.sdot**2 * norm2(S.jt), "3-D")


@check(
    "energy_prescription",
    "derived",
    ["energy_prescription_1", "velocity_compatibility"],
    "E = -f mu |s0'| |[[v]]|^2 / 2",
)
def _():
    S = shock(3)
    return _verdict(norm2(S.jv) - S.sdot**2 * norm2(S.jt), "|[[v]]|^2 = s0'^2 |[[t]]|^2")


@check(
    "prose:folded_E_reduction",
    "derived",
    ["energy_measure_final"],
    "folded chain: |[[t]]|^2 = 4 and E = s0'[[sigma]] (Calkin & March eq. 12)",
)
def _():
    S = _folded()
    return _all_hold(
        _verdict(norm2(S.jt) - 4, "t+ = -t-"),
        _verdict(S.E - S.sdot * S.jsig, "folded shock model"),
    )


@check("prose:calkin_march_xdot", "derived", [], "x' = 2 s0' with the tip drop x = 2 s0 - l")
def _():
    t, l = sp.symbols("t l", real=True)
    s0 = sp.Function("s_0")(t)
    return _verdict(sp.diff(2 * s0 - l, t) - 2 * sp.diff(s0, t), "differentiate x = 2 s0 - l")


@check(
    "prose:folded_compatibility_identity",
    "derived",
    ["compatibility_relation"],
    "folded chain: both sides of the compatibility relation vanish for any E",
)
def _():
    S = _folded()
    return _all_hold(_verdict(norm2(S.st), "{t} = 0"), _verdict(dot(S.P, S.st), "P.{t} = 0"))


@check(
    "prose:folded_falling_velocity",
    "derived",
    ["velocity_compatibility"],
    "falling side of the folded chain: v = -2 s0' t+",
)
def _():
    S = _folded()
    return _verdict(S.v_p + 2 * S.sdot * S.t_p, "fixed side at rest, t+ = -t-")


@check(
    "falling_chain_sigma",
    "derived",
    ["sigma", "energy_prescription_1"],
    "sigma+- = mu s0'(s0' -+ f|s0'|) at the fold, with P = 0",
)
def _():
    S = _folded()
    f = sp.Symbol("f", nonnegative=True)
    u = S.sdot
    E = -HALF * f * S.mu * sp.Abs(u) * u**2 * 4
    # `sigma` with P = 0 and |[[t]]|^2 = 4, and the same tensions put back into the shock model
    sig_p, sig_m = S.mu * u**2 + 2 * E / (4 * u), S.mu * u**2 - 2 * E / (4 * u)
    paper_p, paper_m = S.mu * u * (u - f * sp.Abs(u)), S.mu * u * (u + f * sp.Abs(u))
    sub = {S.sig_p: paper_p, S.sig_m: paper_m}
    return _all_hold(
        _verdict(sig_p - paper_p, "`sigma` with P = 0, |[[t]]|^2 = 4"),
        _verdict(sig_m - paper_m, "`sigma` with P = 0, |[[t]]|^2 = 4"),
        _verdict(S.P.subs(sub), "shock model: P = 0 with these tensions"),
        _verdict(S.E.subs(sub) - E, "shock model: E equals energy_prescription_1"),
    )


def _falling_symbols():
    t = sp.Symbol("t", real=True)
    s, l, g, mu, f = sp.symbols("s l g mu f", positive=True)
    s0 = sp.Function("s_0")(t)
    return t, s, l, g, mu, f, s0


@check(
    "bulk_solution_falling_part",
    "derived",
    ["bulk_momentum_equation", "prose:folded_falling_velocity"],
    "sigma(s) = -mu(|g| - 2 s0'')(l - s) on the falling side, with sigma(l) = 0",
)
def _():
    t, s, l, g, mu, f, s0 = _falling_symbols()
    a = sp.Symbol("alpha", real=True)
    tan = sp.Matrix([sp.cos(a), sp.sin(a)])  # falling side points up: g = -|g| t
    sig = sp.Function("sigma")(s)
    acc = -2 * s0.diff(t, 2) * tan
    bulk = mu * acc - sig.diff(s) * tan - mu * (-g * tan)
    ode = sp.Eq(dot(bulk, tan).simplify(), 0)
    sol = sp.dsolve(ode, sig, ics={sig.subs(s, l): 0})
    return _verdict(
        sol.rhs - (-mu * (g - 2 * s0.diff(t, 2)) * (l - s)),
        "project the bulk equation on t, integrate",
    )


@check(
    "shock_governing_equation",
    "derived",
    ["bulk_solution_falling_part", "falling_chain_sigma"],
    "s0'(s0' - f|s0'|) + (|g| - 2 s0'')(l - s0) = 0",
)
def _():
    t, s, l, g, mu, f, s0 = _falling_symbols()
    u = s0.diff(t)
    at_fold = -mu * (g - 2 * s0.diff(t, 2)) * (l - s0)
    sigma_plus = mu * u * (u - f * sp.Abs(u))
    paper = u * (u - f * sp.Abs(u)) + (g - 2 * s0.diff(t, 2)) * (l - s0)
    return _verdict((sigma_plus - at_fold) / mu - paper, "sigma(s0) = sigma+")


@check(
    "falling_chain_dynamic_weight",
    "derived",
    ["bulk_momentum_equation", "falling_chain_sigma"],
    "sigma(0) = mu s0'(s0' + f|s0'|) + mu |g| s0",
)
def _():
    t, s, l, g, mu, f, s0 = _falling_symbols()
    sig = sp.Function("sigma")(s)
    u = s0.diff(t)
    sigma_minus = mu * u * (u + f * sp.Abs(u))
    # fixed side hangs down at rest: 0 = sigma' + mu |g|
    sol = sp.dsolve(sp.Eq(sig.diff(s) + mu * g, 0), sig, ics={sig.subs(s, s0): sigma_minus})
    return _verdict(
        sol.rhs.subs(s, 0) - (sigma_minus + mu * g * s0), "integrate the fixed side from the fold"
    )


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
)
def _():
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
)
def _():
    y, y0, g, f, w = _first_integral()
    x, l = sp.symbols("x l", positive=True)
    v2 = 4 * w.subs(f, 0).subs({y: (l - x) / 2, y0: l / 2})
    return _verdict(v2 - g * x * (2 * l - x) / (l - x), "v = x' = 2 s0', y = (l - x)/2")


@check(
    "prose:free_fall_limit",
    "derived",
    ["prose:folded_first_integral", "falling_chain_dynamic_weight"],
    "f = 1: free fall, v^2 = 2 g x, and support force mu g (l + 3x)/2",
)
def _():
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
)
def _():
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


# --------------------------------------------------------------------------------------------
# Appendix C: peeling
# --------------------------------------------------------------------------------------------
definition(
    "peeling_lagrangian_density",
    "definition",
    "Lagrangian density with internal energy density epsilon",
)


def _peel_Et(S: Shock, eps_p, eps_m):
    """`peeling_energy_jump`: E~ = -[[sigma t.v + s0'(mu v.v/2 + eps)]]."""
    return S.Et - S.sdot * (eps_p - eps_m)


@check(
    "peeling_energy_jump",
    "derived",
    ["peeling_lagrangian_density", "energy_jump"],
    "E~ + [[sigma t.v + s0'(mu v.v/2 + epsilon)]] = 0",
)
def _():
    S = shock(3)
    ep, em = sp.symbols("epsilon_p epsilon_m", real=True)
    # density mu v.v/2 + epsilon (epsilon uniform and steady on each side), same flux
    supply = -jump(
        S.sig_p * dot(S.t_p, S.v_p) + S.sdot * (HALF * S.mu * norm2(S.v_p) + ep),
        S.sig_m * dot(S.t_m, S.v_m) + S.sdot * (HALF * S.mu * norm2(S.v_m) + em),
    )
    return _all_hold(_verdict(_leibniz_supply(), LEIBNIZ), _verdict(supply - _peel_Et(S, ep, em), "3-D"))


definition("jump_in_adhesion_energy", "definition", "[[epsilon]] = Gamma/d")


def _peel_geometry(mu):
    """Adhered side (-) at rest along the plane, peeled side (+) at angle theta."""
    th = sp.Symbol("theta", real=True)
    sdot = sp.Symbol("sdot", real=True, nonzero=True)
    t_m, t_p = sp.Matrix([1, 0]), sp.Matrix([sp.cos(th), sp.sin(th)])
    v_m = sp.zeros(2, 1)
    v_p = -sdot * (t_p - t_m)
    sig_p, sig_m = sp.symbols("sigma_p sigma_m", real=True)
    return Shock(2, t_p, t_m, v_p, v_m, sig_p, sig_m, mu, sdot, (th,)), th


@check(
    "kendall_comparison_equation",
    "derived",
    ["peeling_energy_jump", "jump_in_adhesion_energy"],
    "quasi-static, E~ = 0, sigma+ = F/bd: Gamma = (F/b)(1 - cos theta) (Rivlin 1944, Kendall 1975)",
)
def _():
    Gam, d, F, b = sp.symbols("Gamma d F b", positive=True)
    S, th = _peel_geometry(sp.Integer(0))
    Et = _peel_Et(S, Gam / d, 0)  # epsilon+ = 0, epsilon- = -Gamma/d
    sol = sp.solve(sp.Eq(Et.subs(S.sig_p, F / (b * d)), 0), Gam)
    return _verdict(sp.Matrix(sol) - sp.Matrix([F / b * (1 - sp.cos(th))]), "solve with mu = 0, v- = 0")


@check(
    "prose:peel_force_with_inertia",
    "derived",
    ["peeling_energy_jump", "jump_in_adhesion_energy"],
    "with tape inertia (mu != 0) and E~ = 0: Gamma/d = (sigma+ - mu s0'^2)(1 - cos theta)",
)
def _():
    Gam, d = sp.symbols("Gamma d", positive=True)
    mu = sp.Symbol("mu", positive=True)
    S, th = _peel_geometry(mu)
    sol = sp.solve(sp.Eq(_peel_Et(S, Gam / d, 0), 0), Gam)
    return _verdict(
        sp.Matrix(sol) - sp.Matrix([d * (S.sig_p - mu * S.sdot**2) * (1 - sp.cos(th))]),
        "v- = 0, v+ = -s0'[[t]]; reduces to kendall_comparison_equation at mu = 0",
    )


@check(
    "prose:rivlin_special_cases",
    "derived",
    ["kendall_comparison_equation"],
    "theta = 0: no peeling (Gamma = 0); Gamma = 0 with F > 0: theta = 0",
)
def _():
    Gam, F, b = sp.symbols("Gamma F b", positive=True)
    th = sp.Symbol("theta", real=True)
    law = F / b * (1 - sp.cos(th))
    sol = sp.solve(sp.Eq(law, 0), th)
    ok = 0 in sol
    return Outcome(
        "holds" if ok and law.subs(th, 0) == 0 else "fails",
        "0",
        "",
        f"Gamma(theta = 0) = 0; roots of (F/b)(1 - cos theta) = 0: {sol} (mod 2 pi)",
    )


@check(
    "adhesion_energy_balance",
    "derived",
    ["peeling_energy_jump", "energy_invariant_definition", "identity"],
    "E + s0'[[epsilon]] = s0'[[sigma]]|[[t]]|^2/4",
)
def _():
    S = shock(3)
    ep, em = sp.symbols("epsilon_p epsilon_m", real=True)
    E = _peel_Et(S, ep, em) - HALF * dot(S.P, S.sv)
    return _verdict(
        E + S.sdot * (ep - em) - QUARTER * S.sdot * S.jsig * norm2(S.jt),
        "momentum jump unchanged: epsilon does not depend on X",
    )


@check(
    "prose:peel_tension_continuous",
    "derived",
    ["adhesion_energy_balance"],
    "E + s0'[[epsilon]] = 0 at a kink gives [[sigma]] = 0",
)
def _():
    S = shock(2)
    sol = sp.solve(sp.Eq(QUARTER * S.sdot * S.jsig * norm2(S.jt), 0), S.sig_p)
    return _verdict(sp.Matrix(sol) - sp.Matrix([S.sig_m]), "solve for sigma+", f"{KINK}; {MOVING}")


@check(
    "prose:peel_P_direction",
    "derived",
    ["momentum_jump_modified", "prose:peel_tension_continuous"],
    "P is along [[t]], antiparallel to it for a positive tension",
)
def _():
    S = shock(2)
    sig = sp.Symbol("sigma", real=True)
    P = S.P.subs({S.sig_p: sig, S.sig_m: sig})
    o = _verdict(P + (sig - S.mu * S.sdot**2) * S.jt, "P = -(sigma - mu s0'^2)[[t]]")
    return _verdict_with(
        o,
        "antiparallel iff sigma > mu s0'^2: always in the quasi-static limit mu = 0, "
        "and whenever Gamma > 0 by prose:peel_force_with_inertia",
    )


@check(
    "prose:peel_energy_injection",
    "inequality",
    ["adhesion_energy_balance", "jump_in_adhesion_energy"],
    "E = -s0' Gamma/d > 0: peeling injects translation-invariant energy",
)
def _():
    Gam, d, c = sp.symbols("Gamma d c", positive=True)
    E = (
        c * Gam / d
    )  # E = -s0' Gamma/d with s0' = -c < 0:: material passes from the adhered to the peeled side
    return Outcome(
        "holds-if" if E.is_positive else "fails",
        "0",
        "s0' < 0 (flow from adhered to peeled side)",
        "E = -s0' [[epsilon]] with s0' = -c",
    )


@check(
    "peeling_compatibility_relation",
    "derived",
    ["adhesion_energy_balance", "momentum_jump_basis"],
    "(E + s0'[[epsilon]])|{t}|^2 = -s0'(P.{t})|[[t]]|^2/2",
)
def _():
    S = shock(3)
    ep, em = sp.symbols("epsilon_p epsilon_m", real=True)
    E = _peel_Et(S, ep, em) - HALF * dot(S.P, S.sv)
    lhs = (E + S.sdot * (ep - em)) * norm2(S.st)
    return _verdict(lhs + HALF * S.sdot * dot(S.P, S.st) * norm2(S.jt), "3-D")


# --------------------------------------------------------------------------------------------
def run_audit(equations=()) -> list[Record]:
    """Run every check; attach the paper's number, section and LaTeX from ``equations``."""
    by_label = {e.label: e for e in equations}
    missing = [e.label for e in equations if e.label not in CHECKS]
    if missing:
        raise KeyError(f"no audit check for the paper's equation labels: {missing}")
    records = []
    order = [e.label for e in equations] + [k for k in CHECKS if k not in by_label]
    for label in order:
        c = CHECKS[label]
        start = time.perf_counter()
        out = c.func()
        if out.verdict not in VERDICTS:
            raise ValueError(f"{label}: bad verdict {out.verdict!r}")
        eq = by_label.get(label)
        records.append(
            Record(
                label=label,
                kind=c.kind,
                verdict=out.verdict,
                conditions=out.conditions,
                residual=out.residual,
                derived_from=list(c.derived_from),
                statement=c.statement,
                method=out.method,
                number=eq.number if eq else "",
                section=eq.section if eq else "",
                latex=eq.latex if eq else "",
                seconds=time.perf_counter() - start,
            )
        )
    return records
