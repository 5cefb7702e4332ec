"""Workflow task of the bubble's withdrawal study: every run (:mod:`.withdrawal`) in one table
(``withdrawal.csv``), the studies by withdrawal time and by stiff case, this project's predictions
of the turn's width, the calls and the claims (``withdrawal.json``).

The ideal chain (B = 0, no lock) is run as the N series at every withdrawal time and the dt
series at the fixed one; the stiffer chains (a bending stiffness B, or joints that lock beyond a
least radius of curvature R: a lock angle h/R per link, so the lock means the same chain at any N)
each as an N series at the fixed withdrawal time (:func:`replicate.infra.config.withdrawal_sweeps`).
"""

from __future__ import annotations

import math

import numpy as np

from replicate.chain_scenes import withdrawal
from replicate.continuum import moving_string as ms
from replicate.infra.config import withdrawal_sweeps
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.numerics.refinement import study
from replicate.reporting import claims as cl
from replicate.tasks.contacts import gate, narrowing
from replicate.tasks.withdrawal import series_of

COLUMNS = {
    "withdraw_time": "c/g (the blade's withdrawal, top to below the floor)",
    "N": "1",
    "dt": "c/g",
    "bending_stiffness": "mu c^4/g (continuum B; joints k = B/h)",
    "lock_radius": "c^2/g (least radius of curvature of the locked chain; empty: no lock)",
    "lock_angle_deg": "deg (per link, h / lock_radius; empty: no lock)",
    "plateau_deg": "deg (median over the window: the airborne side's line at the contact, turn_profile)",
    "turn_width": "c^2/g (median over the window: 10-90 % of the plateau line, turn_profile)",
    "deficit_width": "c^2/g (median over the window: int (1 - psi/line) ds, turn_profile)",
    "contact_speed_over_wave_speed": "1 (median |s0'| / sqrt(sigma-/mu))",
    "effective_tension": "mu c^2 (median sigma- - mu s0'^2)",
    "read_fraction": "1 (records of the window on which the turn was read)",
    "smooth_after": "c/g (after the blade has gone: plateau below smooth_deg or width above smooth_width)",
    "blade_turn_width": "c^2/g (the same reading over the blade window, the blade in place)",
    "blade_plateau_deg": "deg (the same, the blade in place)",
    "predicted_width": "c^2/g (this project's: 10-90 % of the Airy step times moving_string.chain_dispersive_width)",
    "wall_time_s": "s",
}


def predictions(row: dict) -> dict:
    """This project's predictions of a run's turn width (c^2/g), each None with a reason where it
    does not apply: the Airy width of the chain's dispersion on the characteristic (links and
    bending, ``moving_string.chain_dispersive_width``, at the window's mid time, times the Airy
    step's 10-90 % width); the bending layer's ln 9 ``discrete_layer_length`` where
    sigma- - mu s0'^2 > 0; the locked chain's least turn, 0.8 ``lock_turn_length`` (10-90 % of a
    turn at the least radius)."""
    out, why = {}, {}
    a, eff, h, b = row["wave_speed"], row["effective_tension"], row["h"], row["bending_stiffness"]
    t_mid = sum(row["window"]) / 2
    try:
        out["dispersive"] = ms.airy_step_width() * ms.chain_dispersive_width(b, a, h, t_mid)
    except (ms.MovingStringError, TypeError) as exc:
        out["dispersive"], why["dispersive"] = None, str(exc)
    if b > 0 and eff is not None and eff > 0:
        out["layer"] = math.log(9.0) * ms.discrete_layer_length(b, eff, h)
    else:
        out["layer"] = None
        why["layer"] = ("no bending (B = 0)" if not b > 0 else
                        f"sigma- - mu s0'^2 = {eff} is not > 0: no stationary layer")
    if row["lock_radius"] and row["plateau_deg"]:
        turn, lock = math.radians(row["plateau_deg"]), math.radians(row["lock_angle_deg"])
        out["lock"] = 0.8 * ms.lock_turn_length(turn, h, lock)
    else:
        out["lock"], why["lock"] = None, "no lock" if not row["lock_radius"] else "no plateau read"
    return {"width": out, "why_not": why, "whose": "this project's derivation (replicate.continuum.moving_string)"}


def call(plateau_by_n: dict, orders: list | None, th: dict, width: float | None = None,
         least: float | None = None) -> str:
    """A pick-up turn read by N: ``smooth`` if its plateau reads below smooth_deg at the finest N,
    or its width keeps its length as N grows (the finest narrowing order below smooth_narrowing),
    or the finest ``width`` reads at least the ``least`` width the chain allows (a lock's, 0.8
    theta R, which does not shrink with N); ``kinked`` if the plateau reads above kink_deg and the
    width narrows with the links (order at or above smooth_narrowing: a lattice kink's is 1, its
    Airy spreading's 2/3); else ``unclear`` (also with fewer than two N)."""
    vals = [v for _, v in sorted(plateau_by_n.items(), key=lambda kv: float(kv[0]))]
    if not vals or vals[-1] is None or orders is None:
        return "unclear"
    at_least = least is not None and width is not None and width >= least
    if abs(vals[-1]) < th["smooth_deg"] or orders[-1] < th["smooth_narrowing"] or at_least:
        return "smooth"
    return "kinked" if abs(vals[-1]) > th["kink_deg"] else "unclear"


def _by(rows, key):
    return {str(r["N"]): r[key] for r in rows}


def n_study(rows_n: list[dict], rows_dt: list[dict] | None, sweep_n, sweep_dt, gate_, th: dict) -> dict:
    """The N series (and the dt series where given) of one case: every quantity by N, its study,
    the width's narrowing orders and the call."""
    out = {}
    ns = [r["N"] for r in rows_n]
    for key in ("plateau_deg", "turn_width", "deficit_width", "contact_speed_over_wave_speed", "effective_tension",
                "smooth_after", "blade_turn_width", "blade_plateau_deg", "predicted_dispersive_width"):
        series = [sweep_n(key)] + ([sweep_dt(key)] if rows_dt else [])
        s = study(*series, gate=gate_) if all(v is not None for v in series[0].values) else None
        out[key] = {"by_n": _by(rows_n, key), "finest": rows_n[-1][key],
                    "by_dt": {f"{r['dt']:g}": r[key] for r in rows_dt} if rows_dt else None,
                    "richardson": s.richardson if s else None, "change_in_dt": s.change_in_dt if s else None}
    for key in ("turn_width", "blade_turn_width"):
        out[key]["narrowing"] = narrowing(ns, [r[key] for r in rows_n])
    out["width_rate_finest"], out["plateau_rate_finest"] = rows_n[-1]["width_rate"], rows_n[-1]["plateau_rate_deg"]
    last = rows_n[-1]
    # a lock forbids a turn sharper than its radius R: the least 10-90 % width, 0.8 theta R, at any N
    out["least_width"] = (0.8 * math.radians(last["plateau_deg"]) * last["lock_radius"]
                          if last["lock_radius"] and last["plateau_deg"] else None)
    out["call"] = call(out["plateau_deg"]["by_n"], out["turn_width"]["narrowing"], th, last["turn_width"],
                       out["least_width"])
    out["blade_call"] = call(out["blade_plateau_deg"]["by_n"], out["blade_turn_width"]["narrowing"], th)
    pred = [r["predicted_dispersive_width"] for r in rows_n]
    out["width_over_dispersive_by_n"] = {str(r["N"]): (r["turn_width"] / p if p and r["turn_width"] else None)
                                        for r, p in zip(rows_n, pred, strict=True)}
    out["dispersive_narrowing"] = narrowing(ns, pred) if all(pred) else None
    return out


def _gravity_rate(row) -> float | None:
    """The transport law's rate of the angle from gravity alone, -g cos(theta)/(2 s0'), deg per c/g
    at the window's median plateau and wave speed (moving_string.kink_angle_rate with x0'' = 0)."""
    p, a = row["plateau_deg"], row["wave_speed"]
    if not p or not a or not 0 < p < 180:
        return None
    return math.degrees(float(ms.kink_angle_rate(math.radians(p), a, 0.0)))


def _plateau_rate(row, key: str = "plateau_deg") -> float | None:
    """The measured rate of the plateau (or of another series, ``key``) over the window (per c/g),
    a least-squares line."""
    t, p = (np.asarray(row["series"][k], dtype=float) for k in ("since", key))
    lo, hi = row["window"]
    ok = (t >= lo) & (t <= hi) & np.isfinite(p)
    return float(np.polyfit(t[ok], p[ok], 1)[0]) if ok.sum() >= 3 else None


def summarize(inputs, params: dict, out_csv, out_json) -> dict:
    """Every run in one table (``withdrawal.csv``), the studies by withdrawal time and by stiff
    case, the predictions, and the claims (``bubble-free-pickup``, ``bubble-free-pickup-stiff``)."""
    rows = []
    th = params["thresholds"]
    for path in inputs:
        r = read_json(path)
        r.pop("provenance", None)
        series = series_of(r)
        r.update(withdrawal.summary(series, tuple(r["window"]), th["smooth_deg"], th["smooth_width"]))
        blade = withdrawal.summary(series, tuple(r["blade_window"]), th["smooth_deg"], th["smooth_width"])
        r["blade_turn_width"], r["blade_plateau_deg"] = blade["turn_width"], blade["plateau_deg"]
        r["series"] = {"since": series["since"], "plateau_deg": np.degrees(series["plateau"]), "width": series["width"]}
        pr = predictions(r)
        r["predictions"] = pr
        r["predicted_dispersive_width"] = pr["width"]["dispersive"]
        r["predicted_width"] = pr["width"]["dispersive"]
        r["gravity_rate_deg"] = _gravity_rate(r)
        r["plateau_rate_deg"] = _plateau_rate(r)
        r["width_rate"] = _plateau_rate(r, "width")
        r["wall_time_s"] = r["cost"]["wall_time_s"]
        rows.append(r)
    wall = sum(r["wall_time_s"] for r in rows)
    prov = provenance(params, wall)
    table = sorted(rows, key=lambda r: (r["bending_stiffness"], r["lock_radius"] or 0, r["withdraw_time"], -r["dt"],
                                        r["N"]))
    write_csv(out_csv, {k: [r.get(k) for r in table] for k in COLUMNS}, COLUMNS, prov)
    p = params
    ideal, stiff = withdrawal_sweeps(p)
    g = gate(p)
    recs = [{**r, "lock_radius": r["lock_radius"] or 0.0} for r in rows]
    out = {"runs": [{k: r[k] for k in (*COLUMNS, "predictions", "gravity_rate_deg", "plateau_rate_deg")}
                    for r in table], "ideal": {}, "stiff": [], "wall_time_s": wall}
    taus = p["withdraw_times"] if p["cross_withdraw_times"] else [p["withdraw_time_fixed"]]
    for tau in taus:
        at = {"withdraw_time": tau} if p["cross_withdraw_times"] else {}
        rows_n = ideal.along(recs, "N", **at)
        fixed = tau == p["withdraw_time_fixed"]
        rows_dt = ideal.along(recs, "dt") if fixed else None
        s = n_study(rows_n, rows_dt, lambda k, at=at: ideal.along(recs, "N", lambda r, k=k: r[k], **at),
                    lambda k: ideal.along(recs, "dt", lambda r, k=k: r[k]), g, th)
        out["ideal"][f"{tau:g}"] = s
    out["withdraw_time_series"] = {f"{r['withdraw_time']:g}": {k: r[k] for k in (
        "plateau_deg", "turn_width", "smooth_after", "contact_speed_over_wave_speed")}
        for r in ideal.along(recs, "withdraw_time")}
    srec = [{**r, "case": (r["bending_stiffness"], r["lock_radius"])} for r in recs]
    for case in stiff.axes["case"]:
        b, lock = case
        at = {"dt": p["dt_fixed"], "withdraw_time": p["withdraw_time_fixed"], "case": case}
        rows_n = stiff.along(srec, "N", **at)
        s = n_study(rows_n, None, lambda k, at=at: stiff.along(srec, "N", lambda q, k=k: q[k], **at), None, g, th)
        s.update(bending_stiffness=b, lock_radius=lock or None,
                 lock_angle_deg_by_n={str(r["N"]): r["lock_angle_deg"] for r in rows_n},
                 predictions_finest=rows_n[-1]["predictions"])
        out["stiff"].append(s)
    out["fixed"] = out["ideal"][f"{p['withdraw_time_fixed']:g}"]  # the fixed withdrawal time's, as the book reads it
    finest = ideal.along(recs, "N", **({"withdraw_time": p["withdraw_time_fixed"]} if p["cross_withdraw_times"]
                                       else {}))[-1]
    out["gravity"] = {
        "plateau_rate_deg": finest["plateau_rate_deg"], "gravity_alone_rate_deg": finest["gravity_rate_deg"],
        "keeps_fraction": th["keeps_fraction"],
        "gravity_smooths": (finest["plateau_rate_deg"] is not None and finest["gravity_rate_deg"] is not None
                            and finest["plateau_rate_deg"] <= th["keeps_fraction"] * finest["gravity_rate_deg"]),
        "whose": "the rate: this project's transport law (moving_string.kink_angle_rate, x0'' = 0); the plateau: "
                 "a measurement of the discrete chain",
    }
    out["digest"] = digest(out, finest, p)
    out["claims"] = claims(out, p, cl.relative(inputs, out_json))
    write_json(out_json, out, prov)
    return out


def _case(c: dict) -> str:
    return f"R = {c['lock_radius']:g}" if c["lock_radius"] else f"B = {c['bending_stiffness']:g}"


def _n(d: dict) -> dict:
    return {f"N = {k}": v for k, v in d.items()}


def digest(s: dict, finest: dict, p: dict) -> dict:
    """The study's numbers as the book quotes them, keyed by a label (tau = ..., B = ..., R = ...,
    N = ...)."""
    ideal, stiff = s["ideal"], s["stiff"]
    return {
        "withdraw_times": p["withdraw_times"], "withdraw_time_fixed": p["withdraw_time_fixed"],
        "runs": len(s["runs"]), "airy_step_width": ms.airy_step_width(),
        "calls": {f"tau = {k}": v["call"] for k, v in ideal.items()},
        "width_by_tau": {f"tau = {k}": _n(v["turn_width"]["by_n"]) for k, v in ideal.items()},
        "smooth_after": {f"tau = {k}": _n(v["smooth_after"]["by_n"]) for k, v in ideal.items()},
        "effective_tension_finest": finest["effective_tension"],
        "width_rate_finest": {f"tau = {k}": v["width_rate_finest"] for k, v in ideal.items()},
        "plateau_rate_finest": {f"tau = {k}": v["plateau_rate_finest"] for k, v in ideal.items()},
        "stiff_cases": [_case(c) for c in stiff],
        "stiff_calls": {_case(c): c["call"] for c in stiff},
        "stiff_widths": {_case(c): _n(c["turn_width"]["by_n"]) for c in stiff},
        "stiff_plateaus": {_case(c): _n(c["plateau_deg"]["by_n"]) for c in stiff},
        "stiff_smooth_after": {_case(c): _n(c["smooth_after"]["by_n"]) for c in stiff},
        "stiff_predicted": {_case(c): c["predictions_finest"]["width"] for c in stiff},
        "stiff_least_width": {_case(c): c["least_width"] for c in stiff if c["least_width"] is not None},
    }


def _verdict(calls: list[str], want: str) -> str:
    """Every call ``want``: reproduced; none: not reproduced; some, or unclear: partly."""
    if calls and all(c == want for c in calls):
        return cl.REPRODUCED
    return cl.NOT if calls and all(c not in (want, "unclear") for c in calls) else cl.PARTLY


def claims(s: dict, p: dict, inputs: list[str]) -> dict:
    """The free pick-up's two claims: the ideal string (every withdrawal time; control: the same
    reading on the stiffest chain, which can turn smoothly; the blade kept in place, the same reading
    over the blade window, is reported beside it) and the stiffer chain (every case; control: the
    same N series at B = 0 and no lock)."""
    th = p["thresholds"]
    keys = {f"bubble.thresholds.{k}": th[k] for k in ("smooth_deg", "kink_deg", "smooth_narrowing")}
    ideal = s["ideal"]
    calls = {tau: v["call"] for tau, v in ideal.items()}
    fixed = ideal[f"{p['withdraw_time_fixed']:g}"]
    measured = {"calls_by_withdraw_time": calls,
                "plateau_deg_by_n": {tau: v["plateau_deg"]["by_n"] for tau, v in ideal.items()},
                "turn_width_by_n": {tau: v["turn_width"]["by_n"] for tau, v in ideal.items()},
                "width_narrowing": {tau: v["turn_width"]["narrowing"] for tau, v in ideal.items()},
                "width_over_dispersive_by_n": {tau: v["width_over_dispersive_by_n"] for tau, v in ideal.items()},
                "contact_speed_over_wave_speed_by_n": {tau: v["contact_speed_over_wave_speed"]["by_n"]
                                                       for tau, v in ideal.items()},
                "smooth_after_by_n": {tau: v["smooth_after"]["by_n"] for tau, v in ideal.items()},
                "gravity": s["gravity"]}
    blade = {"plateau_deg_by_n": fixed["blade_plateau_deg"]["by_n"],
             "turn_width_by_n": fixed["blade_turn_width"]["by_n"],
             "width_narrowing": fixed["blade_turn_width"]["narrowing"], "call": fixed["blade_call"]}
    measured["blade_in_place"] = blade
    stiff = {f"B{c['bending_stiffness']:g}_R{(c['lock_radius'] or 0):g}": {
        "call": c["call"], "plateau_deg_by_n": c["plateau_deg"]["by_n"], "turn_width_by_n": c["turn_width"]["by_n"],
        "width_narrowing": c["turn_width"]["narrowing"], "smooth_after_by_n": c["smooth_after"]["by_n"],
        "lock_angle_deg_by_n": c["lock_angle_deg_by_n"], "predictions_finest": c["predictions_finest"]["width"]}
        for c in s["stiff"]}
    ideal_fixed = {"call": fixed["call"], "plateau_deg_by_n": fixed["plateau_deg"]["by_n"],
                   "turn_width_by_n": fixed["turn_width"]["by_n"], "width_narrowing": fixed["turn_width"]["narrowing"]}
    # the ideal string's control: the same reading on the stiffest chain, a chain that can turn smoothly
    # (the reading can say smooth); the stiff chain's: the same N series on the ideal chain (B = 0, no lock)
    stiffest = max(s["stiff"], key=lambda c: (c["bending_stiffness"], c["lock_radius"] or 0.0))
    name = f"B{stiffest['bending_stiffness']:g}_R{(stiffest['lock_radius'] or 0):g}"
    out = {"bubble-free-pickup": cl.entry(
        measured, {**keys, "bubble.thresholds.keeps_fraction": th["keeps_fraction"]},
        _verdict(list(calls.values()), "smooth"),
        cl.control(f"a chain given the bending stiffness B = {stiffest['bending_stiffness']:g} (case {name}): the "
                   "same reading on a chain whose turn can spread", stiff[name],
                   cl.contact_verdict(stiff[name]["call"], "smooth")), inputs)}
    out["bubble-free-pickup-stiff"] = cl.entry(
        stiff, keys, _verdict([c["call"] for c in stiff.values()], "smooth"),
        cl.control("B = 0 and no lock: the ideal chain's N series at the same withdrawal time", ideal_fixed,
                   cl.contact_verdict(fixed["call"], "smooth")), inputs)
    return out
