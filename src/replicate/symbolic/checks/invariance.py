"""Audit checks: section III, translational invariance and energy dissipation."""

from __future__ import annotations

import sympy as sp

from ..evaluate import Model, dot, value
from .common import KINK, MOVING, shock_model
from .registry import HALF, _all_hold, _verdict, check, definition, equalities_hold, equality

SECTION = "invariance"


equality("energy_rewritten_1", ["energy_jump", "identity"], "energy jump in terms of sum and jump of velocities",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)

equality("energy_rewritten_2", ["energy_rewritten_1", "momentum_jump"], "0 = E~ - P.{v}/2 + {sigma t}.[[v]]/2",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)


definition("energy_invariant_definition", "definition",
           "translation-invariant energy injection E = E~ - P.{v}/2", section=SECTION)

N_PARTICLES = 3


def particles(moving: bool) -> Model:
    """Three particles in the plane: masses, velocities (functions of t if ``moving``), the
    centre-of-mass velocity, the kinetic energy, and the external force M d v_com/dt."""
    t = sp.Symbol("t", real=True)
    m = Model("particles", variables={"t": t}).set("N", N_PARTICLES)
    masses = sp.symbols(f"m1:{N_PARTICLES + 1}", positive=True)
    if moving:
        vel = [sp.Matrix([sp.Function(f"v{j}{c}")(t) for c in "xy"]) for j in range(1, N_PARTICLES + 1)]
    else:
        vel = [sp.Matrix(sp.symbols(f"v{j}x v{j}y", real=True)) for j in range(1, N_PARTICLES + 1)]
    M = sum(masses)
    vcom = sum((mj * vj for mj, vj in zip(masses, vel, strict=True)), sp.zeros(2, 1)) / M
    kinetic = sum(HALF * mj * dot(vj, vj) for mj, vj in zip(masses, vel, strict=True))
    for j, (mj, vj) in enumerate(zip(masses, vel, strict=True), start=1):
        m.set(f"m_{j}", mj).set(f"v_{j}", vj)
    m.set("v_com", vcom).set("tilde_T", kinetic)
    m.set("T", kinetic - HALF * M * dot(vcom, vcom))  # the text's T = T~ - (sum m/2) v_com.v_com
    m.set("F_ext", M * vcom.diff(t))  # internal forces cancel in pairs: sum m_j a_j = F_ext
    return m


equality("kinetic_energy_split", [], "kinetic energy about the centre of mass plus that of the centre of mass",
         lambda src: particles(False), "three particles in the plane", section=SECTION)

equality("kinetic_energy_analogy_final", ["kinetic_energy_split"], "dT/dt = dT~/dt - F_ext.v_com",
         lambda src: particles(True), "three particles, Newton's law for the centre of mass", section=SECTION)


definition("kinetic energy change", "definition", "change of kinetic energy in a two-particle collision",
           section=SECTION)


def collision(src) -> Model:
    """Two particles exchanging an impulse I = m2 (v2f - v2i) = -m1 (v1f - v1i)."""
    m1, m2 = sp.symbols("m1 m2", positive=True)
    v1i, v2i, imp = (sp.Matrix(sp.symbols(f"{k}x {k}y", real=True)) for k in ("v1i", "v2i", "I"))
    v2f, v1f = v2i + imp / m2, v1i - imp / m1
    m = Model("collision")
    m.set("m_1", m1).set("m_2", m2).set("I", imp)
    for name, v in {"v_1i": v1i, "v_1f": v1f, "v_2i": v2i, "v_2f": v2f}.items():
        m.set(name, v)
    m.set("v_app", v2i - v1i).set("v_sep", v2f - v1f)
    tex = src.latex("kinetic energy change")
    m.set("Delta_tilde_T", value(tex.partition("=")[2], m, "kinetic energy change"))
    return m


equality("kinetic_energy_change_2", ["kinetic energy change"], "difference of squares",
         lambda src: collision(src), "planar", section=SECTION)

equality("kinetic_energy_change_final", ["kinetic_energy_change_2"],
         "Delta T~ = I.(v_app + v_sep)/2, with I the impulse on particle 2",
         lambda src: collision(src), "planar, impulses equal and opposite", section=SECTION)

equality("energy_invariant_raw", ["energy_rewritten_2", "energy_invariant_definition"], "E = -{sigma t}.[[v]]/2",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)

equality("energy_measure_velocity_substituted", ["energy_invariant_raw", "velocity_compatibility"],
         "E = s0' {sigma t}.[[t]]/2 (the driving traction times the shock speed)",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)

equality("energy_measure_final", ["energy_measure_velocity_substituted", "identity"], "E = s0' [[sigma]] |[[t]]|^2 / 4",
         lambda src: shock_model(src, 3), "3-D unit tangents", section=SECTION)


@check("spatial_velocity", "derived", ["velocity_compatibility"],
       "v0 = v+ + s0' t+ = v- + s0' t- = {v}/2 + s0'{t}/2")
def check_spatial_velocity(src):
    return equalities_hold(src.relations("spatial_velocity", shock_model(src, 3)),
                           "v0 = d/dt X(s0(t), t) by the chain rule; both sides, both readings of +-")


@check("virga_1", "derived",
       ["energy_rewritten_2", "spatial_velocity", "energy_invariant_raw", "energy_measure_final"],
       "energy jump with P paired with the spatial velocity v0 of the shock")
def check_virga_1(src):
    return equalities_hold(src.relations("virga_1", shock_model(src, 3)), "3-D")

equality("virga_3", ["virga_1", "momentum_jump_basis", "prose:tangent_sum_jump_norms"],
         "0 = E~ - P.v0 - s0'[[sigma]] (Virga's eq. 2.25, O'Reilly's eq. 34)",
         lambda src: shock_model(src, 3), "3-D", section=SECTION)

equality("sum_of_tension", ["momentum_jump_basis"], "{sigma} from P projected on [[t]]",
         lambda src: shock_model(src, 2), "planar", KINK, section=SECTION)

equality("jump_in_tension", ["energy_measure_final"], "[[sigma]] = 4E/(s0' |[[t]]|^2)",
         lambda src: shock_model(src, 2), "planar", f"{KINK}; {MOVING}", section=SECTION)

equality("sigma", ["sum_of_tension", "jump_in_tension"], "the tensions either side of the shock",
         lambda src: shock_model(src, 2), "planar, both readings of +-", f"{KINK}; {MOVING}", section=SECTION)


def _translated(m: Model, w: sp.Matrix) -> dict:
    """v -> v + w on both sides (v+ follows v- through the derived compatibility): the shift of
    each derived quantity."""
    e = m.extra
    shift = {x: x + wi for x, wi in zip(e["v_m"], w, strict=True)}

    def moved(expr):
        return expr.subs(shift, simultaneous=True) - expr

    return {"P": moved(e["P"]), "E": moved(e["E"]), "Et": moved(e["Et"]),
            "v0": moved(m.values[("v_0", None)]), "half_sum_v": moved(HALF * (e["v_p"] + e["v_m"]))}


@check("prose:translation_invariance", "derived", ["energy_invariant_definition", "momentum_jump", "energy_jump"],
       "under v -> v + w: P and E are unchanged, E~ changes by P.w, and v0 by w, all of it in (1/2){v}",
       section=SECTION)
def check_prose_translation_invariance(src):
    m = shock_model(src, 3)
    w = sp.Matrix(sp.symbols("w_x w_y w_z", real=True))
    d = _translated(m, w)
    parts = [("P unchanged", d["P"]), ("E unchanged", d["E"]), ("E~ changes by P.w", d["Et"] - dot(m.extra["P"], w)),
             ("v0 changes by w", d["v0"] - w), ("(1/2){v} changes by w", d["half_sum_v"] - w)]
    return _all_hold(*(_verdict(res, f"{name}: P, E~ of the Lagrangian, E of the printed definition")
                       for name, res in parts))


@check("prose:invariant_kinetic_energy", "derived", ["kinetic_energy_split"],
       "T = T~ - (sum m_j/2) v_com.v_com is unchanged when every velocity is shifted by w", section=SECTION)
def check_prose_invariant_kinetic_energy(src):
    m = particles(False)
    (rel,) = src.relations("prose:invariant_kinetic_energy", m)
    w = sp.Matrix(sp.symbols("w_x w_y", real=True))
    vel = [m.values[(f"v_{j}", None)] for j in range(1, N_PARTICLES + 1)]
    shift = {c: c + wi for v in vel for c, wi in zip(v, w, strict=True)}
    printed = rel.right  # the printed right side, evaluated for three particles
    return _all_hold(_verdict(rel.residual, "the printed T against T~ less the kinetic energy of the centre of mass"),
                     _verdict(printed.subs(shift, simultaneous=True) - printed, "the printed T after v_j -> v_j + w"))
