"""The audit's verdict, asserted label by label, and checks that the audit can fail."""

import sympy as sp

from replicate.symbolic import audit as A
from replicate.symbolic.shock import Shock, dot, norm2, simplify_residual

EXPECTED = {
    "position_compatibility": "definition",
    "velocity_compatibility": "holds",
    "velocity_constraint": "holds",
    "shock_speed": "holds",
    "identity": "holds",
    "action": "definition",
    "lagrangian_density": "definition",
    "bulk_momentum_equation": "holds",
    "momentum_jump": "holds",
    "energy_jump": "holds",
    "momentum_jump_modified": "holds",
    "momentum_jump_basis": "holds",
    "energy_rewritten_1": "holds",
    "energy_rewritten_2": "holds",
    "energy_invariant_definition": "definition",
    "kinetic_energy_split": "holds",
    "kinetic_energy_analogy_final": "holds",
    "kinetic energy change": "definition",
    "kinetic_energy_change_2": "holds",
    "kinetic_energy_change_final": "holds",
    "energy_invariant_raw": "holds",
    "energy_measure_velocity_substituted": "holds",
    "energy_measure_final": "holds",
    "spatial_velocity": "holds",
    "virga_1": "holds",
    "virga_3": "holds",
    "sum_of_tension": "holds-if",
    "jump_in_tension": "holds-if",
    "sigma": "holds-if",
    "compatibility_relation": "holds",
    "jump_sigma_zero": "holds-if",
    "jump_tangent_zero": "holds-if",
    "momentum_jump_zero": "holds-if",
    "momentum_projection_zero": "holds-if",
    "jump_tangent_zero_2": "holds-if",
    "compatibility_inequality": "holds-if",
    "projection_momentum": "holds",
    "clausius_duhem_general": "definition",
    "clausius_duhem_1": "holds",
    "clausius_duhem_final": "holds",
    "jump_prescription": "definition",
    "energy_prescription_1": "holds",
    "energy_prescription": "holds",
    "falling_chain_sigma": "holds",
    "bulk_solution_falling_part": "holds",
    "shock_governing_equation": "holds",
    "falling_chain_dynamic_weight": "holds",
    "peeling_lagrangian_density": "definition",
    "peeling_energy_jump": "holds",
    "jump_in_adhesion_energy": "definition",
    "kendall_comparison_equation": "holds",
    "adhesion_energy_balance": "holds",
    "peeling_compatibility_relation": "holds",
    "prose:P_orthogonal_without_energy": "holds-if",
    "prose:energy_sign_orientation": "holds-if",
    "prose:jump_sigma_iff_projection": "holds-if",
    "prose:lariat": "holds-if",
    "prose:folded_zero_P_dissipates": "holds",
    "prose:jump_sigma_nonnegative": "holds-if",
    "prose:total_energy_bound": "holds",
    "prose:impact_kinematics": "holds-if",
    "prose:pickup_kinematics": "holds-if",
    "prose:impact_speed_in_kink_criterion": "fails",
    "prose:impact_always_admissible": "holds-if",
    "prose:pickup_never_admissible": "holds-if",
    "prose:smooth_contact_no_force": "holds",
    "prose:pickup_tension_continuity": "holds",
    "prose:steady_catenary_tension": "fails",
    "prose:catenary_arch_sub_wave_speed": "holds-if",
    "prose:kink_criterion": "holds-if",
    "prose:tangent_sum_jump_orthogonal": "holds",
    "prose:tangent_sum_jump_norms": "holds",
    "prose:driving_traction_P_zero": "holds",
    "prose:folded_E_reduction": "holds",
    "prose:calkin_march_xdot": "holds",
    "prose:folded_compatibility_identity": "holds",
    "prose:folded_falling_velocity": "holds",
    "prose:folded_first_integral": "holds-if",
    "prose:calkin_march_closed_form": "holds",
    "prose:free_fall_limit": "holds",
    "prose:folded_energy_balance": "holds-if",
    "prose:peel_force_with_inertia": "holds",
    "prose:rivlin_special_cases": "holds",
    "prose:peel_tension_continuous": "holds-if",
    "prose:peel_P_direction": "holds-if",
    "prose:peel_energy_injection": "holds-if",
}


def test_every_equation_label_has_a_record(equations, audit):
    labels = {e.label for e in equations}
    assert labels <= set(audit)
    assert {k for k in audit if not k.startswith("prose:")} == labels


def test_verdicts_label_by_label(audit):
    assert {k: r.verdict for k, r in audit.items()} == EXPECTED


def test_records_are_complete(audit):
    for r in audit.values():
        assert r.kind in A.KINDS
        assert r.verdict in A.VERDICTS
        if r.verdict == "holds":
            assert r.residual == "0" and not r.conditions, r.label
        if r.verdict in ("holds-if", "fails"):
            assert r.conditions, r.label
        if r.verdict == "definition":
            assert r.kind in ("definition", "assumption"), r.label
        if r.kind == "derived":
            assert r.verdict != "definition", r.label
        for d in r.derived_from:
            assert d in audit, f"{r.label} derives from unknown {d}"


def test_failures_carry_their_residual_and_fix(audit):
    cat = audit["prose:steady_catenary_tension"]
    assert "mu - 1" in cat.residual and "mu g.n/kappa" in cat.conditions
    imp = audit["prose:impact_speed_in_kink_criterion"]
    assert imp.residual == "-V" and "V = 0" in imp.conditions


def test_a_wrong_relation_is_reported_as_failing():
    S = Shock.build(3)
    wrong = S.E - sp.Rational(1, 3) * S.sdot * S.jsig * norm2(S.jt)  # the paper has 1/4
    out = A._verdict(wrong, "mutation")
    assert out.verdict == "fails" and out.residual != "0"


def test_trig_reduction_decides_zero_exactly():
    a, b = sp.symbols("a b", real=True)
    assert simplify_residual(sp.cos(a - b) - sp.cos(a) * sp.cos(b) - sp.sin(a) * sp.sin(b)) == 0
    assert simplify_residual(sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1 + sp.Rational(1, 10**12)) != 0


def test_unit_tangent_identities_in_3d():
    S = Shock.build(3)
    assert simplify_residual(norm2(S.st) + norm2(S.jt) - 4) == 0
    assert simplify_residual(dot(S.st, S.jt)) == 0
