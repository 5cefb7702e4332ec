"""Audit checks: identities the text uses (sections II and III)."""

from __future__ import annotations

import sympy as sp

from .common import folded_view, shock_model, view
from .registry import Outcome, _all_hold, _verdict, check, equality

SECTION = "governing"


equality("prose:tangent_sum_jump_orthogonal", [], "[[t]].{t} = 0 for unit tangents",
         lambda src: shock_model(src, 3), "3-D unit tangents", section="governing")
equality("prose:tangent_sum_jump_norms", [], "|{t}|^2 + |[[t]]|^2 = 4 for unit tangents",
         lambda src: shock_model(src, 3), "3-D unit tangents", section="invariance")


@check("prose:driving_traction_P_zero", "derived", ["momentum_jump_modified", "identity"],
       "when P = 0 the driving traction {sigma t}.[[t]]/2 equals [[sigma]] (footnote)",
       section="invariance")
def check_prose_driving_traction_P_zero(src):
    outs = []
    for name, S in (("kinked", view(src, 2)), ("folded", folded_view(src))):
        unknowns = [S.sig_p, S.sig_m] if name == "kinked" else [S.sig_p]
        sol = sp.solve(list(S.P), unknowns, dict=True)
        if len(sol) != 1:
            return Outcome("fails", str(sol), f"{name}: P = 0 does not fix the tensions", "")
        traction = src.value("prose:driving_traction", S.model)  # as the footnote prints them
        reduced = src.value("prose:driving_traction_reduced", S.model)
        outs.append(_verdict((traction - reduced).subs(sol[0]),
                             f"{name} shock with the tensions that make P = 0"))
    return _all_hold(*outs)
