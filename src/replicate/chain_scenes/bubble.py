"""The chain bubble of the paper's figure of video stills (``bubble``), as a discrete chain.

A chain lies on a smooth floor and is pulled to the left at speed c by its left end, held back at
its right end by a constant tension sigma0 (the drag of its supply).  A blade, a disc of radius r
whose top rises a height b above the floor at x = 0, lifts it into a bubble; then the blade
withdraws and the bubble travels on freely.  Material enters the bubble at its right end (the
pick-up point) and lands at its left end (the impact point).

Units: lengths c^2/g, times c/g, forces mu c^2; so c = g = mu = 1.  Measured at every record,
at both contact points (:mod:`replicate.chain_scenes.contact_points`): the tangent jump over a fixed window,
the floor's concentrated reaction P.N, the tension on the airborne side sigma-, the material
speed of the contact point ds0/dt, and the reaction ``projection_momentum`` predicts from them,
-(sigma- - mu ds0/dt^2) sin(theta).

Independent checks: while the blade holds the chain, the chain meets the blade's flank where the
flank rises at acos(1 - b/r) from the floor, and leaves the floor at that angle.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from replicate.chain import ChainModel, simulate
from replicate.chain_scenes import contact_points
from replicate.infra.validate import numbers, positive

PHASES = ("blade", "free")


class BubbleError(ValueError):
    """An inadmissible scene, or a run that failed."""


@dataclass(frozen=True)
class BubbleScene:
    """The scene, in units c = g = mu = 1 (see the module)."""

    length: float = 4.5  # chain length
    chain_start: float = -1.0  # x of the pulled (left) end at t = 0
    back_tension: float = 0.5  # sigma0 at the trailing (right) end
    blade_radius: float = 0.02
    blade_protrusion: float = 0.004  # b: the blade's top above the floor, once raised
    rise_time: float = 0.1
    t_withdraw: float = 1.5  # the blade starts to withdraw
    withdraw_time: float = 0.05
    t_end: float = 2.3
    window: float = 0.02  # arclength over which a contact's tangent jump is read
    blade_window: tuple[float, float] = (1.2, 1.5)  # times averaged for the blade phase
    free_window: tuple[float, float] = (1.75, 2.05)  # and for the free phase

    def __post_init__(self):
        for name in ("length", "blade_radius", "blade_protrusion", "rise_time", "withdraw_time", "t_end", "window"):
            object.__setattr__(self, name, positive(name, getattr(self, name), BubbleError))
        for name in ("chain_start", "back_tension", "t_withdraw"):
            x = numbers(name, getattr(self, name), BubbleError)
            if x.ndim != 0 or not np.isfinite(x):
                raise BubbleError(f"{name} must be a finite number, got {getattr(self, name)!r}")
            object.__setattr__(self, name, float(x))
        for name in ("blade_window", "free_window"):
            w = numbers(name, getattr(self, name), BubbleError)
            if w.shape != (2,) or not np.all(np.isfinite(w)):
                raise BubbleError(f"{name} must be an interval (t0, t1), got {getattr(self, name)!r}")
            object.__setattr__(self, name, (float(w[0]), float(w[1])))
        if not 0 <= self.back_tension < 1:
            raise BubbleError(f"back_tension must lie in [0, 1) (mu c^2): an arch needs sigma0 < mu c^2, got "
                              f"{self.back_tension!r}")
        if not self.blade_protrusion < self.blade_radius:
            raise BubbleError("the blade's protrusion b must be below its radius r")
        if not self.rise_time < self.t_withdraw < self.t_withdraw + self.withdraw_time < self.t_end:
            raise BubbleError("the blade must rise, then withdraw, before t_end")
        for name in ("blade_window", "free_window"):
            lo, hi = getattr(self, name)
            if not 0 <= lo < hi <= self.t_end:
                raise BubbleError(f"{name} must be an interval of the run, 0 to t_end = {self.t_end}, got {(lo, hi)}")
        if self.chain_start + self.length - self.t_end < 5 * self.blade_radius:
            raise BubbleError("the chain's right end would pass the blade before t_end: make the chain longer")

    @property
    def flank_angle(self) -> float:
        """Angle from the floor at which the blade's flank meets the floor line: acos(1 - b/r)."""
        return math.acos(1.0 - self.blade_protrusion / self.blade_radius)

    def blade_centre(self, t: np.ndarray) -> np.ndarray:
        """The blade's centre: from just below the floor up to height b - r, then down again,
        each with a smoothstep in time."""
        t = np.asarray(t, float)
        up = np.clip(t / self.rise_time, 0, 1)
        down = np.clip((t - self.t_withdraw) / self.withdraw_time, 0, 1)
        lift = up * up * (3 - 2 * up) - down * down * (3 - 2 * down)
        clear = 1e-3 * self.blade_radius  # below the floor at the start, so the chain rests clear of it
        y = -self.blade_radius - clear + (self.blade_protrusion + clear) * lift
        return np.column_stack([np.zeros_like(t), y])


def model(scene: BubbleScene, n_links: int) -> ChainModel:
    x0 = scene.chain_start
    return (ChainModel(n_links, length=scene.length, gravity=1.0).with_floor(0.0)
            .with_drive(lambda t: np.column_stack([x0 - t, np.zeros_like(t)]), end=0)
            .with_load((scene.back_tension, 0.0), end=-1)
            .with_disc(scene.blade_radius, scene.blade_centre, 0.0, scene.t_withdraw + scene.withdraw_time))


def run(scene: BubbleScene, n_links: int, dt: float, record_dt: float = 0.01, max_halvings: int = 3) -> dict:
    """Pull the chain over the blade and measure both contact points at every record.

    Returns ``series`` (arrays per record), ``frames`` (node positions at the records, every
    few nodes) and the run's cost.  Raises :class:`BubbleError` if the run fails."""
    dt = positive("dt", dt, BubbleError)
    every = max(1, round(record_dt / dt))
    m = model(scene, n_links)
    start = time.perf_counter()
    r = simulate(m, m.straight((scene.chain_start, 0.0), 0.0, speed=(-1.0, 0.0)), round(scene.t_end / dt) * dt, dt,
                 record_every=every, max_halvings=max_halvings)
    if not r.success:
        raise BubbleError(f"the bubble run at N = {n_links}, dt = {dt} failed: {r.message}")
    series = measure(m, r.t, r.x, r.tension, r.contact_impulse, scene.window)
    return contact_points.run_summary(r, series, start)


def bubble_run(y: np.ndarray, h: float, min_bubble: float = 0.05) -> tuple[int, int] | None:
    """The bubble: the airborne run that holds the highest node (not a ripple beside it), with
    floor nodes on both sides and at least ``min_bubble`` long; None if there is none."""
    top = int(np.argmax(y))
    for a, b in contact_points.airborne_runs(y):
        if a <= top <= b:
            return (a, b) if a > 0 and b < len(y) - 1 and (b - a + 2) * h >= min_bubble else None
    return None


def measure(m: ChainModel, t, x, tension, impulse, window: float, min_bubble: float = 0.05) -> dict:
    """Both contact points of the bubble (:func:`bubble_run`) at every record; NaN where there is
    no bubble."""
    h = m.h
    weight = m.mass * m.gravity
    interval = float(t[1] - t[0]) if len(t) > 1 else 1.0
    keys = ("impact_x", "pickup_x", "impact_s", "pickup_s", "impact_jump", "pickup_jump", "impact_bend",
            "pickup_bend", "impact_force", "pickup_force", "impact_sigma", "pickup_sigma")
    out = {k: np.full(len(t), np.nan) for k in keys}
    for k in range(len(t)):
        run_ = bubble_run(x[k, :, 1], h, min_bubble)
        if run_ is None:
            continue
        a, b = run_
        for side, node, direction in (("impact", a - 1, 1), ("pickup", b + 1, -1)):
            out[f"{side}_x"][k] = x[k, node, 0]
            out[f"{side}_s"][k] = node * h
            out[f"{side}_jump"][k] = contact_points.contact_angle(x[k], node, direction, window, h)
            out[f"{side}_bend"][k] = contact_points.bend_length_or_nan(x[k], node, direction, window, h)
            out[f"{side}_force"][k] = contact_points.floor_reaction(impulse[k], interval, node, direction, window, h,
                                                                     weight)
            out[f"{side}_sigma"][k] = contact_points.airborne_tension(tension[k], node, direction, window, h)
    out["t"] = np.asarray(t, float)
    for side in ("impact", "pickup"):
        out[f"{side}_speed"] = contact_points.material_speed(out["t"], out[f"{side}_s"], span=3)
        sig = np.maximum(out[f"{side}_sigma"], 0.0)  # a slack side carries no tension
        with np.errstate(divide="ignore", invalid="ignore"):
            out[f"{side}_criterion"] = np.abs(out[f"{side}_speed"]) / np.sqrt(sig)  # inf where slack
        out[f"{side}_force_predicted"] = -(sig - out[f"{side}_speed"] ** 2) * np.sin(out[f"{side}_jump"])
    return out


def phase_summary(scene: BubbleScene, series: dict) -> dict[str, dict]:
    """Per phase (blade, free), the means over its window of the jumps (degrees), the reactions,
    and the criterion; raises :class:`BubbleError` if the bubble is missing in a window."""
    t = series["t"]
    out = {}
    for phase, (lo, hi) in zip(PHASES, (scene.blade_window, scene.free_window), strict=True):
        sel = (t >= lo) & (t <= hi) & np.isfinite(series["impact_jump"]) & np.isfinite(series["impact_speed"])
        if sel.sum() < 3:
            raise BubbleError(f"the bubble is not there for most of the {phase} window {lo}..{hi}")
        mean = {k: contact_points.finite_mean(v[sel]) for k, v in series.items()
                if k not in ("t", "impact_force_predicted") and not k.endswith(("criterion", "bend"))}
        # the predicted force from ds0/dt fitted over the window's own records (contact_points.window_speed),
        # not the series' own, which takes it from local slopes
        speed = contact_points.window_speed(t[sel], series["impact_s"][sel])
        sig = np.maximum(series["impact_sigma"][sel], 0.0)
        predicted = -(sig - speed**2) * np.sin(series["impact_jump"][sel])
        mean["impact_force_predicted"] = contact_points.finite_mean(predicted)
        out[phase] = {
            "pickup_jump_deg": math.degrees(mean["pickup_jump"]),
            "impact_jump_deg": math.degrees(mean["impact_jump"]),  # both exist on every record selected
            # the arclength over which the tangent turns, shrinking with N at a kink: the median
            "pickup_bend": contact_points.finite_median(series["pickup_bend"][sel]),
            "impact_bend": contact_points.finite_median(series["impact_bend"][sel]),
            "impact_force": mean["impact_force"],
            "impact_force_predicted": mean["impact_force_predicted"],
            "impact_force_over_predicted": mean["impact_force"] / mean["impact_force_predicted"]
            if (mean["impact_force_predicted"] or 0) > 0 else None,
            "pickup_force": mean["pickup_force"],
            "impact_sigma": mean["impact_sigma"],
            "pickup_sigma": mean["pickup_sigma"],
            "impact_speed": mean["impact_speed"],
            "pickup_speed": mean["pickup_speed"],
            # the median: the criterion is infinite where the airborne side is slack (None if
            # it is slack most of the window)
            "impact_criterion": contact_points.criterion_median(series["impact_criterion"][sel]),
            "pickup_criterion": contact_points.criterion_median(series["pickup_criterion"][sel]),
            "impact_slack_fraction": float(np.mean(~np.isfinite(series["impact_criterion"][sel]))),
            "records": int(sel.sum()),
        }
    return out
