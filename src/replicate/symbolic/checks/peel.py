"""Audit checks: appendix C, peeling."""

from __future__ import annotations

import sympy as sp

from .. import models
from ..evaluate import Model, dot
from .common import KINK, MOVING, inputs_source, printed_angle, proportional, shock_model, sign_on_samples
from .registry import Outcome, _all_hold, _verdict, _verdict_with, check, definition, equalities_hold, equality

SECTION = "peel"
PEEL = "peeling_lagrangian_density"

definition(PEEL, "definition", "Lagrangian density with internal energy density epsilon", section=SECTION)
definition("jump_in_adhesion_energy", "definition", "[[epsilon]] = Gamma/d: peeled 0, adhered -Gamma/d",
           section=SECTION)

equality("peeling_energy_jump", [PEEL, "energy_jump"], "E~ + [[sigma t.v + s0'(mu v.v/2 + epsilon)]] = 0",
         lambda src: shock_model(src, 3, PEEL), "E~ = -[[j + s0' h]] of the peeling Lagrangian, Leibniz rule",
         section=SECTION)


def _adhesion_energies(src, e, Gam, d):
    """The adhesion energies either side of the front: the adhered side (-) at -Gamma/d, the
    peeled side (+) by the printed jump_in_adhesion_energy (its defining link)."""
    m = Model("adhesion energies").set_sides("epsilon", e["eps_p"], -Gam / d).set("Gamma", Gam).set("d", d)
    rel = src.relations("jump_in_adhesion_energy", m)[0]
    sol = sp.solve(rel.residual, e["eps_p"])
    if len(sol) != 1:
        raise RuntimeError("jump_in_adhesion_energy does not fix the adhesion energy of the peeled side")
    return sol[0], -Gam / d


def _peel_front(src, mu=None):
    """Adhered side (-) at rest along the plane, peeled side (+) at angle theta; the adhesion
    energies of jump_in_adhesion_energy (peeled 0, adhered -Gamma/d)."""
    th = sp.Symbol("theta", real=True)
    t_m, t_p = sp.Matrix([1, 0]), sp.Matrix([sp.cos(th), sp.sin(th)])
    m = models.shock(inputs_source(src), 2, lagrangian=PEEL, tangents=(t_p, t_m, (th,)), velocity_minus=sp.zeros(2, 1))
    e = m.extra
    Gam, d = sp.symbols("Gamma d", positive=True)
    eps_p, eps_m = _adhesion_energies(src, e, Gam, d)
    sub = {e["eps_p"]: eps_p, e["eps_m"]: eps_m}
    if mu is not None:
        sub[e["mu"]] = mu
    for k in ("Et", "E", "P"):
        e[k] = e[k].subs(sub)
    m.set("tilde_E", e["Et"]).set("E", e["E"]).set("P", e["P"]).set("theta", th)
    m.set_sides("epsilon", eps_p, eps_m).set("Gamma", Gam).set("d", d)
    if mu is not None:
        m.set("mu", mu)
    return m, th, Gam, d


@check("kendall_comparison_equation", "derived", ["peeling_energy_jump", "jump_in_adhesion_energy"],
       "quasi-static, E~ = 0, sigma+ = F/bd: Gamma = (F/b)(1 - cos theta) (Rivlin 1944, Kendall 1975)")
def check_kendall_comparison_equation(src):
    m, _th, Gam, _d = _peel_front(src, mu=sp.Integer(0))
    e = m.extra
    F, b = sp.symbols("F b", positive=True)
    m.set("F", F).set("b", b)
    (assoc,) = src.relations("prose:peel_force_association", m)
    sig_p = sp.solve(assoc.residual, e["sig_p"])
    gam = sp.solve(sp.Eq(e["Et"].subs(e["sig_p"], sig_p[0]), 0), Gam)  # E~ = 0, solved for Gamma
    if len(sig_p) != 1 or len(gam) != 1:
        return Outcome("fails", str((sig_p, gam)), "the balance does not fix Gamma", "")
    m.set("Gamma", gam[0])
    return _all_hold(equalities_hold(src.relations("kendall_comparison_equation", m),
                                     "solve E~ = 0 of the peeling balance with mu = 0, v- = 0, sigma+ = F/bd"),
                     printed_angle(src, "prose:peel_angle", m))


@check("prose:peel_force_with_inertia", "derived", ["peeling_energy_jump", "jump_in_adhesion_energy"],
       "with tape inertia (mu != 0) and E~ = 0: Gamma/d = (sigma+ - mu s0'^2)(1 - cos theta)",
       origin="replication")
def check_prose_peel_force_with_inertia(src):
    m, th, Gam, d = _peel_front(src)
    e = m.extra
    sol = sp.solve(sp.Eq(e["Et"], 0), Gam)
    return _all_hold(
        _verdict(sp.Matrix(sol) - sp.Matrix([d * (e["sig_p"] - e["mu"] * e["sdot"] ** 2) * (1 - sp.cos(th))]),
                 "v- = 0, v+ from compatibility; reduces to kendall_comparison_equation at mu = 0"),
        printed_angle(src, "prose:peel_angle", m))


@check("prose:rivlin_special_cases", "derived", ["kendall_comparison_equation"],
       "theta = 0: no peeling (Gamma = 0); Gamma = 0 with F > 0: theta = 0")
def check_prose_rivlin_special_cases(src):
    F, b = sp.symbols("F b", positive=True)
    th, Gam = sp.Symbol("theta", real=True), sp.Symbol("Gamma", positive=True)
    m = Model("Rivlin-Kendall").set("F", F).set("b", b).set("theta", th).set("Gamma", Gam)
    (rel,) = src.relations("kendall_comparison_equation", m)
    law = rel.right if rel.left == Gam else rel.left
    # the two printed special cases: the angle theta = theta*, and the adhesion energy Gamma = Gamma*
    cases = []
    for key, sym in (("prose:rivlin_no_peel_angle", th), ("prose:rivlin_no_adhesion", sp.Symbol("Gamma", real=True))):
        rels = src.relations(key, Model(key).set(sym.name, sym))
        sol = sp.solve(rels[0].residual, sym) if len(rels) == 1 and rels[0].op == "=" else []
        if len(sol) != 1:
            return Outcome("fails", str(sol), f"{key} does not fix {sym.name}", "")
        cases.append(sol[0])
    th_star, gam_star = cases
    roots = sp.solve(sp.Eq(law, gam_star), th)
    ok = sp.simplify(law.subs(th, th_star) - gam_star) == 0 and th_star in roots
    return Outcome("holds" if ok else "fails", "0" if ok else str(law.subs(th, th_star) - gam_star), "",
                   f"the printed law at the printed theta = {th_star} gives the printed Gamma = {gam_star}, "
                   f"and its roots there are {roots} (mod 2 pi)")

equality("adhesion_energy_balance", ["peeling_energy_jump", "energy_invariant_definition", "identity"],
         "E + s0'[[epsilon]] = s0'[[sigma]]|[[t]]|^2/4",
         lambda src: shock_model(src, 3, PEEL), "E of the definition with the peeling E~, 3-D", section=SECTION)


@check("prose:peel_energy_identity", "derived", ["adhesion_energy_balance"],
       "assumption: E + s0'[[epsilon]] = 0; at a kink it is the same as [[sigma]] = 0")
def check_prose_peel_energy_identity(src):
    m = shock_model(src, 2, PEEL)
    e = m.extra
    (rel,) = src.relations("prose:peel_energy_identity", m)
    # not derived by the paper: it is equivalent to a continuous tension, which it then concludes
    jt = e["t_p"] - e["t_m"]
    return proportional(rel.residual, e["sdot"] * (e["sig_p"] - e["sig_m"]) * dot(jt, jt),
                        "E + s0'[[eps]] of the model is s0'[[sigma]]|[[t]]|^2 times a constant",
                        f"an assumption, equivalent to [[sigma]] = 0 ({KINK}; {MOVING})")


@check("prose:peel_tension_continuous", "derived", ["adhesion_energy_balance", "prose:peel_energy_identity"],
       "E + s0'[[epsilon]] = 0 at a kink gives [[sigma]] = 0")
def check_prose_peel_tension_continuous(src):
    m = shock_model(src, 2, PEEL)
    e = m.extra
    (rel,) = src.relations("prose:peel_energy_identity", m)
    sol = sp.solve(rel.residual, e["sig_p"])
    return _verdict(sp.Matrix(sol) - sp.Matrix([e["sig_m"]]), "solve the assumed identity for sigma+",
                    f"{KINK}; {MOVING}; rests on the assumption prose:peel_energy_identity")


@check("prose:peel_P_direction", "derived", ["momentum_jump_modified", "prose:peel_tension_continuous"],
       "P is along [[t]], antiparallel to it for a positive tension")
def check_prose_peel_P_direction(src):
    m = shock_model(src, 2, PEEL)
    e = m.extra
    sig = sp.Symbol("sigma", real=True)
    P = e["P"].subs({e["sig_p"]: sig, e["sig_m"]: sig})
    jt = e["t_p"] - e["t_m"]
    o = _verdict(P + (sig - e["mu"] * e["sdot"] ** 2) * jt, "P = -(sigma - mu s0'^2)[[t]]")
    return _verdict_with(o, "antiparallel iff sigma > mu s0'^2: always in the quasi-static limit mu = 0, "
                            "and whenever Gamma > 0 by prose:peel_force_with_inertia")


@check("prose:peel_energy_injection", "inequality", ["adhesion_energy_balance", "jump_in_adhesion_energy"],
       "E = -s0' Gamma/d > 0: peeling injects translation-invariant energy")
def check_prose_peel_energy_injection(src):
    m, _th, _Gam, _d = _peel_front(src)
    e = m.extra
    c = sp.Symbol("c", positive=True)
    # continuous tension (prose:peel_tension_continuous), material entering the peeled side: s0' = -c
    E = e["E"].subs(e["sig_p"], e["sig_m"]).subs(e["sdot"], -c)
    ranges = {"theta": (0.01, 3.1), "Gamma": (0.01, 5), "d": (0.01, 2), "c": (0.01, 5),
              "sigma_m": (-5, 5), "mu": (0.1, 3)}
    lo, _ = sign_on_samples(E, ranges)
    ok = lo > 0
    return Outcome("holds-if" if ok else "fails", "0" if ok else f"min {lo:.3g}",
                   "s0' < 0 (material passes from the adhered to the peeled side), [[sigma]] = 0",
                   "E of the peel front model, sign on sampled states")

equality("peeling_compatibility_relation", ["adhesion_energy_balance", "momentum_jump_basis"],
         "(E + s0'[[epsilon]])|{t}|^2 = -s0'(P.{t})|[[t]]|^2/2",
         lambda src: shock_model(src, 3, PEEL), "3-D", section=SECTION)


@check("prose:peel_pickup_velocity", "derived", ["velocity_compatibility"],
       "adhered side at rest: the peeled side moves with -s0'[[t]]")
def check_prose_peel_pickup_velocity(src):
    m, _th, _Gam, _d = _peel_front(src)
    return equalities_hold(src.relations("prose:peel_pickup_velocity", m), "v- = 0, derived compatibility")
