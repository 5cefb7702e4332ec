"""Workflow task: the bubble's free pick-up against the moving-string theory
(:mod:`replicate.continuum.moving_string`), run by run, and the symbolic derivations' verdicts."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import sympy as sp

from replicate.continuum import moving_string as ms
from replicate.infra.provenance import provenance, read_csv, read_json, write_json
from replicate.numerics.refinement import order, study, sweep_of
from replicate.tasks.contacts import finite_or_none, gate


def _mean(x) -> float | None:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(np.mean(x)) if x.size else None


BEHIND_TURN = (0.015, 0.035)  # arclength band behind the pick-up where its kink angle is read


def _degrees(x) -> float | None:
    return None if x is None else math.degrees(x)


def _change_deg(t: np.ndarray, theta: np.ndarray) -> float | None:
    """The change of an angle over a window, from a least-squares line through its records."""
    ok = np.isfinite(theta)
    if ok.sum() < 3:
        return None
    return math.degrees(np.polyfit(t[ok], theta[ok], 1)[0] * (t[ok][-1] - t[ok][0]))


def _integrated_deg(t: np.ndarray, rate: np.ndarray) -> float | None:
    """A rate's mean over the window's records times the window's length, in degrees."""
    m = _mean(rate)
    return None if m is None else math.degrees(m * (t[-1] - t[0]))


def _end_x(frames: dict, t: np.ndarray) -> np.ndarray:
    """The floor end's lab x at the series' times, from the frames' last node."""
    ft, node, x = (np.asarray(frames[k], float) for k in ("t", "node", "x"))
    times = np.unique(ft)
    last = np.array([x[(ft == tt)][np.argmax(node[ft == tt])] for tt in times])
    return np.interp(t, times, last, left=np.nan, right=np.nan)


def angle_behind_turn(frames: dict, t: np.ndarray, s0: np.ndarray, n_links: int, length: float,
                      near: float, far: float) -> np.ndarray:
    """The airborne side's angle from the floor just behind the pick-up's turn: the mean angle of
    the frames' links whose midpoints lie ``near`` to ``far`` (arclength) behind the contact s0.
    The contact's own window reading also spans the turn, which a few links smooth; this one is
    the kink angle theta of the transport law.  NaN where no link lies in the band."""
    ft, node, x, y = (np.asarray(frames[k], float) for k in ("t", "node", "x", "y"))
    out = np.full(t.shape, np.nan)
    for i, (ti, si) in enumerate(zip(t, s0, strict=True)):
        at = np.abs(ft - ti) < 1e-9
        if not at.any() or not np.isfinite(si):
            continue
        k = np.argsort(node[at])
        nodes, xs, ys = node[at][k], x[at][k], y[at][k]
        s = nodes * (n_links / nodes[-1]) * (length / n_links)
        mid = si - (s[1:] + s[:-1]) / 2
        band = (mid >= near) & (mid <= far)
        if band.any():
            out[i] = float(np.mean(np.arctan2(-np.diff(ys)[band], np.diff(xs)[band])))
    return out


def derivations() -> dict:
    """Each derivation of the module, and whether it holds (computed from its residuals)."""
    c, k, tr = ms.derive_characteristics(), ms.derive_kink_conditions(), ms.derive_kink_transport()
    s = k["symbols"]
    free_speeds = sorted((sol[s["v"]] for sol in k["free_solutions"]), key=sp.default_sort_key)
    return {
        "characteristic_speeds": [sp.latex(v) for v in c["speeds"]],
        "riemann_invariants_transported": c["fast_residual"] == 0 and c["slow_residual"] == 0,
        "dalembert_solves": c["dalembert_residual"] == 0,
        "momentum_jump_modified_holds": all(v == 0 for v in k["modified_residual"]),
        "momentum_jump_basis_holds": all(v == 0 for v in k["basis_residual"]),
        "energy_measure_final_holds": k["energy_residual"] == 0,
        "free_kink_speeds": [sp.latex(v) for v in free_speeds],
        "free_kink_tension_continuous": all(sol[s["sigma_plus"]] == s["sigma_minus"] for sol in k["free_solutions"]),
        "free_kink_energy_zero": all(e == 0 for e in k["free_energy"]),
        "kink_angle_rate": str(tr["theta_rate"]),
        "kink_angle_rate_holds": tr["rate_residual"] == 0 and tr["xss_free"],
    }


def run_comparison(run: dict, series: dict, frames: dict) -> dict:
    """The free window's prediction against one run (means over the window's records)."""
    sc = run["provenance"]["config"]["scene"]
    t = np.asarray(series["t"], float)
    window_theta = np.radians(np.asarray(series["pickup_jump_deg"], float))
    theta = angle_behind_turn(frames, t, np.asarray(series["pickup_s"], float), run["N"], sc["length"],
                              *BEHIND_TURN)
    r = ms.compare_pickup(t, series["pickup_s"], series["pickup_x"], theta, series["pickup_sigma"],
                          _end_x(frames, t), sc["length"], sc["back_tension"])
    lo, hi = sc["free_window"]
    w = (t >= lo) & (t <= hi)
    airborne_wave = np.sqrt(np.clip(np.asarray(series["pickup_sigma"], float), 0.0, None))
    m = {k: _mean(v[w]) for k, v in r.items() if k != "t"}
    m["airborne_wave_speed"] = _mean(airborne_wave[w])
    gravity_alone = np.where(r["sdot_predicted"] > 0, -np.cos(theta) / (2 * r["sdot_predicted"]), np.nan)
    # the blade's kink released: tan of the blade-phase angle (and of the flank's), the blade's
    # material speed, and the floor side's wave speed at the end of the withdrawal
    end = sc["t_withdraw"] + sc["withdraw_time"]
    i_end = int(np.argmin(np.abs(t - end)))
    a_end = r["sdot_predicted"][i_end]
    blade = run["phases"]["blade"]
    b_lo, b_hi = sc["blade_window"]
    sigma_blade = _mean(r["sigma_predicted"][(t >= b_lo) & (t <= b_hi)])
    split = {}
    if np.isfinite(a_end) and a_end > 0:
        for name, angle in (("measured", math.radians(blade["pickup_jump_deg"])),
                            ("flank", math.radians(run["flank_angle_deg"]))):
            front, back = ms.withdrawal_split(math.tan(angle), blade["pickup_speed"], float(a_end))
            split[name] = {"free_angle_deg": math.degrees(math.atan(front)),
                           "back_angle_deg": math.degrees(math.atan(back))}
    return {
        "N": run["N"], "dt": run["dt"],
        "sdot_measured": m["sdot_measured"],
        "sdot_predicted": m["sdot_predicted"],
        "sdot_over_predicted": m["sdot_measured"] / m["sdot_predicted"] if m["sdot_predicted"] else None,
        "sdot_over_airborne_wave": m["sdot_measured"] / m["airborne_wave_speed"] if m["airborne_wave_speed"] else None,
        "sigma_predicted": m["sigma_predicted"], "sigma_measured": m["sigma_measured"],
        "sigma_over_predicted": m["sigma_measured"] / m["sigma_predicted"] if m["sigma_predicted"] else None,
        "lab_speed_predicted": m["lab_speed_predicted"], "lab_speed_measured": m["lab_speed_measured"],
        "floor_velocity": m["floor_velocity"], "contact_acceleration": m["contact_acceleration"],
        "theta_rate_predicted": m["theta_rate_predicted"], "theta_rate_measured": m["theta_rate_measured"],
        "theta_change_predicted_deg": _integrated_deg(t[w], r["theta_rate_predicted"][w]),
        "theta_change_gravity_alone_deg": _integrated_deg(t[w], gravity_alone[w]),
        "theta_change_measured_deg": _change_deg(t[w], theta[w]),
        "free_angle_deg": _degrees(_mean(theta[w])),
        "free_window_angle_deg": _degrees(_mean(window_theta[w])),
        "blade_speed": blade["pickup_speed"], "wave_speed_at_release": finite_or_none(a_end),
        "free_pickup_bend": run["phases"]["free"]["pickup_bend"],
        # sigma - mu s0'^2 on the floor side of the blade's kink: negative, the chain passes faster than a
        "blade_effective_tension": sigma_blade - blade["pickup_speed"] ** 2 if sigma_blade is not None else None,
        "release_split": split,
    }


def summarize(run_jsons: list, series_csvs: list, frames_csvs: list, params: dict, out_json) -> dict:
    """Every run's comparison, by N at dt_fixed and by dt at n_fixed, and the verdicts."""
    rows = []
    for rj, sc, fc in zip(run_jsons, series_csvs, frames_csvs, strict=True):
        run = read_json(rj)
        for path in (sc, fc):
            if f"N{run['N']}_dt{run['dt']:g}_" not in Path(path).name:
                raise ValueError(f"{path} is not a file of the run N = {run['N']}, dt = {run['dt']}")
        rows.append(run_comparison(run, read_csv(sc)[0], read_csv(fc)[0]))
    sweep = sweep_of(params)
    by_n, by_dt = sweep.along(rows, "N"), sweep.along(rows, "dt")
    finest = by_n[-1]
    ns = [r["N"] for r in by_n]
    tol = params["thresholds"]["carried_kink_rel_tolerance"]
    out = {"derivations": derivations(), "runs": rows, "finest": {"N": finest["N"], "dt": finest["dt"]},
           "tolerance": tol}
    for key in ("sdot_over_predicted", "sdot_over_airborne_wave", "sigma_over_predicted", "sdot_measured",
                "sdot_predicted", "lab_speed_measured", "lab_speed_predicted", "theta_change_predicted_deg",
                "theta_change_gravity_alone_deg", "theta_change_measured_deg", "free_angle_deg",
                "free_window_angle_deg", "contact_acceleration", "free_pickup_bend"):
        vals = [r[key] for r in by_n]
        s = study(sweep.along(rows, "N", lambda r, k=key: r[k]), sweep.along(rows, "dt", lambda r, k=key: r[k]),
                  gate=gate(params))
        out[key] = {"finest": finest[key], "by_n": {str(n): v for n, v in zip(ns, vals, strict=True)},
                    "by_dt": {f"{r['dt']:g}": r[key] for r in by_dt}, "richardson": s.richardson,
                    "change_in_dt": s.change_in_dt}
    deficit = [1 - r["sdot_over_predicted"] for r in by_n]
    out["speed_deficit_order_in_n"] = order(ns, deficit) if all(d > 0 for d in deficit) else None
    out["speed_deficit_local_orders"] = [math.log(d0 / d1) / math.log(n1 / n0) for d0, d1, n0, n1
                                         in zip(deficit, deficit[1:], ns, ns[1:], strict=False) if d0 > 0 and d1 > 0]
    rich = out["sdot_over_predicted"]["richardson"]
    out["speed_extrapolated"] = rich["value"] if rich else None
    out["release_split_finest"] = finest["release_split"]
    out["blade_speed_finest"] = finest["blade_speed"]
    out["blade_effective_tension_finest"] = finest["blade_effective_tension"]
    out["wave_speed_at_release_finest"] = finest["wave_speed_at_release"]
    sc = read_json(run_jsons[0])["provenance"]["config"]["scene"]
    out["withdraw_time"] = sc["withdraw_time"]
    a_rel = finest["wave_speed_at_release"]
    # a withdrawal over a time tau spreads the released kink over (s0'_blade - a) tau of material
    out["release_fan_width"] = (finest["blade_speed"] - a_rel) * sc["withdraw_time"] if a_rel else None
    ratio = finest["sdot_over_predicted"]
    out["speed_on_characteristic_finest"] = ratio is not None and abs(ratio - 1) <= tol
    out["speed_tends_to_characteristic"] = None if rich is None else abs(rich["value"] - 1) <= tol
    sig = finest["sigma_over_predicted"]
    out["tension_continuous_finest"] = sig is not None and abs(sig - 1) <= tol
    out["gravity_alone_would_flatten_deg"] = finest["theta_change_gravity_alone_deg"]
    keeps, law = (params["thresholds"][k] for k in ("keeps_fraction", "law_fraction"))
    out["acceleration_keeps_kink"] = (finest["theta_change_gravity_alone_deg"] is not None
                                      and finest["theta_change_predicted_deg"] is not None
                                      and abs(finest["theta_change_predicted_deg"])
                                      < keeps * abs(finest["theta_change_gravity_alone_deg"]))
    out["angle_band"] = list(BEHIND_TURN)
    measured, predicted = finest["theta_change_measured_deg"], finest["theta_change_predicted_deg"]
    out["theta_change_error_deg"] = None if measured is None or predicted is None else measured - predicted
    out["transport_law_explains_kept_angle"] = (out["theta_change_error_deg"] is not None
                                                and out["acceleration_keeps_kink"]
                                                and abs(out["theta_change_error_deg"])
                                                < law * abs(finest["theta_change_gravity_alone_deg"]))
    out["keeps_fraction"], out["law_fraction"] = keeps, law
    write_json(out_json, out, provenance(params, 0.0))
    return out
