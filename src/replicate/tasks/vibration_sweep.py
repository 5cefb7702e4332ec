"""Workflow task of the taut vibrated touchdown: the forcing swept over (omega, A omega), each
record of each run classified (:mod:`replicate.chain_scenes.taut_vibration`), the pick-up's turn
width along N, a control beyond A omega^2 = g, and the vibrated-touchdown claim.

Whose number is whose: "kinks appear during sufficiently rapid downward motion" and "smooth
pick-up points during upward motion" are Gobat & Grosenbaugh (2001)'s observations of a real
chain, as the paper reports them; |ds0/dt| > sqrt(sigma-/mu) is the paper's criterion
(``projection_momentum``); every number here is a measurement of the discrete chain.
"""

from __future__ import annotations

import math
import time

import numpy as np

from replicate.chain_scenes import taut_vibration as tv
from replicate.chain_scenes import touchdown
from replicate.infra.provenance import provenance, write_csv, write_json
from replicate.numerics.refinement import Series, study
from replicate.reporting import claims as cl
from replicate.tasks.contacts import gate

SPEED, FORCE = "sqrt(g a)", "mu g a"
SWEEP_COLUMNS = {
    "role": "sweep, control (A omega^2 > g) or study (the N series of the pick-up width)",
    "omega": "sqrt(g/a)", "amplitude": "a", "peak_speed": SPEED + " (A omega, the fairlead's)",
    "accel_over_g": "1 (A omega^2 / g)", "N": "1", "dt": "sqrt(a/g)", "records": "1",
    "taut_fraction": "1 (records with sigma- above the slack tension)",
    "laying_taut": "1 (taut records with ds0/dt > 0)", "laying_kinked": "1 (of those: criterion > 1 and a reaction)",
    "laying_kinked_fraction": "1", "down_kinked": "bool (laying_kinked_fraction >= kinked_fraction)",
    "criterion_median": "1 (|s0'|/sqrt(sigma-/mu), median over taut laying records)",
    "criterion_max": "1 (the same, largest)", "reaction_max": FORCE + " (largest |P.N| over taut records)",
    "pickup_turn_width": "a (median over taut pick-up records)",
    "laying_turn_width": "a (median over laying records, slack or taut)",
    "laid_balance_error": FORCE + " (median |sigma- - (H + mu s0 x0'')| over taut records; empty: anchored)",
    "laid_balance_taut_fraction": "1 (records with H + mu s0 x0'' above the slack tension)", "wall_time_s": "s",
}
RECORD_COLUMNS = {
    "omega": "sqrt(g/a)", "peak_speed": SPEED, "N": "1", "t": "sqrt(a/g)", "phase_deg": "deg",
    "speed": SPEED + " (ds0/dt)", "sigma": FORCE, "criterion": "1 (empty: slack, sigma- <= 0)", "reaction": FORCE,
    "class": "slack, kinked (taut, criterion > 1, reaction), or taut",
}


def _line(p: dict) -> touchdown.Line:
    return touchdown.Line(**p["line"])


def _point(line, p: dict, role: str, omega: float, amplitude: float, n_links: int, dt: float) -> tuple[dict, dict]:
    th = p["thresholds"]
    r = tv.run_point(line, omega, amplitude, n_links, dt, ramp_periods=p["ramp_periods"],
                     measure_periods=p["measure_periods"], record_dt=p["record_dt"],
                     max_halvings=p["max_halvings"], turn_angle=math.radians(th["turn_angle_deg"]))
    s = r["series"]
    c = tv.classify(s, th["reaction_min"], th["slack_tension"])
    taut = np.isfinite(s["sigma"]) & (s["sigma"] > th["slack_tension"]) & np.isfinite(s["force"])
    pick = taut & (s["speed"] < -tv.STILL) & np.isfinite(s["turn_width"])
    lay = np.isfinite(s["sigma"]) & (s["speed"] > tv.STILL) & np.isfinite(s["turn_width"])
    frac = c["laying_kinked_fraction"]
    balance = None if line.anchored else tv.laid_tension(s)
    known = np.isfinite(s["sigma"]) & (np.isfinite(balance) if balance is not None else False)
    row = {
        "role": role, "omega": omega, "amplitude": amplitude, "peak_speed": amplitude * omega,
        "accel_over_g": amplitude * omega**2, "N": n_links, "dt": dt, "records": c["records"],
        "taut_fraction": c["taut_fraction"], "laying_taut": c["laying"]["taut"],
        "laying_kinked": c["laying"]["above_with_reaction"], "laying_kinked_fraction": frac,
        "down_kinked": bool(frac is not None and frac >= th["kinked_fraction"]),
        "criterion_median": c["laying_criterion_median"], "criterion_max": c["laying_criterion_max"],
        "reaction_max": float(np.max(np.abs(s["force"][taut]))) if taut.any() else None,
        "pickup_turn_width": float(np.median(s["turn_width"][pick])) if pick.any() else None,
        "laying_turn_width": float(np.median(s["turn_width"][lay])) if lay.any() else None,
        "laid_balance_error": (float(np.median(np.abs(s["sigma"] - balance)[known & taut]))
                               if balance is not None and (known & taut).any() else None),
        "laid_balance_taut_fraction": (float(np.mean(balance[known] > th["slack_tension"]))
                                       if balance is not None and known.any() else None),
        "wall_time_s": r["cost"]["wall_time_s"], "tally": {k: c[k] for k in ("all", "laying", "pickup")},
        "link": r["h"],
    }
    crit = np.asarray(s["criterion"], float)
    kinked = taut & (crit > 1.0) & (np.abs(s["force"]) > th["reaction_min"])
    slack = np.isfinite(s["sigma"]) & ~(s["sigma"] > th["slack_tension"])
    keep = np.isfinite(s["sigma"]) & np.isfinite(s["force"]) & np.isfinite(s["speed"])
    rec = {"omega": omega, "peak_speed": amplitude * omega, "N": n_links, "t": s["t"],
           "phase_deg": np.degrees(s["phase"]), "speed": s["speed"], "sigma": s["sigma"],
           "criterion": np.array([float(x) if np.isfinite(x) else None for x in crit], dtype=object),
           "reaction": s["force"],
           "class": np.where(slack, "slack", np.where(kinked, "kinked", "taut"))}
    return row, {k: np.asarray(v)[keep] if np.ndim(v) else np.full(int(keep.sum()), v) for k, v in rec.items()}


def _width_study(rows: list[dict], p: dict, limit, key: str = "pickup_turn_width", dt_rows=()) -> dict:
    """A turn width (``key``: the pick-up's, or the laying touchdown's) along N, and along dt at
    N = ``n_fixed`` where ``dt_rows`` give it (``dt_fixed`` then smaller), and its call: smooth
    where it converges (its error estimate, and its change in dt, within ``width_rel_tol`` of the
    finest value) to a width of two links or more; kinked where it is missing or under two links
    at the finest N (it shrinks with the link); else unclear."""
    th = p["thresholds"]
    ns = sorted(r["N"] for r in rows)
    by_n = {r["N"]: r for r in rows}
    widths = [by_n[n][key] for n in ns]
    series = [Series("N", tuple(ns), tuple(widths))]
    if dt_rows:
        dts = sorted(dt_rows, key=lambda r: -r["dt"])
        series.append(Series("dt", tuple(r["dt"] for r in dts), tuple(r[key] for r in dts)))
    st = study(*series, gate=limit)
    finest = st.finest
    known = [e for e in (st.error_estimate, st.change_in_dt) if e is not None]
    err = max(known) if known else None
    links = None if finest is None else finest / by_n[ns[-1]]["link"]
    if finest is not None and err is not None and err <= th["width_rel_tol"] * finest and links >= 2:
        call = "smooth"
    elif finest is None or links < 2:
        call = "kinked"
    else:
        call = "unclear"
    return {"N": ns, "width": widths, "finest": finest, "finest_in_links": links,
            "extrapolated": st.extrapolated, "order": st.order, "reason": st.reason, "error_estimate": err,
            "change_in_n": st.change_in_n, "change_in_dt": st.change_in_dt,
            "dt": [r["dt"] for r in sorted(dt_rows, key=lambda r: -r["dt"])],
            "width_rel_tol": th["width_rel_tol"], "call": call}


def _thresholds(rows: list[dict]) -> dict:
    """Per omega: the lowest peak fairlead speed A omega of a down-kinked run (by the criterion,
    taut records only), with the highest below it that is not (None where no run kinks); and the
    lowest A omega whose laying touchdown turns within two links (a kink in the geometry alone,
    slack or taut), with that run's taut fraction."""
    out = {}
    for om in sorted({r["omega"] for r in rows}):
        rr = sorted((r for r in rows if r["omega"] == om), key=lambda r: r["peak_speed"])
        first = next((r for r in rr if r["down_kinked"]), None)
        below = [r["peak_speed"] for r in rr if not r["down_kinked"] and (first is None or
                                                                           r["peak_speed"] < first["peak_speed"])]
        sharp = next((r for r in rr if r["laying_turn_width"] is not None and r["laying_turn_width"] < 2 * r["link"]),
                     None)
        out[str(om)] = {"kinked_from": None if first is None else first["peak_speed"],
                        "smooth_up_to": max(below) if below else None,
                        "peak_speeds": [r["peak_speed"] for r in rr],
                        "taut_fractions": [r["taut_fraction"] for r in rr],
                        "criterion_medians": [r["criterion_median"] for r in rr],
                        "laid_balance_taut_fractions": [r["laid_balance_taut_fraction"] for r in rr],
                        "geometric_kink_from": None if sharp is None else sharp["peak_speed"],
                        "taut_fraction_there": None if sharp is None else sharp["taut_fraction"]}
    return out


def _combined(calls: list[str]) -> str:
    """smooth if every call is, kinked if any is, else unclear (also with no call at all)."""
    return "smooth" if calls and set(calls) == {"smooth"} else "kinked" if "kinked" in calls else "unclear"


def _pickup_call(widths: list[dict]) -> str:
    """The pick-up's call from the study points whose runs are taut (``taut``) alone."""
    return _combined([w["call"] for w in widths if w["taut"]])


def _pickup_study(line, params: dict, rows: list[dict], sp: dict) -> tuple[dict, list[dict]]:
    """The pick-up's turn width at the sweep point ``sp`` (omega, peak_speed) along N (at
    dt_fixed) and at dt_check (at n_fixed), the sweep's own run reused; the study (``taut``: the
    run's taut fraction reaches ``taut_min``, so that it speaks for a taut line) and the runs it
    added."""
    n0, dt = params["n_fixed"], params["dt_fixed"]
    at = next((r for r in rows if math.isclose(r["omega"], sp["omega"]) and math.isclose(r["peak_speed"],
                                                                                         sp["peak_speed"])), None)
    if at is None:
        raise touchdown.TouchdownError(f"the study point {sp!r} is not a sweep point")
    amplitude = sp["peak_speed"] / sp["omega"]
    by_n = [at if n == n0 else _point(line, params, "study", sp["omega"], amplitude, n, dt)[0]
            for n in params["n_values"]]
    finer = _point(line, params, "study", sp["omega"], amplitude, n0, params["dt_check"])[0]
    width = _width_study(by_n, params, gate(params), dt_rows=[at, finer])
    taut = at["taut_fraction"] is not None and at["taut_fraction"] >= params["thresholds"]["taut_min"]
    return ({"omega": sp["omega"], "peak_speed": sp["peak_speed"], "taut_fraction": at["taut_fraction"],
             "taut": taut, **width}, [*(r for r in by_n if r is not at), finer])


def sweep(params: dict, sweep_csv, records_csv, out_json) -> dict:
    """Every run of the sweep (``params``: config ``vibration.sweep`` with the preset's numerics),
    the table, the records and the summary with its claims block."""
    start = time.perf_counter()
    line, th = _line(params), params["thresholds"]
    n0, dt = params["n_fixed"], params["dt_fixed"]
    if not th["reaction_min"] > 0 or not th["slack_tension"] > 0:
        raise touchdown.TouchdownError(f"thresholds {th!r}: reaction_min and slack_tension must be positive")
    rows, recs = [], []
    for om in params["omegas"]:
        for v in params["peak_speeds"]:
            if not (v / om) * om**2 < 1.0:
                raise touchdown.TouchdownError(f"the sweep point omega = {om}, A omega = {v} has A omega^2 = "
                                               f"{v * om:.3g} >= g: the sweep is of taut forcing (A omega^2 < g)")
            row, rec = _point(line, params, "sweep", om, v / om, n0, dt)
            rows.append(row)
            recs.append(rec)
    ctl = params["control"]
    if not ctl["amplitude"] * ctl["omega"] ** 2 > 1.0:
        raise touchdown.TouchdownError(f"the control {ctl!r} must have A omega^2 > g")
    control_row, rec = _point(line, params, "control", ctl["omega"], ctl["amplitude"], n0, dt)
    recs.append(rec)
    widths, extra = [], []
    for sp in params["study"]:
        w, more = _pickup_study(line, params, rows, sp)
        widths.append(w)
        extra += more
    pickup_call = _pickup_call(widths)
    om_c, amp_c = ctl["omega"], ctl["amplitude"]
    control_rows = [control_row if n == n0 else _point(line, params, "control", om_c, amp_c, n, dt)[0]
                    for n in params["n_values"]]
    control_width = _width_study(control_rows, params, gate(params), "laying_turn_width")
    slow = [min((r for r in rows if r["omega"] == om), key=lambda r: r["peak_speed"]) for om in params["omegas"]]
    noise = max(r["reaction_max"] or 0.0 for r in slow)
    table = [*rows, control_row, *(r for r in control_rows if r is not control_row),
             *extra]
    wall = time.perf_counter() - start
    prov = provenance(params, wall)
    write_csv(sweep_csv, {k: [r[k] for r in table] for k in SWEEP_COLUMNS}, SWEEP_COLUMNS, prov)
    write_csv(records_csv, {k: np.concatenate([r[k] for r in recs]) for k in RECORD_COLUMNS}, RECORD_COLUMNS, prov)
    out = {
        "runs": len(table), "wall_time_s": wall,
        "whose": {"kinks_downward_smooth_upward": "Gobat & Grosenbaugh (2001)'s observation, as the paper reports it",
                  "criterion": "the paper's: |ds0/dt| > sqrt(sigma-/mu) for a kinked contact (projection_momentum)",
                  "laid_balance": "this project's derivation: sigma- = H + mu s0 x0'' (Newton on the laid chain)",
                  "numbers": "measurements of the discrete chain"},
        "taut_fraction_min": min(r["taut_fraction"] for r in rows),
        "laid_balance_error_max": max((r["laid_balance_error"] for r in rows if r["laid_balance_error"] is not None),
                                      default=None),
        "thresholds_by_omega": _thresholds(rows),
        "noise_floor": {"reaction": noise, "reaction_min": th["reaction_min"], "above": th["reaction_min"] > noise,
                        "slowest_criterion_max": max(r["criterion_max"] or 0.0 for r in slow),
                        "from": "the largest |P.N| over the taut records of the slowest forcing at each omega"},
        "control": {**{k: control_row[k] for k in SWEEP_COLUMNS if k != "role"}, "laying_width": control_width},
        "pickup_width": widths[0], "pickup_widths": widths, "pickup_call": pickup_call,
        "pickup_call_all": _combined([w["call"] for w in widths]),
        "points": [{k: r[k] for k in (*SWEEP_COLUMNS, "tally") if k != "role"} for r in rows],
    }
    out["claims"] = claims(out, th, cl.relative([], out_json))
    write_json(out_json, out, prov)
    return out


def _down(points: list[dict]) -> dict:
    kinked = [p for p in points if p["down_kinked"]]
    taut = [p for p in points if not p["down_kinked"]]
    return {"kinked_points": len(kinked), "smooth_points": len(taut),
            "threshold": min((p["peak_speed"] for p in kinked), default=None),
            "found": bool(kinked) and bool(taut)}


def claims(s: dict, th: dict, inputs: list[str]) -> dict:
    """The vibrated-touchdown claim: a taut forcing (A omega^2 < g) kinks the laying touchdown
    record by record above some peak speed and not below it (a threshold found), and the
    pick-up's turn width converges in N and dt (smooth) at every taut study point.  The control: the
    same two tests on a forcing beyond A omega^2 = g, the width read at its laying touchdown,
    where the bottom lands slack with a turn that narrows with the links; its slack records
    never count as kinks."""
    down, up = _down(s["points"]), s["pickup_call"]
    noise_ok = s["noise_floor"]["above"]
    ok_down, ok_up = down["found"] and noise_ok, up == "smooth"
    keys = {f"vibration.sweep.thresholds.{k}": th[k] for k in
            ("reaction_min", "slack_tension", "kinked_fraction", "turn_angle_deg", "width_rel_tol", "taut_min")}
    c = s["control"]
    ctl_down, ctl_up = c["down_kinked"] and noise_ok, c["laying_width"]["call"] == "smooth"
    control = cl.control(
        f"the fairlead forced beyond A omega^2 = g (omega = {c['omega']:g}, A = {c['amplitude']:g}: "
        f"{c['accel_over_g']:.2f} g), where the bottom goes slack; the turn width read at its laying "
        "touchdown; its slack records never count as kinks",
        {"taut_fraction": c["taut_fraction"], "laying_kinked": c["laying_kinked"], "down_kinked": c["down_kinked"],
         "accel_over_g": c["accel_over_g"], "width_call": c["laying_width"]["call"],
         "width_finest": c["laying_width"]["finest"], "width_by_n": c["laying_width"]["width"]},
        cl.verdict(ctl_down and ctl_up, ctl_down or ctl_up))
    measured = {"down": down, "down_threshold_by_omega": s["thresholds_by_omega"], "noise_floor": s["noise_floor"],
                "taut_fraction_min": s["taut_fraction_min"], "pickup_width": up,
                "pickup_width_finest": [w["finest"] for w in s["pickup_widths"]],
                "pickup_width_error": [w["error_estimate"] for w in s["pickup_widths"]],
                "pickup_width_calls": [w["call"] for w in s["pickup_widths"]],
                "pickup_study_taut": [w["taut"] for w in s["pickup_widths"]],
                "pickup_study_speeds": [w["peak_speed"] for w in s["pickup_widths"]]}
    return {"vibrated-touchdown": cl.entry(measured, keys, cl.verdict(ok_down and ok_up, ok_down or ok_up),
                                           control, inputs)}
