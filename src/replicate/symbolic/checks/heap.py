"""Audit checks: appendix D, a string pulled from a pile.

The appendix has no displayed equation; it states that textbook treatments of such problems
"beg the question of the geometry and kinematics" and violate velocity compatibility.  The
textbook model of lifting a string from a pile at rest (material picked up at a fixed point and
carried off at speed U along t+) is checked against the paper's own jump conditions.
"""

from __future__ import annotations

import sympy as sp

from ..evaluate import dot
from .common import shock_model
from .registry import HALF, Outcome, _all_hold, _verdict, check

SECTION = "heap"


def _textbook_lift(src):
    m = shock_model(src, 2, free=True).copy()
    e = m.extra
    U = sp.Symbol("U", positive=True)
    at = {**dict(zip(e["v_p"], U * e["t_p"], strict=True)), **{x: 0 for x in e["v_m"]}, e["sdot"]: -U,
          e["sig_m"]: 0}
    m.set_sides("d1_t(X)", U * e["t_p"], sp.zeros(2, 1)).set("d1_t(s_0)", -U).set_sides("sigma", e["sig_p"], 0)
    return m, at, U


@check("prose:heap_textbook_lift", "derived", ["velocity_compatibility", "momentum_jump", "energy_jump"],
       "lifting a string from a pile at rest at a fixed point, at speed U: velocity compatibility fails "
       "(the residual is U t-, of length U for any unit t-), while P = 0 gives sigma+ = mu U^2 and "
       "E = -mu U^3/2 (Cayley's loss), so it is the kinematics, not the energy, that is impossible",
       section=SECTION)
def check_prose_heap_textbook_lift(src):
    m, at, U = _textbook_lift(src)
    e = m.extra
    (rel,) = src.relations("velocity_compatibility", m)
    norm2 = sp.simplify(sp.trigsimp(dot(rel.residual, rel.residual)))
    if not (norm2 - U**2).equals(0):
        return Outcome("fails", str(norm2), "the compatibility residual is not U t-", "")
    P = sp.simplify(e["P"].subs(at, simultaneous=True))
    sol = sp.solve(list(P), e["sig_p"], dict=True)
    if len(sol) != 1:
        return Outcome("fails", str(P), "P = 0 does not fix the tension of the lifted side", "")
    E = sp.simplify(e["E"].subs(at, simultaneous=True).subs(sol[0]))
    return _all_hold(Outcome("holds", "0", "", "|[[v]] + s0'[[t]]|^2 = U^2 > 0 for every unit t-: compatibility fails"),
                     _verdict(sol[0][e["sig_p"]] - e["mu"] * U**2, "sigma+ from P = 0 (momentum_jump)"),
                     _verdict(E + HALF * e["mu"] * U**3, "E from the derived E~ and the printed definition"))
