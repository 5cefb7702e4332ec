"""Audit checks: section II, geometry and governing equations."""

from __future__ import annotations

import sympy as sp
from sympy.calculus.euler import euler_equations

from .. import models
from ..evaluate import Model
from ..shock import simplify_residual
from .common import shock_model
from .registry import Outcome, _all_hold, _verdict, check, definition, equalities_hold

SECTION = "governing"

definition("position_compatibility", "assumption", "the curve is continuous across the shock", section=SECTION)


def _equivalent_constraints(paper_expr, derived_expr, unknowns, method: str) -> Outcome:
    """Two linear constraints on ``unknowns`` are the same: each vanishes where the other does."""
    paper_eqs = [e for e in (list(paper_expr) if isinstance(paper_expr, sp.MatrixBase) else [paper_expr])]
    derived_eqs = list(derived_expr) if isinstance(derived_expr, sp.MatrixBase) else [derived_expr]
    sol_d = sp.solve(derived_eqs, unknowns, dict=True)
    sol_p = sp.solve(paper_eqs, unknowns, dict=True)
    if len(sol_d) != 1:
        raise RuntimeError("the derived constraint does not fix the unknowns")
    if len(sol_p) != 1 or set(sol_p[0]) != set(unknowns):
        return Outcome("fails", str(paper_eqs), "the printed relation does not fix the unknowns", method)
    forward = sp.Matrix([e.xreplace(sol_d[0]) for e in paper_eqs])
    backward = sp.Matrix([e.xreplace(sol_p[0]) for e in derived_eqs])
    return _all_hold(_verdict(forward, method), _verdict(backward, method))


@check("velocity_compatibility", "derived", ["position_compatibility"],
       "total time derivative of [[X(s0(t),t)]] = 0")
def check_velocity_compatibility(src):
    m = shock_model(src, 3, free=True)
    (rel,) = src.relations("velocity_compatibility", m)
    rate, syms, sd = models.derived_velocity_compatibility(3)
    e = m.extra
    (vp, qp), (vm, qm) = syms["p"], syms["m"]
    sub = {**dict(zip(vm, e["v_m"], strict=True)), **dict(zip(qp, e["t_p"], strict=True)),
           **dict(zip(qm, e["t_m"], strict=True)), sd: e["sdot"]}
    w = list(e["v_p"])
    derived = rate.xreplace(sub).xreplace(dict(zip(vp, w, strict=True)))
    return _equivalent_constraints(
        rel.residual, derived, w,
        "d/dt [[X(s0(t),t)]] of general trajectories (sympy), against the printed condition",
    )


@check("velocity_constraint", "derived", ["velocity_compatibility"],
       "[[v]].{t} = 0, projection of velocity compatibility on the sum of tangents")
def check_velocity_constraint(src):
    return equalities_hold(src.relations("velocity_constraint", shock_model(src, 3)),
                           "3-D unit tangents, velocities by the derived compatibility")


@check("shock_speed", "derived", ["velocity_compatibility"], "[[v]].[[t]] = -s0' |[[t]]|^2")
def check_shock_speed(src):
    return equalities_hold(src.relations("shock_speed", shock_model(src, 3)),
                           "3-D unit tangents, velocities by the derived compatibility")


@check("identity", "derived", [], "2[[A.B]] = [[A]].{B} + {A}.[[B]] for any vectors")
def check_identity(src):
    return equalities_hold(src.relations("identity", shock_model(src, 3)), "general 3-vectors")


definition("action", "definition", "action with a time-dependent boundary s0(t), one per side",
           section=SECTION)
definition("lagrangian_density", "definition", "constrained kinetic energy density of the string",
           section=SECTION)


def field_model() -> tuple[Model, list, sp.Expr]:
    """Planar fields x(s, t), y(s, t), sigma(s, t) of the bulk."""
    s, t = sp.symbols("s t", real=True)
    x, y, sig = (sp.Function(n)(s, t) for n in ("x", "y", "sigma"))
    m = Model("bulk fields", variables={"s": s, "t": t})
    m.set("X", sp.Matrix([x, y])).set("sigma", sig).set("mu", sp.Symbol("mu", positive=True))
    return m, [x, y], sig


@check("bulk_momentum_equation", "derived", ["action", "lagrangian_density"],
       "Euler-Lagrange equations of the action in the bulk")
def check_bulk_momentum_equation(src):
    m, (x, y), sig = field_model()
    s, t = m.variables["s"], m.variables["t"]
    cur = models.lagrangian_currents(src.latex("lagrangian_density"), "lagrangian_density", 2)
    sub = {cur["v"][0]: x.diff(t), cur["v"][1]: y.diff(t), cur["q"][0]: x.diff(s),
           cur["q"][1]: y.diff(s), cur["sigma"]: sig, cur["mu"]: m.lookup("mu", None)}
    L = (cur["v"].T * cur["p"])[0, 0] - cur["h"]  # the density itself, from h = v.p - L
    L = sp.expand(L).xreplace(sub)
    eqs = euler_equations(L, [x, y], [s, t])
    (rel,) = src.relations("bulk_momentum_equation", m)
    paper = rel.residual
    # the printed equation must be the Euler-Lagrange equations times one nonzero constant
    ratio = sp.simplify(paper[0] / eqs[0].lhs)
    if ratio == 0 or ratio.free_symbols & {s, t} or ratio.has(sp.Function):
        return Outcome("fails", str(ratio), "not proportional to the Euler-Lagrange equations",
                       "sympy euler_equations of the parsed Lagrangian density")
    return _all_hold(*(
        _verdict(simplify_residual(p - ratio * e.lhs), "sympy euler_equations of the parsed Lagrangian density")
        for p, e in zip(paper, eqs, strict=True)
    ))


@check("momentum_jump", "derived", ["bulk_momentum_equation"], "P + [[sigma t + mu s0' v]] = 0")
def check_momentum_jump(src):
    return equalities_hold(src.relations("momentum_jump", shock_model(src, 3)),
                           "P = -[[n + s0' p]] from the Lagrangian's momentum density and flux, Leibniz rule")


@check("energy_jump", "derived", ["bulk_momentum_equation"], "E~ + [[sigma t.v + mu s0' v.v/2]] = 0")
def check_energy_jump(src):
    return equalities_hold(src.relations("energy_jump", shock_model(src, 3)),
                           "E~ = -[[j + s0' h]] from the Lagrangian's energy density and flux, Leibniz rule")


@check("momentum_jump_modified", "derived", ["momentum_jump", "velocity_compatibility"],
       "P = -[[(sigma - mu s0'^2) t]]")
def check_momentum_jump_modified(src):
    return equalities_hold(src.relations("momentum_jump_modified", shock_model(src, 3)),
                           "3-D, compatible velocities")


@check("momentum_jump_basis", "derived", ["momentum_jump_modified", "identity"],
       "P in the sum-jump basis of the tangents")
def check_momentum_jump_basis(src):
    return equalities_hold(src.relations("momentum_jump_basis", shock_model(src, 3)), "3-D")
