"""The claims blocks the scenes' summaries write: the call each claim takes from the values and
the thresholds, and its negative control."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.reporting import claims as cl
from replicate.reporting import status
from replicate.tasks import admissibility, bubble, folded_chain, peeling, symbolic


def test_an_entry_is_checked():
    e = cl.entry({"x": 1}, {"a.b": 0.1}, cl.REPRODUCED, cl.control("case", {"x": 2}, cl.NOT), ["b", "a"])
    assert e["inputs"] == ["a", "b"]
    assert e["control"]["call"] == cl.NOT
    with pytest.raises(cl.ClaimError, match="call"):
        cl.entry({}, {}, "fine")
    with pytest.raises(cl.ClaimError, match="control"):
        cl.entry({}, {}, cl.NOT, {"description": "x"})
    with pytest.raises(cl.ClaimError, match="control call"):
        cl.control("case", {}, "maybe")
    with pytest.raises(cl.ClaimError, match=r"'a\.c' is missing"):
        cl.lookup({"a": {"b": 1}}, "a.c")


def test_relative_inputs(tmp_path):
    out = tmp_path / "scene/summary.json"
    assert cl.relative([tmp_path / "scene/runs/N1.json", tmp_path / "other/x.json"], out) == [
        "../other/x.json", "runs/N1.json"]


def _row(f, **kw):
    base = {"f": f, "fall_time": 1.2, "fall_time_exact": "1.2", "fall_time_freefall_ratio": 0.85,
            "calkin_march_error": None, "free_fall_error": None, "fall_time_rel_error": 1e-14,
            "fall_time_quadrature_rel_error": 1e-15, "ode_fall_time_rel_error": 1e-12, "energy_residual_max": 1e-14,
            "energy_budget_residual_max": 1e-14, "dissipated_total_over_initial_pe_drop": 0.0}
    return {**base, **kw}


FOLDED_TH = {"error_max": 1e-12, "fall_time_error_max": 1e-10}


def test_the_folded_chain_claims_and_their_controls():
    rows = [_row(0.0, calkin_march_error=3e-14, fall_time=1.19814, fall_time_exact="1.19814"),
            _row(1.0, free_fall_error=2e-15, fall_time=1.41421356, dissipated_total_over_initial_pe_drop=0.25)]
    c = folded_chain.claims(rows, 30, FOLDED_TH, [])
    assert c["calkin-march"]["call"] == cl.REPRODUCED
    assert c["calkin-march"]["thresholds"] == {"claims.folded_chain.error_max": 1e-12}
    # the Calkin-March fall time does not describe f = 1 (18 % off): the control comes out differently
    assert c["calkin-march"]["control"]["call"] == cl.NOT
    assert c["calkin-march"]["control"]["measured"]["rel_error"] == pytest.approx(1.41421356 / 1.19814 - 1)
    assert c["free-fall"]["call"] == cl.REPRODUCED
    assert c["free-fall"]["control"]["call"] == cl.NOT
    assert c["energy-balance"]["control"]["measured"] == {"f": 1.0, "budget_residual": 0.25}
    assert c["fall-time"]["call"] == cl.REPRODUCED
    # every f's fall time against the f = 0 reference: f = 1 falls 18 % slower, the control fails
    assert c["fall-time"]["control"]["call"] == cl.NOT
    assert c["fall-time"]["control"]["measured"]["rel_error_max"] == pytest.approx(1.41421356 / 1.19814 - 1)
    only_f0 = [rows[0], {**rows[1], "fall_time": 1.19814}]  # were the fall time the same for every f
    assert folded_chain.claims(only_f0, 30, FOLDED_TH, [])["fall-time"]["control"]["call"] == cl.REPRODUCED
    # the threshold decides: an error of 1e-11 passed the old hard-coded 1e-10, not the config's 1e-12
    rows[0]["calkin_march_error"] = 1e-11
    assert folded_chain.claims(rows, 30, FOLDED_TH, [])["calkin-march"]["call"] == cl.NOT
    rows[1]["ode_fall_time_rel_error"] = 2e-10
    assert folded_chain.claims(rows, 30, FOLDED_TH, [])["fall-time"]["call"] == cl.NOT
    with pytest.raises(ValueError, match="f = 1"):
        folded_chain.claims(rows[:1], 30, FOLDED_TH, [])


def _phase(pickup_call, impact_call):
    def q(v):
        return {"finest": v, "by_n": {"900": v}, "narrowing": [1.0]}
    return {"pickup_jump_deg": q(30.0), "impact_jump_deg": q(60.0), "pickup_bend": q(0.01), "impact_bend": q(0.01),
            "pickup_contact": {"call": pickup_call}, "impact_contact": {"call": impact_call},
            "pickup_force": q(1e-3), "impact_force_over_predicted": q(0.82)}


BUBBLE_TH = {"smooth_deg": 5.0, "kink_deg": 15.0, "smooth_narrowing": 0.25, "force_rel_tolerance": 0.3,
             "carried_kink_rel_tolerance": 0.15}


def _bubble(blade_pickup, free_pickup, blade_impact="smooth", free_impact="kinked"):
    return {"phases": {"blade": _phase(blade_pickup, blade_impact), "free": _phase(free_pickup, free_impact)},
            "flank_angle_deg": 36.9, "blade_pickup_error_finest_deg": 5.6,
            "free_pickup_jump_over_blade_by_n": {"900": 1.0},
            "free_pickup_wave_speed_ratio": 0.92, "free_pickup_carries_blade_kink": True}


def test_the_bubble_claims_and_their_controls():
    c = bubble.claims(_bubble("kinked", "kinked"), BUBBLE_TH, ["runs/a.json"])
    assert c["bubble-blade-pickup"]["call"] == cl.REPRODUCED
    # the blade withdrawn, the discrete chain keeps its kink: the control gives the same verdict
    assert c["bubble-blade-pickup"]["control"]["call"] == cl.REPRODUCED
    assert c["bubble-free-pickup"]["call"] == cl.NOT
    assert c["bubble-free-pickup"]["control"]["call"] == cl.NOT
    assert c["bubble-impact"]["call"] == cl.REPRODUCED
    assert c["impact-force"]["call"] == cl.REPRODUCED
    assert c["impact-force"]["thresholds"] == {"bubble.thresholds.force_rel_tolerance": 0.3}
    assert c["bubble-impact"]["inputs"] == ["runs/a.json"]
    c = bubble.claims(_bubble("kinked", "smooth", "kinked", "kinked"), BUBBLE_TH, [])
    assert c["bubble-free-pickup"]["call"] == cl.REPRODUCED
    assert c["bubble-free-pickup"]["control"]["call"] == cl.NOT
    assert c["bubble-impact"]["call"] == cl.PARTLY
    assert bubble.claims(_bubble("unclear", "smooth"), BUBBLE_TH, [])["bubble-blade-pickup"]["call"] == cl.PARTLY
    smooth_after = bubble.claims(_bubble("kinked", "smooth", "smooth", "smooth"), BUBBLE_TH, [])
    assert smooth_after["bubble-impact"]["call"] == cl.NOT


def test_the_peeling_and_admissibility_claims():
    ch = {"max_rel_error": 1e-14, "small_angle_coefficient": 2.0, "kendall_tends_to_rivlin": True,
          "derived_equals_law_with_inertia": True, "quasi_static_equals_rivlin_kendall": True,
          "textbook_root_max_rel_error": 1e-4, "textbook_root_not_finite": 1}
    pn = peeling.claims(ch, {"rel_error_max": 1e-12}, [])["peeling-numerics"]
    assert pn["call"] == cl.REPRODUCED
    assert pn["control"]["call"] == cl.NOT
    exact = {**ch, "textbook_root_max_rel_error": 1e-14, "textbook_root_not_finite": 0}
    assert peeling.claims(exact, {"rel_error_max": 1e-12}, [])["peeling-numerics"]["control"]["call"] == cl.REPRODUCED
    coarse = peeling.claims({**ch, "max_rel_error": 1e-11}, {"rel_error_max": 1e-12}, [])
    assert coarse["peeling-numerics"]["call"] == cl.NOT
    side = {"admissible_fraction_where_reaction": 1.0, "admissible_points": 0, "points": 100,
            "E_two_ways_max_difference": 1e-16}
    cat = {"arches": 4, "heights": 2, "flow_speeds": 2, "closed_form_ratio_rel_error_max": 1e-9,
           "criterion_holds_everywhere": True, "min_ratio": 1.2, "sagging_criterion_holds_everywhere": False,
           "sagging_max_margin": -0.1}
    pick = {**side, "admissible_fraction_where_reaction": 0.0}
    data = {"kink_map": {"impact": side, "pickup": pick}, "catenary": cat,
            "lowering": {"smooth_touchdowns": 3, "examples": [1, 2, 3, 4], "critical_speed_at_a_over_h_1": 0.866,
                         "criterion_can_fail": True}}
    c = admissibility.claims(data)
    assert c["admissibility-maps"]["call"] == cl.REPRODUCED
    assert c["kink-criterion-arches"]["call"] == cl.REPRODUCED
    # the controls: the maps with the kinematics reversed, the arches sagging, both fail
    assert c["admissibility-maps"]["control"]["call"] == cl.NOT
    assert c["kink-criterion-arches"]["control"]["call"] == cl.NOT
    data["kink_map"]["pickup"] = {**pick, "admissible_points": 3}
    data["lowering"]["criterion_can_fail"] = False
    c = admissibility.claims(data)
    assert c["admissibility-maps"]["call"] == cl.NOT
    assert c["kink-criterion-arches"]["call"] == cl.NOT


RECORDS = [{"label": "eq_a", "section": "governing", "verdict": "holds"},
           {"label": "prose:b", "section": "governing", "verdict": "fails"},
           {"label": "eq_c", "section": "invariance", "verdict": "holds"}]


def _mutant(formula, record, verdict, message=""):
    return {"formula": formula, "record": record, "mutant": "x", "verdict": verdict, "message": message}


def test_the_audit_claims_and_the_mutation_study_as_their_control():
    rows = [_mutant("eq_a", "eq_a", "fails", "eq_a"), _mutant("eq_a", "eq_a", "passes"),
            _mutant("eq_c", "eq_c; eq_a", "fails", "eq_c"), _mutant("eq_c", "eq_c", "error")]
    groups = {"one": {"labels": ["eq_a"]}, "sec": {"sections": ["governing"]}, "inv": {"labels": ["eq_c"]},
              "none": {"labels": ["prose:b"]}}
    c = symbolic.claims(RECORDS, rows, groups, ["audit.json"])
    assert c["one"]["call"] == cl.REPRODUCED
    assert c["sec"]["call"] == cl.PARTLY
    assert c["sec"]["measured"]["counts"] == {"holds": 1, "holds-if": 0, "fails": 1, "definition": 0}
    # eq_a's checks read three typos (the third, in eq_c, failed eq_c only): one caught of three
    assert c["one"]["control"]["measured"]["typos"] == 3
    assert c["one"]["control"]["measured"]["caught"] == 1
    assert c["one"]["control"]["call"] == cl.PARTLY
    assert c["inv"]["control"]["call"] == cl.NOT  # both typos read by eq_c's check are caught
    assert c["none"]["control"] == cl.NO_CONTROL  # no typo is planted where prose:b's check reads
    with pytest.raises(ValueError, match="no record"):
        symbolic.claims(RECORDS, rows, {"x": {"labels": ["nowhere"]}}, [])


@given(st.lists(st.sampled_from(cl.VERDICTS), min_size=1, max_size=5))
def test_combine_lies_between_the_worst_and_the_best(calls):
    v = cl.VERDICTS.index(status.combine(calls))
    assert min(map(cl.VERDICTS.index, calls)) <= v <= max(map(cl.VERDICTS.index, calls))
    assert (status.combine(calls) == cl.REPRODUCED) == all(c == cl.REPRODUCED for c in calls)
