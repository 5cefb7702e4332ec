"""Audit checks: appendix A, the Clausius-Duhem inequality."""

from __future__ import annotations

from .common import shock_model
from .registry import Outcome, _all_hold, _verdict, check, definition

SECTION = "clausius_duhem"

definition("clausius_duhem_general", "assumption",
           "Clausius-Duhem inequality for a material interval enclosing the shock (no free energy)",
           section=SECTION)


def _local_form(src, m):
    """clausius_duhem_general, as printed, on a material interval [s_1, s_2] shrinking onto the
    shock, as 'expression <= 0': the rate of kinetic energy by Leibniz's rule, -s0'[[mu v.v/2]],
    less the working [[sigma t.v]] and the supply P.{v}/2."""
    interval = m.copy()
    interval.extra["interval"] = {"s_1": "-", "s_2": "+"}
    rels = src.relations("clausius_duhem_general", interval)
    if len(rels) != 1 or rels[0].op not in ("<=", ">="):
        raise RuntimeError("clausius_duhem_general is not one non-strict inequality")
    return rels[0].residual if rels[0].op == "<=" else -rels[0].residual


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
    return _verdict(lhs - _local_form(src, m), method)


@check("clausius_duhem_1", "inequality", ["clausius_duhem_general"],
       "local form at the shock: -[[sigma t.v + mu s0' v.v/2]] - P.{v}/2 <= 0")
def check_clausius_duhem_1(src):
    return _inequality(src, "clausius_duhem_1",
                       "the printed clausius_duhem_general on a material interval shrinking onto the "
                       "shock (Leibniz's rule), as 'expression <= 0'")


@check("clausius_duhem_final", "inequality", ["clausius_duhem_1", "energy_jump", "energy_invariant_definition"],
       "E <= 0")
def check_clausius_duhem_final(src):
    return _all_hold(_inequality(src, "clausius_duhem_final",
                                 "E of the definition (E~ of the Lagrangian) against the printed "
                                 "clausius_duhem_general on a shrinking interval, same direction"))
