"""The refinement study: a sweep's runs and series, Richardson and the measured order, the gate."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.numerics.refinement import (
    Gate,
    RefinementError,
    Series,
    Sweep,
    last_change,
    order,
    richardson,
    study,
    sweep_of,
)

GATE = Gate(order_min=0.3, order_max=10.0, error_fraction=0.5)
FAST = settings(max_examples=80, deadline=None)


@FAST
@given(
    limit=st.one_of(st.floats(-10, -1), st.floats(1, 10)),  # the gate reads the error against the value
    scale=st.floats(0.1, 10),
    sign=st.sampled_from([-1.0, 1.0]),
    p=st.floats(0.5, 3.0),
    ratio=st.sampled_from([1.5, 2.0, 3.0]),
    n0=st.integers(10, 1000),
    count=st.integers(3, 5),
)
def test_a_geometric_series_gives_back_its_order_and_limit(limit, scale, sign, p, ratio, n0, count):
    ns = [n0 * ratio**k for k in range(count)]
    values = [limit + sign * scale * (n / n0) ** -p for n in ns]
    s = study(Series("N", ns, values), gate=GATE)
    tol = 1e-6 * (1 + abs(limit))
    assert s.order == pytest.approx(p, rel=1e-5)
    assert s.extrapolated == pytest.approx(limit, abs=tol)
    assert s.reason is None
    assert s.richardson["value"] == s.extrapolated
    assert s.change_in_n == pytest.approx(abs(values[-1] - values[-2]), rel=1e-12)
    # with four values the estimate is the extrapolate's own change: roundoff, for an exact series
    assert s.error_estimate <= (tol if count >= 4 else s.change_in_n * (1 + 1e-12))
    # the errors against the limit converge at order -p in N, and at p in a step 1/N
    errs = [abs(v - limit) for v in values]
    assert order(ns, errs) == pytest.approx(-p, abs=1e-6)
    assert order([1 / n for n in ns], errs) == pytest.approx(p, abs=1e-6)


@FAST
@given(p=st.floats(0.5, 3.0), scale=st.floats(0.1, 10), limit=st.floats(-10, 10))
def test_a_dt_series_is_extrapolated_as_its_step_falls(p, scale, limit):
    dts = [4e-3, 2e-3, 1e-3, 5e-4]
    values = [limit + scale * (dt / 4e-3) ** p for dt in dts]
    r = richardson(dts, values)
    assert r["order"] == pytest.approx(p, rel=1e-5)
    assert r["value"] == pytest.approx(limit, abs=1e-6 * (1 + abs(limit)))


@FAST
@given(
    base=st.floats(-10, 10),
    amp=st.floats(0.01, 10),
    growth=st.floats(1.0, 4.0),
    count=st.integers(3, 6),
)
def test_a_non_convergent_series_gives_no_order_and_a_finite_change(base, amp, growth, count):
    ns = [100 * 2**k for k in range(count)]
    oscillating = [base + amp * (-1) ** k for k in range(count)]  # changes of alternating sign
    diverging = [base + amp * growth**k for k in range(count)]  # changes that grow (or stay)
    for values in (oscillating, diverging):
        s = study(Series("N", ns, values), Series("dt", [1e-3, 5e-4], [values[0], values[1]]), gate=GATE)
        assert s.order is None
        assert s.extrapolated is None
        assert s.richardson is None
        assert isinstance(s.reason, str)
        assert s.reason
        assert math.isfinite(s.change_in_n)
        assert s.change_in_n == pytest.approx(abs(values[-1] - values[-2]))
        assert s.change_in_dt == pytest.approx(abs(values[1] - values[0]))
        assert s.error_estimate == max(s.change_in_n, s.change_in_dt)


def test_the_gate_decides_where_richardson_alone_would_report():
    ns = [100, 200, 400, 800]
    slow = [1 + 0.5 * n**-0.1 for n in ns]  # order 0.1: Richardson extrapolates, the gate refuses
    assert richardson(ns, slow)["order"] == pytest.approx(0.1, rel=1e-6)
    gated = study(Series("N", ns, slow), gate=GATE)
    assert gated.extrapolated is None
    assert "order 0.1" in gated.reason
    ungated = study(Series("N", ns, slow), gate=None)
    assert ungated.order == pytest.approx(0.1, rel=1e-6)
    # a series the old hand-written check refused as not geometric, and a short one
    assert study(Series("N", [450, 900, 1800, 3600], [20.2, 29.7, 32.5, 35.3]), gate=GATE).richardson is None
    short = study(Series("N", [100, 200], [1.0, 1.1]), gate=GATE)
    assert short.richardson is None
    assert short.reason == "fewer than three values"
    missing = study(Series("N", [100, 200, 400], [1.0, None, 1.2]), gate=GATE)
    assert missing.reason == "a value is missing"
    assert missing.change_in_n is None
    assert study(Series("N", [100, 200, 300], [1.0, 1.1, 1.15]), gate=GATE).reason.startswith("the refinement ratio")


def test_last_change_and_order_where_there_is_none():
    assert last_change([1.0, 1.5, 1.25]) == 0.25
    assert last_change([1.0]) is None
    assert last_change([1.0, None]) is None
    assert order([10, 20, 40], [1e-2, 0.0, 1e-4]) is None  # an exact answer: no order
    assert order([10, 20], [1e-2, 1e-3]) is None  # a single pair
    # a pre-asymptotic coarse point is left out, and scattered local orders give none
    assert order([10, 20, 40, 80], [1.0, 2.5e-2, 6.25e-3, 1.5625e-3]) == pytest.approx(-2.0, abs=1e-9)
    assert order([10, 20, 40, 80], [1e-1, 1e-3, 5e-4, 1e-6]) is None


def test_a_contact_sweep_holds_its_two_series_once():
    sweep = sweep_of({"n_values": [450, 900, 1800], "dt_values": [1e-3, 5e-4, 2.5e-4], "n_fixed": 900,
                      "dt_fixed": 2.5e-4})
    runs = sweep.runs()
    assert len(runs) == 3 + 3 - 1
    assert [(r["N"], r["dt"]) for r in runs] == [(900, 1e-3), (900, 5e-4), (450, 2.5e-4), (900, 2.5e-4),
                                                 (1800, 2.5e-4)]
    assert [r["N"] for r in sweep.series("N")] == [450, 900, 1800]
    assert [r["dt"] for r in sweep.series("dt")] == [1e-3, 5e-4, 2.5e-4]
    records = [{**r, "value": 10.0 * r["N"] + r["dt"]} for r in reversed(runs)]
    s = sweep.along(records, "dt", lambda r: r["value"])
    assert s.at == (1e-3, 5e-4, 2.5e-4)
    assert s.values == (9000.001, 9000.0005, 9000.00025)
    with pytest.raises(RefinementError, match="no run at"):
        sweep.along(records[1:], "N")


def test_a_third_axis_is_one_more_key():
    p = {"n_values": [450, 900, 1800], "dt_values": [1e-3, 5e-4], "n_fixed": 900, "dt_fixed": 5e-4}
    sweep = sweep_of(p, t_withdraw=([1.0, 1.5, 2.0], 1.5))
    assert len(sweep.runs()) == 3 + 2 + 3 - 2  # the fixed point lies on all three series
    assert {(r["N"], r["dt"]) for r in sweep.series("t_withdraw")} == {(900, 5e-4)}
    assert [r["t_withdraw"] for r in sweep.series("N")] == [1.5, 1.5, 1.5]


def test_crossed_axes_repeat_a_series():
    sweep = Sweep({"N": [50, 100, 200], "dt": [4e-4, 2e-4, 1e-4], "gap": [0.02, 0.01], "scheme": ["moreau", "rattle"]},
                  {"N": 100, "dt": 1e-4, "gap": 0.01}, across={"N": ["gap"]})
    runs = sweep.runs()
    assert len(runs) == (3 * 2 + 3 - 1) * 2  # the N series at both gaps, the dt series at one; each scheme
    assert [r["N"] for r in sweep.series("N", gap=0.02, scheme="rattle")] == [50, 100, 200]
    with pytest.raises(RefinementError, match="no dt series"):
        sweep.series("dt", gap=0.02, scheme="rattle")
    with pytest.raises(RefinementError, match="scheme"):
        sweep.series("N")


BAD_SERIES = [
    (lambda: Series("N", [100, 200, 400], [1.0, math.nan, 1.2]), "values[1]"),
    (lambda: Series("N", [100, 200, 400], [1.0, 1.1]), "values has 2"),
    (lambda: Series("N", [100, 400, 200], [1.0, 1.1, 1.2]), "at ="),
    (lambda: Series("N", [100, -200, 400], [1.0, 1.1, 1.2]), "at[1]"),
    (lambda: Series("", [100, 200], [1.0, 1.1]), "axis"),
    (lambda: Series("N", [100, 200], [1.0, "1.1"]), "values[1]"),
    (lambda: order([10, 20, 40], [1e-2, 1e-3]), "errs has 2"),
    (lambda: order([10, 10, 40], [1e-2, 1e-3, 1e-4]), "xs ="),
    (lambda: order([10, math.inf, 40], [1e-2, 1e-3, 1e-4]), "xs[1]"),
    (lambda: Gate(order_min=2.0, order_max=1.0, error_fraction=0.5), "order_min"),
    (lambda: Gate(order_min=0.3, order_max=10.0, error_fraction=-1.0), "error_fraction"),
    (lambda: Gate(order_min=True, order_max=10.0, error_fraction=0.5), "order_min"),
    (lambda: study(Series("N", [1, 2, 4], [1.0, 1.5, 1.75]), Series("N", [1, 2], [1.0, 1.5]), gate=GATE), "axis"),
    (lambda: study([1.0, 1.5, 1.75], gate=GATE), "series 0"),
    (lambda: study(Series("N", [1, 2, 4], [1.0, 1.5, 1.75]), gate=0.5), "gate"),
    (lambda: Sweep({}, {"N": 1}), "axes"),
    (lambda: Sweep({"N": [1, 1, 2]}, {"N": 1}), "axes['N']"),
    (lambda: Sweep({"N": "abc"}, {"N": "a"}), "axes['N']"),
    (lambda: Sweep({"N": [1, 2]}, {"dt": 1e-3}), "fixed"),
    (lambda: Sweep({"N": [1, 2], "gap": [0.1]}, {"N": 1}, across={"gap": ["N"]}), "across['gap']"),
    (lambda: Sweep({"N": [1, 2]}, {"N": 1}).series("dt"), "axis = 'dt'"),
    (lambda: Sweep({"N": [1, 2]}, {"N": 1}).series("N", dt=1e-3), "at names"),
    (lambda: sweep_of({"n_values": [1, 2], "n_fixed": 1}), "dt_values"),
    (lambda: sweep_of({"n_values": [1, 2], "n_fixed": 1, "dt_values": [1.0], "dt_fixed": 1.0}, gap=[0.1]), "gap"),
]


@pytest.mark.parametrize(("call", "named"), BAD_SERIES)
def test_bad_inputs_raise_the_modules_error_naming_the_argument(call, named):
    with pytest.raises(RefinementError) as err:
        call()
    assert named in str(err.value)


@FAST
@given(values=st.lists(st.one_of(st.none(), st.floats(-1e6, 1e6)), min_size=3, max_size=6))
def test_any_finite_series_gives_a_study_of_finite_numbers_or_none(values):
    ns = [10 * 2**k for k in range(len(values))]
    s = study(Series("N", ns, values), gate=GATE)
    for x in (s.extrapolated, s.order, s.extrapolation_error, s.change_in_n, s.error_estimate):
        assert x is None or math.isfinite(x)
    assert (s.extrapolated is None) == (s.reason is not None)
