"""The folded chain at a finite gap: what a fold of radius r = gap/2 changes (appendix B).

Calkin and March's continuum (``shock_governing_equation`` at f = 0) folds the chain at a point.
The discrete chain of :mod:`replicate.chain_scenes.folded_discrete` starts instead with its arms a gap delta
apart, joined by a half circle of radius r = delta/2.  Two results, derived with sympy:

* :func:`rigid_fold_speed_squared`: if the fold is a rigid half circle rolling down between the
  arms (its arc pi r, its mass mu pi r and its kinetic energy all kept), the pinned arm's growth
  u = a - a0 obeys (du/dt)^2 = g u (1 - u)/(1 - 2u) (units L = 1) whatever r: the free end,
  level with the pinned one at rest, falls 0.9 L in Calkin and March's time exactly.  Every
  geometric effect of the gap (arc against chord, the mass in the fold, the level start) cancels:
  there is no term of any order in delta from a rigid fold.
* :func:`release_pull`: a string's fold is not rigid.  At rest in the folded shape its tension
  obeys sigma'' = kappa^2 sigma, and the fold pulls on the free arm with
  sigma_e = mu g r b0 / (b0 sinh(pi) + r cosh(pi)), so the free arm starts with acceleration
  g (1 + r/(b0 sinh(pi) + r cosh(pi))), where Calkin and March's starts with g.

The excess pull is of order r/L and lasts for the fold's own time sqrt(r/g) (its tension mu g r
against its inertia); the speed it adds, of order r^(3/2), saves the time Delta v/g near the start
(:func:`predicted_offset`), and an energy gained while the speed is of order sqrt(g r) saves a
time of the same order later.  The offset of t(0.9 L)/t_ff from the f = 0 value is then of
order delta^(3/2) (PREDICTED_ORDER).  A pull (or a distortion of the fold) that outlasts the
fold's time would lower the order towards 1; an order above 3/2 needs the transient's net effect
to cancel at order 3/2.  The coefficient of :func:`predicted_offset` takes the duration as
exactly sqrt(r/g): an estimate of the size, not an exact constant.

The next order (NEXT_ORDER) comes from the end of the fall: in the fold's frame the effective
gravity g - ds0'/dt grows without bound as the free arm b shortens, the fold distorts by a
fraction of order r/b and the energy it holds differs from the rigid fold's by (r/b)^2 of the
free arm's, a relative change of order delta^2 in the time to fall 0.9 L (its coefficient grows
as the drop timed nears L).  :func:`fit_orders` fits offset = A delta^(3/2) + B delta^2.
"""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import sympy as sp

from replicate.infra.validate import positive
from replicate.numerics.refinement import richardson

PREDICTED_ORDER = 1.5  # the offset's order in delta from the release transient (see the module docstring)
NEXT_ORDER = 2.0  # the next: the fold against the short free arm at the end of the fall
DROP = 0.9  # the tip drop at which the fall is timed, a fraction of L


class FoldedGapError(ValueError):
    """An inadmissible parameter of the finite-gap analysis."""


@cache
def rigid_fold_speed_squared() -> sp.Expr:
    """(du/dt)^2 of the rigid rolling fold from rest, u = a - a0 the pinned arm's growth (units
    L = g = mu = 1), by sympy from the Lagrangian; the fold's radius r cancels.

    The pinned arm has length a, the half circle of radius r (centre at depth a, its arc's centre
    of mass 2r/pi lower) rolls on it: its centre goes down at v/2 and its material on the pinned
    side is at rest, so its mean squared speed is v^2/2 (v = 2 da/dt the free arm's speed); the
    free arm b = 1 - pi r - a hangs from depth a up to the free end.  At rest the free end is
    level with the pinned one: a0 = b0 = (1 - pi r)/2."""
    a, r, u, w, g, phi = sp.symbols("a r u w g phi", positive=True)  # w = da/dt
    b = 1 - sp.pi * r - a
    v = 2 * w
    # the fold's material at angle phi from its pinned end: centre velocity (0, -v/2), spin
    # -v/(2r), so that the pinned end is at rest and the free end goes down at v
    rho = sp.Matrix([-r * sp.cos(phi), -r * sp.sin(phi)])
    spin = -v / (2 * r)
    vel = sp.Matrix([0, -v / 2]) + spin * sp.Matrix([-rho[1], rho[0]])
    fold_kinetic = sp.integrate(sp.simplify(vel.dot(vel)) * r, (phi, 0, sp.pi)) / 2
    kinetic = sp.Rational(1, 2) * b * v**2 + fold_kinetic
    potential = -g * (a**2 / 2 + sp.pi * r * (a + 2 * r / sp.pi) + b * (a - b / 2))
    a0 = (1 - sp.pi * r) / 2
    energy = kinetic + potential - potential.subs(a, a0)  # from rest at a0
    w2 = sp.solve(sp.Eq(energy.subs(a, a0 + u), 0), w**2)
    if len(w2) != 1:
        raise FoldedGapError(f"the energy integral of the rigid fold has {len(w2)} roots in (da/dt)^2, not one")
    return sp.factor(sp.simplify(w2[0]))


def rigid_fold_t09_over_freefall(gap: float) -> float:
    """t(0.9 L)/t_ff of the rigid rolling fold at ``gap``, by quadrature of dt = du/sqrt(w2)
    (substituting u = 0.45 sin^2 theta, which takes out the start's square root): an
    independent route to Calkin and March's closed form."""
    gap = positive("gap", gap, FoldedGapError)
    r = gap / 2.0
    if math.pi * r >= 1.0:
        raise FoldedGapError(f"gap = {gap} L leaves no arms: the half circle alone is {math.pi * r:.3g} L")
    expr = rigid_fold_speed_squared()
    sym = {x.name: x for x in expr.free_symbols}
    w2 = sp.lambdify(sym["u"], expr.subs({sym[k]: val for k, val in (("r", r), ("g", 1.0)) if k in sym}), "numpy")
    top = DROP / 2.0
    theta, weights = np.polynomial.legendre.leggauss(200)
    theta = (theta + 1.0) * math.pi / 4.0  # [0, pi/2]
    u = top * np.sin(theta) ** 2
    du = 2.0 * top * np.sin(theta) * np.cos(theta)
    t = float(np.sum(weights * math.pi / 4.0 * du / np.sqrt(w2(u))))
    return t / math.sqrt(2.0 * DROP)


@cache
def release_pull_symbolic() -> sp.Expr:
    """The fold's pull on the free arm at release, sigma_e (units mu g), by sympy: the tension
    of the string at rest obeys sigma'' = kappa^2 sigma (inextensibility), so it is linear in
    the straight arms (slope -mu g in the pinned arm, which stays at rest; zero at the free end)
    and sigma_f cosh(s/r) - mu g r sinh(s/r) round the half circle, sigma and sigma' continuous."""
    r, b0, sf = sp.symbols("r b0 sigma_f", positive=True)
    s = sp.symbols("s")
    sigma = sf * sp.cosh(s / r) - r * sp.sinh(s / r)  # mu g = 1; sigma'(0) = -1 continues the pinned arm
    if sp.simplify(sp.diff(sigma, s, 2) - sigma / r**2) != 0:
        raise FoldedGapError("the fold's tension does not solve sigma'' = sigma / r^2")
    end, slope = sigma.subs(s, sp.pi * r), sp.diff(sigma, s).subs(s, sp.pi * r)
    # the free arm: sigma = slope (s - l) with sigma(l) = 0, so sigma_e = -b0 slope
    sf_value = sp.solve(sp.Eq(end, -b0 * slope), sf)[0]
    return sp.simplify(end.subs(sf, sf_value))


def release_pull(gap: float) -> float:
    """The free arm's acceleration at release over g, minus 1 (Calkin and March: 0): the fold's
    pull r/(b0 sinh(pi) + r cosh(pi)) with r = gap/2 and b0 = (1 - pi r)/2 (units L = 1)."""
    gap = positive("gap", gap, FoldedGapError)
    r = gap / 2.0
    b0 = (1.0 - math.pi * r) / 2.0
    if b0 <= 0:
        raise FoldedGapError(f"gap = {gap} L leaves no arms: the half circle alone is {math.pi * r:.3g} L")
    return r / (b0 * math.sinh(math.pi) + r * math.cosh(math.pi))


def predicted_offset(gap: float) -> float:
    """The estimate of t(0.9 L)/t_ff minus its f = 0 value: the excess pull g release_pull(gap)
    held for sqrt(r/g) gives the free arm Delta v, which saves the time Delta v / g near the
    start (units L = g = 1); negative, of order gap^(3/2)."""
    r = positive("gap", gap, FoldedGapError) / 2.0
    dv = release_pull(gap) * math.sqrt(r)
    return -dv / math.sqrt(2.0 * DROP)


def predicted_coefficient() -> float:
    """The small-gap limit of predicted_offset(gap) / gap^(3/2): -1/(sqrt(2) sinh(pi) sqrt(1.8))."""
    return -1.0 / (math.sqrt(2.0) * math.sinh(math.pi) * math.sqrt(2.0 * DROP))


def extrapolate_in_n(ns, values) -> dict:
    """Richardson in N (:func:`replicate.numerics.refinement.richardson`, from the three finest values at a
    constant ratio), kept only where the differences shrink (a positive order): ``value``,
    ``order`` and ``error``, the change of the extrapolate when the triple moves one step coarser,
    or with three values the size of the correction itself.  None values where there is no
    asymptotic order.  Raises :class:`FoldedGapError` where the ratio of ``ns`` is not constant."""
    none = {"value": None, "order": None, "error": None}
    if len(ns) < 3:
        return none
    ext = richardson(ns, values)
    if ext["reason"] and "ratio" in ext["reason"]:
        raise FoldedGapError(f"the N series {list(ns)} needs a constant ratio for Richardson")
    if ext["value"] is None or not ext["order"] > 0:
        return none
    err = ext["error_estimate"]
    if err is None:
        err = abs(ext["value"] - float(values[-1]))
    return {"value": ext["value"], "order": ext["order"], "error": float(err)}


def fit_power(gaps, offsets, errors) -> dict:
    """offset = a gap^p by weighted least squares of log|offset| against log gap (weights
    |offset|/error); ``a`` carries the offsets' sign.  Returns a, p, their standard errors (from
    the weights, scaled by the residual when there are more points than parameters) and the
    number of points; at least three points of one sign."""
    g, o, e = (np.asarray(x, float) for x in (gaps, offsets, errors))
    if g.size < 3:
        raise FoldedGapError(f"fit_power needs at least three gaps, got {g.size}")
    sign = np.sign(o)
    if not (np.all(sign == sign[0]) and sign[0] != 0):
        raise FoldedGapError(f"fit_power needs offsets of one sign, got {o.tolist()}")
    if not np.all(e > 0):
        raise FoldedGapError(f"fit_power needs positive errors, got {e.tolist()}")
    y, x, w = np.log(np.abs(o)), np.log(g), np.abs(o) / e
    design = np.stack([np.ones_like(x), x], axis=1) * w[:, None]
    coef, *_ = np.linalg.lstsq(design, y * w, rcond=None)
    cov = np.linalg.inv(design.T @ design)
    dof = g.size - 2
    if dof > 0:
        resid = (y - coef[0] - coef[1] * x) * w
        cov = cov * max(float(resid @ resid) / dof, 1.0)
    a = float(sign[0] * math.exp(coef[0]))
    return {"a": a, "a_error": float(abs(a) * math.sqrt(cov[0, 0])), "p": float(coef[1]),
            "p_error": float(math.sqrt(cov[1, 1])), "points": int(g.size)}


def fit_orders(gaps, offsets, errors, orders=(PREDICTED_ORDER, NEXT_ORDER)) -> dict:
    """offset = sum_k c_k gap^(orders_k) by weighted linear least squares (weights 1/error):
    the coefficients, their standard errors (from the errors alone), and chi^2 per degree of
    freedom (None without one); at least as many gaps as orders."""
    g, o, e = (np.asarray(x, float) for x in (gaps, offsets, errors))
    if g.size < len(orders):
        raise FoldedGapError(f"fit_orders needs at least {len(orders)} gaps, got {g.size}")
    if not np.all(e > 0):
        raise FoldedGapError(f"fit_orders needs positive errors, got {e.tolist()}")
    design = np.stack([g**p for p in orders], axis=1) / e[:, None]
    coef, *_ = np.linalg.lstsq(design, o / e, rcond=None)
    cov = np.linalg.inv(design.T @ design)
    dof = g.size - len(orders)
    chi2 = float(np.sum((design @ coef - o / e) ** 2))
    return {"orders": list(orders), "coefficients": coef.tolist(), "errors": np.sqrt(np.diag(cov)).tolist(),
            "chi2_per_dof": chi2 / dof if dof > 0 else None}
