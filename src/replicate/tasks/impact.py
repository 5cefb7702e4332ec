"""Workflow task of the impact point of the chain bubble, read record by record and converged in dt.

Two claims of section VI are read here from the bubble's runs (:mod:`replicate.tasks.bubble` makes
them; this task makes none of its own):

- ``bubble-impact``: "later, the impact point undergoes a transition from smooth to kinked".  The
  blade phase's series of impact angles is bimodal (near 0 on most records, about 30 deg on some),
  so a mean over the window describes neither; each record is called kinked where its tangent jump
  exceeds ``bubble.thresholds.kink_deg``, and what is reported is the fraction of kinked records
  and the mean angle of those and of the rest, by N.  The call: after the withdrawal at least
  ``impact.thresholds.kinked_fraction`` of the records kinked, before it at most
  ``impact.thresholds.smooth_fraction`` and falling as N doubles.  The control keeps the blade in
  place: the blade phase read as both the before and the after.
- ``impact-force``: the floor's reaction at the free phase's impact over projection_momentum's
  -(sigma- - mu s0'^2) sin(theta), with its convergence in dt at the finest N (the dt series of
  ``fidelities.<f>.impact``) and in N at the bubble's dt_fixed.  The bubble's impact is slack
  (sigma- ~ 0), so this tests the momentum-flux term alone; the control drops that term, the
  prediction -sigma- sin(theta), which must fail.

Whose numbers: the prediction is the paper's (``projection_momentum``); the angles, fractions,
reactions and tensions are measurements of the discrete chain.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from replicate.infra.provenance import provenance, read_csv, read_json, write_csv, write_json
from replicate.numerics.refinement import Sweep, study
from replicate.reporting import claims as cl
from replicate.tasks.contacts import gate

PHASES = ("blade", "free")

RECORD_COLUMNS = {
    "N": "1", "dt": "c/g", "phase": "", "records": "1",
    "kinked_fraction": "1 (records whose impact jump exceeds bubble.thresholds.kink_deg)",
    "kinked_mean_deg": "deg (mean impact jump of the kinked records)",
    "rest_mean_deg": "deg (mean impact jump of the other records)", "mean_deg": "deg (mean over all records)",
}


class ImpactError(ValueError):
    """A run or a series that cannot be read as the bubble's."""


def record_split(t, jump_deg, window: tuple[float, float], kink_deg: float) -> dict:
    """The records of ``window`` (t0 <= t <= t1, the jump finite): how many, the fraction whose
    jump exceeds ``kink_deg``, and the mean jump of those, of the rest and of all (None where a
    class is empty).  Raises :class:`ImpactError` where the window holds no record."""
    t, j = np.asarray(t, float), np.asarray(jump_deg, float)
    if t.shape != j.shape or t.ndim != 1:
        raise ImpactError(f"t and jump_deg must be 1-D arrays of one length, got {t.shape} and {j.shape}")
    lo, hi = window
    sel = (t >= lo) & (t <= hi) & np.isfinite(j)
    if not sel.any():
        raise ImpactError(f"no record with a finite impact jump in the window {lo}..{hi}")
    x = j[sel]
    kinked = x > kink_deg
    return {"records": int(x.size), "kinked_fraction": float(kinked.mean()),
            "kinked_mean_deg": float(x[kinked].mean()) if kinked.any() else None,
            "rest_mean_deg": float(x[~kinked].mean()) if (~kinked).any() else None,
            "mean_deg": float(x.mean())}


def transition_call(before: list[float], after: float, smooth_fraction: float, kinked_fraction: float) -> dict:
    """The call of a transition from smooth to kinked from kinked fractions: ``before`` by N
    (rising), ``after`` at the finest N.  Smooth before: at most ``smooth_fraction`` at the finest
    N and not rising over the last doubling; kinked after: at least ``kinked_fraction``."""
    smooth = before[-1] <= smooth_fraction and (len(before) < 2 or before[-1] <= before[-2])
    kinked = after >= kinked_fraction
    return {"smooth_before": bool(smooth), "kinked_after": bool(kinked),
            "call": cl.verdict(smooth and kinked, kinked)}


def sweep(bubble: dict, impact: dict) -> Sweep:
    """The runs read: the bubble's N series at its dt_fixed, and the dt series ``impact.dt_values``
    at the finest N (``impact.n``)."""
    return Sweep({"N": tuple(bubble["n_values"]), "dt": tuple(impact["dt_values"])},
                 {"N": impact["n"], "dt": bubble["dt_fixed"]})


def summarize(run_jsons: list[str | Path], series_csvs: list[str | Path], params: dict, records_csv,
              out_json, taut_json: str | Path) -> dict:
    """The per-record table of the bubble's impact (every series given), the claims it measures,
    the free impact's force ratio studied in dt and N (``run_jsons``: every run of :func:`sweep`),
    and the taut impact's summary (``taut_json``, :mod:`replicate.tasks.taut_impact`)."""
    th, scene = params["thresholds"], params["scene"]
    windows = {"blade": tuple(scene["blade_window"]), "free": tuple(scene["free_window"])}
    rows = []
    for path in series_csvs:
        cols, _units, prov = read_csv(path)
        n, dt = int(prov["N"]), float(prov["dt"])
        for phase in PHASES:
            split = record_split(cols["t"], cols["impact_jump_deg"], windows[phase], th["kink_deg"])
            rows.append({"N": n, "dt": dt, "phase": phase, **split})
    rows.sort(key=lambda r: (-r["dt"], r["N"], r["phase"]))
    runs = [read_json(p) for p in run_jsons]
    wall = sum(r["cost"]["wall_time_s"] for r in runs)
    prov = provenance(params, wall)
    write_csv(records_csv, {k: [r[k] for r in rows] for k in RECORD_COLUMNS}, RECORD_COLUMNS, prov)
    taut = read_json(taut_json)
    out = {"records": _records_by_n(rows, params["dt_fixed"]), "force": force_study(runs, params),
           "taut": {k: taut[k] for k in ("finest", "taut_kinked_fraction", "by_tension_ratio", "slack_fraction_finest",
                                         "kinked_fraction_finest", "tension_term_tested",
                                         "taut_kinked_force_over_predicted")},
           "wall_time_s": wall, "runs": len(runs)}
    out["claims"] = claims(out, params, cl.relative([*run_jsons, *series_csvs, taut_json], out_json))
    write_json(out_json, out, prov)
    return out


def _records_by_n(rows: list[dict], dt_fixed: float) -> dict:
    """phase -> quantity -> {N: value} over the N series at ``dt_fixed``, N rising."""
    out = {}
    for r in sorted(rows, key=lambda r: r["N"]):
        if math.isclose(r["dt"], dt_fixed, rel_tol=1e-9):
            q = out.setdefault(r["phase"], {})
            for k in ("records", "kinked_fraction", "kinked_mean_deg", "rest_mean_deg", "mean_deg"):
                q.setdefault(k, {})[str(r["N"])] = r[k]
    return out


def _flux_free(phase: dict) -> float | None:
    """The control's prediction, projection_momentum without its momentum flux: -sigma- sin(theta)
    from the window's means; its ratio to the reaction (None where it is not positive)."""
    pred = -max(phase["impact_sigma"], 0.0) * math.sin(math.radians(phase["impact_jump_deg"]))
    return phase["impact_force"] / pred if pred > 0 else None


def force_study(runs: list[dict], params: dict) -> dict:
    """The free impact's reaction over the prediction along dt at the finest N (first: its finest
    dt is the value reported) and along N at the bubble's dt_fixed."""
    sw = sweep(params, params["impact"])
    free = runs

    def ratio(r):
        return r["phases"]["free"]["impact_force_over_predicted"]

    s = study(sw.along(free, "dt", ratio), sw.along(free, "N", ratio), gate=gate(params))
    by_dt, by_n = sw.along(free, "dt"), sw.along(free, "N")
    finest = by_dt[-1]
    return {
        "N": finest["N"], "dt": finest["dt"], "finest": s.finest,
        "by_dt": {f"{r['dt']:g}": ratio(r) for r in by_dt}, "by_n": {str(r["N"]): ratio(r) for r in by_n},
        "richardson_in_dt": s.richardson, "reason": s.reason, "change_in_dt": s.change_in_dt,
        "change_in_n": s.change_in_n, "error_estimate": s.error_estimate,
        "sigma_over_mu_speed_squared": finest["phases"]["free"]["impact_sigma"]
        / finest["phases"]["free"]["impact_speed"] ** 2,
        "slack_fraction": finest["phases"]["free"]["impact_slack_fraction"],
        "without_flux_by_dt": {f"{r['dt']:g}": _flux_free(r["phases"]["free"]) for r in by_dt},
        "force": finest["phases"]["free"]["impact_force"],
        "predicted": finest["phases"]["free"]["impact_force_predicted"],
        "predicted_without_flux": -max(finest["phases"]["free"]["impact_sigma"], 0.0)
        * math.sin(math.radians(finest["phases"]["free"]["impact_jump_deg"])),
    }


def claims(s: dict, params: dict, inputs: list[str]) -> dict:
    """The bubble-impact and impact-force entries of the summary ``s`` (see the module)."""
    th, ith = params["thresholds"], params["impact"]["thresholds"]
    keys = {"bubble.thresholds.kink_deg": th["kink_deg"],
            "impact.thresholds.smooth_fraction": ith["smooth_fraction"],
            "impact.thresholds.kinked_fraction": ith["kinked_fraction"]}
    imp = s["records"]
    frac = {p: list(imp[p]["kinked_fraction"].values()) for p in PHASES}
    call = transition_call(frac["blade"], frac["free"][-1], ith["smooth_fraction"], ith["kinked_fraction"])
    kept = transition_call(frac["blade"], frac["blade"][-1], ith["smooth_fraction"], ith["kinked_fraction"])
    out = {"bubble-impact": cl.entry(
        {p: {k: imp[p][k] for k in ("kinked_fraction", "kinked_mean_deg", "rest_mean_deg", "mean_deg", "records")}
         for p in PHASES} | {k: call[k] for k in ("smooth_before", "kinked_after")},
        keys, call["call"],
        cl.control("the blade kept in place: the blade phase's impact read as both the before and the after",
                   {"kinked_fraction": frac["blade"][-1], **{k: kept[k] for k in ("smooth_before", "kinked_after")}},
                   kept["call"]), inputs)}
    f, tol = s["force"], th["force_rel_tolerance"]
    ratio = f["finest"]
    changes = [c for c in (f["change_in_dt"], f["change_in_n"]) if c is not None]
    near = ratio is not None and abs(ratio - 1.0) <= tol
    converged = len(changes) == 2 and max(changes) <= tol
    ctrl = f["without_flux_by_dt"][f"{f['dt']:g}"]
    t = s["taut"]
    taut_ratio = t["taut_kinked_force_over_predicted"]
    taut_ok = t["tension_term_tested"] and taut_ratio is not None and abs(taut_ratio - 1.0) <= tol
    out["impact-force"] = cl.entry(
        {"scene": "bubble, free phase", "N": f["N"], "dt": f["dt"], "force_over_predicted": ratio,
         "by_dt": f["by_dt"], "by_n": f["by_n"], "change_in_dt": f["change_in_dt"], "change_in_n": f["change_in_n"],
         "sigma_over_mu_speed_squared": f["sigma_over_mu_speed_squared"], "slack_fraction": f["slack_fraction"],
         "taut": {"taut_kinked_fraction": t["taut_kinked_fraction"]["finest"],
                  "taut_kinked_fraction_by_n": t["taut_kinked_fraction"]["by_n"],
                  "slack_fraction": t["slack_fraction_finest"], "kinked_fraction": t["kinked_fraction_finest"],
                  "tension_term_tested": t["tension_term_tested"], "force_over_predicted": taut_ratio}},
        {"bubble.thresholds.force_rel_tolerance": tol,
         "taut_impact.thresholds.taut_kinked_min": params["taut_kinked_min"]},
        cl.verdict(near and converged and taut_ok, near),
        cl.control("the momentum flux dropped: the reaction over -sigma- sin(theta)",
                   {"force_over_predicted": ctrl, "force": f["force"], "predicted": f["predicted_without_flux"]},
                   cl.verdict(ctrl is not None and abs(ctrl - 1.0) <= tol)), inputs)
    return out
