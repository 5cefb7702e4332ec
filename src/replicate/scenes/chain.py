"""Workflow tasks of the discrete chain: validation against exact answers, and the cost per step."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..chain import validation as V
from ..provenance import provenance, write_csv, write_json


def _table(rows: list[dict], drop=()) -> dict[str, list]:
    keys = [k for k in rows[0] if k not in drop]
    return {k: [r[k] for r in rows] for k in keys}


def _units(cols, **special):
    return {k: special.get(k, "1") for k in cols}


def validate(p: dict, out_dir) -> dict:
    start = time.perf_counter()
    out = Path(out_dir)
    sub = {
        k: {kk[len(k) + 1 :]: vv for kk, vv in p.items() if kk.startswith(k + "_")}
        for k in ("hanging", "falling", "energy", "heap")
    }
    hang = V.hanging_chain({**sub["hanging"], "mode_amplitude": p["mode_amplitude"]})
    fall = V.falling({**sub["falling"], "fraction": p["falling_fraction"]})
    energy = V.energy({**sub["energy"], "angle_deg": p["swing_angle_deg"]})
    driven = V.driven({**sub["heap"], "lift_speed": p["lift_speed"], "pull_speed": p["pull_speed"]})
    prov = provenance(p, time.perf_counter() - start)
    write_csv(
        out / "hanging_by_n.csv",
        _table(hang["by_n"]),
        _units(_table(hang["by_n"]), omega_discrete="sqrt(g/L)", omega_continuum="sqrt(g/L)"),
        prov,
    )
    t = _table(hang["by_dt"])
    write_csv(
        out / "hanging_by_dt.csv",
        t,
        _units(
            t, method="", dt="sqrt(L/g)", omega_sim="sqrt(g/L)", omega_discrete="sqrt(g/L)", wall_time_s="s"
        ),
        prov,
    )
    for name, rows in (("falling_by_n", fall["by_n"]), ("falling_by_dt", fall["by_dt"])):
        t = _table(rows, drop=("force_ratio_series", "force_times"))
        write_csv(out / f"{name}.csv", t, _units(t, dt="sqrt(L/g)", wall_time_s="s"), prov)
    series = fall["by_n"][-1]
    write_csv(
        out / "falling_force.csv",
        {"t": series["force_times"], "force_ratio": series["force_ratio_series"]},
        {"t": "sqrt(L/g)", "force_ratio": "1 (floor force / weight landed)"},
        prov,
    )
    run = energy["run"]
    write_csv(
        out / "energy_run.csv",
        {"t": run["t"], "rel_energy_error": run["rel_energy_error"]},
        {"t": "sqrt(L/g)", "rel_energy_error": "1"},
        prov,
    )
    t = _table(energy["by_dt"])
    write_csv(out / "energy_by_dt.csv", t, _units(t, dt="sqrt(L/g)", wall_time_s="s"), prov)
    for name, rows in (("heap_by_n", driven["heap_by_n"]), ("heap_by_dt", driven["heap_by_dt"])):
        t = _table(rows)
        write_csv(out / f"{name}.csv", t, _units(t, dt="sqrt(L/g)", wall_time_s="s"), prov)
    worst_length = max(
        [r["length_error"] for r in hang["by_dt"]]
        + [r["length_error"] for r in fall["by_n"] + fall["by_dt"]]
        + [run["length_error"]]
        + [r["length_error"] for r in driven["heap_by_n"] + driven["heap_by_dt"]]
        + [driven["pulled"]["length_error"]]
    )
    summary = {
        "hanging": {
            "order_in_n": hang["order_in_n"],
            "order_in_dt": hang["order_in_dt"],
            "finest_n_rel_error": {
                str(k + 1): [r["rel_error"] for r in hang["by_n"] if r["mode"] == k + 1][-1]
                for k in range(sub["hanging"]["modes"])
            },
            "finest_dt_rel_error": {
                m: [r["rel_error"] for r in hang["by_dt"] if r["method"] == m][-1]
                for m in ("rattle", "moreau")
            },
        },
        "falling": {
            "order_in_n": fall["order_in_n"],
            "order_in_n_force_ratio": fall["order_in_n_force_ratio"],
            "order_in_dt": fall["order_in_dt"],
            "force_ratio_finest": fall["by_n"][-1]["force_ratio"],
            "force_ratio_extrapolated": fall["force_ratio_richardson"]["value"],
            "force_ratio_extrapolation_order": fall["force_ratio_richardson"]["order"],
            "force_ratio_extrapolation_error": fall["force_ratio_richardson"]["error_estimate"],
            "impulse_error_vs_discrete_max": max(
                r["impulse_error_vs_discrete"] for r in fall["by_n"] + fall["by_dt"]
            ),
        },
        "energy": {
            k: run[k]
            for k in (
                "n_links",
                "dt",
                "steps",
                "max_rel_energy_error",
                "drift",
                "length_error",
                "wall_time_s",
            )
        }
        | {"order_in_dt": energy["order_in_dt"]},
        "driven": {
            "order_in_n": driven["order_in_n"],
            "order_in_dt": driven["order_in_dt"],
            "finest_n_rel_error": driven["heap_by_n"][-1]["impulse_rel_error"],
            "pulled": driven["pulled"],
        },
        "worst_length_error": worst_length,
        "wall_time_s": time.perf_counter() - start,
    }
    write_json(out / "summary.json", summary, prov)
    return summary


def benchmark(p: dict, out_csv, out_json) -> dict:
    start = time.perf_counter()
    rows = []
    for floor in (False, True):
        for N in p["bench_n_values"]:
            steps = max(200, int(p["bench_link_steps"] // N))
            s = V.cost_per_step(N, floor, steps, p["bench_repeats"])
            rows.append(
                {
                    "n_links": N,
                    "floor": floor,
                    "steps": steps,
                    "s_per_step": s,
                    "ns_per_link_step": s / N * 1e9,
                }
            )
    prov = provenance(p, time.perf_counter() - start)
    cols = _table(rows)
    write_csv(
        out_csv,
        cols,
        {"n_links": "1", "floor": "", "steps": "1", "s_per_step": "s", "ns_per_link_step": "ns"},
        prov,
    )
    fits = {}
    for floor in (False, True):
        rs = [r for r in rows if r["floor"] == floor and r["n_links"] >= 100]
        fits["floor" if floor else "no_floor"] = float(
            np.polyfit(np.log([r["n_links"] for r in rs]), np.log([r["s_per_step"] for r in rs]), 1)[0]
        )
    at = {(r["n_links"], r["floor"]): r for r in rows}
    n1000 = at.get((1000, True))
    n10 = at.get((10, True))
    targets = {"floor_1000_ns_per_link_step_max": 200.0, "floor_10_us_per_step_max": 5.0}
    data = {
        "rows": rows,
        "cost_exponent": fits,
        "targets": targets,
        "floor_1000_ns_per_link_step": None if n1000 is None else n1000["ns_per_link_step"],
        "floor_10_us_per_step": None if n10 is None else n10["s_per_step"] * 1e6,
        "meets_targets": bool(
            n1000 and n10 and n1000["ns_per_link_step"] <= 200.0 and n10["s_per_step"] * 1e6 <= 5.0
        ),
        "linear": all(abs(v - 1.0) < 0.2 for v in fits.values()),
    }
    write_json(out_json, data, prov)
    return data
