"""Workflow task of the taut impact (:mod:`replicate.chain_scenes.taut_impact`): every run of its
sweep in one job (N at the fixed tension ratio and dt, dt at the fixed N, the tension ratio
sigma-/(mu c^2) at the fixed N and dt), one row per run, and what the sweep says of the tension
term of ``projection_momentum``."""

from __future__ import annotations

import time

from replicate.chain_scenes import taut_impact
from replicate.infra.provenance import provenance, write_csv, write_json
from replicate.numerics.refinement import study, sweep_of
from replicate.tasks.contacts import gate

COLUMNS = {
    "N": "1", "dt": "length/c", "tension_ratio": "1 (sigma-/(mu c^2) the floor load sets)", "records": "1",
    "speed": "c (|s0'|, one fit over the records)", "slack_fraction": "1 (records with sigma- <= slack_tension)",
    "kinked_fraction": "1 (records with a jump above kink_deg)",
    "taut_kinked_fraction": "1 (records both taut and kinked)",
    "sigma_over_mu_speed_squared": "1 (all records)",
    "force_over_predicted": "1 (all records, -(sigma- - mu s0'^2) sin theta)",
    "force_over_flux_term": "1 (all records, mu s0'^2 sin theta)",
    "taut_kinked_sigma_over_mu_speed_squared": "1", "taut_kinked_force_over_predicted": "1",
    "wall_time_s": "s",
}


def sweep(params: dict):
    """The runs: N at ``r_fixed`` and ``dt_fixed``, dt at ``n_fixed``, the tension ratio at both."""
    return sweep_of(params, tension_ratio=(tuple(params["tension_ratios"]), params["r_fixed"]))


def run_all(params: dict, out_csv, out_json) -> dict:
    """Every run of :func:`sweep`; the table and the summary (see the module)."""
    start = time.perf_counter()
    th = params["thresholds"]
    rows = []
    for run in sweep(params).runs():
        sc = taut_impact.Scene(**{**params["scene"], "tension_ratio": run["tension_ratio"]})
        r = taut_impact.run(sc, run["N"], run["dt"], record_dt=params["record_dt"],
                            max_halvings=params["max_halvings"])
        c = taut_impact.classify(r["series"], sc.t_measure, th["kink_deg"], th["slack_tension"])
        rows.append({**run, **{k: c[k] for k in ("records", "speed", "slack_fraction", "kinked_fraction",
                                                 "taut_kinked_fraction")},
                     **c["all"], **{f"taut_kinked_{k}": v for k, v in c["taut_kinked"].items()},
                     "wall_time_s": r["wall_time_s"]})
    wall = time.perf_counter() - start
    prov = provenance(params, wall)
    write_csv(out_csv, {k: [row[k] for row in rows] for k in COLUMNS}, COLUMNS, prov)
    out = summary(rows, params)
    out["wall_time_s"] = wall
    write_json(out_json, out, prov)
    return out


def summary(rows: list[dict], params: dict) -> dict:
    """The fraction of records both taut and kinked, studied in N and dt at ``r_fixed``, and by
    tension ratio; whether the tension term is tested (at least ``thresholds.taut_kinked_min`` of
    the records taut and kinked at the finest run) and, where it is, the reaction over the
    prediction there."""
    sw = sweep(params)

    def frac(r):
        return r["taut_kinked_fraction"]

    s = study(sw.along(rows, "N", frac), sw.along(rows, "dt", frac), gate=gate(params))
    finest = sw.along(rows, "N")[-1]
    by_r = sw.along(rows, "tension_ratio")
    tested = finest["taut_kinked_fraction"] >= params["thresholds"]["taut_kinked_min"]
    return {
        "finest": {"N": finest["N"], "dt": finest["dt"], "tension_ratio": finest["tension_ratio"]},
        "taut_kinked_fraction": {"finest": s.finest, "by_n": {str(r["N"]): frac(r) for r in sw.along(rows, "N")},
                                 "by_dt": {f"{r['dt']:g}": frac(r) for r in sw.along(rows, "dt")},
                                 "change_in_n": s.change_in_n, "change_in_dt": s.change_in_dt},
        "by_tension_ratio": {f"{r['tension_ratio']:g}": {k: r[k] for k in (
            "slack_fraction", "kinked_fraction", "taut_kinked_fraction", "taut_kinked_sigma_over_mu_speed_squared",
            "force_over_predicted")} for r in by_r},
        "taut_kinked_fraction_by_r": {f"{r['tension_ratio']:g}": r["taut_kinked_fraction"] for r in by_r},
        "taut_kinked_sigma_by_r": {f"{r['tension_ratio']:g}": r["taut_kinked_sigma_over_mu_speed_squared"]
                                   for r in by_r},
        "slack_fraction_finest": finest["slack_fraction"],
        "kinked_fraction_finest": finest["kinked_fraction"],
        "tension_term_tested": bool(tested),
        "taut_kinked_force_over_predicted": finest["taut_kinked_force_over_predicted"] if tested else None,
        "runs": len(rows),
    }
