"""Audit checks: section II, geometry and governing equations."""

from __future__ import annotations

import sympy as sp
from sympy.calculus.euler import euler_equations

from .. import models
from ..evaluate import Model
from ..shock import simplify_residual
from .common import shock_model
from .registry import Outcome, _all_hold, _verdict, check, definition, equality

SECTION = "governing"

definition("position_compatibility", "assumption", "the curve is continuous across the shock", section=SECTION)


def _equivalent_constraints(paper_expr, derived_expr, unknowns, method: str) -> Outcome:
    """Two linear constraints on ``unknowns`` are the same: each vanishes where the other does."""
    paper_eqs = list(paper_expr) if isinstance(paper_expr, sp.MatrixBase) else [paper_expr]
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
    e = m.extra
    derived = models.compatibility_residual(e["v_p"], e["v_m"], e["t_p"], e["t_m"], e["sdot"],
                                            src.latex(models.POSITION))
    return _equivalent_constraints(
        rel.residual, derived, list(e["v_p"]),
        "d/dt [[X(s0(t),t)]] of general trajectories (sympy), against the printed condition",
    )

equality("velocity_constraint", ["velocity_compatibility"],
         "[[v]].{t} = 0, projection of velocity compatibility on the sum of tangents",
         lambda src: shock_model(src, 3), "3-D unit tangents, velocities by the derived compatibility", section=SECTION)

equality("shock_speed", ["velocity_compatibility"], "[[v]].[[t]] = -s0' |[[t]]|^2",
         lambda src: shock_model(src, 3), "3-D unit tangents, velocities by the derived compatibility", section=SECTION)

equality("identity", [], "2[[A.B]] = [[A]].{B} + {A}.[[B]] for any vectors",
         lambda src: shock_model(src, 3), "general 3-vectors", section=SECTION)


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


equality("momentum_jump", ["bulk_momentum_equation"], "P + [[sigma t + mu s0' v]] = 0",
         lambda src: shock_model(src, 3),
         "P = -[[n + s0' p]] from the Lagrangian's momentum density and flux, Leibniz rule", section=SECTION)

equality("energy_jump", ["bulk_momentum_equation"], "E~ + [[sigma t.v + mu s0' v.v/2]] = 0",
         lambda src: shock_model(src, 3),
         "E~ = -[[j + s0' h]] from the Lagrangian's energy density and flux, Leibniz rule", section=SECTION)

equality("momentum_jump_modified", ["momentum_jump", "velocity_compatibility"], "P = -[[(sigma - mu s0'^2) t]]",
         lambda src: shock_model(src, 3), "3-D, compatible velocities", section=SECTION)

equality("momentum_jump_basis", ["momentum_jump_modified", "identity"], "P in the sum-jump basis of the tangents",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)
