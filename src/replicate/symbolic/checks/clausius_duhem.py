"""Audit checks: appendix A, the Clausius-Duhem inequality."""

from __future__ import annotations

from ..evaluate import dot
from .common import shock_model
from .registry import HALF, Outcome, _all_hold, _verdict, check, definition

SECTION = "clausius_duhem"

definition("clausius_duhem_general", "assumption",
           "Clausius-Duhem inequality for a material interval enclosing the shock (no free energy)",
           section=SECTION)


def _local_form(m):
    """Rate of kinetic energy minus the working on a shrinking interval around the shock: by the
    balance-law lemma (Leibniz rule) it is E~ - P.{v}/2, with E~ the supply of the Lagrangian's
    energy balance, and it must be <= 0 (clausius_duhem_general)."""
    e = m.extra
    return e["Et"] - HALF * dot(e["P"], e["v_p"] + e["v_m"])


def _inequality(src, label, method):
    m = shock_model(src, 3)
    rels = src.relations(label, m)
    if len(rels) != 1:
        return Outcome("fails", "", "not a single relation", method)
    (rel,) = rels
    if rel.op not in ("<=", ">="):
        return Outcome("fails", rel.op, "the printed relation is not a non-strict inequality", method)
    # bring it to the form  expression <= 0
    lhs = rel.residual if rel.op == "<=" else -rel.residual
    return _verdict(lhs - _local_form(m), method)


@check("clausius_duhem_1", "inequality", ["clausius_duhem_general"],
       "local form at the shock: -[[sigma t.v + mu s0' v.v/2]] - P.{v}/2 <= 0")
def check_clausius_duhem_1(src):
    return _inequality(src, "clausius_duhem_1",
                       "the limit of clausius_duhem_general by the balance-law lemma, as 'expression <= 0'")


@check("clausius_duhem_final", "inequality", ["clausius_duhem_1", "energy_jump", "energy_invariant_definition"],
       "E <= 0")
def check_clausius_duhem_final(src):
    return _all_hold(_inequality(src, "clausius_duhem_final",
                                 "E of the definition against the local form of the inequality, same direction"))
