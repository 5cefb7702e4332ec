"""Workflow tasks of the lowering threshold from rest: one job per line (N, dt, initial height,
length, ramp time) over the grid of lowering speeds, and the summary over the lines."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from replicate.chain_scenes import lowering_threshold as lt
from replicate.chain_scenes import touchdown
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.numerics.refinement import Gate, study, sweep_of
from replicate.reporting import claims as cl
from replicate.tasks.contacts import finite_or_none

FORCE, SPEED = "mu g a", "sqrt(g a)"
AXES = ("initial_height", "length", "ramp_time")
COUNTS = ("above_with_reaction", "above_without_reaction", "below_with_reaction", "below_without_reaction",
          "slack", "no_contact", "taut")
RECORD_COLUMNS = {
    "N": "1", "dt": "sqrt(a/g)", "initial_height": "a", "length": "a", "ramp_time": "sqrt(a/g)",
    "speed": SPEED + " (lowering speed V)", "t": "sqrt(a/g)", "fairlead_y": "a", "in_band": "1 (0/1)",
    "reaction": FORCE + " (floor's concentrated reaction P.N)", "criterion": "1 (|s0'| / sqrt(sigma-/mu))",
    "sigma": FORCE + " (sigma-)", "jump_deg": "deg", "touchdown_speed": SPEED + " (|s0'|)",
}
THRESHOLD_COLUMNS = {
    "initial_height": "a", "length": "a", "ramp_time": "sqrt(a/g)", "N": "1", "dt": "sqrt(a/g)",
    "threshold": SPEED + " (half the taut measuring records kinked; measured, discrete chain)",
    "criterion_threshold": SPEED + " (half the taut measuring records with c > 1; measured)",
    "kinked_fraction_max": "1 (the largest share of a speed's taut measuring records that is kinked)",
    "slack_threshold": SPEED + " (half the measuring records slack, sigma- <= slack_tension; measured)",
    "quasi_static_threshold": SPEED + " (this project's quasi-static estimate)",
    "noise_floor": FORCE + " (99 % of |P.N| on the slowly lowered line; empty off the fixed line)",
    "sigma_median": FORCE + " (sigma- over the measuring records, median over the speeds; H = 1)",
    "surge_period_at_measuring_height": "sqrt(a/g) (the laid part's surge on the catenary, this project's estimate)",
    "lock_onset": SPEED + " (the band's criterion first rises through lock_level here; measured)",
    "lock_bracket_half_rel": "1 (half the grid interval holding the onset, over the onset)",
    "criterion_locked": "1 (the band's criterion, median over the speeds from the lock onset up, slack bands apart)",
    "sigma_locked": FORCE + " (the band's sigma-, median over the same speeds)",
    "touchdown_speed_locked": SPEED + " (the band's |ds0/dt|, median over the same speeds)",
    "balance_smooth": "1 (kappa (sigma- - mu s0'^2) / mu g, median over the speeds below the lock: 1 if smooth)",
    "balance_locked": "1 (the same over the speeds from the lock onset up)",
    "wall_time_s": "s",
}
TALLY_COLUMNS = {
    "initial_height": "a", "length": "a", "ramp_time": "sqrt(a/g)", "N": "1", "dt": "sqrt(a/g)",
    "speed": SPEED, "records": "1 (band: the measuring records; all: every record of the run)",
    **{k: "1 (records)" for k in COUNTS},
    "kinked_fraction": "1 (of taut records)", "criterion_fraction": "1 (of taut records)",
    "band_touchdown_speed": SPEED + " (ds0/dt, one slope over the band; band rows only)",
    "band_sigma": FORCE + " (sigma-, the band's median; band rows only)",
    "band_criterion": "1 (|ds0/dt| / sqrt(sigma-/mu) of the band's state; empty if slack; band rows only)",
    "balance": "1 (kappa (sigma- - mu s0'^2) / mu g, the band's median; 1 at a smooth touchdown; band rows only)",
    "band_sigma_laid": FORCE + " (H + mu s0 x0'', the laid part's balance from its end's motion, the band's median; "
                               "band rows only)",
}
BAND_KEYS = {"band_touchdown_speed": "touchdown_speed", "band_sigma": "sigma", "band_criterion": "criterion"}


def sweep(params: dict):
    """The lines of the study: the N and dt series at the fixed line, and one series each of
    the initial height, the length and the ramp time (:func:`sweep_of`)."""
    return sweep_of(params, **{a: (params[a]["values"], params[a]["fixed"]) for a in AXES})


def tag(run: dict) -> str:
    """The file name of one line's job."""
    return (f"N{run['N']}_dt{run['dt']:g}_h{run['initial_height']:g}_L{run['length']:g}"
            f"_T{run['ramp_time']:g}")


def _line(params: dict, h0: float, length: float) -> touchdown.Line:
    return touchdown.Line(length=length, height=h0, **params["line"])


def _records(speed: float, s: dict) -> dict:
    m = s["in_band"]
    return {"speed": np.full(int(m.sum()), speed), "t": s["t"][m], "fairlead_y": s["fairlead_y"][m],
            "in_band": np.ones(int(m.sum()), int), "reaction": s["force"][m], "criterion": s["criterion"][m],
            "sigma": s["sigma"][m], "jump_deg": np.degrees(s["jump"][m]), "touchdown_speed": np.abs(s["speed"][m])}


def line_study(n_links: int, dt: float, h0: float, length: float, ramp_time: float, params: dict) -> tuple[dict, dict]:
    """Lower one line from rest at every speed of ``speeds``: per speed the tally of its
    measuring records and of all its records; on the fixed line, also at ``slow_speed`` (the
    noise floor of the reaction and the claim's control).  Returns the line's results and its
    measuring records (columns of :data:`RECORD_COLUMNS`)."""
    line, th = _line(params, h0, length), params["thresholds"]
    fixed = all(math.isclose(v, params[a]["fixed"]) for a, v in zip(AXES, (h0, length, ramp_time), strict=True))
    speeds = sorted(params["speeds"]) + ([params["slow_speed"]] if fixed else [])
    per, rec, wall = [], [], 0.0
    for v in speeds:
        r = lt.lower(line, n_links, dt, v, ramp_time, params["measure_height"], params["band"],
                     params["record_dt"], params["max_halvings"])
        s, wall = r["series"], wall + r["wall_time_s"]
        state = lt.band_state(s, s["in_band"], th["slack_tension"])
        speed = np.nan if state["touchdown_speed"] is None else state["touchdown_speed"]
        laid = _median(lt.laid_part_tension(s["t"], s["floor_end_x"], s["touchdown_s"])[s["in_band"]])
        taut = state["slack"] is False  # sigma- of a band with a state, above slack_tension
        row = {"band_state": state, "sigma_laid": laid,
               "laid_ratio": laid / state["sigma"] if taut and laid is not None else None,
               "massless_ratio": 1.0 / state["sigma"] if taut else None,
               "quasi_static_ratio": lt.quasi_static_laid_tension(params["measure_height"], v, length) / state["sigma"]
               if taut else None,
               "balance": _median(lt.smooth_touchdown_balance(s["curvature"], s["sigma"], speed)[s["in_band"]]),
               "speed": v, "control": v == params["slow_speed"] and fixed, "wall_time_s": r["wall_time_s"],
               "band": lt.tally_of(s, s["in_band"], th["reaction_min"], th["slack_tension"]),
               "all": lt.tally_of(s, np.ones(len(s["t"]), bool), th["reaction_min"], th["slack_tension"]),
               "criterion_median": _median(s["criterion"][s["in_band"]]),
               "reaction_median": _median(s["force"][s["in_band"]]),
               "sigma_median": _median(s["sigma"][s["in_band"]]),
               "jump_deg_median": _median(np.degrees(s["jump"][s["in_band"]]))}
        if row["control"]:
            row["noise_floor"] = lt.noise_floor(s)
        per.append(row)
        rec.append(_records(v, s))
    grid = [p for p in per if not p["control"]]
    vs = [p["speed"] for p in grid]
    level = th["kinked_level"]
    out = {"N": n_links, "dt": dt, "initial_height": h0, "length": length, "ramp_time": ramp_time,
           "speeds": per, "wall_time_s": wall,
           "threshold": lt.rising_crossing(vs, [p["band"]["kinked_fraction"] for p in grid], level),
           "criterion_threshold": lt.rising_crossing(vs, [p["band"]["criterion_fraction"] for p in grid], level),
           "slack_threshold": lt.rising_crossing(vs, [_slack(p["band"]) for p in grid], level),
           "kinked_fraction_max": max((p["band"]["kinked_fraction"] for p in grid
                                       if p["band"]["kinked_fraction"] is not None), default=None),
           "noise_floor": next((p["noise_floor"] for p in per if p["control"]), None),
           "sigma_median": _median([p["sigma_median"] for p in grid if p["sigma_median"] is not None]),
           "surge_period_at_measuring_height": lt.surge_period(params["measure_height"], length),
           "surge_period_at_start": lt.surge_period(h0, length),
           **_lock(grid, per, th["lock_level"], th["locked_slack_max"])}
    cols = {k: np.concatenate([r[k] for r in rec]) for k in RECORD_COLUMNS if k not in LINE_KEYS}
    n = len(cols["speed"])
    cols.update({k: np.full(n, out[k], float) for k in LINE_KEYS})
    return out, cols


LINE_KEYS = ("N", "dt", "initial_height", "length", "ramp_time")
# sigma- read as the laid part's balance, as H alone, and as H plus the laid part's quasi-static pull
LAID_KEYS = ("laid", "massless", "quasi_static")


def _lock(grid: list[dict], per: list[dict], level: float, slack_max: float) -> dict:
    """The lock onset over the grid (:func:`lt.lock_onset` of the bands' states), the locked
    state (medians over the grid's taut bands from the onset up with at most ``slack_max`` of
    their records slack), and the smooth-touchdown balance of each band below the onset (the slow
    control included) and of the locked bands."""
    lock = lt.lock_onset([p["speed"] for p in grid], [p["band_state"] for p in grid], level)
    onset = lock["onset"]

    def taut(p):
        share = _slack(p["band"])
        return p["band_state"]["criterion"] is not None and share is not None and share <= slack_max

    locked = [p for p in grid if onset is not None and p["speed"] >= onset and taut(p)]
    smooth = [p for p in per if p["band_state"]["criterion"] is not None and p["band_state"]["criterion"] < level
              and (onset is None or p["speed"] < onset)]

    def med(rows, key):
        return _median([abs(p["band_state"][key]) for p in rows])

    bracket = lock["bracket"]
    above_one = [p["speed"] for p in grid if taut(p) and p["band_state"]["criterion"] > 1.0]
    return {"lock_onset": onset, "lock_bracket": bracket, "lock_reason": lock["reason"], "lock_rise": lock["rise"],
            "taut_bands_above_one": above_one,
            "lock_bracket_half_rel": (bracket[1] - bracket[0]) / 2 / onset if bracket else None,
            "criterion_locked": med(locked, "criterion"), "sigma_locked": med(locked, "sigma"),
            "touchdown_speed_locked": med(locked, "touchdown_speed"),
            "balance_smooth": _median([p["balance"] for p in smooth if p["balance"] is not None]),
            "balance_locked": _median([p["balance"] for p in locked if p["balance"] is not None]),
            "balance_smooth_bands": [p["balance"] for p in smooth if p["balance"] is not None],
            "balance_locked_bands": [p["balance"] for p in locked if p["balance"] is not None],
            **{f"{k}_{w}_bands": [p[f"{k}_ratio"] for p in rows if p[f"{k}_ratio"] is not None]
               for k in LAID_KEYS for w, rows in (("smooth", smooth), ("locked", locked))},
            "turn_needed_locked_bands": [x for x in (_turn_needed(p) for p in locked) if x is not None],
            "turn_measured_locked_bands": [p["jump_deg_median"] for p in locked if p["jump_deg_median"] is not None],
            "smooth_speeds": [p["speed"] for p in smooth], "locked_speeds": [p["speed"] for p in locked]}


def _turn_needed(p: dict) -> float | None:
    """The turn (deg) at which the paper's jump condition, ``momentum_jump_modified`` with a
    vertical reaction, puts the laid side's tension at the band's measured H + mu s0 x0'':
    sigma+/sigma- = cos theta + c^2 (1 - cos theta), c the band's criterion; None where no turn
    gives it (c >= 1, or the ratio outside [2 c^2 - 1, 1])."""
    r, c = p["laid_ratio"], p["band_state"]["criterion"]
    if r is None or c is None or not c < 1.0:
        return None
    cos = (r - c * c) / (1.0 - c * c)
    return math.degrees(math.acos(cos)) if -1.0 <= cos <= 1.0 else None


def threshold_runs(params: dict, records_csv, out_json) -> dict:
    """Every line of the study (:func:`sweep`), one after another: their results (``out_json``)
    and their measuring records (``records_csv``: empty where a record has no value)."""
    lines, recs = [], []
    for run in sweep(params).runs():
        out, cols = line_study(run["N"], run["dt"], run["initial_height"], run["length"], run["ramp_time"], params)
        lines.append(out)
        recs.append(cols)
    surges = [{"length": length, "N": params["n_fixed"], "dt": params["dt_fixed"],
               **lt.surge(_line(params, params["measure_height"], length), params["n_fixed"], params["dt_fixed"],
                          params["surge"]["duration"], params["surge"]["kick"], params["record_dt"])}
              for length in params["length"]["values"]]
    wall = sum(x["wall_time_s"] for x in lines) + sum(x["wall_time_s"] for x in surges)
    prov = provenance(params, wall)
    cols = {k: [finite_or_none(v) for v in np.concatenate([r[k] for r in recs])] for k in RECORD_COLUMNS}
    write_csv(records_csv, cols, RECORD_COLUMNS, prov)
    write_json(out_json, {"lines": lines, "surge": surges, "wall_time_s": wall}, prov)
    return {"lines": lines, "surge": surges}


def _resolution(st) -> float | None:
    """The larger of the last changes in N and in dt relative to the finest value: how finely the
    numerics pin it (None without a finest value or a change)."""
    ch = [abs(c) for c in (st.change_in_n, st.change_in_dt) if c is not None]
    return max(ch) / abs(st.finest) if ch and st.finest else None


def _quantiles(values) -> dict:
    """The 10th, 50th and 90th percentiles of the values, and how many there are."""
    v = np.asarray([x for x in values if x is not None], float)
    if not v.size:
        return {"p10": None, "p50": None, "p90": None, "count": 0}
    p10, p50, p90 = (float(q) for q in np.percentile(v, [10, 50, 90]))
    return {"p10": p10, "p50": p50, "p90": p90, "count": int(v.size)}


def _ratios(values) -> dict:
    """The percentiles of the ratios (``ratio``) and of their distances from 1 (``error``)."""
    return {"ratio": _quantiles(values), "error": _quantiles([abs(v - 1.0) for v in values])}


def _spread_of(values) -> dict:
    """The median, least and largest of the lines' values that exist, and how many there are."""
    v = [x for x in values if x is not None]
    return {"median": _median(v), "min": min(v) if v else None, "max": max(v) if v else None, "lines": len(v)}


def _slack(t: dict) -> float | None:
    n = t["slack"] + t["taut"]
    return t["slack"] / n if n else None


def _median(x) -> float | None:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(np.median(x)) if x.size else None


def _pool(rows: list[dict], key: str) -> dict:
    return {k: int(sum(r[key][k] for r in rows)) for k in COUNTS}


def _rates(c: dict) -> dict:
    """How often a reaction appears with the criterion above and below 1."""
    above = c["above_with_reaction"] + c["above_without_reaction"]
    below = c["below_with_reaction"] + c["below_without_reaction"]
    return {"reaction_given_above": c["above_with_reaction"] / above if above else None,
            "reaction_given_below": c["below_with_reaction"] / below if below else None,
            "above": above, "below": below}


def threshold_summary(lines_json: str | Path, params: dict, out_csv, tally_csv, out_json,
                      claim_thresholds: dict) -> dict:
    """The thresholds of every line (``threshold.csv``), the per-speed tallies (``tally.csv``),
    their studies in N and dt and across the initial height, the length and the ramp time,
    the pooled per-record table of ``projection_momentum`` and the claims block."""
    runs = read_json(lines_json)
    lines, surges = list(runs["lines"]), list(runs.get("surge", []))
    wall = sum(x["wall_time_s"] for x in lines) + sum(x["wall_time_s"] for x in surges)
    qs = lt.quasi_static_threshold(params["measure_height"])
    prov = provenance(params, wall, quasi_static_threshold=qs)
    lines.sort(key=lambda x: (x["initial_height"], x["length"], x["ramp_time"], -x["dt"], x["N"]))
    write_csv(out_csv, {k: [qs if k == "quasi_static_threshold" else x[k] for x in lines]
                        for k in THRESHOLD_COLUMNS}, THRESHOLD_COLUMNS, prov)
    rows = [{**{a: x[a] for a in ("initial_height", "length", "ramp_time", "N", "dt")}, "speed": p["speed"],
             "records": which, **{k: p[which][k] for k in (*COUNTS, "kinked_fraction", "criterion_fraction")},
             **{k: p["band_state"][v] if which == "band" else None for k, v in BAND_KEYS.items()},
             "balance": p["balance"] if which == "band" else None,
             "band_sigma_laid": p["sigma_laid"] if which == "band" else None}
            for x in lines for p in x["speeds"] for which in ("band", "all")]
    write_csv(tally_csv, {k: [r[k] for r in rows] for k in TALLY_COLUMNS}, TALLY_COLUMNS, prov)
    sw, gate = sweep(params), Gate(**params["refinement"])
    out = {"quasi_static_threshold": qs, "wall_time_s": wall, "lines": len(lines),
           "runs": sum(len(x["speeds"]) for x in lines)}
    for key in ("threshold", "criterion_threshold", "slack_threshold", "lock_onset", "criterion_locked"):
        def q(x, key=key):
            return x[key]

        st = study(sw.along(lines, "N", q), sw.along(lines, "dt", q), gate=gate)
        fixed_line = sw.along(lines, "N")[-1]
        across = {a: {f"{x[a]:g}": x[key] for x in sw.along(lines, a)} for a in AXES}
        at_fixed = {a: across[a][f"{params[a]['fixed']:g}"] for a in AXES}
        out[key] = {"finest": st.finest, "N": fixed_line["N"], "dt": fixed_line["dt"], "richardson": st.richardson,
                    "reason": st.reason, "change_in_n": st.change_in_n, "change_in_dt": st.change_in_dt,
                    "by_n": {str(x["N"]): x[key] for x in sw.along(lines, "N")},
                    "by_dt": {str(x["dt"]): x[key] for x in sw.along(lines, "dt")},
                    "across": across,
                    "spread": {a: lt.relative_spread(list(across[a].values()), at_fixed[a]) for a in AXES},
                    "resolution": _resolution(st)}
    half = out["lock_onset"]["bracket_half_rel"] = sw.along(lines, "N")[-1]["lock_bracket_half_rel"]
    out["lock_onset"]["rise"] = _spread_of([x["lock_rise"] for x in lines])
    out["lock_onset"]["taut_bands_above_one"] = sum(len(x["taut_bands_above_one"]) for x in lines)
    out["lock_onset"]["lines_with_taut_bands_above_one"] = sum(bool(x["taut_bands_above_one"]) for x in lines)
    res = out["lock_onset"]["resolution"]
    out["lock_onset"]["resolution_with_grid"] = None if res is None or half is None else max(res, half)
    fixed_line = sw.along(lines, "N")[[x["N"] for x in sw.along(lines, "N")].index(params["n_fixed"])]
    out["fixed_line"] = {k: fixed_line[k] for k in (*LINE_KEYS, "sigma_median", "surge_period_at_measuring_height",
                                                    "surge_period_at_start", "kinked_fraction_max", "lock_onset",
                                                    "criterion_locked", "sigma_locked", "touchdown_speed_locked",
                                                    "balance_smooth", "balance_locked", "smooth_speeds",
                                                    "locked_speeds", "lock_bracket", "lock_reason")}
    out["kinked_fraction_max"] = max((x["kinked_fraction_max"] for x in lines if x["kinked_fraction_max"] is not None),
                                     default=None)
    out["fixed_line"]["ramp_over_surge_period"] = fixed_line["ramp_time"] / fixed_line["surge_period_at_start"]
    # the surge held at the measuring height, per length: each reading a {length: value} map
    out["surge"] = {k: {f"{x['length']:g}": x[k] for x in surges}
                    for k in ("period", "estimate", "decay", "amplitude_first", "amplitude_last", "sigma_min",
                              "sigma_max", "reason")}
    out["surge"].update(N=params["n_fixed"], dt=params["dt_fixed"], **params["surge"])
    fixed_surge = out["surge"]["period"].get(f"{fixed_line['length']:g}")
    if fixed_line["lock_onset"] is not None:  # the descent from the start to the measuring height, at the lock onset
        descent = lt.measuring_time(fixed_line["initial_height"], fixed_line["lock_onset"], fixed_line["ramp_time"],
                                    params["measure_height"], params["band"])
        out["fixed_line"]["descent_time_at_lock"] = descent
        out["fixed_line"]["descent_over_surge_period"] = descent / fixed_line["surge_period_at_measuring_height"]
        out["fixed_line"]["descent_over_measured_surge"] = descent / fixed_surge if fixed_surge else None
    fastest = max((p for p in fixed_line["speeds"] if not p["control"]), key=lambda p: p["speed"])
    out["fixed_line"]["fastest"] = {k: fastest[k] for k in ("speed", "jump_deg_median", "sigma_median")}
    out["fixed_line"]["fastest"]["slack_fraction"] = _slack(fastest["band"])
    out["sigma_median_across"] = {a: {f"{x[a]:g}": x["sigma_median"] for x in sw.along(lines, a)} for a in AXES}
    out["sigma_locked_across"] = {a: {f"{x[a]:g}": x["sigma_locked"] for x in sw.along(lines, a)} for a in AXES}
    out["balance"] = {w: {**_spread_of([x[f"balance_{w}"] for x in lines]),
                          "bands": _quantiles([b for x in lines for b in x[f"balance_{w}_bands"]])}
                      for w in ("smooth", "locked")}
    out["laid_part"] = {w: {k: _ratios([b for x in lines for b in x[f"{k}_{w}_bands"]]) for k in LAID_KEYS}
                        for w in ("smooth", "locked")}
    out["laid_part"]["locked_turn_deg"] = {k: _quantiles([b for x in lines for b in x[f"turn_{k}_locked_bands"]])
                                           for k in ("needed", "measured")}
    lock_level, hm = params["thresholds"]["lock_level"], params["measure_height"]
    lengths = [x["length"] for x in sw.along(lines, "length")]
    by_length = {f"{x:g}": lt.quasi_static_onset(lock_level, hm, x) for x in lengths}
    at_level_one = {f"{x:g}": lt.quasi_static_onset(1.0, hm, x) for x in lengths}
    fixed_length = f"{params['length']['fixed']:g}"
    out["quasi_static_onset"] = {
        "level": lock_level, "massless": lock_level * lt.quasi_static_threshold(hm), "by_length": by_length,
        "spread": lt.relative_spread(list(by_length.values()), by_length[fixed_length]),
        "at_level_one": at_level_one,
        "at_level_one_spread": lt.relative_spread(list(at_level_one.values()), at_level_one[fixed_length])}
    grid = [p for x in lines for p in x["speeds"] if not p["control"]]
    control = [p for x in lines for p in x["speeds"] if p["control"]]
    out["records"] = {w: {**_pool(grid, w), **_rates(_pool(grid, w))} for w in ("band", "all")}
    floors = {str(x["N"]) + "_" + f"{x['dt']:g}": x["noise_floor"] for x in lines if x["noise_floor"] is not None}
    out["noise_floor"] = {"by_run": floors, "max": max(floors.values()) if floors else None,
                          "reaction_min": params["thresholds"]["reaction_min"]}
    out["noise_floor"]["below_reaction_min"] = (out["noise_floor"]["max"] is not None
                                                and out["noise_floor"]["max"] < params["thresholds"]["reaction_min"])
    out["control"] = {"speed": params["slow_speed"], **_pool(control, "band"), **_rates(_pool(control, "band"))}
    out["claims"] = threshold_claims(out, params["thresholds"], claim_thresholds, cl.relative([lines_json], out_json))
    write_json(out_json, out, prov)
    return out


def _verdict(records: dict, spreads: dict, found: bool, th: dict, claim_th: dict) -> tuple[str, dict]:
    """The lowering-threshold test on a set of records: reproduced if a threshold is found,
    independent of every protocol axis within ``independence_rel``, and reactions follow the
    criterion (a reaction on at most ``violation_max`` of the records below 1, and on a larger
    share of those above 1: the criterion allows a kink, it does not make one); partly if the
    per-record test alone passes."""
    tol, vmax = claim_th["independence_rel"], claim_th["violation_max"]
    below, above = records["reaction_given_below"], records["reaction_given_above"]
    follows = below is not None and above is not None and below <= vmax and above > below
    independent = found and all(s is not None and s <= tol for s in spreads.values())
    return cl.verdict(follows and independent, follows), {"reactions_follow_criterion": follows,
                                                         "independent": independent}


def _laid_flags(laid: dict, claim_th: dict) -> dict:
    """Where the start enters: below the lock, sigma- is the laid part's balance H + mu s0 x0''
    within ``laid_balance_max`` (median over the bands), and the massless laid part (sigma- = H,
    the quasi-static estimate's assumption: the check's control) is off by more."""
    tol, smooth = claim_th["laid_balance_max"], laid["smooth"]
    err, ctrl = smooth["laid"]["error"]["p50"], smooth["massless"]["error"]["p50"]
    return {"laid_part_balance_error": err, "massless_laid_part_error": ctrl,
            "quasi_static_laid_part_error": smooth["quasi_static"]["error"]["p50"],
            "start_enters_through_laid_part": err is not None and ctrl is not None and err <= tol < ctrl}


def threshold_claims(s: dict, th: dict, claim_th: dict, inputs: list[str]) -> dict:
    """The lowering-threshold claim (``claim_th``: config ``claims.lowering_threshold``) and its
    control, the line lowered slowly at ``slow_speed``."""
    t, lock = s["threshold"], s["lock_onset"]
    call, flags = _verdict(s["records"]["band"], lock["spread"], lock["finest"] is not None and
                           s["noise_floor"]["below_reaction_min"], th, claim_th)
    ctrl_call, ctrl_flags = _verdict(s["control"], lock["spread"], False, th, claim_th)
    measured = {"threshold": t["finest"], "criterion_threshold": s["criterion_threshold"]["finest"],
                "N": t["N"], "dt": t["dt"], "quasi_static_threshold": s["quasi_static_threshold"],
                "slack_threshold": s["slack_threshold"]["finest"],
                "spread": t["spread"], "criterion_spread": s["criterion_threshold"]["spread"],
                "slack_spread": s["slack_threshold"]["spread"],
                "records": s["records"]["band"], "noise_floor": s["noise_floor"]["max"],
                "lock_onset": s["lock_onset"]["finest"], "lock_onset_spread": s["lock_onset"]["spread"],
                "lock_onset_resolution": s["lock_onset"]["resolution"],
                "lock_onset_resolution_with_grid": s["lock_onset"]["resolution_with_grid"],
                "independence_resolved": (s["lock_onset"]["resolution_with_grid"] is not None
                                          and s["lock_onset"]["resolution_with_grid"] <= claim_th["independence_rel"]),
                "criterion_locked": s["criterion_locked"]["finest"],
                "criterion_locked_by_n": s["criterion_locked"]["by_n"],
                "criterion_locked_spread": s["criterion_locked"]["spread"],
                "smooth_touchdown_balance": s["balance"], **flags, **_laid_flags(s["laid_part"], claim_th),
                "quasi_static_onset": s["quasi_static_onset"]}
    keys = {"claims.lowering_threshold.independence_rel": claim_th["independence_rel"],
            "claims.lowering_threshold.violation_max": claim_th["violation_max"],
            "claims.lowering_threshold.laid_balance_max": claim_th["laid_balance_max"],
            "lowering_threshold.thresholds.reaction_min": th["reaction_min"],
            "lowering_threshold.thresholds.slack_tension": th["slack_tension"],
            "lowering_threshold.thresholds.kinked_level": th["kinked_level"],
            "lowering_threshold.thresholds.lock_level": th["lock_level"],
            "lowering_threshold.thresholds.locked_slack_max": th["locked_slack_max"]}
    ctrl = cl.control(f"the line lowered slowly (V = {s['control']['speed']:g} sqrt(g a)), where no kink can form",
                      {**s["control"], **ctrl_flags}, ctrl_call)
    return {"lowering-threshold": cl.entry(measured, keys, call, ctrl, inputs)}
