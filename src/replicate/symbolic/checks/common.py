"""Helpers shared by the audit's section modules: the models, cached by the formulas they read."""

from __future__ import annotations

import dataclasses
import random
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache, wraps

import numpy as np
import sympy as sp
from scipy.stats import qmc

from .. import models
from ..evaluate import Model, dot
from ..shock import READABLE, Shock, reduces_to_zero
from .registry import Outcome, _verdict

KINK = "[[t]] != 0 (a kink, theta != 0), for the division by |[[t]]|^2"
MOVING = "s0' != 0 (a moving shock)"
NOT_FOLDED = "{t} != 0 (not folded back)"


class _Texts:
    """A stand-in source holding just the definitions a model reads (hashable, for the cache)."""

    def __init__(self, texts: tuple[tuple[str, str], ...]):
        self.texts = dict(texts)

    def latex(self, label: str) -> str:
        return self.texts[label]


_MODEL_INPUTS = ("position_compatibility", "lagrangian_density", "peeling_lagrangian_density",
                 "energy_invariant_definition")


def model_inputs(source) -> tuple[tuple[str, str], ...]:
    """The formulas every model is built from, as read from ``source`` (the cache key)."""
    return tuple((k, source.latex(k)) for k in _MODEL_INPUTS)


def inputs_source(source) -> _Texts:
    """A stand-in for ``source`` holding just the formulas the models read."""
    return _Texts(model_inputs(source))


def memo_outcome(*labels: str):
    """Reuse the outcome of a sub-check that several records share (the alternatives of
    section V), keyed by every formula it reads: the model inputs and ``labels``.  The formulas
    are still read through the source, so each record's ``reads`` is what it would be."""

    def decorate(func):
        cache: dict = {}

        @wraps(func)
        def wrapper(src):
            key = (model_inputs(src), tuple(src.latex(k) for k in labels), READABLE.get())
            if key not in cache:
                if len(cache) >= 32:
                    cache.clear()
                cache[key] = func(src)
            return dataclasses.replace(cache[key])

        return wrapper

    return decorate


@lru_cache(maxsize=64)
def _shock_cached(dim: int, texts, lagrangian: str, free: bool):
    return models.shock(_Texts(texts), dim, lagrangian=lagrangian, free_velocities=free)


def shock_model(source, dim: int = 3, lagrangian: str = "lagrangian_density", free: bool = False):
    """The general shock model of :func:`replicate.symbolic.models.shock` for this source."""
    return _shock_cached(dim, model_inputs(source), lagrangian, free).copy()


def sign_on_samples(expr, ranges: dict, n: int = 400):
    """(min, max) of ``expr`` at ``n`` points of a scrambled Halton sequence (fixed seed, so the
    same points every run) filling the box of ``ranges``.

    ``ranges`` maps symbol names (or symbols) to intervals; the expression's free symbols are
    sampled over theirs, and a free symbol without a range is an error that names it.
    """
    by_name = {str(k): v for k, v in ranges.items()}
    free = {str(x): x for x in expr.free_symbols}
    missing = sorted(set(free) - set(by_name))
    if missing:
        raise ValueError(f"no sampling range for {missing} in {expr}")
    syms = [free[name] for name in by_name if name in free]  # in the order the ranges are given
    f = sp.lambdify(syms, expr, "numpy")
    if not syms:
        val = float(f())
        return val, val
    lo_b, hi_b = np.array([by_name[str(x)] for x in syms], dtype=float).T
    points = qmc.scale(qmc.Halton(d=len(syms), scramble=True, seed=7).random(n), lo_b, hi_b)
    vals = np.asarray(f(*points.T), dtype=float) * np.ones(n)
    if not np.all(np.isfinite(vals)):
        raise ValueError(f"{expr} is not finite at some sampled points")
    return float(vals.min()), float(vals.max())


@dataclass
class ShockView(Shock):
    """The derived shock model through the attributes of :class:`Shock` (tangents, velocities,
    their sums and jumps); P, E~ and E are the model's derived values, not Shock's own."""

    model: Model | None = None

    @classmethod
    def of(cls, model: Model) -> ShockView:
        e = model.extra
        return cls(e["dim"], e["t_p"], e["t_m"], e["v_p"], e["v_m"], e["sig_p"], e["sig_m"], e["mu"],
                   e["sdot"], e["angles"], model)

    @property
    def P(self):
        return self.model.extra["P"]

    @property
    def Et(self):
        return self.model.extra["Et"]

    @property
    def E(self):
        return self.model.extra["E"]


def view(source, dim: int = 2) -> ShockView:
    return ShockView.of(shock_model(source, dim))


@lru_cache(maxsize=16)
def _folded_cached(texts):
    a = sp.Symbol("alpha_m", real=True)
    t_m = sp.Matrix([sp.cos(a), sp.sin(a)])
    u = sp.Symbol("u", positive=True)
    return models.shock(_Texts(texts), 2, tangents=(-t_m, t_m, (a,)), velocity_minus=sp.zeros(2, 1), sdot=u)


def folded_view(source) -> ShockView:
    """The folded shock: t+ = -t-, the fixed side (-) at rest, s0' = u > 0 (the fold descends)."""
    return ShockView.of(_folded_cached(model_inputs(source)).copy())


def _rational_ratio(numerator, denominator):
    """A rational c with numerator = c denominator exactly, guessed from their values at a few
    points and then proven by the exact trigonometric reduction; None where that does not
    decide it (sympy's simplify then finds the ratio)."""
    expr = sp.Tuple(numerator, denominator)
    if expr.atoms(sp.Derivative, sp.core.function.AppliedUndef):
        return None
    rng = random.Random(1)
    symbols = sorted(expr.free_symbols, key=str)
    guesses = []
    for _ in range(3):
        at = {x: (-1 if x.is_negative else 1) * sp.Float(rng.uniform(0.2, 0.9), 30) for x in symbols}
        try:
            n, d = complex(numerator.evalf(30, subs=at)), complex(denominator.evalf(30, subs=at))
        except (TypeError, ValueError, ZeroDivisionError):
            return None
        if abs(d) < 1e-8 or abs((n / d).imag) > 1e-12:
            return None
        guesses.append((n / d).real)
    c = sp.Rational(Fraction(guesses[0]).limit_denominator(1000))
    if c == 0 or any(abs(g - float(c)) > 1e-12 * max(1.0, abs(g)) for g in guesses):
        return None
    return c if reduces_to_zero(numerator - c * denominator) else None


def _ratio_varies(numerator, denominator, probes: int = 3) -> bool:
    """Whether numerator/denominator changes with a field or a symbol of unknown sign, at a few
    random points (the positive parameters held fixed), each field and derivative a value of its
    own (a jet: any such values are those of some smooth field at a point).  Such a ratio is not
    the constant :func:`proportional` asks for (positive parameters aside), and sympy's simplify
    could not make it one.  False where a value is not a real number: simplify then decides."""
    expr = sp.Tuple(numerator, denominator)
    jet = {a: sp.Dummy(real=True) for a in expr.atoms(sp.Derivative, sp.core.function.AppliedUndef)}
    numerator, denominator = sp.sympify(numerator).xreplace(jet), sp.sympify(denominator).xreplace(jet)
    rng = random.Random(2)
    symbols = sorted(sp.Tuple(numerator, denominator).free_symbols, key=str)
    fixed = {x: sp.Float(rng.uniform(0.2, 0.9), 30) for x in symbols if x.is_positive}
    values = []
    for _ in range(probes):
        at = fixed | {x: (-1 if x.is_negative else 1) * sp.Float(rng.uniform(0.2, 0.9), 30)
                      for x in symbols if x not in fixed}
        try:
            n, d = complex(numerator.evalf(30, subs=at)), complex(denominator.evalf(30, subs=at))
        except (TypeError, ValueError, ZeroDivisionError):
            return False
        if abs(d) < 1e-20 or abs(n.imag) > 1e-20 * (1 + abs(n)) or abs(d.imag) > 1e-20 * (1 + abs(d)):
            return False
        values.append(n.real / d.real)
    return max(values) - min(values) > 1e-8 * max(1.0, *(abs(v) for v in values))


def proportional(numerator, denominator, method: str, conditions: str):
    """``numerator`` is a nonzero constant times ``denominator``: the two vanish together.  Where
    only the verdict counts (the mutation study), a ratio that random points show to vary fails
    without sympy's simplify."""
    c = _rational_ratio(numerator, denominator)
    if c is None and not READABLE.get() and _ratio_varies(numerator, denominator):
        return Outcome("fails", "", "the printed alternatives are not where the relation vanishes (their "
                       "ratio varies)", method)
    c = sp.simplify(numerator / denominator) if c is None else c
    # a constant: no field, no derivative, and nonzero by the symbols' assumptions (1/mu is)
    constant = not c.has(sp.Derivative) and not c.atoms(sp.core.function.AppliedUndef) and c.is_zero is False
    if not constant or not (c.is_number or all(s.is_positive for s in c.free_symbols)):
        return Outcome("fails", str(c), "the printed alternatives are not where the relation vanishes", method)
    return _verdict(numerator - c * denominator, f"{method} (ratio {c})", conditions)


def linear_root(residual, x):
    """The root in ``x`` of ``residual`` = 0 when the residual is linear in ``x`` with a coefficient
    that is not identically zero, else None; both decided by the exact reduction of
    :func:`replicate.symbolic.shock.reduces_to_zero`, whose cost does not depend on the order in
    which sympy happens to visit the terms (sympy's solve simplifies its root, a path that follows
    the hash seed and sympy's random generator)."""
    if isinstance(residual, sp.MatrixBase) or not reduces_to_zero(sp.diff(residual, x, 2)):
        return None
    coefficient = sp.diff(residual, x)
    if reduces_to_zero(coefficient):
        return None
    return -residual.subs(x, 0) / coefficient


def in_kink_angle(expr, view):
    """``expr``, a function of the two tangents' angles of the plane shock ``view`` through
    cos theta = t+.t- alone, written in cos theta (as cos(alpha_m - alpha_p)): the angles are
    turned to alpha_m = 0, alpha_p = theta, sin^2 theta = 1 - cos^2 theta, and the result is
    factored and then proven equal to ``expr`` by the exact reduction.  None where ``expr`` is not
    such a function or the proof fails (odd powers of sin theta left, or the rotation changes it)."""
    (ap,), (am,) = view.t_p.free_symbols, view.t_m.free_symbols
    theta, c = sp.Dummy("theta", real=True), sp.Dummy("c", real=True)
    turned = sp.expand(sp.expand_trig(sp.sympify(expr).subs({am: 0, ap: theta})))
    turned = turned.subs(sp.sin(theta) ** 2, 1 - c**2).subs(sp.cos(theta), c)
    if turned.has(theta):
        return None
    form = sp.factor(sp.cancel(turned))
    if not reduces_to_zero(expr - form.subs(c, dot(view.t_p, view.t_m))):
        return None
    return form.subs(c, sp.cos(ap - am))


def as_nonpositive(rel):
    """A printed inequality as 'expression <= 0' (or '< 0'), or None if it is not one."""
    if rel.op in ("<=", "<"):
        return rel.residual
    if rel.op in (">=", ">"):
        return -rel.residual
    return None


def range_is(relations, expected, method: str) -> Outcome:
    """A printed range (``\\text{for} a \\le s \\le b``) is the one derived: each of its relations,
    as 'expression <= 0', is one of ``expected`` (each 'e <= 0'), and every expected bound is
    printed.  Strict and non-strict bounds are alike (the endpoints of a closed interval)."""
    if relations is None:
        return Outcome("fails", "", "the range of validity is not printed", method)
    got = [as_nonpositive(r) for r in relations]
    if any(g is None for g in got):
        return Outcome("fails", str([r.op for r in relations]), "the printed range is not made of inequalities",
                       method)
    unmatched = [e for e in expected if not any(sp.simplify(g - e) == 0 for g in got)]
    extra = [g for g in got if not any(sp.simplify(g - e) == 0 for e in expected)]
    if unmatched or extra:
        return Outcome("fails", f"printed {[f'{g} <= 0' for g in got]}",
                       f"the range is {' and '.join(f'{e} <= 0' for e in expected)}", method)
    return Outcome("holds", "0", "", method)


def printed_angle(src, label: str, model, method: str = "the model's theta by the printed definition") -> Outcome:
    """The model's angle theta is the one the paper defines in ``label`` (``\\cos\\theta = ...``)."""
    rels = src.relations(label, model)
    if len(rels) != 1 or rels[0].op != "=":
        return Outcome("fails", "", f"{label} is not one equality", method)
    return _verdict(rels[0].residual, method)
