"""Audit checks: section III, translational invariance and energy dissipation."""

from __future__ import annotations

import sympy as sp

from ..evaluate import Model, dot, value
from .common import KINK, MOVING, shock_model
from .registry import HALF, check, definition, equalities_hold

SECTION = "invariance"


@check("energy_rewritten_1", "derived", ["energy_jump", "identity"],
       "energy jump in terms of sum and jump of velocities")
def check_energy_rewritten_1(src):
    return equalities_hold(src.relations("energy_rewritten_1", shock_model(src, 3)), "3-D")


@check("energy_rewritten_2", "derived", ["energy_rewritten_1", "momentum_jump"],
       "0 = E~ - P.{v}/2 + {sigma t}.[[v]]/2")
def check_energy_rewritten_2(src):
    return equalities_hold(src.relations("energy_rewritten_2", shock_model(src, 3)), "3-D")


definition("energy_invariant_definition", "definition",
           "translation-invariant energy injection E = E~ - P.{v}/2", section=SECTION)

N_PARTICLES = 3


def particles(moving: bool) -> Model:
    """Three particles in the plane: masses, velocities (functions of t if ``moving``), the
    centre-of-mass velocity, the kinetic energy, and the external force M d v_com/dt."""
    t = sp.Symbol("t", real=True)
    m = Model("particles", variables={"t": t}, sums={"j": N_PARTICLES})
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


@check("kinetic_energy_split", "derived", [],
       "kinetic energy about the centre of mass plus that of the centre of mass")
def check_kinetic_energy_split(src):
    return equalities_hold(src.relations("kinetic_energy_split", particles(False)),
                           "three particles in the plane")


@check("kinetic_energy_analogy_final", "derived", ["kinetic_energy_split"],
       "dT/dt = dT~/dt - F_ext.v_com")
def check_kinetic_energy_analogy_final(src):
    return equalities_hold(src.relations("kinetic_energy_analogy_final", particles(True)),
                           "three particles, Newton's law for the centre of mass")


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


@check("kinetic_energy_change_2", "derived", ["kinetic energy change"], "difference of squares")
def check_kinetic_energy_change_2(src):
    return equalities_hold(src.relations("kinetic_energy_change_2", collision(src)), "planar")


@check("kinetic_energy_change_final", "derived", ["kinetic_energy_change_2"],
       "Delta T~ = I.(v_app + v_sep)/2, with I the impulse on particle 2")
def check_kinetic_energy_change_final(src):
    return equalities_hold(src.relations("kinetic_energy_change_final", collision(src)),
                           "planar, impulses equal and opposite")


@check("energy_invariant_raw", "derived", ["energy_rewritten_2", "energy_invariant_definition"],
       "E = -{sigma t}.[[v]]/2")
def check_energy_invariant_raw(src):
    return equalities_hold(src.relations("energy_invariant_raw", shock_model(src, 3)), "3-D")


@check("energy_measure_velocity_substituted", "derived", ["energy_invariant_raw", "velocity_compatibility"],
       "E = s0' {sigma t}.[[t]]/2 (the driving traction times the shock speed)")
def check_energy_measure_velocity_substituted(src):
    return equalities_hold(src.relations("energy_measure_velocity_substituted", shock_model(src, 3)), "3-D")


@check("energy_measure_final", "derived", ["energy_measure_velocity_substituted", "identity"],
       "E = s0' [[sigma]] |[[t]]|^2 / 4")
def check_energy_measure_final(src):
    return equalities_hold(src.relations("energy_measure_final", shock_model(src, 3)), "3-D unit tangents")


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


@check("virga_3", "derived", ["virga_1", "momentum_jump_basis", "prose:tangent_sum_jump_norms"],
       "0 = E~ - P.v0 - s0'[[sigma]] (Virga's eq. 2.25, O'Reilly's eq. 34)")
def check_virga_3(src):
    return equalities_hold(src.relations("virga_3", shock_model(src, 3)), "3-D")


@check("sum_of_tension", "derived", ["momentum_jump_basis"], "{sigma} from P projected on [[t]]")
def check_sum_of_tension(src):
    return equalities_hold(src.relations("sum_of_tension", shock_model(src, 2)), "planar", KINK)


@check("jump_in_tension", "derived", ["energy_measure_final"], "[[sigma]] = 4E/(s0' |[[t]]|^2)")
def check_jump_in_tension(src):
    return equalities_hold(src.relations("jump_in_tension", shock_model(src, 2)), "planar", f"{KINK}; {MOVING}")


@check("sigma", "derived", ["sum_of_tension", "jump_in_tension"], "the tensions either side of the shock")
def check_sigma(src):
    return equalities_hold(src.relations("sigma", shock_model(src, 2)), "planar, both readings of +-",
                           f"{KINK}; {MOVING}")
