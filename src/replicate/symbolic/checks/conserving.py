"""Audit checks: section V, shocks conserving translation-invariant energy."""

from __future__ import annotations

import sympy as sp

from ..evaluate import dot, is_vector
from ..shock import simplify_residual
from .common import MOVING, NOT_FOLDED, folded_view, memo_outcome, proportional, shock_model, view
from .registry import Outcome, _all_hold, _verdict, check

SECTION = "conserving"


def _measure(rel):
    """A relation's residual as one scalar that vanishes with it (|R|^2 for a vector)."""
    r = rel.residual
    return dot(r, r) if is_vector(r) else r


def _one(src, label, model):
    rels = src.relations(label, model)
    if len(rels) != 1 or rels[0].op != "=":
        return None
    return rels[0]


@memo_outcome("jump_sigma_zero", "jump_tangent_zero")
def _energy_alternatives(src):
    """E = 0 exactly where [[sigma]] = 0 or [[t]] = 0 (jump_sigma_zero, jump_tangent_zero)."""
    m = shock_model(src, 2)
    a, b = _one(src, "jump_sigma_zero", m), _one(src, "jump_tangent_zero", m)
    if a is None or b is None:
        return Outcome("fails", "", "the alternatives are not equalities", "")
    E, sdot = m.extra["E"], m.extra["sdot"]
    return proportional(E, sdot * _measure(a) * _measure(b),
                        "E over s0' times the printed alternatives", MOVING)


@check("jump_sigma_zero", "derived", ["energy_measure_final"], "E = 0 implies [[sigma]] = 0 or ...")
def check_jump_sigma_zero(src):
    return _energy_alternatives(src)


@check("jump_tangent_zero", "derived", ["energy_measure_final"], "... or [[t]] = 0")
def check_jump_tangent_zero(src):
    return _energy_alternatives(src)


@memo_outcome("momentum_projection_zero", "jump_tangent_zero_2")
def _supply_alternatives(src):
    """E = 0 exactly where P.{t} = 0 or [[t]] = 0, when {t} != 0 (compatibility_relation)."""
    m = shock_model(src, 2)
    b, c = _one(src, "momentum_projection_zero", m), _one(src, "jump_tangent_zero_2", m)
    if b is None or c is None:
        return Outcome("fails", "", "the alternatives are not equalities", "")
    e = m.extra
    st = e["t_p"] + e["t_m"]
    return proportional(e["E"] * dot(st, st), e["sdot"] * _measure(b) * _measure(c),
                        "E|{t}|^2 over s0' times the printed alternatives", f"{MOVING}; {NOT_FOLDED}")


def _condition(src, label, model, expected, method):
    """The printed side condition (``\\text{if} ... \\ne 0``) says ``expected != 0``."""
    rels = src.condition(label, model)
    if rels is None:
        return Outcome("fails", "", "the side condition is missing", method)
    if len(rels) != 1:
        return Outcome("fails", str(len(rels)), "the side condition is not one inequation", method)
    (rel,) = rels
    if rel.op != "!=":
        return Outcome("fails", rel.op, "the side condition is not an inequation", method)
    return _verdict(rel.residual - expected, method)


@check("momentum_jump_zero", "derived", ["compatibility_relation"],
       "E = 0: P = 0 if {t} != 0 (a special case of momentum_projection_zero)")
def check_momentum_jump_zero(src):
    m = shock_model(src, 2)
    rel = _one(src, "momentum_jump_zero", m)
    if rel is None:
        return Outcome("fails", "", "not an equality", "")
    e = m.extra
    zero_P = m.copy()
    zero_P.set("P", sp.zeros(2, 1))
    proj = _one(src, "momentum_projection_zero", zero_P)
    return _all_hold(
        _verdict(rel.residual - e["P"], "the printed alternative is P = 0"),
        _condition(src, "momentum_jump_zero", m, e["t_p"] + e["t_m"], "its condition is {t} != 0"),
        _verdict(proj.residual if proj else sp.Symbol("unparsed"), "P = 0 gives P.{t} = 0: a special case"),
        _supply_alternatives(src),
    )


@check("momentum_projection_zero", "derived", ["compatibility_relation"], "E = 0: P.{t} = 0 if P != 0")
def check_momentum_projection_zero(src):
    m = shock_model(src, 2)
    return _all_hold(
        _supply_alternatives(src),
        _condition(src, "momentum_projection_zero", m, m.extra["P"], "its condition is P != 0"),
    )


@check("jump_tangent_zero_2", "derived", ["compatibility_relation"], "E = 0: or [[t]] = 0")
def check_jump_tangent_zero_2(src):
    return _supply_alternatives(src)


@check("prose:jump_sigma_zero_P", "derived", ["momentum_jump_modified"],
       "with [[sigma]] = 0, momentum_jump_modified reduces to P = -(sigma - mu s0'^2)[[t]]")
def check_prose_jump_sigma_zero_P(src):
    m = shock_model(src, 2)
    e = m.extra
    sig = sp.Symbol("sigma", real=True)
    m.set_sides("sigma", sig, sig).set("sigma", sig)  # continuous tension, with or without a side
    m.set("P", e["P"].subs({e["sig_p"]: sig, e["sig_m"]: sig}))
    return _all_hold(*(_verdict(r.residual, "P of the model with sigma+ = sigma- = sigma")
                       for r in src.relations("prose:jump_sigma_zero_P", m)))


@check("prose:jump_sigma_iff_projection", "derived", ["momentum_jump_modified", "momentum_jump_basis"],
       "[[sigma]] = 0 if and only if P.{t} = 0")
def check_prose_jump_sigma_iff_projection(src):
    S = view(src, 2)
    return proportional(dot(S.P, S.st), S.jsig * dot(S.st, S.st),
                        "P.{t} is [[sigma]]|{t}|^2 times a constant", NOT_FOLDED)


@check("prose:lariat", "derived", ["momentum_jump_basis"],
       "P = 0 at a kink requires sigma+ = sigma- = mu s0'^2 (lariats)")
def check_prose_lariat(src):
    S = view(src, 2)
    sol = sp.solve([dot(S.P, S.st), dot(S.P, S.jt)], [S.sig_p, S.sig_m], dict=True)
    if len(sol) != 1:
        return Outcome("fails", str(sol), "P = 0 does not fix the tensions", "solve P = 0 for the tensions")
    m = S.model.copy()
    m.set_sides("sigma", sol[0][S.sig_p], sol[0][S.sig_m])
    outs = [_verdict(r.residual, "the tensions that make P = 0, in the printed sigma+- = mu s0'^2",
                     "[[t]] != 0 and {t} != 0 (a kink, not folded)")
            for r in src.relations("prose:lariat", m)]
    return _all_hold(*outs)


@check("prose:folded_zero_P_dissipates", "derived", ["compatibility_relation", "jump_prescription"],
       "P = 0 does not imply E = 0 when {t} = 0 (the folded chain)", origin="replication")
def check_prose_folded_zero_P_dissipates(src):
    S = folded_view(src)
    f = sp.Symbol("f", positive=True)
    u = S.sdot
    # {sigma} = 2 mu u^2 makes P = 0 on the folded shock; [[sigma]] = -2 f mu u^2 dissipates
    sub = {S.sig_p: S.mu * u**2 - f * S.mu * u**2, S.sig_m: S.mu * u**2 + f * S.mu * u**2}
    P, E = S.P.subs(sub), S.E.subs(sub)
    e_val = simplify_residual(E)
    return _all_hold(
        _verdict(P, "folded shock: P = 0 with {sigma} = 2 mu s0'^2"),
        Outcome("holds" if e_val != 0 else "fails", str(e_val), "",
                f"and yet E = {e_val} != 0 for f > 0"),
    )
