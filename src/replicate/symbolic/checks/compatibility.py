"""Audit checks: section IV, the compatibility relation between the supplies."""

from __future__ import annotations

import sympy as sp

from ..evaluate import dot
from .common import KINK, MOVING, NOT_FOLDED, shock_model, view
from .registry import _verdict, check, equality

SECTION = "compatibility"


equality("compatibility_relation", ["momentum_jump_basis", "energy_measure_final"],
         "E |{t}|^2 = -s0' (P.{t}) |[[t]]|^2 / 2",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)


@check("prose:P_orthogonal_without_energy", "derived", ["compatibility_relation"],
       "with [[t]] != 0 and {t} != 0, a momentum supply without energy supply must be orthogonal to {t}")
def check_prose_P_orthogonal_without_energy(src):
    S = view(src, 2)
    # E = 0 in the model: solve for the tension on the + side, then P.{t} must vanish
    sols = sp.solve(sp.Eq(S.E, 0), S.sig_p)
    if not sols:
        return _verdict(S.E, "E = 0 has no solution for sigma+", f"{KINK}; {MOVING}")
    return _verdict(sp.Matrix([dot(S.P, S.st).subs(S.sig_p, s) for s in sols]),
                    "every tension with E = 0 gives P.{t} = 0", f"{KINK}; {MOVING}; {NOT_FOLDED}")


@check("prose:energy_sign_orientation", "inequality", ["compatibility_relation"],
       "for s0' < 0, sign E = sign(P.{t}): a positive projection injects energy")
def check_prose_energy_sign_orientation(src):
    S = view(src, 2)
    c = sp.Symbol("c", positive=True)
    ratio = (S.E / dot(S.P, S.st)).subs(S.sdot, -c)
    # the ratio must be c (1 - cos)/(2 (1 + cos)) >= 0, and nonnegative on the samples below
    return _verdict(
        ratio - c * (1 - S.cos_theta) / (1 + S.cos_theta) / 2,  # _verdict reduces it exactly
        "E/(P.{t}) for s0' = -c < 0 is c tan^2(theta/2)/2 >= 0",
        "[[t]] != 0 and {t} != 0 (a kink, not folded)",
    )
