"""Workflow tasks of the touchdown scenes: the line lowered onto the floor (one run per N, dt and
lowering speed) and the vibrated line (one run per N and dt), and their tables."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np

from replicate.chain_scenes import contact_points, touchdown
from replicate.continuum.admissibility import lowering_critical_speed
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.numerics.refinement import study, sweep_of
from replicate.reporting import claims as cl
from replicate.tasks.contacts import contact_call, frames_table, gate, narrowing, series_table

FORCE, SPEED = "mu g a", "sqrt(g a)"


def _line(params: dict) -> touchdown.Line:
    return touchdown.Line(**params["line"])


def _write_run(r: dict, prov: dict, series_csv, frames_csv):
    write_csv(series_csv, *series_table(r["series"], FORCE, SPEED), prov)
    write_csv(frames_csv, *frames_table(r["frames"]), prov)
    return {k: r[k] for k in contact_points.COST_KEYS}


def _means(series: dict, sel: np.ndarray) -> dict:
    if sel.sum() < 3:
        raise touchdown.TouchdownError(f"only {int(sel.sum())} records in the measuring window")
    out = {}
    for k in ("jump", "force", "force_predicted", "sigma", "speed", "fairlead_vy"):
        out[k] = contact_points.finite_mean(series[k][sel])
        if out[k] is None:
            raise touchdown.TouchdownError(f"no finite {k} in the measuring window")
    out["jump_deg"] = math.degrees(out.pop("jump"))
    out["bend"] = contact_points.finite_median(series["bend"][sel])  # None if no record had a bend to read
    out["criterion"] = contact_points.criterion_median(series["criterion"][sel])
    out["slack_fraction"] = float(np.mean(~np.isfinite(series["criterion"][sel])))
    return out


# ------------------------------------------------------------------------------------------
# lowering
# ------------------------------------------------------------------------------------------
LOWERING_COLUMNS = {
    "N": "1", "dt": "sqrt(a/g)", "speed": SPEED + " (lowering speed V)", "jump_deg": "deg",
    "bend": "a (arclength of half the turn, contact_points.bend_length)", "force": FORCE,
    "force_predicted": FORCE + " (-(sigma- - mu s0'^2) sin theta)", "sigma": FORCE, "touchdown_speed": SPEED,
    "quasi_static_touchdown_speed": SPEED + " (V (h + a)/L_s)", "criterion": "1 (|s0'| / sqrt(sigma-/mu), median)",
    "wall_time_s": "s",
}


def lowering_one(n_links: int, dt: float, params: dict, series_csv, frames_csv, out_json) -> dict:
    """Lower the line at each of ``speeds`` from its start height past a/h = 1; the touchdown's
    means while the fairlead is within ``band`` of the measuring height.  The series and frames
    written are those of the speed nearest the predicted threshold's middle (``frames_speed``)."""
    line = _line(params)
    h_m, band = params["measure_height"], params["band"]
    ls = math.sqrt(h_m**2 + 2 * h_m)
    rows, costs, shown = [], [], None
    for speed in params["speeds"]:
        path = touchdown.lowering_path(line.fairlead, line.height, speed)
        t_end = (line.height - (h_m - 2 * band)) / speed
        r = touchdown.run(line, path, n_links, dt, t_end, record_dt=params["record_dt"],
                   max_halvings=params["max_halvings"], lowering_speed=speed)
        s = r["series"]
        row = _means(s, np.abs(s["fairlead_y"] - h_m) <= band)
        row.update(N=n_links, dt=dt, speed=speed, touchdown_speed=row.pop("speed"),
                   quasi_static_touchdown_speed=speed * (h_m + 1.0) / ls, wall_time_s=r["wall_time_s"])
        rows.append(row)
        costs.append({k: r[k] for k in contact_points.COST_KEYS})
        if speed == params["frames_speed"]:
            shown = r
    if shown is None:
        raise touchdown.TouchdownError(f"frames_speed {params['frames_speed']} is not among the speeds "
                                       f"{params['speeds']}")
    prov = provenance(params, sum(c["wall_time_s"] for c in costs), N=n_links, dt=dt)
    _write_run(shown, prov, series_csv, frames_csv)
    write_json(out_json, {"rows": rows, "cost": costs}, prov)
    return {"rows": rows}


def _crossing(xs, ys, level: float) -> float | None:
    """The first x where y rises through ``level`` (linear between the points), or None."""
    for i in range(len(xs) - 1):
        if ys[i] <= level < ys[i + 1]:
            return float(xs[i] + (level - ys[i]) * (xs[i + 1] - xs[i]) / (ys[i + 1] - ys[i]))
    return None


def lowering_summary(inputs: list[str | Path], params: dict, out_csv, out_json, claim_thresholds: dict) -> dict:
    """The table over N, dt and V; per (N, dt) the measured thresholds (where the criterion
    |s0'|/sqrt(sigma-/mu) rises through 1 and where the floor's concentrated force turns
    positive), against the quasi-static prediction at a/h = 1; their convergence in N; the
    claims block (``claim_thresholds``: config ``claims.lowering``)."""
    rows = sorted((row for p in inputs for row in read_json(p)["rows"]), key=lambda r: (-r["dt"], r["N"], r["speed"]))
    wall = sum(r["wall_time_s"] for r in rows)
    predicted = float(lowering_critical_speed(1.0 / params["measure_height"]) * math.sqrt(params["measure_height"]))
    prov = provenance(params, wall, predicted_critical_speed=predicted)
    write_csv(out_csv, {k: [r[k] for r in rows] for k in LOWERING_COLUMNS}, LOWERING_COLUMNS, prov)
    thresholds = []
    for key in sorted({(r["N"], r["dt"]) for r in rows}):
        rr = [r for r in rows if (r["N"], r["dt"]) == key]
        v = [r["speed"] for r in rr]
        thresholds.append({
            "N": key[0], "dt": key[1],
            "criterion_threshold": _crossing(v, [r["criterion"] for r in rr], 1.0),
            "force_threshold": _crossing(v, [r["force"] for r in rr], 0.0),
        })
    sweep, limit = sweep_of(params), gate(params)
    finest = sweep.along(thresholds, "N")[-1]
    out = {"predicted_critical_speed": predicted, "thresholds": thresholds, "finest": finest,
           "by_dt": sorted(sweep.along(thresholds, "dt"), key=lambda t: t["dt"]),  # as the table: dt rising
           "wall_time_s": wall, "runs": len(rows)}
    for k in ("criterion_threshold", "force_threshold"):
        out[f"{k}_richardson"] = study(sweep.along(thresholds, "N", lambda t, k=k: t[k]), gate=limit).richardson
        out[f"{k}_rel_to_predicted"] = None if finest[k] is None else finest[k] / predicted - 1.0
    fin = [r for r in rows if r["N"] == finest["N"] and r["dt"] == finest["dt"]]
    slow = [r for r in fin if r["speed"] < 0.8 * predicted]
    out["quasi_static_speed_error_below_threshold"] = (
        max(abs(r["touchdown_speed"] / r["quasi_static_touchdown_speed"] - 1) for r in slow) if slow else None)
    out["claims"] = lowering_claims(out, claim_thresholds, cl.relative(inputs, out_json))
    write_json(out_json, out, prov)
    return out


def lowering_claims(s: dict, th: dict, inputs: list[str]) -> dict:
    """The lowering-threshold claim: the simulated criterion's threshold and the floor reaction's
    agree, and lie near the quasi-static prediction, each within ``claims.lowering.agreement_rel``."""
    fin, vc, tol = s["finest"], s["predicted_critical_speed"], th["agreement_rel"]
    crit, force = fin["criterion_threshold"], fin["force_threshold"]
    measured = {"N": fin["N"], "criterion_threshold": crit, "force_threshold": force, "predicted": vc,
                "quasi_static_speed_error_below_threshold": s["quasi_static_speed_error_below_threshold"]}
    if crit is None or force is None:
        agree = near = False
    else:
        agree = abs(force / crit - 1) <= tol
        near = all(abs(x / vc - 1) <= tol for x in (crit, force))
    measured.update(agree=agree, near_prediction=near)
    return {"lowering-threshold": cl.entry(measured, {"claims.lowering.agreement_rel": tol},
                                           cl.verdict(agree and near, agree), cl.NO_CONTROL, inputs)}


# ------------------------------------------------------------------------------------------
# vibration
# ------------------------------------------------------------------------------------------
PHASE_COLUMNS = {
    "N": "1", "dt": "sqrt(a/g)", "phase_deg": "deg (of the fairlead's motion h0 - A sin(omega t), bin centre)",
    "fairlead_vy": SPEED, "jump_deg": "deg", "bend": "a (arclength of half the turn, contact_points.bend_length)",
    "force": FORCE, "force_predicted": FORCE, "sigma": FORCE,
    "speed": SPEED + " (ds0/dt)", "criterion": "1 (median)", "records": "1",
}


def vibration_one(n_links: int, dt: float, params: dict, series_csv, frames_csv, out_json) -> dict:
    """Vibrate the line for ``periods`` periods after a one-period ramp; the touchdown's means in
    ``bins`` bins of the phase, and over the fast downward and upward parts (|vy| above half
    its peak)."""
    line = _line(params)
    amp, omega, periods = params["amplitude"], params["omega"], params["periods"]
    period = 2 * math.pi / omega
    path = touchdown.vibration_path(line.fairlead, line.height, amp, omega, period)
    r = touchdown.run(line, path, n_links, dt, period * (1 + periods), record_dt=params["record_dt"],
               max_halvings=params["max_halvings"])
    s = r["series"]
    late = s["t"] >= 1.25 * period  # after the ramp and a quarter period
    phase = (omega * s["t"]) % (2 * math.pi)
    edges = np.linspace(0, 2 * math.pi, params["bins"] + 1)
    bins = []
    for lo, hi in itertools.pairwise(edges):
        sel = late & (phase >= lo) & (phase < hi) & np.isfinite(s["jump"])
        bins.append({"phase_deg": math.degrees(0.5 * (lo + hi)), **_means(s, sel), "records": int(sel.sum())})
    peak = amp * omega
    parts = {name: _means(s, late & sel & np.isfinite(s["jump"]))
             for name, sel in (("down", s["fairlead_vy"] < -0.5 * peak), ("up", s["fairlead_vy"] > 0.5 * peak))}
    ok = late & np.isfinite(s["force"]) & np.isfinite(s["criterion"])
    force_tol = params["thresholds"]["force"]
    agree = (s["force"][ok] > force_tol) == (s["criterion"][ok] > 1.0)
    prov = provenance(params, r["wall_time_s"], N=n_links, dt=dt)
    cost = _write_run(r, prov, series_csv, frames_csv)
    out = {"N": n_links, "dt": dt, "bins": bins, "parts": parts, "peak_speed": peak,
           "criterion_agrees_with_force": float(agree.mean()), "cost": cost}
    write_json(out_json, out, prov)
    return out


def vibration_summary(inputs: list[str | Path], params: dict, out_csv, out_json, claim_thresholds: dict) -> dict:
    """The phase bins of every run in one table; the finest run's fast down and up parts, and
    their convergence in N; the claims block (``claim_thresholds``: config ``claims.vibration``)."""
    runs = sorted((read_json(p) for p in inputs), key=lambda r: (-r["dt"], r["N"]))
    rows = [{"N": r["N"], "dt": r["dt"], **b} for r in runs for b in r["bins"]]
    wall = sum(r["cost"]["wall_time_s"] for r in runs)
    prov = provenance(params, wall)
    write_csv(out_csv, {k: [row[k] for row in rows] for k in PHASE_COLUMNS}, PHASE_COLUMNS, prov)
    sweep, limit = sweep_of(params), gate(params)
    by_n, by_dt = sweep.along(runs, "N"), sweep.along(runs, "dt")
    finest = by_n[-1]
    th = params["thresholds"]
    out = {"finest": {"N": finest["N"], "dt": finest["dt"]}, "parts": finest["parts"], "wall_time_s": wall,
           "criterion_agrees_with_force": finest["criterion_agrees_with_force"], "runs": len(runs),
           "by_dt": {str(r["dt"]): {p: {k: r["parts"][p][k] for k in ("jump_deg", "bend", "force", "criterion")}
                                    for p in r["parts"]} for r in by_dt},
           "by_n": {str(r["N"]): {p: {k: r["parts"][p][k] for k in ("jump_deg", "bend", "force", "criterion")}
                                  for p in r["parts"]} for r in by_n}}
    down, up = finest["parts"]["down"], finest["parts"]["up"]
    # a criterion of None: the suspended side slack most of the time, so |s0'| exceeds the wave speed 0
    out["down_kinked"] = (down["jump_deg"] > th["kink_deg"] and down["force"] > th["force"]
                          and (down["criterion"] is None or down["criterion"] > 1))
    out["up_smooth"] = abs(up["force"]) <= th["force"] and up["criterion"] is not None and up["criterion"] < 1
    def down_jump(r):
        return r["parts"]["down"]["jump_deg"]

    jump = study(sweep.along(runs, "N", down_jump), sweep.along(runs, "dt", down_jump), gate=limit)
    out["down_jump_richardson"] = jump.richardson
    out["down_jump_change_in_n"] = jump.change_in_n
    for part in ("down", "up"):
        bends = [r["parts"][part]["bend"] for r in by_n]
        out[f"{part}_bend_by_n"] = {str(r["N"]): b for r, b in zip(by_n, bends, strict=True)}
        out[f"{part}_bend_narrowing"] = narrowing([r["N"] for r in by_n], bends)
        out[f"{part}_contact"] = contact_call({str(r["N"]): r["parts"][part]["jump_deg"] for r in by_n}, th,
                                              out[f"{part}_bend_narrowing"])
    out["down_jump_change_in_dt"] = jump.change_in_dt
    out["claims"] = vibration_claims(out, th, claim_thresholds, cl.relative(inputs, out_json))
    write_json(out_json, out, prov)
    return out


def vibration_claims(s: dict, th: dict, claim_th: dict, inputs: list[str]) -> dict:
    """The vibrated-touchdown claim (``th``: ``vibration.thresholds``) and the vibrated line's
    part of the impact-force claim (``claim_th``: ``claims.vibration``)."""
    d, u = s["parts"]["down"], s["parts"]["up"]
    keys = {f"vibration.thresholds.{k}": th[k] for k in ("kink_deg", "force", "smooth_deg", "smooth_narrowing")}
    ok = s["down_kinked"] and s["up_smooth"]
    up_call = s["up_contact"]["call"]
    out = {"vibrated-touchdown": cl.entry(
        {"down": {k: d[k] for k in ("jump_deg", "force", "criterion")}, "down_kinked": s["down_kinked"],
         "up": {k: u[k] for k in ("jump_deg", "force", "criterion")}, "up_smooth": s["up_smooth"],
         "up_call": up_call, "up_bend_by_n": s["up_bend_by_n"], "up_narrowing": s["up_bend_narrowing"],
         "down_bend_by_n": s["down_bend_by_n"], "down_narrowing": s["down_bend_narrowing"]},
        keys, cl.verdict(ok and up_call == "smooth", ok), cl.NO_CONTROL, inputs)}
    tol = claim_th["force_rel_tolerance"]
    ratio = d["force"] / d["force_predicted"] if d["force_predicted"] > 0 else None
    out["impact-force"] = cl.entry(
        {"force": d["force"], "force_predicted": d["force_predicted"], "force_over_predicted": ratio},
        {"claims.vibration.force_rel_tolerance": tol},
        cl.verdict(ratio is not None and abs(ratio - 1.0) <= tol), cl.NO_CONTROL, inputs)
    return out
