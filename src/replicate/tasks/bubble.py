"""Workflow tasks of the chain bubble: one run per (N, dt), and the table of kinks."""

from __future__ import annotations

import math
from pathlib import Path

from replicate.chain_scenes import bubble
from replicate.chain_scenes.contact_points import COST_KEYS
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.numerics.refinement import order, study, sweep_of
from replicate.reporting import claims as cl
from replicate.tasks.contacts import contact_call, frames_table, gate, narrowing, series_table

KINK_COLUMNS = {
    "N": "1",
    "dt": "c/g",
    "phase": "",
    "pickup_jump_deg": "deg",
    "impact_jump_deg": "deg",
    "pickup_bend": "c^2/g (arclength of half the turn, contact_points.bend_length)",
    "impact_bend": "c^2/g (arclength of half the turn, contact_points.bend_length)",
    "impact_force": "mu c^2",
    "impact_force_predicted": "mu c^2 (-(sigma- - mu s0'^2) sin theta, projection_momentum)",
    "impact_force_over_predicted": "1",
    "pickup_force": "mu c^2",
    "impact_criterion": "1 (|s0'| / sqrt(sigma-/mu), median)",
    "pickup_criterion": "1 (|s0'| / sqrt(sigma-/mu), median)",
    "pickup_speed": "c (material speed of the pick-up point)",
    "pickup_sigma": "mu c^2",
    "blade_pickup_error_deg": "deg (blade phase: the pick-up jump less the flank angle acos(1 - b/r))",
    "wall_time_s": "s",
}


def scene(params: dict) -> bubble.BubbleScene:
    s = params["scene"]
    return bubble.BubbleScene(**{k: tuple(v) if isinstance(v, list) else v for k, v in s.items()})


def run_one(n_links: int, dt: float, params: dict, series_csv, frames_csv, out_json) -> dict:
    """One bubble run: its series and frames (tidy CSV) and its phase means (JSON)."""
    sc = scene(params)
    r = bubble.run(sc, n_links, dt, record_dt=params["record_dt"], max_halvings=params["max_halvings"])
    phases = bubble.phase_summary(sc, r["series"])
    prov = provenance(params, r["wall_time_s"], N=n_links, dt=dt)
    write_csv(series_csv, *series_table(r["series"], "mu c^2", "c"), prov)
    write_csv(frames_csv, *frames_table(r["frames"]), prov)
    cost = {k: r[k] for k in COST_KEYS}
    write_json(out_json, {"N": n_links, "dt": dt, "phases": phases, "cost": cost,
                          "flank_angle_deg": math.degrees(sc.flank_angle)}, prov)
    return phases


def carried_kink(summary: dict, tolerance: float) -> dict:
    """Whether the free phase's pick-up kink is the blade's kink carried on as a free wave.

    Two readings, each by N at ``dt_fixed``: the free phase's pick-up jump over the blade phase's
    (the kink the blade made, kept), and the pick-up point's material speed over the wave speed
    sqrt(sigma-/mu) (the only speed at which projection_momentum lets a kink travel with P = 0 and
    the tension continuous). The verdict: both within ``tolerance`` of 1 at the finest N.
    """
    blade, free = (summary["phases"][p]["pickup_jump_deg"]["by_n"] for p in ("blade", "free"))
    ratio = {n: free[n] / blade[n] for n in free if blade.get(n)}
    wave = summary["phases"]["free"]["pickup_criterion"]["by_n"]
    finest = str(summary["finest"]["N"])
    kept, speed = ratio.get(finest), wave.get(finest)
    carried = (kept is not None and speed is not None
               and abs(kept - 1.0) <= tolerance and abs(speed - 1.0) <= tolerance)
    return {"free_pickup_jump_over_blade_by_n": ratio, "free_pickup_carries_blade_kink": carried}


def summarize(inputs: list[str | Path], params: dict, kinks_csv, out_json) -> dict:
    """Every run's phase means in one table; per phase and quantity, the finest run's value and
    its convergence in N (Richardson, order measured) at ``dt_fixed`` and in dt at ``n_fixed``;
    the verdict inputs (smooth or kinked, from the finest N and the trend in N)."""
    runs = sorted((read_json(p) for p in inputs), key=lambda r: (-r["dt"], r["N"]))
    flank = runs[0]["flank_angle_deg"]
    rows = []
    for r in runs:
        for phase, v in r["phases"].items():
            rows.append({"N": r["N"], "dt": r["dt"], "phase": phase, **{k: v.get(k) for k in KINK_COLUMNS if k in v},
                         "blade_pickup_error_deg": v["pickup_jump_deg"] - flank if phase == "blade" else None,
                         "wall_time_s": r["cost"]["wall_time_s"]})
    wall = sum(r["cost"]["wall_time_s"] for r in runs)
    prov = provenance(params, wall, flank_angle_deg=flank)
    write_csv(kinks_csv, {k: [row.get(k) for row in rows] for k in KINK_COLUMNS}, KINK_COLUMNS, prov)
    sweep, limit = sweep_of(params), gate(params)
    by_n, by_dt = sweep.along(runs, "N"), sweep.along(runs, "dt")
    finest = by_n[-1]
    th = params["thresholds"]
    out = {"flank_angle_deg": flank, "finest": {"N": finest["N"], "dt": finest["dt"]}, "phases": {},
           "wall_time_s": wall, "runs": len(runs)}
    ns = [r["N"] for r in by_n]
    for phase in bubble.PHASES:
        q = {}
        for key in ("pickup_jump_deg", "impact_jump_deg", "pickup_bend", "impact_bend",
                    "impact_force_over_predicted", "pickup_criterion", "pickup_force"):
            def value(r, key=key, phase=phase):
                return r["phases"][phase][key]

            s = study(sweep.along(runs, "N", value), sweep.along(runs, "dt", value), gate=limit)
            q[key] = {
                "finest": value(finest),
                "by_n": {str(r["N"]): value(r) for r in by_n},
                "by_dt": {str(r["dt"]): value(r) for r in by_dt},
                "richardson": s.richardson,
                "change_in_n": s.change_in_n,
                "change_in_dt": s.change_in_dt,
            }
        for side in ("pickup", "impact"):
            bend = q[f"{side}_bend"]
            bend["narrowing"] = narrowing(ns, [r["phases"][phase][f"{side}_bend"] for r in by_n])
            q[f"{side}_contact"] = contact_call(q[f"{side}_jump_deg"]["by_n"], th, bend["narrowing"])
        out["phases"][phase] = q
    errs = [abs(r["phases"]["blade"]["pickup_jump_deg"] - flank) for r in by_n]
    out["blade_pickup_error_order_in_n"] = order(ns, errs)
    out["blade_pickup_error_finest_deg"] = errs[-1]
    tol = th["blade_pickup_tolerance_deg"]
    ok = [r for r in runs if abs(r["phases"]["blade"]["pickup_jump_deg"] - flank) <= tol]
    cheapest = min(ok, key=lambda r: r["cost"]["wall_time_s"]) if ok else None
    out["cheapest_within_tolerance"] = "none of the runs" if cheapest is None else {
        "N": cheapest["N"], "dt": cheapest["dt"], "wall_time_s": cheapest["cost"]["wall_time_s"], "tolerance_deg": tol}
    force = out["phases"]["free"]["impact_force_over_predicted"]["finest"]
    out["impact_force_matches"] = force is not None and abs(force - 1.0) <= th["force_rel_tolerance"]
    out["free_pickup_wave_speed_ratio"] = out["phases"]["free"]["pickup_criterion"]["finest"]
    out.update(carried_kink(out, th["carried_kink_rel_tolerance"]))
    out["ns_per_link_step_finest"] = finest["cost"]["ns_per_link_step"]
    out["claims"] = claims(out, th, cl.relative(inputs, out_json))
    write_json(out_json, out, prov)
    return out


def claims(s: dict, th: dict, inputs: list[str]) -> dict:
    """The claims this summary ``s`` measures (see :mod:`.claims`); ``th`` is ``bubble.thresholds``."""
    contact = {f"bubble.thresholds.{k}": th[k] for k in ("smooth_deg", "kink_deg", "smooth_narrowing")}
    ph = s["phases"]

    def side(phase, name):
        jump, bend = ph[phase][f"{name}_jump_deg"], ph[phase][f"{name}_bend"]
        return {"jump_deg_by_n": jump["by_n"], "bend_by_n": bend["by_n"], "narrowing": bend["narrowing"],
                "call": ph[phase][f"{name}_contact"]["call"]}

    blade, free = side("blade", "pickup"), side("free", "pickup")
    out = {}
    out["bubble-blade-pickup"] = cl.entry(
        {**blade, "flank_angle_deg": s["flank_angle_deg"], "error_finest_deg": s["blade_pickup_error_finest_deg"],
         "floor_force_finest": ph["blade"]["pickup_force"]["finest"]},
        contact, cl.contact_verdict(blade["call"], "kinked"),
        cl.control("the blade withdrawn: the pick-up point of the free phase", free,
                   cl.contact_verdict(free["call"], "kinked")), inputs)
    out["bubble-free-pickup"] = cl.entry(
        {**free, "jump_over_blade_by_n": s["free_pickup_jump_over_blade_by_n"],
         "wave_speed_ratio": s["free_pickup_wave_speed_ratio"],
         "carries_blade_kink": s["free_pickup_carries_blade_kink"]},
        {**contact, "bubble.thresholds.carried_kink_rel_tolerance": th["carried_kink_rel_tolerance"]},
        cl.contact_verdict(free["call"], "smooth"),
        cl.control("the blade kept in place: the pick-up point of the blade phase", blade,
                   cl.contact_verdict(blade["call"], "smooth")), inputs)
    bi, fi = side("blade", "impact"), side("free", "impact")
    out["bubble-impact"] = cl.entry(
        {"blade": bi, "free": fi}, contact,
        cl.verdict(bi["call"] == "smooth" and fi["call"] == "kinked", fi["call"] == "kinked"), cl.NO_CONTROL, inputs)
    tol = th["force_rel_tolerance"]
    ratio = ph["free"]["impact_force_over_predicted"]["finest"]
    out["impact-force"] = cl.entry(
        {"force_over_predicted": ratio}, {"bubble.thresholds.force_rel_tolerance": tol},
        cl.verdict(ratio is not None and abs(ratio - 1.0) <= tol), cl.NO_CONTROL, inputs)
    return out
