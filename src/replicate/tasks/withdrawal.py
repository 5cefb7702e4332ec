"""Workflow task of the bubble's withdrawal study: one run per (withdrawal time, N, dt, bending
stiffness, lock); the table, the predictions and the calls are :mod:`.withdrawal_summary`'s.

The ideal chain (B = 0, no lock) is run as the N series at every withdrawal time and the dt
series at the fixed one; the stiffer chains (a bending stiffness B, or joints that lock beyond a
least radius of curvature R: a lock angle h/R per link, so the lock means the same chain at any N)
each as an N series at the fixed withdrawal time (:func:`replicate.infra.config.withdrawal_sweeps`).
"""

from __future__ import annotations

import math

import numpy as np

from replicate.chain_scenes import bubble, withdrawal
from replicate.infra.provenance import provenance, write_json

SERIES = ("since", "plateau", "width", "deficit_width", "criterion", "sigma", "speed")  # per record, as the run


def _scene(params: dict, tau: float) -> tuple[bubble.BubbleScene, withdrawal.Withdrawal]:
    s = {k: tuple(v) if isinstance(v, list) else v for k, v in params["scene"].items()}
    w = withdrawal.Withdrawal(**{k: tuple(v) if isinstance(v, list) else v for k, v in params["withdrawal"].items()})
    return withdrawal.scene_for(bubble.BubbleScene(**s), tau, w), w


def lock_angle(lock_radius: float, n_links: int, length: float) -> float | None:
    """The lock angle per link (rad) of a chain whose least radius of curvature is ``lock_radius``
    (0: no lock): h / R."""
    return None if not lock_radius else (length / n_links) / lock_radius


def run_one(tau: float, n_links: int, dt: float, b: float, lock_radius: float, params: dict, out_json) -> dict:
    """One withdrawal run: its settings and the per-record series (JSON) that
    :mod:`.withdrawal_summary` reads over its windows (``window``: after the blade has gone;
    ``blade_window``: the blade in place, in the same times since the blade has gone)."""
    sc, w = _scene(params, tau)
    lock = lock_angle(lock_radius, n_links, sc.length)
    r = withdrawal.run(sc, w, n_links, dt, b, lock, record_dt=params["record_dt"], max_halvings=params["max_halvings"])
    gone = sc.t_withdraw + sc.withdraw_time
    out = {"withdraw_time": tau, "N": n_links, "dt": dt, "bending_stiffness": b,
           "lock_radius": lock_radius or None, "lock_angle_deg": None if lock is None else math.degrees(lock),
           "h": sc.length / n_links, "window": list(w.window),
           "blade_window": [sc.blade_window[0] - gone, sc.blade_window[1] - gone],
           "series": {k: r[k] for k in SERIES},
           "cost": {k: r[k] for k in ("steps", "length_error", "engine_wall_time_s", "wall_time_s")}}
    write_json(out_json, {k: _finite(v) for k, v in out.items()}, provenance(params, r["wall_time_s"], N=n_links,
                                                                            dt=dt, withdraw_time=tau))
    return out


def series_of(run: dict) -> dict:
    """A run file's series as arrays (NaN where a record has no reading), as
    :func:`replicate.chain_scenes.withdrawal.summary` takes them."""
    return {k: np.array([np.nan if v is None else v for v in run["series"][k]], float) for k in SERIES}


def _finite(v):
    """NaN (a record without a turn) as None, which a results file may hold."""
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, (np.ndarray, list)):
        return [None if x is None or not np.isfinite(x) else float(x) for x in np.asarray(v, float)]
    return v
