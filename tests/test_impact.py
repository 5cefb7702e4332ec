"""The bubble's impact point read record by record (replicate.tasks.impact): the split of a
window's records into kinked and not, the call of a transition from smooth to kinked, the force
ratio's study in dt and N, and the claims with their controls."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.infra.provenance import read_csv, read_json, write_csv, write_json
from replicate.reporting import claims as cl
from replicate.tasks import impact


def test_record_split_of_a_bimodal_window():
    t = np.arange(10) * 0.1
    jump = np.array([0.5, 31.0, 1.0, 0.0, 35.0, np.nan, 2.0, 0.5, 1.5, 99.0])
    s = impact.record_split(t, jump, (0.0, 0.85), 15.0)  # the last record lies outside
    assert s["records"] == 8
    assert s["kinked_fraction"] == pytest.approx(2 / 8)
    assert s["kinked_mean_deg"] == pytest.approx(33.0)
    assert s["rest_mean_deg"] == pytest.approx(5.5 / 6)
    assert s["mean_deg"] == pytest.approx(71.5 / 8)  # the mean describes neither mode
    assert impact.record_split(t, np.zeros(10), (0.0, 1.0), 15.0)["kinked_mean_deg"] is None
    with pytest.raises(impact.ImpactError, match="no record"):
        impact.record_split(t, jump, (2.0, 3.0), 15.0)
    with pytest.raises(impact.ImpactError, match="one length"):
        impact.record_split(t, jump[:3], (0.0, 1.0), 15.0)


@given(st.lists(st.floats(0.0, 90.0), min_size=1, max_size=40), st.floats(1.0, 80.0))
def test_record_split_fractions_and_means_are_consistent(jumps, kink):
    t = np.arange(len(jumps), dtype=float)
    s = impact.record_split(t, jumps, (0.0, float(len(jumps))), kink)
    k = s["kinked_fraction"]
    assert 0.0 <= k <= 1.0
    parts = (k * (s["kinked_mean_deg"] or 0.0) + (1 - k) * (s["rest_mean_deg"] or 0.0))
    assert parts == pytest.approx(s["mean_deg"], rel=1e-9, abs=1e-9)


@pytest.mark.parametrize(("before", "after", "call"), [
    ([0.3, 0.2, 0.1], 0.97, cl.REPRODUCED),
    ([0.1, 0.2], 1.0, cl.PARTLY),  # rising with N: not smooth
    ([0.5, 0.4], 1.0, cl.PARTLY),  # too many kinked before
    ([0.1, 0.05], 0.5, cl.NOT),  # not kinked after
])
def test_transition_call(before, after, call):
    assert impact.transition_call(before, after, 0.25, 0.9)["call"] == call


PARAMS = {"thresholds": {"kink_deg": 15.0, "force_rel_tolerance": 0.3},
          "scene": {"blade_window": [0.0, 1.0], "free_window": [2.0, 3.0]},
          "n_values": [100, 200], "n_fixed": 100, "dt_fixed": 2e-3, "dt_values": [4e-3, 2e-3],
          "impact": {"n": 200, "dt_values": [4e-3, 2e-3, 1e-3],
                     "thresholds": {"smooth_fraction": 0.25, "kinked_fraction": 0.9}},
          "refinement": {"order_min": 0.3, "order_max": 10.0, "error_fraction": 0.5}, "taut_kinked_min": 0.5}


def _taut(tmp_path, fraction=0.03, ratio=None):
    p = tmp_path / "taut.json"
    t = {"finest": {"N": 800}, "taut_kinked_fraction": {"finest": fraction, "by_n": {"800": fraction}},
         "by_tension_ratio": {}, "slack_fraction_finest": 0.4, "kinked_fraction_finest": 0.43,
         "tension_term_tested": fraction >= 0.5, "taut_kinked_force_over_predicted": ratio}
    write_json(p, t, {"created_utc": "2026-01-01T00:00:00+00:00"})
    return p


def _run(n, dt, ratio, sigma=0.0, jump_deg=60.0, force=0.4):
    free = {"impact_force_over_predicted": ratio, "impact_force": force, "impact_force_predicted": force / ratio,
            "impact_sigma": sigma, "impact_speed": 0.7, "impact_jump_deg": jump_deg, "impact_slack_fraction": 1.0}
    return {"N": n, "dt": dt, "phases": {"free": free, "blade": dict(free)}, "cost": {"wall_time_s": 1.0}}


def _files(tmp_path, ratios, blade_kinked):
    """Runs and series of the sweep: N 100, 200 at dt 2e-3; dt 4e-3, 2e-3, 1e-3 at N 200."""
    runs, series = [], []
    for (n, dt), ratio in ratios.items():
        p = tmp_path / f"N{n}_dt{dt:g}.json"
        write_json(p, _run(n, dt, ratio), {"created_utc": "2026-01-01T00:00:00+00:00"})
        t = np.linspace(0.0, 3.0, 31)
        blade = np.where(np.arange(31) < round(blade_kinked[n] * 11), 30.0, 1.0)
        jump = np.where(t <= 1.0, blade, 60.0)
        c = tmp_path / f"N{n}_dt{dt:g}_series.csv"
        write_csv(c, {"t": t, "impact_jump_deg": jump}, {"t": "c/g", "impact_jump_deg": "deg"}, {"N": n, "dt": dt})
        runs.append(p)
        series.append(c)
    return runs, series


def test_summary_reads_the_records_and_the_force_in_dt(tmp_path):
    ratios = {(100, 2e-3): 1.1, (200, 4e-3): 0.9, (200, 2e-3): 1.05, (200, 1e-3): 1.02}
    runs, series = _files(tmp_path, ratios, {100: 0.3, 200: 0.1})
    out = impact.summarize(runs, series, PARAMS, tmp_path / "records.csv", tmp_path / "summary.json",
                           _taut(tmp_path, 0.9, 1.05))
    f = out["force"]
    assert (f["N"], f["dt"], f["finest"]) == (200, 1e-3, 1.02)
    assert f["by_dt"] == {"0.004": 0.9, "0.002": 1.05, "0.001": 1.02}
    assert f["change_in_dt"] == pytest.approx(0.03)
    assert f["change_in_n"] == pytest.approx(0.05)
    c = out["claims"]
    assert c["impact-force"]["call"] == cl.REPRODUCED
    # the control drops the momentum flux: -sigma- sin(theta) = 0 is no prediction of a push
    assert c["impact-force"]["control"]["call"] == cl.NOT
    assert c["bubble-impact"]["measured"]["blade"]["kinked_fraction"] == pytest.approx(
        {"100": 3 / 11, "200": 1 / 11})
    assert c["bubble-impact"]["call"] == cl.REPRODUCED
    assert c["bubble-impact"]["control"]["call"] == cl.NOT
    cols, _units, _prov = read_csv(tmp_path / "records.csv")
    assert len(cols["N"]) == 2 * len(ratios)
    assert read_json(tmp_path / "summary.json")["claims"] == c


def test_an_unconverged_force_ratio_is_partly(tmp_path):
    """Within the tolerance at the finest dt but changing by more than it over the last halving."""
    ratios = {(100, 2e-3): 1.0, (200, 4e-3): 0.5, (200, 2e-3): 0.6, (200, 1e-3): 1.0}
    runs, series = _files(tmp_path, ratios, {100: 0.3, 200: 0.1})
    out = impact.summarize(runs, series, PARAMS, tmp_path / "r.csv", tmp_path / "s.json", _taut(tmp_path, 0.9, 1.05))
    assert out["force"]["change_in_dt"] == pytest.approx(0.4)
    assert out["claims"]["impact-force"]["call"] == cl.PARTLY


def test_an_untested_tension_term_is_partly(tmp_path):
    """The bubble's flux term converged, but the taut impact's kinked records are slack: partly."""
    ratios = {(100, 2e-3): 1.1, (200, 4e-3): 0.9, (200, 2e-3): 1.05, (200, 1e-3): 1.02}
    runs, series = _files(tmp_path, ratios, {100: 0.3, 200: 0.1})
    out = impact.summarize(runs, series, PARAMS, tmp_path / "r.csv", tmp_path / "s.json", _taut(tmp_path))
    c = out["claims"]["impact-force"]
    assert c["call"] == cl.PARTLY
    assert c["measured"]["taut"]["tension_term_tested"] is False
    assert c["control"]["call"] == cl.NOT  # the flux dropped: differs from partly


def test_the_flux_free_control_would_pass_a_taut_impact():
    """The control can pass: where sigma- sin(theta) alone accounts for the reaction it is reproduced."""
    phase = {"impact_sigma": 0.5, "impact_jump_deg": -30.0, "impact_force": 0.25}
    assert impact._flux_free(phase) == pytest.approx(0.25 / (0.5 * math.sin(math.radians(30.0))))
    assert impact._flux_free({**phase, "impact_jump_deg": 30.0}) is None
