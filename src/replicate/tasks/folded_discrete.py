"""Workflow tasks of the discrete folded chain: one fall per (N, gap, dt, scheme), and the table."""

from __future__ import annotations

from pathlib import Path

from replicate.chain_scenes import folded_discrete
from replicate.infra.config import folded_discrete_sweep
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.numerics.refinement import order
from replicate.tasks.contacts import frames_table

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
    r = folded_discrete.fall(n_links, gap, dt, scheme, max_halvings=params["max_halvings"])
    row = {"N": n_links, "gap": gap, "dt": dt, "scheme": scheme, "links": folded_discrete.SCHEMES[scheme]}
    row.update({k: r[k] for k in COLUMNS if k in r})
    prov = provenance(params, r.wall_time_s, N=n_links, gap=gap, dt=dt, scheme=scheme)
    write_json(out_json, {"row": row, "support_at_drops": r.support_at_drops,
                          "support_drops": list(folded_discrete.SUPPORT_DROPS)}, prov)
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
              blocks: dict | None = None) -> dict:
    """Every run in one tidy table, sorted by scheme, gap, dt and N; and a summary: the continuum's
    t09 for f = 0, 1/2, 1; per scheme, the effective f of the finest run (largest N, then
    smallest dt and gap) that reached 0.9 L; the cheapest run within each of TOLERANCES of
    the f = 0 continuum (:func:`cheapest_within`); and ``blocks`` (such as ``finite_gap``, from
    :mod:`replicate.tasks.folded_gap`) as they are."""
    rows = sorted((read_json(p)["row"] for p in inputs), key=lambda r: (r["scheme"], -r["gap"], -r["dt"], r["N"]))
    cont = {f"continuum_f{f:g}": folded_discrete.continuum_t09_over_freefall(f) for f in (0.0, 0.5, 1.0)}
    wall = sum(r["wall_time_s"] for r in rows)
    prov = provenance(params, wall, **cont)
    write_csv(out_csv, {k: [r.get(k) for r in rows] for k in COLUMNS}, COLUMNS, prov)
    finest = {}
    for r in rows:
        if r["success"]:
            key = (r["N"], -r["dt"], -r["gap"])
            if r["scheme"] not in finest or key > finest[r["scheme"]][0]:
                finest[r["scheme"]] = (key, r)
    # per scheme, the order in N of the effective f (against the f = 0 continuum) at the
    # smallest dt and gap, over the releases that reached 0.9 L
    sweep, orders = folded_discrete_sweep(params), {}
    for scheme in params["schemes"]:
        ok = [r for r in sweep.along(rows, "N", gap=min(params["gaps"]), scheme=scheme)
              if r["success"] and r["f_effective"]]
        orders[scheme] = order([r["N"] for r in ok], [r["f_effective"] for r in ok]) if len(ok) >= 3 else None
    drops = folded_discrete.SUPPORT_DROPS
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
        "continuum_support_f0": dict(zip(map(str, drops), folded_discrete.continuum_support(0.0, drops).tolist(),
                                         strict=True)),
        "wall_time_s": wall,
    }
    summary.update(blocks or {})
    write_json(out_json, summary, prov)
    return summary

