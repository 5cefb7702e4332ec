"""The bubble's free pick-up after the blade withdraws, read from the tangent profile.

One run is the bubble scene (:mod:`replicate.chain_scenes.bubble`) with a given withdrawal time
tau, ended ``after`` the blade has gone, on a chain that may be given a bending stiffness B
between its links and a lock angle beyond which two links cannot turn (options of the engine, off
by default).  At every record from the start of the withdrawal on, the pick-up point's turn is
read from the airborne side's tangent profile (:mod:`replicate.chain_scenes.turn_profile`): its
plateau angle and its 10-90 % width; beside them, from :func:`bubble.measure`, the contact's
material speed over the wave speed sqrt(sigma-/mu) (the criterion of `projection_momentum`) and
the effective tension sigma- - mu s0'^2, which decides whether a bending layer can exist there.
Units c = g = mu = 1.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace

import numpy as np

from replicate.chain import simulate
from replicate.chain_scenes import bubble, turn_profile
from replicate.infra.validate import numbers, positive


class WithdrawalError(ValueError):
    """An inadmissible withdrawal study, or a run that failed."""


def _interval(name: str, v) -> tuple[float, float]:
    w = numbers(name, v, WithdrawalError)
    if w.shape != (2,) or not np.all(np.isfinite(w)) or not 0 <= w[0] < w[1]:
        raise WithdrawalError(f"{name} must be an interval (t0, t1) with 0 <= t0 < t1, got {v!r}")
    return float(w[0]), float(w[1])


@dataclass(frozen=True)
class Withdrawal:
    """How a withdrawal run is read.  ``after``: the run ends this long after the blade has gone;
    ``window``: the times after the blade has gone over which each run's turn is summarised;
    ``band``: the arclength beyond the pick-up over which its plateau line is fitted."""

    after: float = 0.45
    window: tuple[float, float] = (0.1, 0.4)
    band: tuple[float, float] = (0.06, 0.14)

    def __post_init__(self):
        object.__setattr__(self, "after", positive("after", self.after, WithdrawalError))
        object.__setattr__(self, "window", _interval("window", self.window))
        object.__setattr__(self, "band", _interval("band", self.band))
        if not self.band[0] > 0:
            raise WithdrawalError(f"band must start beyond the contact (near > 0), got {self.band!r}")
        if not self.window[1] <= self.after:
            raise WithdrawalError(f"window {self.window} must end within the run, {self.after} after the blade "
                                  "has gone")


def scene_for(base: bubble.BubbleScene, withdraw_time: float, w: Withdrawal) -> bubble.BubbleScene:
    """The bubble scene with the withdrawal time ``withdraw_time``, ended ``w.after`` after the
    blade has gone; its free window is the summary window."""
    tau = positive("withdraw_time", withdraw_time, WithdrawalError)
    gone = base.t_withdraw + tau
    return replace(base, withdraw_time=tau, t_end=gone + w.after,
                   free_window=(gone + w.window[0], gone + w.window[1]))


def model(scene: bubble.BubbleScene, n_links: int, bending_stiffness: float = 0.0, lock_angle: float | None = None):
    """The bubble's chain, with bending stiffness B (continuum, mu c^4/g) and a lock angle (rad)
    where they are given (B = 0 and None: the ideal chain)."""
    b = float(numbers("bending_stiffness", bending_stiffness, WithdrawalError))
    if not (math.isfinite(b) and b >= 0):
        raise WithdrawalError(f"bending_stiffness must be a finite number >= 0, got {bending_stiffness!r}")
    m = bubble.model(scene, n_links)
    try:
        if b > 0:
            m = m.with_bending(b)
        if lock_angle is not None:
            m = m.with_lock_angle(positive("lock_angle", lock_angle, WithdrawalError))
    except AttributeError as exc:
        raise WithdrawalError(f"the chain engine has no bending or lock option ({exc}): B = {b}, lock = {lock_angle}"
                              ) from exc
    return m


def pickup_turns(t, x, h: float, band: tuple[float, float]) -> dict:
    """The pick-up point's turn at every record (:func:`turn_profile.measure_turn`): arrays
    ``plateau`` (rad), ``width``, ``deficit_width``, NaN where there is no bubble or no turn to read."""
    out = {k: np.full(len(t), np.nan) for k in ("plateau", "width", "deficit_width")}
    for k in range(len(t)):
        run = bubble.bubble_run(x[k, :, 1], h)
        if run is None:
            continue
        s, angle = turn_profile.tangent_profile(x[k], run[1] + 1, -1, h, band[1] + 2 * h)
        m = turn_profile.measure_or_none(s, angle, band)
        if m is not None:
            for key in out:
                out[key][k] = m[key]
    return out


def run(scene: bubble.BubbleScene, w: Withdrawal, n_links: int, dt: float, bending_stiffness: float = 0.0,
        lock_angle: float | None = None, record_dt: float = 0.01, max_halvings: int = 3) -> dict:
    """One withdrawal run: per record from the blade window's start on, the time since the blade
    has gone (``since``), the pick-up's turn (:func:`pickup_turns`), its criterion
    |s0'|/sqrt(sigma-/mu), sigma- and s0'.  Raises :class:`WithdrawalError` if the run fails."""
    dt = positive("dt", dt, WithdrawalError)
    m = model(scene, n_links, bending_stiffness, lock_angle)
    start = time.perf_counter()
    r = simulate(m, m.straight((scene.chain_start, 0.0), 0.0, speed=(-1.0, 0.0)), round(scene.t_end / dt) * dt, dt,
                 record_every=max(1, round(record_dt / dt)), max_halvings=max_halvings)
    if not r.success:
        raise WithdrawalError(f"the withdrawal run at N = {n_links}, dt = {dt}, tau = {scene.withdraw_time} failed: "
                              f"{r.message}")
    keep = r.t >= scene.blade_window[0] - 1e-9  # the blade window too: the same reading, the blade in place
    t, x = r.t[keep], r.x[keep]
    series = bubble.measure(m, t, x, r.tension[keep], r.contact_impulse[keep], scene.window)
    turns = pickup_turns(t, x, m.h, w.band)
    gone = scene.t_withdraw + scene.withdraw_time
    return {"since": t - gone, **turns, "criterion": series["pickup_criterion"], "sigma": series["pickup_sigma"],
            "speed": series["pickup_speed"], "steps": r.steps, "length_error": float(r.length_error.max()),
            "engine_wall_time_s": r.wall_time_s, "wall_time_s": time.perf_counter() - start}


def _median(x) -> float | None:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(np.median(x)) if x.size else None


def summary(r: dict, window: tuple[float, float], smooth_deg: float, smooth_width: float) -> dict:
    """A run's turn over ``window`` (times since the blade has gone; negative: before): medians of
    the plateau (deg), the width, the deficit width, the criterion and sigma- - mu s0'^2, with the
    fraction of records the turn was read on; and ``smooth_after``, the first time after the blade
    has gone at which the plateau reads below ``smooth_deg`` or the width above ``smooth_width``
    (None if neither within the run)."""
    since = np.asarray(r["since"], float)
    lo, hi = window
    if not lo < hi:
        raise WithdrawalError(f"window must be an interval (t0, t1) with t0 < t1, got {window!r}")
    sel = (since >= lo) & (since <= hi)
    plateau = np.degrees(np.asarray(r["plateau"], float))
    width = np.asarray(r["width"], float)
    eff = np.asarray(r["sigma"], float) - np.asarray(r["speed"], float) ** 2
    after = since >= 0
    smooth = after & np.isfinite(plateau) & ((np.abs(plateau) < smooth_deg) | (width > smooth_width))
    return {
        "plateau_deg": _median(plateau[sel]),
        "turn_width": _median(width[sel]),
        "deficit_width": _median(np.asarray(r["deficit_width"], float)[sel]),
        "contact_speed_over_wave_speed": _median(np.asarray(r["criterion"], float)[sel]),
        "effective_tension": _median(eff[sel]),
        "wave_speed": _median(np.sqrt(np.clip(np.asarray(r["sigma"], float)[sel], 0.0, None))),
        "read_fraction": float(np.mean(np.isfinite(width[sel]))) if sel.any() else 0.0,
        "smooth_after": float(since[smooth][0]) if smooth.any() else None,
    }
