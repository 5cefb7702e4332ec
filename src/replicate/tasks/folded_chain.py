"""Workflow tasks of appendix B: one solve per f, the summary, the speed/accuracy study and the
benchmark of the default route.  All numbers are computed here and only read downstream."""

from __future__ import annotations

import math
import statistics
import time
from pathlib import Path

import mpmath as mp
import numpy as np

from replicate.continuum import folded_chain
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.reporting import claims as cl

CROSS_CHECK_ROUTE = "regularized:DOP853"
CROSS_CHECK_RTOL = 1e-12


def _speed_exponent(res) -> float:
    """Log-log slope of the tip speed against the falling length over the last decades."""
    y, v = res.falling_length / res.length, res.tip_speed
    m = (y < 1e-4) & (y > 0)
    if m.sum() < 3:
        m = np.argsort(y)[:10]
    return float(np.polyfit(np.log(y[m]), np.log(v[m]), 1)[0])


def solve_one(f: float, params: dict, history_csv: str | Path, summary_json: str | Path) -> dict:
    """Solve for one f, check it against every exact or independent answer, write both files."""
    f = folded_chain.check_f(f)
    phys = {k: params[k] for k in ("length", "gravity", "mass_per_length")}
    res = folded_chain.solve(
        f,
        **phys,
        route=params["route"],
        n_output=params["n_output"],
        n_end=params["n_end"],
        y_min=params["y_min"],
    )
    t_check = time.perf_counter()
    dps = params["reference_dps"]
    T_beta = folded_chain.fall_time_beta_mp(f, dps)
    T_quad = folded_chain.fall_time_quadrature(f, dps)
    scale = math.sqrt(phys["length"] / phys["gravity"])
    T = res.fall_time / scale
    ode = folded_chain.solve(
        f,
        **phys,
        route=CROSS_CHECK_ROUTE,
        rtol=CROSS_CHECK_RTOL,
        atol=CROSS_CHECK_RTOL * 1e-3,
        n_output=params["n_output"],
        n_end=params["n_end"],
        y_min=params["y_min"],
    )
    row = {
        "f": f,
        "route": res.route,
        "fall_time": T,
        "fall_time_exact": mp.nstr(T_beta, 20),
        "fall_time_rel_error": float(abs(mp.mpf(T) - T_beta) / T_beta),
        "fall_time_quadrature_rel_error": float(abs(T_quad - T_beta) / T_beta),
        "fall_time_freefall_ratio": T / math.sqrt(2.0),
        "history_error": folded_chain.history_error(res),
        "ode_route": CROSS_CHECK_ROUTE,
        "ode_fall_time_rel_error": float(abs(mp.mpf(ode.fall_time / scale) - T_beta) / T_beta),
        "ode_history_error": folded_chain.history_error(ode),
        "calkin_march_error": folded_chain.calkin_march_error(res) if f == 0.0 else None,
        "free_fall_error": folded_chain.free_fall_error(res) if f == 1.0 else None,
        "energy_residual_max": res.energy_residual_max,
        "energy_budget_residual_max": res.energy_budget_residual_max,
        "speed_exponent": _speed_exponent(res),
        "speed_exponent_exact": (f - 1.0) / 2.0,
        "dissipated_total_over_initial_pe_drop": float(
            -res.dissipated_energy[-1]
            / (0.25 * phys["mass_per_length"] * phys["gravity"] * phys["length"] ** 2)
        ),
        "support_force_over_weight_last": float(
            res.support_force[-1] / (phys["mass_per_length"] * phys["gravity"] * phys["length"])
        ),
        "falling_length_last": float(res.falling_length[-1] / phys["length"]),
        "n_output": int(res.t.size),
        "wall_time_s": res.wall_time_s,
        "check_wall_time_s": time.perf_counter() - t_check,
    }
    prov = provenance(params, res.wall_time_s, f=f)
    weight = phys["mass_per_length"] * phys["gravity"] * phys["length"]
    columns = {k: res[k] for k in folded_chain.UNITS}
    columns["support_force_over_weight"] = res.support_force / weight
    units = dict(folded_chain.UNITS, support_force_over_weight="1")
    write_csv(history_csv, columns, units, prov)
    write_json(summary_json, {"summary": row}, prov)
    return row


SUMMARY_UNITS = {
    "f": "1",
    "route": "",
    "fall_time": "sqrt(l/g)",
    "fall_time_exact": "sqrt(l/g)",
    "fall_time_rel_error": "1",
    "fall_time_quadrature_rel_error": "1",
    "fall_time_freefall_ratio": "1",
    "history_error": "1",
    "ode_route": "",
    "ode_fall_time_rel_error": "1",
    "ode_history_error": "1",
    "calkin_march_error": "1",
    "free_fall_error": "1",
    "energy_residual_max": "1",
    "energy_budget_residual_max": "1",
    "speed_exponent": "1",
    "speed_exponent_exact": "1",
    "dissipated_total_over_initial_pe_drop": "1",
    "support_force_over_weight_last": "1",
    "falling_length_last": "l",
    "n_output": "1",
    "wall_time_s": "s",
    "check_wall_time_s": "s",
}


def summarize(inputs: list[str | Path], params: dict, out_csv: str | Path, curve_csv: str | Path,
              claims_json: str | Path, claim_thresholds: dict) -> list[dict]:
    """Collect the per-f summaries into one tidy table, one row per f; the closed-form fall
    time on a fine grid of f (:func:`fall_time_curve`); and the claims they measure
    (``claim_thresholds``: config ``claims.folded_chain``)."""
    rows = sorted((read_json(p)["summary"] for p in inputs), key=lambda r: r["f"])
    columns = {k: [r[k] for r in rows] for k in SUMMARY_UNITS}
    wall = sum(r["wall_time_s"] for r in rows)
    prov = provenance(params, wall)
    write_csv(out_csv, columns, SUMMARY_UNITS, prov)
    fall_time_curve(params, curve_csv)
    blocks = claims(rows, params["reference_dps"], claim_thresholds, cl.relative(inputs, claims_json))
    write_json(claims_json, {"claims": blocks}, prov)
    return rows


def claims(rows: list[dict], reference_dps: int, th: dict, inputs: list[str]) -> dict:
    """The claims of appendix B that the per-f rows measure, each with its control (the same test
    on the other end of the f-family)."""
    by_f = {r["f"]: r for r in rows}
    for f in (0.0, 1.0):
        if f not in by_f:
            raise ValueError(f"folded_chain.f_values must hold f = {f:g}: a claim of appendix B reads it")
    f0, f1 = by_f[0.0], by_f[1.0]
    err, t_err = th["error_max"], th["fall_time_error_max"]
    key, t_key = {"claims.folded_chain.error_max": err}, {"claims.folded_chain.fall_time_error_max": t_err}
    cm_time, ff_time = float(f0["fall_time_exact"]), math.sqrt(2.0)  # sqrt(l/4g) B(3/4, 1/2), sqrt(2 l/g)
    out = {}
    cm_off = abs(f1["fall_time"] / cm_time - 1.0)
    out["calkin-march"] = cl.entry(
        {"error": f0["calkin_march_error"], "fall_time": f0["fall_time"],
         "fall_time_freefall_ratio": f0["fall_time_freefall_ratio"]},
        key, cl.verdict(f0["calkin_march_error"] < err),
        cl.control("f = 1: the Calkin-March fall time against the fall at f = 1",
                   {"fall_time": f1["fall_time"], "calkin_march_fall_time": cm_time, "rel_error": cm_off},
                   cl.verdict(cm_off < err)), inputs)
    ff_off = abs(f0["fall_time"] / ff_time - 1.0)
    out["free-fall"] = cl.entry(
        {"error": f1["free_fall_error"], "fall_time": f1["fall_time"]},
        key, cl.verdict(f1["free_fall_error"] < err),
        cl.control("f = 0: the free-fall time sqrt(2 l/g) against the fall at f = 0",
                   {"fall_time": f0["fall_time"], "free_fall_time": ff_time, "rel_error": ff_off},
                   cl.verdict(ff_off < err)), inputs)
    e = max(r["fall_time_rel_error"] for r in rows)
    q = max(r["fall_time_quadrature_rel_error"] for r in rows)
    o = max(r["ode_fall_time_rel_error"] for r in rows)
    # control: the f-dependence removed, every f's solved fall time against the f = 0 reference
    off = max(abs(r["fall_time"] / cm_time - 1.0) for r in rows)
    out["fall-time"] = cl.entry(
        {"n_f": len(rows), "rel_error_max": e, "quadrature_rel_error_max": q, "ode_rel_error_max": o,
         "reference_dps": reference_dps},
        t_key, cl.verdict(max(e, o) < t_err),
        cl.control("the f-dependence removed: every f's fall time against the f = 0 (Calkin-March) reference",
                   {"rel_error_max": off, "calkin_march_fall_time": cm_time}, cl.verdict(off < t_err)), inputs)
    r_max = max(r["energy_residual_max"] for r in rows)
    b_max = max(r["energy_budget_residual_max"] for r in rows)
    lossy = max(rows, key=lambda r: r["f"])
    lost = lossy["dissipated_total_over_initial_pe_drop"]
    out["energy-balance"] = cl.entry(
        {"residual_max": r_max, "budget_residual_max": b_max}, key, cl.verdict(max(r_max, b_max) < err),
        cl.control(f"the fold's dissipation E left out of the budget, f = {lossy['f']:g}",
                   {"f": lossy["f"], "budget_residual": lost}, cl.verdict(lost < err)), inputs)
    return out


# ------------------------------------------------------------------------------------------
def _timed(fn, repeats: int):
    best, out = math.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return out, best


def pareto(params: dict, tolerances: dict[str, float], out_csv: str | Path, out_json: str | Path) -> dict:
    """Error against wall time for every route, method and tolerance (and the default route);
    and, for each fidelity's tolerance, the cheapest route that meets it."""
    start = time.perf_counter()
    n_output, n_end, y_min = params["n_output"], params["n_end"], params["y_min"]
    configs = [("first-integral", None)]
    for kind in ("ivp", "regularized"):
        for m in params["pareto"]["methods"]:
            configs += [(f"{kind}:{m}", r) for r in params["pareto"]["rtols"]]
    rows = []
    for route, rtol in configs:
        for f in params["pareto"]["f_values"]:
            kw = {} if rtol is None else {"rtol": rtol, "atol": rtol * 1e-3}
            T = folded_chain.fall_time_exact(f)
            try:
                res, wall = _timed(
                    lambda f=f, kw=kw, route=route: folded_chain.solve(
                        f, route=route, n_output=n_output, n_end=n_end, y_min=y_min, **kw
                    ),
                    params["pareto"]["repeats"],
                )
                err_T = abs(res.fall_time - T) / T
                err_h = folded_chain.history_error(res)
                ok, msg, nfev = True, "", res.nfev
            except folded_chain.FoldedChainError as exc:
                wall, err_T, err_h, ok, msg, nfev = None, None, None, False, str(exc), 0
            rows.append(
                {
                    "route": route,
                    "kind": route.split(":")[0],
                    "method": route.split(":")[-1],
                    "rtol": rtol,
                    "f": f,
                    "fall_time_rel_error": err_T,
                    "history_error": err_h,
                    "error": None if not ok else max(err_T, err_h),
                    "wall_time_s": wall,
                    "nfev": nfev,
                    "success": ok,
                    "message": msg,
                    "is_default": route == params["route"],
                }
            )
    units = {k: "1" for k in rows[0]}
    units.update(route="", kind="", method="", message="", wall_time_s="s")
    prov = provenance(params, time.perf_counter() - start)
    write_csv(out_csv, {k: [r[k] for r in rows] for k in rows[0]}, units, prov)
    choice = {name: choose_route(rows, tol) for name, tol in tolerances.items()}
    data = {
        "tolerances": tolerances,
        "cheapest_route_per_fidelity": choice,
        "choices": [
            {"fidelity": name, "tolerance": tolerances[name], "route": "none meets it", "error": None,
             "wall_time_ms": None}
            if c is None
            else {"fidelity": name, "tolerance": tolerances[name],
                  "route": c["route"] + (f" rtol={c['rtol']:g}" if c["rtol"] else ""), "error": c["error"],
                  "wall_time_ms": 1e3 * c["wall_time_s"]}
            for name, c in choice.items()
        ],
        "default_route": params["route"],
        "default_is_cheapest": all(c is not None and c["route"] == params["route"] for c in choice.values()),
    }
    write_json(out_json, data, prov)
    return data


def choose_route(rows: list[dict], tolerance: float) -> dict | None:
    """The cheapest (route, rtol) whose worst error over the f values meets ``tolerance``."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault((r["route"], r["rtol"]), []).append(r)
    best = None
    for (route, rtol), rs in groups.items():
        if not all(r["success"] for r in rs):
            continue
        err = max(r["error"] for r in rs)
        cost = statistics.fmean(r["wall_time_s"] for r in rs)
        if err <= tolerance and (best is None or cost < best["wall_time_s"]):
            best = {"route": route, "rtol": rtol, "error": err, "wall_time_s": cost}
    return best


def benchmark(params: dict, out_json: str | Path) -> dict:
    """Time the default route on the full history (>= 1000 outputs) and record the figures."""
    n = max(1000, params["n_output"])
    figures = []
    for f in params["pareto"]["f_values"]:
        folded_chain.solve(f, route=params["route"], n_output=n)  # warm caches
        times = []
        for _ in range(params["benchmark"]["repeats"]):
            t0 = time.perf_counter()
            res = folded_chain.solve(f, route=params["route"], n_output=n)
            times.append(time.perf_counter() - t0)
        figures.append(
            {
                "f": f,
                "n_output": int(res.t.size),
                "best_s": min(times),
                "median_s": statistics.median(times),
                "history_error": folded_chain.history_error(res),
            }
        )
    target = {"max_time_s": 0.05, "max_error": 1e-10, "min_outputs": 1000}
    data = {
        "route": params["route"],
        "target": target,
        "figures": figures,
        "worst_median_s": max(x["median_s"] for x in figures),
        "worst_error": max(x["history_error"] for x in figures),
        "meets_target": all(
            x["median_s"] < target["max_time_s"]
            and x["history_error"] < target["max_error"]
            and x["n_output"] >= target["min_outputs"]
            for x in figures
        ),
    }
    write_json(out_json, data, provenance(params, sum(x["best_s"] for x in figures)))
    return data


def fall_time_curve(params: dict, out_csv: str | Path, n: int = 201) -> None:
    """The closed-form fall time on a fine grid of f, with its error against mpmath."""
    start = time.perf_counter()
    fs = np.linspace(0.0, 1.0, n)
    T = np.array([folded_chain.fall_time_exact(f) for f in fs])
    ref = [folded_chain.fall_time_beta_mp(f, params["reference_dps"]) for f in fs]
    err = [float(abs(mp.mpf(t) - r) / r) for t, r in zip(T, ref, strict=True)]
    write_csv(
        out_csv,
        {
            "f": fs,
            "fall_time": T,
            "fall_time_freefall_ratio": T / math.sqrt(2.0),
            "rel_error_vs_mpmath": err,
        },
        {
            "f": "1",
            "fall_time": "sqrt(l/g)",
            "fall_time_freefall_ratio": "1",
            "rel_error_vs_mpmath": "1",
        },
        provenance(params, time.perf_counter() - start),
    )
