"""Workflow task of the folded chain at a finite gap: the offset of t(0.9 L)/t_ff from the f = 0
continuum against the gap, from the RATTLE releases of :mod:`replicate.tasks.folded_discrete`."""

from __future__ import annotations

from pathlib import Path

from replicate.chain_scenes import folded_discrete as fd
from replicate.chain_scenes import folded_gap as gp
from replicate.infra.provenance import provenance, read_json, write_csv

GAP_COLUMNS = {
    "gap": "L",
    "offset_extrapolated": "1 (t(0.9 L)/t_ff minus the f = 0 continuum's, N -> infinity)",
    "offset_error": "1 (error estimate of the extrapolation)",
    "order_in_n": "1 (Richardson order of the N series)",
    "n_finest": "1",
    "offset_finest": "1 (the same at the finest N)",
    "in_fit": "(resolved: error below finite_gap.resolved_fraction of |offset|)",
    "predicted_offset": "1 (folded_gap.predicted_offset: the release transient, an estimate of size)",
}
RELEASE_CHECK_N = (400, 800, 1600)  # the discrete chain's pull at release, against folded_gap.release_pull


def finite_gap(rows: list[dict], cfg: dict, f0: float, check: tuple[int, float]) -> tuple[dict, dict]:
    """The offset of t(0.9 L)/t_ff from the f = 0 continuum ``f0`` against the gap: per gap of
    ``cfg`` its RATTLE N series at ``cfg['dt']``, extrapolated (folded_gap.extrapolate_in_n); the
    fit offset = a gap^p over the resolved gaps (folded_gap.fit_power) and the fit in the derived
    orders (folded_gap.fit_orders); the dt check (``cfg['dt']`` against ``cfg['dt_check']`` at
    ``check`` = (N, gap)); the derived prediction (folded_gap) and the computed calls on the
    order.  Returns the block and the table."""
    ok = [r for r in rows if r["scheme"] == "rattle" and r["success"]]
    per_gap, table = [], {k: [] for k in GAP_COLUMNS}
    for gap in sorted(cfg["gaps"], reverse=True):
        series = sorted((r["N"], r["t09_over_freefall"] - f0) for r in ok
                        if r["gap"] == gap and r["dt"] == cfg["dt"] and r["N"] in cfg["n_values"])
        ns, offsets = [n for n, _ in series], [o for _, o in series]
        ext = gp.extrapolate_in_n(ns, offsets) if len(ns) == len(cfg["n_values"]) else gp.extrapolate_in_n([], [])
        resolved = (ext["value"] is not None and ext["value"] < 0
                    and ext["error"] < cfg["resolved_fraction"] * abs(ext["value"]))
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
    check_n, check_gap = check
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
        "resolved_fraction": cfg["resolved_fraction"],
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



def summarize_gap(inputs: list[str | Path], params: dict, out_csv: str | Path) -> dict:
    """The ``finite_gap`` block (:func:`finite_gap`, settings ``params['finite_gap']``, the dt
    check at the sweep's ``n_fixed`` and ``gap_fixed``) from the releases ``inputs`` (each file
    once); its table per gap goes to ``out_csv``, with the fits in the provenance (for the figure)."""
    rows = list({str(p): read_json(p)["row"] for p in inputs}.values())
    f0 = fd.continuum_t09_over_freefall(0.0)
    cfg = params["finite_gap"]
    block, table = finite_gap(rows, cfg, f0, (params["n_fixed"], params["gap_fixed"]))
    fit = block["fit"] or {}
    two = (block["fit_derived_orders"] or {}).get("coefficients", [None, None])
    prov = provenance({**cfg, "n_fixed": params["n_fixed"], "gap_fixed": params["gap_fixed"]}, block["wall_time_s"],
                      continuum_f0=f0, fit_a=fit.get("a"), fit_p=fit.get("p"),
                      fit_leading=two[0], fit_next=two[1], predicted_order=gp.PREDICTED_ORDER,
                      next_order=gp.NEXT_ORDER)
    write_csv(out_csv, table, GAP_COLUMNS, prov)
    return block
