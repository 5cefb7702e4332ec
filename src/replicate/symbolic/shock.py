"""Symbolic model of a moving discontinuity (shock) in an inextensible string.

Quantities on the two sides of the shock at ``s = s0(t)`` are explicit sympy expressions:
unit tangents built from angles (in the plane, or in 3-D from spherical angles), velocities that
satisfy the velocity compatibility condition `velocity_compatibility` by construction, and the
singular supplies P and E~ *defined* by the jump conditions `momentum_jump` and `energy_jump`.
Every other relation of the paper is then a statement about these expressions.
"""

from __future__ import annotations

import contextvars
import random
from dataclasses import dataclass

import sympy as sp

# Whether a nonzero residual is simplified to be read (the audit), or only shown to be nonzero
# (the mutation study, where only the verdict counts and simplify dominates the cost).
READABLE = contextvars.ContextVar("readable_residuals", default=True)


def jump(plus, minus):
    """[[Q]] = Q+ - Q-."""
    return plus - minus


def add(plus, minus):
    """{Q} = Q+ + Q- (the paper's sum, twice the average)."""
    return plus + minus


def dot(a: sp.Matrix, b: sp.Matrix):
    return (a.T * b)[0, 0]


def norm2(a: sp.Matrix):
    return dot(a, a)


def unit_tangent(name: str, dim: int) -> tuple[sp.Matrix, tuple[sp.Symbol, ...]]:
    """A unit vector from angles: (cos a, sin a) in the plane, spherical angles in 3-D."""
    if dim == 2:
        a = sp.Symbol(f"alpha_{name}", real=True)
        return sp.Matrix([sp.cos(a), sp.sin(a)]), (a,)
    if dim == 3:
        th, ph = sp.symbols(f"theta_{name} phi_{name}", real=True)
        return (
            sp.Matrix([sp.sin(th) * sp.cos(ph), sp.sin(th) * sp.sin(ph), sp.cos(th)]),
            (th, ph),
        )
    raise ValueError(f"dim must be 2 or 3, got {dim}")


@dataclass
class Shock:
    """The fields on either side of a shock, with compatible kinematics.

    ``v_minus`` is arbitrary; ``v_plus`` follows from `velocity_compatibility`:
    v+ + s0' t+ = v- + s0' t-.  P and Et (E~) are defined by `momentum_jump` and `energy_jump`,
    and E by `energy_invariant_definition`.
    """

    dim: int
    t_p: sp.Matrix
    t_m: sp.Matrix
    v_p: sp.Matrix
    v_m: sp.Matrix
    sig_p: sp.Symbol
    sig_m: sp.Symbol
    mu: sp.Symbol
    sdot: sp.Symbol
    angles: tuple

    @classmethod
    def build(cls, dim: int = 2, sdot=None) -> Shock:
        t_p, ap = unit_tangent("p", dim)
        t_m, am = unit_tangent("m", dim)
        v_m = sp.Matrix(sp.symbols(f"v1:{dim + 1}", real=True))
        sdot = sp.Symbol("sdot", real=True, nonzero=True) if sdot is None else sdot
        v_p = v_m + sdot * (t_m - t_p)
        sig_p, sig_m = sp.symbols("sigma_p sigma_m", real=True)
        mu = sp.Symbol("mu", positive=True)
        return cls(dim, t_p, t_m, v_p, v_m, sig_p, sig_m, mu, sdot, ap + am)

    # sums and jumps of the basic fields
    @property
    def jt(self):
        return jump(self.t_p, self.t_m)

    @property
    def st(self):
        return add(self.t_p, self.t_m)

    @property
    def jv(self):
        return jump(self.v_p, self.v_m)

    @property
    def sv(self):
        return add(self.v_p, self.v_m)

    @property
    def jsig(self):
        return self.sig_p - self.sig_m

    @property
    def ssig(self):
        return self.sig_p + self.sig_m

    @property
    def P(self) -> sp.Matrix:
        """`momentum_jump`: P = -[[sigma t + mu s0' v]]."""
        return -jump(
            self.sig_p * self.t_p + self.mu * self.sdot * self.v_p,
            self.sig_m * self.t_m + self.mu * self.sdot * self.v_m,
        )

    @property
    def Et(self):
        """`energy_jump`: E~ = -[[sigma t.v + mu s0' v.v / 2]]."""
        half = sp.Rational(1, 2)
        return -jump(
            self.sig_p * dot(self.t_p, self.v_p) + half * self.mu * self.sdot * norm2(self.v_p),
            self.sig_m * dot(self.t_m, self.v_m) + half * self.mu * self.sdot * norm2(self.v_m),
        )

    @property
    def E(self):
        """`energy_invariant_definition`: E = E~ - P.{v}/2."""
        return self.Et - sp.Rational(1, 2) * dot(self.P, self.sv)

    @property
    def cos_theta(self):
        return dot(self.t_p, self.t_m)


def simplify_residual(expr) -> sp.Expr:
    """Simplify a residual to zero when it is zero; a vector residual is simplified entrywise.

    Trigonometric polynomials in the angles are decided exactly and fast: sin and cos of each
    angle become symbols (s, c) and the numerator is reduced modulo s^2 + c^2 - 1.  Anything
    else (or a nonzero remainder, to be shown readably) goes to sympy's simplify.
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(simplify_residual)
    e = sp.expand(sp.expand_trig(sp.sympify(expr)))
    if e == 0:
        return sp.Integer(0)
    num = sp.expand(sp.fraction(sp.together(e))[0])
    if num == 0:
        return sp.Integer(0)
    if _trig_reduces_to_zero(num):
        return sp.Integer(0)
    if not READABLE.get() and _probably_nonzero(num):
        return num
    return sp.simplify(expr)


def reduces_to_zero(expr) -> bool:
    """Whether ``expr`` is shown zero by the exact, fast part of :func:`simplify_residual` (its
    expansion and trigonometric reduction), without sympy's simplify."""
    e = sp.expand(sp.expand_trig(sp.sympify(expr)))
    if e == 0:
        return True
    num = sp.expand(sp.fraction(sp.together(e))[0])
    return num == 0 or _trig_reduces_to_zero(num)


def _probably_nonzero(num, probes: int = 3, seed: int = 0) -> bool:
    """Whether ``num`` is nonzero at every one of a few random points, each value real and well
    above roundoff.  Only expressions of symbols are probed (undefined functions and derivatives
    are not); values in (0.2, 0.9), signed by each symbol's assumptions, keep square roots of
    1 - x^2 and the like real, so that a branch cut cannot make an identity look nonzero."""
    if num.atoms(sp.Derivative, sp.core.function.AppliedUndef):
        return False
    rng = random.Random(seed)
    symbols = sorted(num.free_symbols, key=str)
    terms = sp.Add.make_args(num)
    for _ in range(probes):
        at = {x: (-1 if x.is_negative else 1) * sp.Float(rng.uniform(0.2, 0.9), 30) for x in symbols}
        try:
            val = complex(num.evalf(30, subs=at))
            size = sum(abs(complex(t.evalf(30, subs=at))) for t in terms)
        except (TypeError, ValueError, ZeroDivisionError):  # not a number there: left to simplify
            return False
        if not (abs(val.imag) <= 1e-20 * (size + 1) and abs(val.real) > 1e-12 * size):
            return False
    return True


def _trig_reduces_to_zero(num) -> bool:
    trig = num.atoms(sp.sin, sp.cos)
    args = {a.args[0] for a in trig}
    if not trig or not all(isinstance(a, sp.Symbol) for a in args):
        return False
    sub, rels, gens = {}, [], []
    for a in sorted(args, key=str):
        s, c = sp.Dummy(f"s_{a}"), sp.Dummy(f"c_{a}")
        sub[sp.sin(a)], sub[sp.cos(a)] = s, c
        rels.append(s**2 + c**2 - 1)
        gens += [s, c]
    poly = num.xreplace(sub)
    if poly.atoms(sp.sin, sp.cos, sp.tan, sp.cot):
        return False
    try:
        _, rem = sp.reduced(poly, rels, *gens, order="lex")
    except sp.PolynomialError:
        return False
    return sp.expand(rem) == 0


def is_zero(expr) -> bool:
    if isinstance(expr, sp.MatrixBase):
        return all(e == 0 for e in expr)
    return expr == 0
