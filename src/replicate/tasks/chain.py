"""Workflow tasks of the discrete chain: validation against exact answers, and the cost per step."""

from __future__ import annotations

import time

import numpy as np

from replicate.chain import validation
from replicate.infra.provenance import provenance, read_json, write_csv, write_json


def _table(rows: list[dict], drop=()) -> dict[str, list]:
    keys = [k for k in rows[0] if k not in drop]
    return {k: [r[k] for r in rows] for k in keys}


def _units(cols, **special):
    return {k: special.get(k, "1") for k in cols}


def _timed_prov(params: dict, start: float) -> dict:
    return provenance(params, time.perf_counter() - start)


# Each study is given its block of fidelities.<preset>.chain and the physical setting it reads
# (replicate.infra.config.JOB_PARAMS), in one dict.


def hanging(params: dict, by_n_csv, by_dt_csv, out_json) -> dict:
    """Hanging chain: mode frequencies against the continuum (in N) and the discrete modes (in dt)."""
    start = time.perf_counter()
    hang = validation.hanging_chain(params)
    prov = _timed_prov(params, start)
    t = _table(hang["by_n"])
    write_csv(by_n_csv, t, _units(t, omega_discrete="sqrt(g/L)", omega_continuum="sqrt(g/L)"), prov)
    t = _table(hang["by_dt"])
    units = _units(t, method="", dt="sqrt(L/g)", omega_sim="sqrt(g/L)", omega_discrete="sqrt(g/L)", wall_time_s="s")
    write_csv(by_dt_csv, t, units, prov)
    summary = {
        "order_in_n": hang["order_in_n"],
        "order_in_dt": hang["order_in_dt"],
        "finest_n_rel_error": {
            str(k + 1): [r["rel_error"] for r in hang["by_n"] if r["mode"] == k + 1][-1]
            for k in range(params["modes"])
        },
        "finest_dt_rel_error": {
            m: [r["rel_error"] for r in hang["by_dt"] if r["method"] == m][-1] for m in ("rattle", "moreau")
        },
        "length_error": max(r["length_error"] for r in hang["by_dt"]),
        "wall_time_s": time.perf_counter() - start,
    }
    write_json(out_json, summary, prov)
    return summary


def falling(params: dict, by_n_csv, by_dt_csv, force_csv, out_json) -> dict:
    """A vertical chain falling onto the floor: impulse, floor force over landed weight, free fall."""
    start = time.perf_counter()
    fall = validation.falling({**params, "fraction": params["falling_fraction"]})
    prov = _timed_prov(params, start)
    for path, rows in ((by_n_csv, fall["by_n"]), (by_dt_csv, fall["by_dt"])):
        t = _table(rows, drop=("force_ratio_series", "force_times"))
        write_csv(path, t, _units(t, dt="sqrt(L/g)", wall_time_s="s"), prov)
    series = fall["by_n"][-1]
    write_csv(
        force_csv,
        {"t": series["force_times"], "force_ratio": series["force_ratio_series"]},
        {"t": "sqrt(L/g)", "force_ratio": "1 (floor force / weight landed)"},
        prov,
    )
    rich = fall["force_ratio_richardson"]
    summary = {
        "order_in_n": fall["order_in_n"],
        "order_in_n_force_ratio": fall["order_in_n_force_ratio"],
        "order_in_dt": fall["order_in_dt"],
        "force_ratio_finest": fall["by_n"][-1]["force_ratio"],
        "force_ratio_extrapolated": rich["value"],
        "force_ratio_extrapolation_order": rich["order"],
        "force_ratio_extrapolation_error": rich["error_estimate"],
        "impulse_error_vs_discrete_max": max(r["impulse_error_vs_discrete"] for r in fall["by_n"] + fall["by_dt"]),
        "length_error": max(r["length_error"] for r in fall["by_n"] + fall["by_dt"]),
        "wall_time_s": time.perf_counter() - start,
    }
    write_json(out_json, summary, prov)
    return summary


def energy(params: dict, run_csv, by_dt_csv, out_json) -> dict:
    """The conservative (RATTLE) swinging chain: energy error and its order in dt."""
    start = time.perf_counter()
    en = validation.energy({**params, "angle_deg": params["swing_angle_deg"]})
    prov = _timed_prov(params, start)
    run = en["run"]
    write_csv(
        run_csv,
        {"t": run["t"], "rel_energy_error": run["rel_energy_error"]},
        {"t": "sqrt(L/g)", "rel_energy_error": "1"},
        prov,
    )
    t = _table(en["by_dt"])
    write_csv(by_dt_csv, t, _units(t, dt="sqrt(L/g)", wall_time_s="s"), prov)
    keys = ("n_links", "dt", "steps", "max_rel_energy_error", "drift", "length_error", "wall_time_s")
    summary = {k: run[k] for k in keys} | {"order_in_dt": en["order_in_dt"]}
    write_json(out_json, summary, prov)
    return summary


def heap(params: dict, by_n_csv, by_dt_csv, out_json) -> dict:
    """A chain lifted from a heap at constant speed, and one pulled straight along the floor."""
    start = time.perf_counter()
    dr = validation.driven(params)
    prov = _timed_prov(params, start)
    for path, rows in ((by_n_csv, dr["heap_by_n"]), (by_dt_csv, dr["heap_by_dt"])):
        t = _table(rows)
        write_csv(path, t, _units(t, dt="sqrt(L/g)", wall_time_s="s"), prov)
    summary = {
        "order_in_n": dr["order_in_n"],
        "order_in_dt": dr["order_in_dt"],
        "finest_n_rel_error": dr["heap_by_n"][-1]["impulse_rel_error"],
        "pulled": dr["pulled"],
        "length_error": max([r["length_error"] for r in dr["heap_by_n"] + dr["heap_by_dt"]]
                            + [dr["pulled"]["length_error"]]),
        "wall_time_s": time.perf_counter() - start,
    }
    write_json(out_json, summary, prov)
    return summary


def pickup(params: dict, by_dt_csv, energy_csv, out_json) -> dict:
    """A smooth pick-up from the floor: RATTLE with the floor's active set against Moreau-Jean,
    the free end's position (driven end) and the energy balance (end pulled by a constant force)."""
    start = time.perf_counter()
    pk = validation.pickup(params)
    prov = _timed_prov(params, start)
    t = _table(pk["by_dt"])
    write_csv(by_dt_csv, t, _units(t, dt="sqrt(L/g)", wall_time_s="s", tip="L", tip_error="L"), prov)
    t = _table(pk["energy_by_dt"])
    units = _units(t, method="", dt="sqrt(L/g)", wall_time_s="s", load="M g", max_energy_error="M g L")
    write_csv(energy_csv, t, units, prov)
    summary = {k: v for k, v in pk.items() if k not in ("by_dt", "energy_by_dt")}
    summary["length_error"] = max(r["length_error"] for r in pk["by_dt"] + pk["energy_by_dt"])
    summary["wall_time_s"] = time.perf_counter() - start
    write_json(out_json, summary, prov)
    return summary


def summarize(hanging_json, falling_json, energy_json, heap_json, pickup_json, out_json) -> dict:
    """The five validation studies in one summary (the headlines read it)."""
    parts = {"hanging": hanging_json, "falling": falling_json, "energy": energy_json, "driven": heap_json,
             "pickup": pickup_json}
    data = {name: read_json(path) for name, path in parts.items()}
    provs = {name: d.pop("provenance") for name, d in data.items()}
    summary = {
        **data,
        "worst_length_error": max(d["length_error"] for d in data.values()),
        "wall_time_s": sum(d["wall_time_s"] for d in data.values()),
    }
    write_json(out_json, summary, provenance({k: v["config"] for k, v in provs.items()}, summary["wall_time_s"]))
    return summary


def benchmark(p: dict, out_csv, out_json) -> dict:
    start = time.perf_counter()
    rows = []
    for floor in (False, True):
        for N in p["n_values"]:
            steps = max(200, int(p["link_steps"] // N))
            s = validation.cost_per_step(N, floor, steps, p["repeats"])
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
