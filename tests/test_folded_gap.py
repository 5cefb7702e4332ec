"""The folded chain at a finite gap: the rigid fold, the pull at release, and the offset's analysis."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.chain_scenes import folded_discrete as fd
from replicate.chain_scenes import folded_gap as gp
from replicate.tasks.folded_gap import finite_gap


def test_the_rigid_fold_obeys_calkin_march_whatever_its_radius():
    w2 = gp.rigid_fold_speed_squared()
    names = {s.name for s in w2.free_symbols}
    assert names == {"g", "u"}  # the radius r has cancelled
    g, u = sp.symbols("g u", positive=True)
    assert sp.simplify(w2 - g * u * (1 - u) / (1 - 2 * u)) == 0


@settings(max_examples=15, deadline=None)
@given(st.floats(min_value=1e-4, max_value=0.2))
def test_the_rigid_fold_falls_in_the_f0_time_at_every_gap(gap):
    # quadrature of the rigid fold's energy integral against the closed form (Beta function)
    assert gp.rigid_fold_t09_over_freefall(gap) == pytest.approx(fd.continuum_t09_over_freefall(0.0), rel=1e-12)


def test_the_pull_at_release_formula():
    expr = gp.release_pull_symbolic()
    r, b0 = sp.symbols("r b0", positive=True)
    assert sp.simplify(expr - b0 * r / (b0 * sp.sinh(sp.pi) + r * sp.cosh(sp.pi))) == 0
    gap = 0.1
    b0v = (1 - math.pi * gap / 2) / 2
    value = float(expr.subs({r: gap / 2, b0: b0v})) / b0v  # the pull over the free arm's weight
    assert gp.release_pull(gap) == pytest.approx(value, rel=1e-14)
    assert gp.release_pull(1e-6) == pytest.approx(1e-6 / math.sinh(math.pi), rel=1e-5)  # small-gap limit


def test_the_discrete_chain_starts_with_the_continuum_pull():
    # an independent route: RATTLE's first 4e-3 of the fall at N = 400, 800, 1600, extrapolated
    ns = (400, 800, 1600)
    pulls = [fd.release_acceleration(n, 0.16) for n in ns]
    ext = gp.extrapolate_in_n(ns, pulls)
    assert ext["value"] == pytest.approx(gp.release_pull(0.16), rel=2e-3)  # 6.7e-4 measured
    assert 0.5 < ext["order"] < 1.5  # first order in 1/N (the lumped masses at the ends)
    assert pulls[-1] > 0.99 * gp.release_pull(0.16)  # not Calkin and March's 0


def test_the_predicted_offset_is_of_order_three_halves():
    small = [gp.predicted_offset(g) for g in (1e-5, 2e-5)]
    assert math.log(small[1] / small[0]) / math.log(2.0) == pytest.approx(gp.PREDICTED_ORDER, abs=1e-4)
    assert small[0] < 0  # the string falls faster
    assert small[0] / 1e-5**1.5 == pytest.approx(gp.predicted_coefficient(), rel=1e-4)


def test_richardson_in_n():
    ns = [50, 100, 200, 400]
    vals = [-1e-3 + 5.0 / n**2 + 40.0 / n**3 for n in ns]
    out = gp.extrapolate_in_n(ns, vals)
    assert out["value"] == pytest.approx(-1e-3, abs=2e-6)
    assert out["order"] == pytest.approx(2.0, abs=0.15)
    assert 0 < out["error"] < 1e-4
    exact = gp.extrapolate_in_n(ns[:3], [2.0 + 1.0 / n**2 for n in ns[:3]])
    assert exact["value"] == pytest.approx(2.0, abs=1e-12)
    assert exact["error"] == pytest.approx(1.0 / 200**2, rel=1e-9)  # the correction's size
    assert gp.extrapolate_in_n(ns[:3], [1.0, 2.0, 1.5])["value"] is None  # not monotone
    assert gp.extrapolate_in_n(ns[:2], [1.0, 2.0])["value"] is None
    with pytest.raises(gp.FoldedGapError, match="constant ratio"):
        gp.extrapolate_in_n([50, 100, 300], [1.0, 0.5, 0.4])


def test_the_power_fit():
    gaps = np.array([0.16, 0.08, 0.04, 0.02])
    fit = gp.fit_power(gaps, -0.3 * gaps**1.7, 1e-6 * np.ones(4))
    assert fit["a"] == pytest.approx(-0.3, rel=1e-10)
    assert fit["p"] == pytest.approx(1.7, rel=1e-10)
    noisy = gp.fit_power(gaps, -0.3 * gaps**1.7 * (1 + np.array([0.01, -0.01, 0.01, -0.01])), 0.01 * 0.3 * gaps**1.7)
    assert noisy["p"] == pytest.approx(1.7, abs=3 * noisy["p_error"])
    assert 0.001 < noisy["p_error"] < 0.05
    with pytest.raises(gp.FoldedGapError, match="one sign"):
        gp.fit_power(gaps, [-1.0, 1.0, -1.0, -1.0], np.ones(4))
    with pytest.raises(gp.FoldedGapError, match="three"):
        gp.fit_power(gaps[:2], [-1.0, -1.0], [1.0, 1.0])


def test_the_fit_in_the_derived_orders():
    gaps = np.array([0.16, 0.08, 0.04, 0.02])
    offsets = -0.06 * gaps**1.5 - 0.15 * gaps**2
    two = gp.fit_orders(gaps, offsets, 1e-6 * np.ones(4))
    assert two["coefficients"] == pytest.approx([-0.06, -0.15], rel=1e-9)
    assert two["chi2_per_dof"] < 1e-12
    assert two["errors"][0] == pytest.approx(float(np.sqrt(np.linalg.inv(
        (np.stack([gaps**1.5, gaps**2], 1) / 1e-6).T @ (np.stack([gaps**1.5, gaps**2], 1) / 1e-6))[0, 0])))
    alt = gp.fit_orders(gaps, offsets, 1e-6 * np.ones(4), orders=(2.0, 2.5))
    assert alt["chi2_per_dof"] > 1.0  # without the order 3/2 the same data do not fit
    assert gp.fit_orders(gaps[:2], offsets[:2], [1.0, 1.0])["chi2_per_dof"] is None
    with pytest.raises(gp.FoldedGapError, match="at least 2"):
        gp.fit_orders(gaps[:1], offsets[:1], [1.0])


def test_the_effective_f_is_reported_only_inside_the_family():
    lo = fd.continuum_t09_over_freefall(0.0)
    assert fd.family_note(lo + 1e-3) is None
    note = fd.family_note(lo - 2.17e-4)
    assert note.startswith("faster than f = 0 by 0.000217")
    assert "outside the f-family" in note
    assert fd.family_note(1.01).startswith("slower than f = 1")
    assert fd.effective_f(lo - 2.17e-4) is None


def test_the_finite_gap_block_from_synthetic_runs():
    f0 = fd.continuum_t09_over_freefall(0.0)
    cfg = {"gaps": [0.16, 0.08, 0.04, 0.02], "n_values": [100, 200, 400], "dt": 1e-4, "dt_check": 2e-4,
           "order_tolerance": 0.15, "resolved_fraction": 0.5}
    rows = [{"scheme": "rattle", "success": True, "N": n, "gap": g, "dt": 1e-4, "wall_time_s": 1.0,
             "t09_over_freefall": f0 - 0.2 * g**1.6 + 3.0 / n**2} for g in cfg["gaps"] for n in cfg["n_values"]]
    rows.append({**rows[-2], "dt": 2e-4, "t09_over_freefall": rows[-2]["t09_over_freefall"] + 1e-7})
    block, table = finite_gap(rows, cfg, f0, (200, 0.02))
    assert block["fit"]["p"] == pytest.approx(1.6, abs=1e-6)
    assert block["fit"]["a"] == pytest.approx(-0.2, rel=1e-5)
    assert block["order_agrees"] is True  # |1.6 - 1.5| <= 0.15
    assert block["dt_check"]["t09_difference"] == pytest.approx(1e-7, rel=1e-6)
    assert table["gap"] == [0.16, 0.08, 0.04, 0.02]
    assert all(e["f_effective"] is None and e["f_effective_note"].startswith("faster") for e in block["per_gap"])
    assert block["derived"]["rigid_fold_offset_worst"] < 1e-12
    assert block["derived"]["release_pull_check"]["relative_difference"] < 2e-3
    ratios = [gp.predicted_offset(g) / (-0.2 * g**1.6) for g in cfg["gaps"]]
    assert block["estimate_over_measured"] == pytest.approx([min(ratios), max(ratios)], rel=1e-5)
    assert block["order_excess"] == pytest.approx(0.1, abs=1e-6)
    assert block["fit_derived_orders"]["orders"] == [1.5, 2.0]
    assert block["leading_order_supported"] is True  # a gap^1.6 is nearer 3/2 and 2 than 2 and 5/2
    tight = finite_gap(rows, {**cfg, "order_tolerance": 0.05}, f0, (200, 0.02))[0]
    assert tight["order_agrees"] is False
    square = [{**r, "t09_over_freefall": f0 - 0.5 * r["gap"] ** 2 + 3.0 / r["N"] ** 2} for r in rows]
    block = finite_gap(square, cfg, f0, (200, 0.02))[0]
    assert block["fit"]["p"] == pytest.approx(2.0, abs=1e-6)
    assert block["leading_order_supported"] is False  # no term of order 3/2 in these data


@settings(max_examples=50, deadline=None)
@given(st.floats(min_value=1e-6, max_value=0.6))
def test_the_pull_is_positive_and_below_its_small_gap_form(gap):
    b0 = (1 - math.pi * gap / 2) / 2
    pull = gp.release_pull(gap)
    assert 0 < pull < gap / 2 / (b0 * math.sinh(math.pi))
    assert gp.predicted_offset(gap) < 0


@pytest.mark.parametrize(
    ("call", "words"),
    [(lambda: gp.release_pull(0.0), "gap"), (lambda: gp.release_pull(0.7), "no arms"),
     (lambda: gp.rigid_fold_t09_over_freefall(-0.1), "gap"), (lambda: gp.rigid_fold_t09_over_freefall(0.7), "no arms"),
     (lambda: gp.predicted_offset(float("nan")), "gap")],
)
def test_bad_gaps_are_named(call, words):
    with pytest.raises(gp.FoldedGapError, match=words):
        call()


def test_the_discrete_release_needs_steps_to_fit():
    with pytest.raises(fd.FoldedDiscreteError, match="t_fit"):
        fd.release_acceleration(20, 0.1, t_fit=5e-5, dt=1e-5)
    with pytest.raises(fd.FoldedDiscreteError, match="gap"):
        fd.release_acceleration(20, 0.0)
