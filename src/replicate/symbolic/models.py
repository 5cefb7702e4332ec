"""Models in which the audit evaluates the paper's formulas, each derived, not restated.

* Velocity compatibility is derived from position compatibility `position_compatibility`, as
  printed: the two sides' positions are general functions of (s, t) whose first Taylor
  coefficients at the shock are the velocities and tangents; d/dt [[X(s0(t), t)]] = 0 is taken
  by sympy.
* The supplies P and E~ come from the paper's Lagrangian density (`lagrangian_density`, or
  `peeling_lagrangian_density`), parsed from the source: the momentum and energy densities and
  fluxes of its Euler-Lagrange and Noether currents, and the jump of a balance law across a
  moving point, derived with sympy's Leibniz rule.
* E is the paper's definition `energy_invariant_definition`, parsed.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .evaluate import Model, formula, value
from .shock import dot, unit_tangent

HALF = sp.Rational(1, 2)


class ModelError(RuntimeError):
    """A derivation that a model rests on did not come out (a bug, or a paper's definition that
    does not define what it should)."""


def vector(name: str, dim: int) -> sp.Matrix:
    return sp.Matrix(sp.symbols(f"{name}_1:{dim + 1}", real=True))


POSITION = "position_compatibility"


@cache
def derived_velocity_compatibility(dim: int, position: str = "\\jump{\\bX}=0"):
    """d/dt of the printed position compatibility ``position`` (the paper's [[X]] = 0) at the
    shock X(s0(t), t), at a time t*, for trajectories with velocity v and tangent at the shock;
    returns (expression that must vanish, symbols) with symbols v_p, v_m, t_p, t_m, sdot."""
    t, ts, ss = sp.symbols("t t_star s_star", real=True)
    s = sp.Symbol("s", real=True)
    sdot, sddot = sp.symbols("sdot sddot", real=True)
    s0 = ss + sdot * (t - ts) + sddot * (t - ts) ** 2 / 2
    syms, traj = {}, {}
    for side in ("p", "m"):
        x0, v, q = vector(f"x0{side}", dim), vector(f"v{side}", dim), vector(f"q{side}", dim)
        c = [vector(f"c{side}{k}", dim) for k in range(3)]  # second-order terms, arbitrary
        X = x0 + v * (t - ts) + q * (s - ss) + c[0] * (t - ts) ** 2 + c[1] * (t - ts) * (s - ss) \
            + c[2] * (s - ss) ** 2
        traj[side] = X.subs(s, s0)  # the trajectory's point at the shock
        syms[side] = (v, q)
    m = Model("trajectories at the shock").set_sides("X", traj["p"], traj["m"])
    rels = formula(position, m, POSITION)
    if len(rels) != 1 or rels[0].op != "=":
        raise ModelError(f"{POSITION}: not one equality")
    rate = rels[0].residual.diff(t).subs(t, ts)
    return sp.expand(rate), syms, sdot


@cache
def _balance_lemma_residual():
    """The jump of a balance law d_t q = d_s n across a moving point s0(t), by Leibniz's rule:
    d/dt int_{s1}^{s2} q ds = n(s2) - n(s1) + S gives S = -[[n + s0' q]]; returns the residual."""
    s, t, s1, s2 = sp.symbols("s t s_1 s_2", real=True)
    s0 = sp.Function("s_0")(t)
    qm, qp, nm, np_ = (sp.Function(n) for n in ("q_m", "q_p", "n_m", "n_p"))
    rate = sp.diff(sp.Integral(qm(s, t), (s, s1, s0)) + sp.Integral(qp(s, t), (s, s0, s2)), t)
    bulk = {qm: nm, qp: np_}
    rate = rate.replace(
        lambda e: isinstance(e, sp.Derivative) and e.expr.func in bulk and e.variables == (t,),
        lambda e: sp.Derivative(bulk[e.expr.func](*e.expr.args), s),
    ).doit()
    supply = rate - (np_(s2, t) - nm(s1, t))
    expected = -((np_(s0, t) + sp.diff(s0, t) * qp(s0, t)) - (nm(s0, t) + sp.diff(s0, t) * qm(s0, t)))
    return sp.simplify(supply - expected)


def balance_supply(flux_p, flux_m, density_p, density_m, sdot):
    """S = -[[n + s0' q]], after checking the Leibniz lemma that gives it."""
    if _balance_lemma_residual() != 0:
        raise ModelError("the Leibniz rule did not give the jump of a balance law")
    return -((flux_p + sdot * density_p) - (flux_m + sdot * density_m))


def lagrangian_currents(latex: str, label: str, dim: int):
    """Densities and fluxes of momentum and energy of a Lagrangian density printed as
    ``2\\mathcal{L} = ...`` in the variables v = d_t X, q = d_s X, sigma, mu, epsilon."""
    v, q = vector("V", dim), vector("Q", dim)
    sig, mu, eps, L = sp.symbols("sigma mu epsilon L", real=True)
    m = Model("lagrangian")
    m.set("d1_t(X)", v).set("d1_s(X)", q).set("sigma", sig).set("mu", mu).set("epsilon", eps)
    m.set("cal_L", L)
    (rel,) = formula(latex, m, label)
    sol = sp.solve(rel.left - rel.right, L)
    if len(sol) != 1:
        raise ModelError(f"{label}: does not define the Lagrangian density")
    lag = sol[0]
    p = sp.Matrix([sp.diff(lag, vi) for vi in v])  # momentum density d L / d v
    n = sp.Matrix([-sp.diff(lag, qi) for qi in q])  # momentum flux -d L / d q
    h = dot(v, p) - lag  # energy density
    j = dot(v, n)  # energy flux
    return dict(v=v, q=q, sigma=sig, mu=mu, epsilon=eps, p=p, n=n, h=h, j=j)


def compatibility_residual(v_p, v_m, t_p, t_m, sdot, position: str = "\\jump{\\bX}=0") -> sp.Matrix:
    """What velocity compatibility, as derived in :func:`derived_velocity_compatibility` from
    the printed ``position``, says must vanish for these velocities, tangents and shock speed."""
    rate, syms, sd = derived_velocity_compatibility(len(t_p), position)
    (vp, qp), (vm, qm) = syms["p"], syms["m"]
    sub = {sd: sdot}
    for names, vals in ((vp, v_p), (vm, v_m), (qp, t_p), (qm, t_m)):
        sub.update(zip(names, vals, strict=True))
    return rate.xreplace(sub)


def _on_side(expr, cur, v, q, sig, eps):
    sub = {**dict(zip(cur["v"], v, strict=True)), **dict(zip(cur["q"], q, strict=True)),
           cur["sigma"]: sig, cur["epsilon"]: eps}
    return expr.xreplace(sub)


def shock(source, dim: int = 3, *, lagrangian: str = "lagrangian_density",
          free_velocities: bool = False, tangents=None, velocity_minus=None, sdot=None) -> Model:
    """The general shock: unit tangents, velocities compatible by the derived condition, tensions,
    and the supplies P, E~ of the Lagrangian's balance laws; E by its definition."""
    if tangents is None:
        t_p, ap = unit_tangent("p", dim)
        t_m, am = unit_tangent("m", dim)
        angles = ap + am
    else:
        t_p, t_m, angles = tangents
    sdot = sp.Symbol("sdot", real=True, nonzero=True) if sdot is None else sdot
    v_m = vector("v", dim) if velocity_minus is None else velocity_minus
    v_p = vector("w", dim)
    if not free_velocities:
        residual = compatibility_residual(v_p, v_m, t_p, t_m, sdot, source.latex(POSITION))
        sol = sp.solve(list(residual), list(v_p), dict=True)
        if len(sol) != 1:
            raise ModelError("velocity compatibility does not fix the velocity on the + side")
        v_p = sp.Matrix([sp.simplify(sol[0][x]) for x in v_p])
    sig_p, sig_m = sp.symbols("sigma_p sigma_m", real=True)
    eps_p, eps_m = sp.symbols("epsilon_p epsilon_m", real=True)
    mu = sp.Symbol("mu", positive=True)
    m = Model(f"shock{dim}")
    m.set_sides("d1_s(X)", t_p, t_m).set_sides("d1_t(X)", v_p, v_m)
    m.set_sides("sigma", sig_p, sig_m).set_sides("epsilon", eps_p, eps_m)
    m.set("mu", mu).set("d1_t(s_0)", sdot)
    for name in ("A", "B"):
        m.set_sides(name, vector(f"{name}p", dim), vector(f"{name}m", dim))
    m.extra.update(t_p=t_p, t_m=t_m, v_p=v_p, v_m=v_m, sig_p=sig_p, sig_m=sig_m, mu=mu, sdot=sdot,
                   angles=angles, eps_p=eps_p, eps_m=eps_m, dim=dim)
    # supplies from the Lagrangian's balance laws
    cur = lagrangian_currents(source.latex(lagrangian), lagrangian, dim)
    cur = {k: (x.subs(cur["mu"], mu) if k in ("p", "n", "h", "j") else x) for k, x in cur.items()}
    side = {"p": (v_p, t_p, sig_p, eps_p), "m": (v_m, t_m, sig_m, eps_m)}
    vals = {}
    for k in ("p", "n", "h", "j"):
        vals[k] = {s: _on_side(cur[k], cur, *side[s]) for s in ("p", "m")}
    P = balance_supply(vals["n"]["p"], vals["n"]["m"], vals["p"]["p"], vals["p"]["m"], sdot)
    Et = balance_supply(vals["j"]["p"], vals["j"]["m"], vals["h"]["p"], vals["h"]["m"], sdot)
    # (the constraint term sigma (q.q - 1)/2 of the energy density vanishes on unit tangents;
    # the residuals' trigonometric reduction removes it)
    m.set("P", P).set("tilde_E", Et)
    m.set("v_0", v_p + sdot * t_p)  # d/dt X(s0(t), t): the chain rule, from the + side
    E = value(_definition_rhs(source, "energy_invariant_definition"), m, "energy_invariant_definition")
    m.set("E", E)
    m.extra.update(P=P, Et=Et, E=E)
    return m


def _definition_rhs(source, label: str) -> str:
    """The right side of a definition printed as ``NAME = ...``."""
    tex = source.latex(label)
    _, _, rhs = tex.partition("=")
    if not rhs:
        raise ModelError(f"{label}: not a definition of the form NAME = ...")
    return rhs
