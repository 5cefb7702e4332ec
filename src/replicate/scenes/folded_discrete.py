"""Workflow tasks of the discrete folded chain: one fall per (N, gap, dt, scheme), and the table."""

from __future__ import annotations

from pathlib import Path

from .. import folded_discrete as fd
from .. import folded_gap as gp
from ..chain.validation import order
from ..provenance import provenance, read_json, write_csv, write_json
from .contacts import frames_table

COLUMNS = {
    "N": "1",
    "gap": "L",
    "dt": "sqrt(L/g)",
    "scheme": "",
    "links": "",
    "t09_over_freefall": "1 (t(0.9 L) / sqrt(1.8 L/g))",
    "f_effective": "1 (the continuum f with the same t09)",
    "f_effective_note": "(why f_effective is None)",
    "energy_lost_at_09": "1 (of the potential energy released)",
    "support_rel_diff_f0": "1 (support force at tip drops 0.25, 0.5, 0.75 L against the continuum f = 0, worst)",
    "support_rel_diff_f_effective": "1 (the same against the continuum at the effective f)",
    "success": "",
    "completed": "",
    "message": "",
    "steps": "1",
    "substepped_pieces": "1",
    "length_error": "L",
    "wall_time_s": "s",
}


def run_one(n_links: int, gap: float, dt: float, scheme: str, params: dict, out_json: str | Path,
            frames_csv: str | Path) -> dict:
    """One release of the folded chain; a run that stops early is recorded with its message.
    Its frames (every FRAME_DT) and the support force go to ``frames_csv``."""
    r = fd.fall(n_links, gap, dt, scheme, max_halvings=params["max_halvings"])
    row = {"N": n_links, "gap": gap, "dt": dt, "scheme": scheme, "links": fd.SCHEMES[scheme]}
    row.update({k: r[k] for k in COLUMNS if k in r})
    prov = provenance(params, r.wall_time_s, N=n_links, gap=gap, dt=dt, scheme=scheme)
    write_json(out_json, {"row": row, "support_at_drops": r.support_at_drops,
                          "support_drops": list(fd.SUPPORT_DROPS)}, prov)
    write_csv(frames_csv, *frames_table(r.frames), prov)
    return row


TOLERANCES = (1e-2, 3e-3, 1e-3)  # on t(0.9 L) against the energy-conserving continuum, relative


def cheapest_within(rows: list[dict], reference: float, tolerances=TOLERANCES) -> list[dict]:
    """For each tolerance, the cheapest release (by wall time) whose t(0.9 L) / free fall is
    within it of ``reference`` (the continuum's at f = 0, an independent answer), relative; its
    fields None where no run is."""
    keys = ("scheme", "N", "gap", "dt", "wall_time_s", "t09_over_freefall")
    out = []
    for tol in tolerances:
        ok = [r for r in rows if r["success"] and abs(r["t09_over_freefall"] - reference) <= tol * reference]
        best = min(ok, key=lambda r: r["wall_time_s"], default=None)
        out.append({"tolerance": tol, **{k: None if best is None else best[k] for k in keys},
                    "error": None if best is None else abs(best["t09_over_freefall"] - reference) / reference})
    return out


def summarize(inputs: list[str | Path], params: dict, out_csv: str | Path, out_json: str | Path,
              gap_inputs: list[str | Path] = (), gap_csv: str | Path | None = None) -> dict:
    """Every run in one tidy table, sorted by scheme, gap, dt and N; and a summary: the continuum's
    t09 for f = 0, 1/2, 1; per scheme, the effective f of the finest run (largest N, then
    smallest dt and gap) that reached 0.9 L; the cheapest run within each of TOLERANCES of
    the f = 0 continuum (:func:`cheapest_within`); and, from the releases ``gap_inputs``, the
    ``finite_gap`` block (:func:`finite_gap`), its table per gap written to ``gap_csv``."""
    rows = sorted((read_json(p)["row"] for p in inputs), key=lambda r: (r["scheme"], -r["gap"], -r["dt"], r["N"]))
    cont = {f"continuum_f{f:g}": fd.continuum_t09_over_freefall(f) for f in (0.0, 0.5, 1.0)}
    wall = sum(r["wall_time_s"] for r in rows)
    prov = provenance(params, wall, **cont)
    write_csv(out_csv, {k: [r.get(k) for r in rows] for k in COLUMNS}, COLUMNS, prov)
    finest = {}
    for r in rows:
        if r["success"]:
            key = (r["N"], -r["dt"], -r["gap"])
            if r["scheme"] not in finest or key > finest[r["scheme"]][0]:
                finest[r["scheme"]] = (key, r)
    orders = {}
    for scheme in {r["scheme"] for r in rows}:
        ok = [r for r in rows if r["scheme"] == scheme and r["success"] and r["f_effective"]]
        if ok:
            dt, gap = min(r["dt"] for r in ok), min(r["gap"] for r in ok)
            series = sorted((r["N"], r["f_effective"]) for r in ok if r["dt"] == dt and r["gap"] == gap)
            orders[scheme] = order([n for n, _ in series], [f for _, f in series]) if len(series) >= 3 else None
    summary = {
        **cont,
        "cheapest_within": cheapest_within(rows, cont["continuum_f0"], TOLERANCES),
        "f_effective_order_in_n": orders,
        "runs": len(rows),
        "failed_runs": sum(not r["success"] for r in rows),
        "finest": {s: {k: r.get(k) for k in ("N", "dt", "gap", "t09_over_freefall", "f_effective", "f_effective_note",
                                             "energy_lost_at_09",
                                         "support_rel_diff_f0", "support_rel_diff_f_effective")}
                   for s, (_, r) in finest.items()},
        "continuum_support_f0": dict(zip(map(str, fd.SUPPORT_DROPS),
                                         fd.continuum_support(0.0, fd.SUPPORT_DROPS).tolist(), strict=True)),
        "wall_time_s": wall,
    }
    if gap_inputs:
        gap_rows = list({str(p): read_json(p)["row"] for p in gap_inputs}.values())
        summary["finite_gap"], table = finite_gap(gap_rows, params["finite_gap"], cont["continuum_f0"])
        if gap_csv is not None:
            fit = summary["finite_gap"]["fit"] or {}
            two = (summary["finite_gap"]["fit_derived_orders"] or {}).get("coefficients", [None, None])
            gap_prov = provenance(params["finite_gap"], summary["finite_gap"]["wall_time_s"],
                                  continuum_f0=cont["continuum_f0"], fit_a=fit.get("a"), fit_p=fit.get("p"),
                                  fit_leading=two[0], fit_next=two[1], predicted_order=gp.PREDICTED_ORDER,
                                  next_order=gp.NEXT_ORDER)
            write_csv(gap_csv, table, GAP_COLUMNS, gap_prov)
    write_json(out_json, summary, prov)
    return summary


GAP_COLUMNS = {
    "gap": "L",
    "offset_extrapolated": "1 (t(0.9 L)/t_ff minus the f = 0 continuum's, N -> infinity)",
    "offset_error": "1 (error estimate of the extrapolation)",
    "order_in_n": "1 (Richardson order of the N series)",
    "n_finest": "1",
    "offset_finest": "1 (the same at the finest N)",
    "in_fit": "(resolved: error below RESOLVED of |offset|)",
    "predicted_offset": "1 (folded_gap.predicted_offset: the release transient, an estimate of size)",
}
RELEASE_CHECK_N = (400, 800, 1600)  # the discrete chain's pull at release, against folded_gap.release_pull
RESOLVED = 0.5  # a gap's extrapolated offset enters the fit if its error is below this fraction of it


def finite_gap(rows: list[dict], cfg: dict, f0: float) -> tuple[dict, dict]:
    """The offset of t(0.9 L)/t_ff from the f = 0 continuum ``f0`` against the gap: per gap of
    ``cfg`` its RATTLE N series at ``cfg['dt']``, extrapolated (folded_gap.extrapolate_in_n); the
    fit offset = a gap^p over the resolved gaps (folded_gap.fit_power); the dt check; the derived
    prediction (folded_gap) and the computed call on the order.  Returns the block and the table."""
    ok = [r for r in rows if r["scheme"] == "rattle" and r["success"]]
    per_gap, table = [], {k: [] for k in GAP_COLUMNS}
    for gap in sorted(cfg["gaps"], reverse=True):
        series = sorted((r["N"], r["t09_over_freefall"] - f0) for r in ok
                        if r["gap"] == gap and r["dt"] == cfg["dt"] and r["N"] in cfg["n_values"])
        ns, offsets = [n for n, _ in series], [o for _, o in series]
        ext = gp.extrapolate_in_n(ns, offsets) if len(ns) == len(cfg["n_values"]) else gp.extrapolate_in_n([], [])
        resolved = ext["value"] is not None and ext["value"] < 0 and ext["error"] < RESOLVED * abs(ext["value"])
        ratio = None if ext["value"] is None else f0 + ext["value"]
        entry = {"gap": gap, "n_values": ns, "offsets": offsets, "offset_extrapolated": ext["value"],
                 "offset_error": ext["error"], "order_in_n": ext["order"], "n_finest": max(ns, default=None),
                 "offset_finest": offsets[-1] if offsets else None, "in_fit": bool(resolved),
                 "predicted_offset": gp.predicted_offset(gap),
                 "f_effective": None if ratio is None else fd.effective_f(ratio),
                 "f_effective_note": "no extrapolation" if ratio is None else fd.family_note(ratio)}
        per_gap.append(entry)
        for k in GAP_COLUMNS:
            table[k].append(entry[k])
    fitted = [e for e in per_gap if e["in_fit"]]
    ratios = [e["predicted_offset"] / e["offset_extrapolated"] for e in fitted]
    fit = (gp.fit_power(*zip(*((e["gap"], e["offset_extrapolated"], e["offset_error"]) for e in fitted), strict=True))
           if len(fitted) >= 3 else None)
    two = alt = None
    if fit is not None:
        fit["gaps"] = [e["gap"] for e in fitted]
        data = [[e[k] for e in fitted] for k in ("gap", "offset_extrapolated", "offset_error")]
        two = gp.fit_orders(*data)
        alt = gp.fit_orders(*data, orders=(gp.NEXT_ORDER, gp.NEXT_ORDER + 0.5))  # no term of order 3/2
    check_n, check_gap = sorted(cfg["n_values"])[-2], min(cfg["gaps"])
    pair = {r["dt"]: r["t09_over_freefall"] for r in ok if r["N"] == check_n and r["gap"] == check_gap}
    both = cfg["dt"] in pair and cfg["dt_check"] in pair
    tol = cfg["order_tolerance"]
    big = max(cfg["gaps"])
    pulls = [fd.release_acceleration(n, big) for n in RELEASE_CHECK_N]
    pull = gp.extrapolate_in_n(RELEASE_CHECK_N, pulls)
    block = {
        "derived": {
            "rigid_fold_speed_squared": str(gp.rigid_fold_speed_squared()),
            "rigid_fold_offset_worst": max(abs(gp.rigid_fold_t09_over_freefall(g) - f0) for g in cfg["gaps"]),
            "release_pull": str(gp.release_pull_symbolic()),
            "predicted_order": gp.PREDICTED_ORDER,
            "next_order": gp.NEXT_ORDER,
            "predicted_coefficient_small_gap": gp.predicted_coefficient(),
            "release_pull_check": {"gap": big, "N": list(RELEASE_CHECK_N), "discrete": pulls,
                                   "extrapolated": pull["value"], "continuum": gp.release_pull(big),
                                   "relative_difference": None if pull["value"] is None
                                   else abs(pull["value"] / gp.release_pull(big) - 1.0)},
        },
        "per_gap": per_gap,
        "fit": fit,
        "order_tolerance": tol,
        "order_agrees": None if fit is None else bool(abs(fit["p"] - gp.PREDICTED_ORDER) <= tol),
        "order_excess": None if fit is None else fit["p"] - gp.PREDICTED_ORDER,
        "fit_derived_orders": two,
        "fit_without_leading_order": alt,
        "leading_order_supported": None if two is None or two["chi2_per_dof"] is None else bool(
            abs(two["coefficients"][0]) >= 3 * two["errors"][0] and two["chi2_per_dof"] < alt["chi2_per_dof"]),
        "estimate_over_measured": [min(ratios), max(ratios)] if ratios else None,
        "dt_check": {"N": check_n, "gap": check_gap, "dt": cfg["dt"], "dt_check": cfg["dt_check"],
                     "t09_difference": abs(pair[cfg["dt_check"]] - pair[cfg["dt"]]) if both else None},
        "runs": len(ok),
        "wall_time_s": sum(r["wall_time_s"] for r in rows),
    }
    return block, table
