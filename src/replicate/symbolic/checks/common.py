"""Helpers shared by the audit's section modules: the models, cached by the formulas they read."""

from __future__ import annotations

from functools import cache, lru_cache

import sympy as sp

from .. import models
from ..shock import Shock

KINK = "[[t]] != 0 (a kink, theta != 0), for the division by |[[t]]|^2"
MOVING = "s0' != 0 (a moving shock)"
NOT_FOLDED = "{t} != 0 (not folded back)"


class _Texts:
    """A stand-in source holding just the definitions a model reads (hashable, for the cache)."""

    def __init__(self, texts: tuple[tuple[str, str], ...]):
        self.texts = dict(texts)

    def latex(self, label: str) -> str:
        return self.texts[label]


_MODEL_INPUTS = ("lagrangian_density", "peeling_lagrangian_density", "energy_invariant_definition")


@lru_cache(maxsize=64)
def _shock_cached(dim: int, texts, lagrangian: str, free: bool):
    return models.shock(_Texts(texts), dim, lagrangian=lagrangian, free_velocities=free)


def shock_model(source, dim: int = 3, lagrangian: str = "lagrangian_density", free: bool = False):
    """The general shock model of :func:`replicate.symbolic.models.shock` for this source."""
    texts = tuple((k, source.latex(k)) for k in _MODEL_INPUTS)
    return _shock_cached(dim, texts, lagrangian, free).copy()


@cache
def shock(dim: int = 2) -> Shock:
    """The explicit shock of :mod:`replicate.symbolic.shock`, for the prose relations."""
    return Shock.build(dim)


def sign_on_samples(expr, symbols_ranges: dict, n: int = 400, seed: int = 7):
    """Signs of ``expr`` at ``n`` deterministic sample points (low-discrepancy) of the given
    ranges: returns (min, max) of the sampled values."""
    syms = list(symbols_ranges)
    f = sp.lambdify(syms, expr, "math")
    lo, hi = float("inf"), float("-inf")
    golden = [((k + 1) * 0.6180339887498949 + 0.1 * (k + 1)) % 1 for k in range(len(syms))]
    for i in range(1, n + 1):
        point = []
        for k, s in enumerate(syms):
            a, b = symbols_ranges[s]
            u = (0.5 + i * golden[k] + seed * 0.013 * (k + 1)) % 1
            point.append(a + (b - a) * u)
        val = float(f(*point))
        lo, hi = min(lo, val), max(hi, val)
    return lo, hi


class ShockView:
    """The derived shock model seen through the attributes of :class:`Shock` (t_p, P, E, ...),
    for checks written against those names; P, E~ and E are the model's derived values."""

    def __init__(self, model):
        e = model.extra
        self.model, self.dim = model, e["dim"]
        self.t_p, self.t_m, self.v_p, self.v_m = e["t_p"], e["t_m"], e["v_p"], e["v_m"]
        self.sig_p, self.sig_m, self.mu, self.sdot = e["sig_p"], e["sig_m"], e["mu"], e["sdot"]
        self.angles, self.P, self.Et, self.E = e["angles"], e["P"], e["Et"], e["E"]
        self.jt, self.st = self.t_p - self.t_m, self.t_p + self.t_m
        self.jv, self.sv = self.v_p - self.v_m, self.v_p + self.v_m
        self.jsig, self.ssig = self.sig_p - self.sig_m, self.sig_p + self.sig_m
        self.cos_theta = (self.t_p.T * self.t_m)[0, 0]


def view(source, dim: int = 2) -> ShockView:
    return ShockView(shock_model(source, dim))


@lru_cache(maxsize=16)
def _folded_cached(texts):
    a = sp.Symbol("alpha_m", real=True)
    t_m = sp.Matrix([sp.cos(a), sp.sin(a)])
    u = sp.Symbol("u", positive=True)
    return models.shock(_Texts(texts), 2, tangents=(-t_m, t_m, (a,)), velocity_minus=sp.zeros(2, 1), sdot=u)


def folded_view(source) -> ShockView:
    """The folded shock: t+ = -t-, the fixed side (-) at rest, s0' = u > 0 (the fold descends)."""
    texts = tuple((k, source.latex(k)) for k in _MODEL_INPUTS)
    return ShockView(_folded_cached(texts).copy())


def proportional(numerator, denominator, method: str, conditions: str):
    """``numerator`` is a nonzero constant times ``denominator``: the two vanish together."""
    from .registry import Outcome, _verdict

    c = sp.simplify(numerator / denominator)
    # a constant: no field, no derivative, and nonzero by the symbols' assumptions (1/mu is)
    constant = not c.has(sp.Derivative) and not c.atoms(sp.core.function.AppliedUndef) and c.is_zero is False
    if not constant or not (c.is_number or all(s.is_positive for s in c.free_symbols)):
        return Outcome("fails", str(c), "the printed alternatives are not where the relation vanishes", method)
    out = _verdict(numerator - c * denominator, f"{method} (ratio {c})", conditions)
    return out
