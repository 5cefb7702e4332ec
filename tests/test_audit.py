"""The audit's verdicts, asserted label by label, and evidence that the audit can fail."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.symbolic import audit as A
from replicate.symbolic.latex import LatexError, parse_statement
from replicate.symbolic.shock import Shock, dot, norm2, simplify_residual


@pytest.fixture
def quick():
    """Mutants need only their verdicts: a nonzero residual is not simplified to be read."""
    from replicate.symbolic.shock import READABLE

    token = READABLE.set(False)
    yield
    READABLE.reset(token)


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
    "shock_governing_equation": "holds-if",
    "falling_chain_dynamic_weight": "holds-if",
    "peeling_lagrangian_density": "definition",
    "peeling_energy_jump": "holds",
    "jump_in_adhesion_energy": "definition",
    "kendall_comparison_equation": "holds",
    "adhesion_energy_balance": "holds",
    "peeling_compatibility_relation": "holds",
    "prose:jump_sigma_nonnegative": "holds-if",
    "prose:total_energy_bound": "holds",
    "prose:impact_kinematics": "holds-if",
    "prose:pickup_kinematics": "holds-if",
    "prose:impact_speed_in_kink_criterion": "fails",
    "prose:impact_always_admissible": "holds-if",
    "prose:pickup_never_admissible": "holds-if",
    "prose:smooth_contact_no_force": "holds",
    "prose:pickup_tension_continuity": "holds",
    "prose:pickup_tangent_continuity": "holds",
    "prose:steady_catenary_tension": "fails",
    "prose:catenary_arch_sub_wave_speed": "holds-if",
    "prose:kink_criterion": "holds-if",
    "prose:P_orthogonal_without_energy": "holds-if",
    "prose:energy_sign_orientation": "holds-if",
    "prose:jump_sigma_zero_P": "holds",
    "prose:jump_sigma_iff_projection": "holds-if",
    "prose:lariat": "holds-if",
    "prose:folded_zero_P_dissipates": "holds",
    "prose:folded_E_reduction": "holds",
    "prose:calkin_march_xdot": "holds",
    "prose:folded_compatibility_identity": "holds",
    "prose:folded_falling_velocity": "holds",
    "prose:folded_projected_bulk": "holds",
    "prose:folded_falling_acceleration": "holds",
    "prose:folded_first_integral": "holds-if",
    "prose:calkin_march_closed_form": "holds",
    "prose:free_fall_limit": "holds",
    "prose:folded_energy_balance": "holds-if",
    "prose:tangent_sum_jump_orthogonal": "holds",
    "prose:tangent_sum_jump_norms": "holds",
    "prose:driving_traction_P_zero": "holds",
    "prose:peel_force_with_inertia": "holds",
    "prose:rivlin_special_cases": "holds",
    "prose:peel_energy_identity": "holds-if",
    "prose:peel_tension_continuous": "holds-if",
    "prose:peel_P_direction": "holds-if",
    "prose:peel_energy_injection": "holds-if",
    "prose:peel_pickup_velocity": "holds",
    "prose:translation_invariance": "holds",
    "prose:invariant_kinetic_energy": "holds",
    "prose:folded_E_equals_Etilde": "holds",
    "prose:prescribing_E_folded_only": "holds-if",
    "prose:heap_textbook_lift": "holds",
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
        assert r.origin in A.ORIGINS
        assert r.section, f"{r.label} has no section"
        if r.verdict == "holds":
            assert r.residual == "0", r.label
            assert not r.conditions, r.label
        if r.verdict in ("holds-if", "fails"):
            assert r.conditions, r.label
        if r.verdict == "definition":
            assert r.kind in ("definition", "assumption"), r.label
        for d in r.derived_from:
            assert d in audit, f"{r.label} derives from unknown {d}"


def test_every_derivable_formula_is_read_by_its_own_check(paper, audit):
    """A check that does not read its formula cannot be failed by a typo in it."""
    for label, r in audit.items():
        own = label in paper.prose or any(e.label == label for e in paper.equations)
        if own and r.verdict != "definition":
            assert label in r.reads, f"{label} is judged without reading its formula"


def test_replication_records_are_not_the_papers(audit):
    own = {k for k, r in audit.items() if r.origin == "replication"}
    assert {"prose:folded_first_integral", "prose:calkin_march_closed_form", "prose:free_fall_limit",
            "prose:folded_energy_balance", "prose:peel_force_with_inertia"} <= own


def test_failures_carry_their_residual_and_fix(audit):
    cat = audit["prose:steady_catenary_tension"]
    assert "mu - 1" in cat.residual
    assert "mu g.n/kappa" in cat.conditions
    imp = audit["prose:impact_speed_in_kink_criterion"]
    assert imp.residual == "-V"
    assert "V = 0" in imp.conditions


# six typos, each in a different equation: a coefficient, a sign, a factor, a side, a jump, a bound
TYPOS = {
    "energy_measure_final": (r"\tfrac{1}{4}", r"\tfrac{1}{3}"),
    "momentum_jump": ("+\\jump", "-\\jump"),
    "sum_of_tension": ("2\\mu", "\\mu"),
    "projection_momentum": ("\\sigma^-", "\\sigma^+"),
    "velocity_constraint": ("\\add{\\partial_s", "\\jump{\\partial_s"),
    "clausius_duhem_final": ("\\le", "\\ge"),
}


@pytest.mark.parametrize("label", sorted(TYPOS))
def test_a_typo_in_the_paper_turns_the_verdict_to_fails(quick, paper, audit, label):
    old, new = (x.replace("\\\\", "\\") for x in TYPOS[label])
    tex = paper.equation(label).latex
    assert old in tex, (old, tex)
    good = audit[label]
    (bad,) = A.run_audit(paper, [label], {label: tex.replace(old, new, 1)})
    assert good.verdict in ("holds", "holds-if")
    assert bad.verdict == "fails"


def test_velocity_compatibility_fails_with_its_term_flipped_or_dropped(quick, paper):
    tex = paper.equation("velocity_compatibility").latex
    for mutant in (tex.replace("+\\partial_t s_0", "-\\partial_t s_0"),
                   tex.replace("+\\partial_t s_0 \\partial_s\\bX", "")):
        assert mutant != tex
        (rec,) = A.run_audit(paper, ["velocity_compatibility"], {"velocity_compatibility": mutant})
        assert rec.verdict == "fails", mutant


def test_unreadable_construct_names_label_and_token():
    with pytest.raises(LatexError, match=r"mylabel: unknown construct at token '\\\\oint'"):
        parse_statement(r"\oint x = 0", "mylabel")
    with pytest.raises(LatexError, match="no relation"):
        parse_statement(r"\sigma + 1", "other")


def test_trig_reduction_decides_zero_exactly():
    a, b = sp.symbols("a b", real=True)
    assert simplify_residual(sp.cos(a - b) - sp.cos(a) * sp.cos(b) - sp.sin(a) * sp.sin(b)) == 0
    assert simplify_residual(sp.sin(a) ** 2 + sp.cos(a) ** 2 - 1 + sp.Rational(1, 10**12)) != 0


def test_quick_residuals_keep_every_verdict():
    # the mutation study skips simplify on a residual that random points show nonzero; a zero
    # that only simplify (or the assumptions) can show must still come out zero
    from replicate.symbolic.shock import READABLE, _probably_nonzero

    x = sp.Symbol("x", positive=True)
    y = sp.Symbol("y")
    zeros = [sp.gamma(x + 1) - x * sp.gamma(x), sp.sinh(x) - (sp.exp(x) - sp.exp(-x)) / 2]
    token = READABLE.set(False)
    try:
        for z in zeros:
            assert simplify_residual(z) == 0, z
        assert simplify_residual(sp.gamma(x + 1) + x * sp.gamma(x)) != 0
        assert simplify_residual(sp.Rational(1, 10**9) * x) != 0
        assert simplify_residual(sp.acos(y) + sp.asin(y) - sp.pi / 2 + y / 10**9) != 0
    finally:
        READABLE.reset(token)
    assert not _probably_nonzero(sp.Function("f")(x) - 1)  # functions are left to simplify
    assert _probably_nonzero(x - 1 + 10 ** -6 * y)


def test_unit_tangent_identities_in_3d():
    S = Shock.build(3)
    assert simplify_residual(norm2(S.st) + norm2(S.jt) - 4) == 0
    assert simplify_residual(dot(S.st, S.jt)) == 0


def _differing(full, paper):
    """The labels whose equation (its line, number, section or lead) or inline formula reads
    differently in ``full`` than in ``paper``; None if the two list different labels."""
    mine, theirs = {e.label: e for e in paper.equations}, {e.label: e for e in full.equations}
    if list(mine) != list(theirs) or set(paper.prose) != set(full.prose):
        return None
    return ({k for k in mine if mine[k] != theirs[k]}
            | {k for k in paper.prose if paper.prose[k] != full.prose[k]})


def test_full_source_gives_the_same_verdicts(full_source, paper, audit):
    """The audit reads nothing of the paper but its equations and inline formulas (a Paper,
    through registry.Source): the full source's records are the extract's wherever they read
    only what the two read alike, and every record that reads anything else (or all of them, if
    the two list different labels) is audited anew on the full source."""
    from replicate.infra.paper import load_paper

    full = load_paper(full_source)
    differ = _differing(full, paper)
    anew = None if differ is None else sorted(k for k, r in audit.items() if ({k, *r.reads} & differ))
    verdicts = {k: r.verdict for k, r in audit.items()}
    if anew is None:
        verdicts = {r.label: r.verdict for r in A.run_audit(full)}
    elif anew:
        verdicts.update({r.label: r.verdict for r in A.run_audit(full, anew)})
    assert verdicts == {k: r.verdict for k, r in audit.items()}


def test_mutation_candidates_cover_every_operator():
    from replicate.symbolic.mutations import candidates, select

    tex = (r"\bP=-\tfrac{1}{2}\jump{\sigma}\add{\partial_s\bX}"
           r"-\tfrac{1}{2}\add{\sigma-\mu\partial_t s_0^2}\jump{\partial_s\bX}")
    ops = {op for op, _ in candidates(tex)}
    assert {"sign", "coefficient", "jump-for-sum", "sum-for-jump", "drop-term", "d_t/d_s"} <= ops
    assert len(select(candidates(tex), 5)) == 5


def test_sign_sampling_fills_the_box():
    """The inequality checks sample a box of states; the samples must reach its corners, not a
    curve through it: [[sigma]] = p/(1 + cos(a - b)) falls below 1 for small p."""
    from replicate.symbolic.checks.common import sign_on_samples

    p, a, b = sp.symbols("p alpha_p alpha_m", real=True)
    lo, hi = sign_on_samples(p / (sp.cos(a - b) + 1), {"p": (0, 5), "alpha_p": (-3.1, 3.1), "alpha_m": (-3.1, 3.1)})
    assert lo < 0.1
    assert hi > 100
    with pytest.raises(ValueError, match=r"no sampling range for \['q'\]"):
        sign_on_samples(p + sp.Symbol("q"), {"p": (0, 1)})


# -- one check's error is its own record's verdict -----------------------------------------------

def test_a_formula_reading_an_undefined_symbol_is_an_error_record_not_an_abort(paper):
    """A sum that starts one index early reads m_0, which no model defines: that record says
    error (with its label, formula and reason), and the record run after it keeps its verdict."""
    tex = paper.equation("kinetic_energy_split").latex
    bad = tex.replace("j=1", "j=0", 1)
    assert bad != tex
    recs = {r.label: r for r in A.run_audit(paper, ["kinetic_energy_split", "kinetic_energy_analogy_final"],
                                            {"kinetic_energy_split": bad})}
    err = recs["kinetic_energy_split"]
    assert err.verdict == "error"
    assert "kinetic_energy_split" in err.error
    assert "'m_0'" in err.error
    assert repr(bad) in err.error
    assert err.latex == bad
    assert recs["kinetic_energy_analogy_final"].verdict == "holds"


def test_a_speed_squared_typeset_as_an_acceleration_is_an_error_record(paper):
    tex = paper.equation("momentum_jump_modified").latex
    bad = tex.replace(r"\partial_t s_0^2", r"\partial^2_t s_0")
    assert bad != tex
    (rec,) = A.run_audit(paper, ["momentum_jump_modified"], {"momentum_jump_modified": bad})
    assert rec.verdict == "error"
    assert "d2_t(s_0)" in rec.error
    assert "momentum_jump_modified" in rec.error


def test_the_papers_audit_has_no_error(audit):
    assert [k for k, r in audit.items() if r.verdict == "error" or r.error] == []


def test_a_mutant_is_killed_only_when_the_audit_wrote_its_record(paper):
    from replicate.symbolic.checks.budget import CHECK_BUDGET_S
    from replicate.symbolic.mutations import _one

    tex = paper.equation("kinetic_energy_split").latex
    row = _one((paper, "kinetic_energy_split", ["kinetic_energy_split"], "sum-start", tex.replace("j=1", "j=0"),
                "abort", CHECK_BUDGET_S))
    assert (row["verdict"], row["killed"]) == ("error", True)
    assert "m_0" in row["message"]
    # an exception that escapes the audit (here: a record no check has) writes nothing: not killed
    row = _one((paper, "kinetic_energy_split", ["no_such_record"], "sign", tex, "typo", CHECK_BUDGET_S))
    assert (row["verdict"], row["killed"]) == ("crash", False)


# -- printed conditions are read -----------------------------------------------------------------

@pytest.mark.parametrize(("old", "new"), [(r"s_0\le s\le l", r"l\le s\le s_0"), (r"s_0\le s\le l", r"0\le s\le l"),
                                      (r"s_0\le s\le l", r"s_0\ge s\le l")])
def test_a_changed_range_of_validity_fails(quick, paper, old, new):
    label = "bulk_solution_falling_part"
    tex = paper.equation(label).latex
    assert old in tex
    (rec,) = A.run_audit(paper, [label], {label: tex.replace(old, new)})
    assert rec.verdict == "fails", rec


def test_a_changed_side_condition_fails(quick, paper):
    label = "momentum_projection_zero"
    tex = paper.equation(label).latex
    assert r"\bP\ne 0" in tex
    (rec,) = A.run_audit(paper, [label], {label: tex.replace(r"\bP\ne 0", r"\add{\partial_s\bX}\ne 0")})
    assert rec.verdict == "fails"


def test_a_check_that_leaves_its_printed_condition_unread_is_an_error(paper, monkeypatch):
    from replicate.symbolic.checks import registry
    from replicate.symbolic.evaluate import FreeModel

    def ignores_its_condition(src):
        return registry.equalities_hold(src.relations("prose:test_condition", FreeModel("free")), "")

    label = "prose:test_condition"
    monkeypatch.setitem(registry.CHECKS, label,
                        registry.Check(label, "derived", (), "", "governing", func=ignores_its_condition))
    (rec,) = A.run_audit(paper, [label], {label: r"x = x \quad\text{if}\quad y \ne 0"})
    assert rec.verdict == "error"
    assert "condition" in rec.error


def test_every_printed_condition_is_read_by_its_own_check(paper, audit):
    from replicate.symbolic.latex import parse_statement

    def condition(e):
        try:
            return parse_statement(e.latex, e.label).condition
        except LatexError:  # the action, which no check parses
            return None

    with_condition = [e.label for e in paper.equations if condition(e) is not None]
    assert sorted(with_condition) == ["bulk_solution_falling_part", "momentum_jump_zero", "momentum_projection_zero"]
    for label in with_condition:
        assert audit[label].verdict in ("holds", "holds-if"), label


# -- posited definitions are parsed, or say that they are not -------------------------------------

def test_a_chain_inside_a_definition_is_checked(quick, paper, audit):
    label = "jump_in_adhesion_energy"
    tex = paper.equation(label).latex
    assert tex.endswith(r"= \Gamma /d")
    good = audit[label]
    assert good.verdict == "definition"
    assert "further links hold" in good.method
    (bad,) = A.run_audit(paper, [label], {label: tex.replace(r"= \Gamma /d", r"= 2\Gamma /d")})
    assert bad.verdict == "fails"


def test_the_peel_front_reads_the_adhesion_energy_definition(quick, paper):
    label = "jump_in_adhesion_energy"
    tex = paper.equation(label).latex
    bad = tex.replace(r"0 - (-\Gamma /d)", r"0 - (-2\Gamma /d)")
    assert bad != tex
    recs = {r.label: r for r in A.run_audit(paper, ["kendall_comparison_equation"], {label: bad})}
    assert recs["kendall_comparison_equation"].verdict == "fails"
    assert label in recs["kendall_comparison_equation"].reads


@pytest.mark.parametrize(("old", "new"), [(r"+ \tfrac{1}{2}\bP", r"- \tfrac{1}{2}\bP"), (r"\le", r"\ge"),
                                      (r"\int_{s_1}^{s_2}", r"\int_{s_2}^{s_1}")])
def test_the_general_clausius_duhem_inequality_is_what_its_local_forms_specialise(quick, paper, old, new):
    label = "clausius_duhem_general"
    tex = paper.equation(label).latex
    assert old in tex
    recs = {r.label: r for r in A.run_audit(paper, ["clausius_duhem_1", "clausius_duhem_final"],
                                            {label: tex.replace(old, new, 1)})}
    assert recs["clausius_duhem_1"].verdict == "fails"
    assert recs["clausius_duhem_final"].verdict == "fails"


def test_velocity_compatibility_is_derived_from_the_printed_position_compatibility(quick, paper):
    recs = {r.label: r for r in A.run_audit(paper, ["velocity_compatibility", "velocity_constraint"],
                                            {"position_compatibility": r"\add{\bX}=0"})}
    assert recs["velocity_compatibility"].verdict == "fails"
    assert recs["velocity_constraint"].verdict == "fails"


def test_every_posited_record_is_parsed_or_says_it_is_not(audit):
    posited = {k: r for k, r in audit.items() if r.verdict == "definition"}
    assert {k for k, r in posited.items() if r.unchecked} == {"action"}
    assert audit["action"].unchecked.startswith("no formula of it is checked")
    for k, r in posited.items():
        if not r.unchecked:
            assert "parsed" in r.method or "further links hold" in r.method, k
        assert r.unchecked or r.read_by or "further links hold" in r.method, k


# -- inline formulas are read, not rebuilt --------------------------------------------------------

@pytest.mark.parametrize(("formula", "record"), [("prose:impact_angle", "projection_momentum"),
                                             ("prose:impact_angle", "prose:kink_criterion"),
                                             ("prose:impact_angle", "prose:impact_always_admissible"),
                                             ("prose:peel_angle", "kendall_comparison_equation"),
                                             ("prose:peel_angle", "prose:peel_force_with_inertia")])
def test_the_printed_definition_of_the_angle_is_read(quick, paper, audit, formula, record):
    tex = paper.formula(formula)
    assert tex == r"\cos\theta = \partial_s\bX^+\cdot\partial_s\bX^-"
    good = audit[record]
    assert formula in good.reads
    assert good.verdict in ("holds", "holds-if")
    (bad,) = A.run_audit(paper, [record], {formula: tex.replace(r"\bX^-", r"\bX^+")})
    assert bad.verdict == "fails"


@pytest.mark.parametrize(("formula", "old", "new"), [("prose:driving_traction", r"\tfrac{1}{2}", r"\tfrac{1}{4}"),
                                               ("prose:driving_traction", r"\add{\sigma", r"\jump{\sigma"),
                                               ("prose:driving_traction_reduced", r"\jump", r"\add")])
def test_the_printed_driving_traction_is_read(quick, paper, formula, old, new):
    record = "prose:driving_traction_P_zero"
    tex = paper.formula(formula)
    assert old in tex
    (bad,) = A.run_audit(paper, [record], {formula: tex.replace(old, new)})
    assert bad.verdict == "fails"


@pytest.mark.parametrize(("formula", "new"), [("prose:rivlin_no_peel_angle", r"\theta=\pi"),
                                          ("prose:rivlin_no_adhesion", r"\Gamma = 1")])
def test_the_printed_special_cases_of_rivlins_law_are_read(quick, paper, formula, new):
    (bad,) = A.run_audit(paper, ["prose:rivlin_special_cases"], {formula: new})
    assert bad.verdict == "fails"


def test_mutants_are_tagged_with_their_family(paper):
    from replicate.symbolic.mutations import family, family_candidates

    falling = paper.equation("bulk_solution_falling_part").latex
    ranges = [m for op, m in family_candidates(falling) if op == "range"]
    assert any(m.endswith(r"l \le s \le s_0") for m in ranges)
    assert {family("bulk_solution_falling_part", falling, "range", m) for m in ranges} == {"condition"}
    assert family("bulk_solution_falling_part", falling, "sign", falling.replace("-2", "+2")) == "typo"
    split = paper.equation("kinetic_energy_split").latex
    assert ("sum-start", split.replace("j=1", "j=0")) in family_candidates(split)
    assert family("kinetic_energy_split", split, "sum-start", split) == "abort"
    assert family("jump_in_adhesion_energy", "", "sign", "") == "definition"
    assert family("prose:impact_angle", "", "sign", "") == "inline"


@given(st.integers(1, 9), st.integers(1, 9), st.integers(0, 20))
@settings(max_examples=30, deadline=None)
def test_a_chain_inside_a_definition_holds_exactly_when_its_arithmetic_does(a, b, c):
    """The further links of a definition's chain are judged with its symbols free: x = a/d + b/d
    = c/d holds for any d exactly when a + b = c."""
    from replicate.symbolic.checks.registry import equalities_hold
    from replicate.symbolic.evaluate import FreeModel, evaluate
    from replicate.symbolic.latex import Statement

    st_ = parse_statement(rf"\jump{{x}} = {a}\Gamma/d + {b}\Gamma/d = {c}\Gamma/d", "chain")
    out = equalities_hold(evaluate(Statement(st_.members[1:], st_.relations[1:]), FreeModel("free")), "")
    assert (out.verdict == "holds") == (a + b == c)
