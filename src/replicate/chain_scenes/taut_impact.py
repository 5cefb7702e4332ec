"""A chain laid onto the floor with its airborne side held under tension: the taut impact.

The steady state of the continuum (``projection_momentum``): the laid chain rests on the floor
from its end (x = 0) to the contact; the airborne side is straight at angle theta and translates
with the velocity c (1 - cos theta, -sin theta), so that the contact runs along the floor at c and
the material enters it at |s0'| = c.  A drive moves the airborne end at that velocity; a load H on
the floor end holds the laid chain under tension sigma+ = H.  The jump conditions across the kink
(no tangential reaction on a smooth floor) then give

    sigma- - mu c^2 = (sigma+ - mu c^2) / cos theta,   P.N = -(sigma- - mu c^2) sin theta,

so the load H = mu c^2 (1 - (1 - r) cos theta) sets the airborne tension sigma- = r mu c^2
(:func:`floor_load`; this project's derivation from the paper's jump conditions).  With r in (0, 1)
the impact is supersonic and both terms of the reaction matter.

Units: c = mu = 1, lengths the chain's length.  Measured at every record, at the contact (the last
floor node; :mod:`replicate.chain_scenes.contact_points`): the tangent jump, the floor's
concentrated reaction, sigma- and s0.  A record is taut where sigma- exceeds ``slack_tension`` and
kinked where its jump exceeds ``kink_deg``; the reaction is compared with the prediction on the
records that are both (:func:`classify`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from replicate.chain import ChainModel, simulate
from replicate.chain_scenes import contact_points
from replicate.infra.validate import positive


class TautImpactError(ValueError):
    """An inadmissible scene, or a run that failed."""


def floor_load(tension_ratio: float, angle: float) -> float:
    """H/(mu c^2) = 1 - (1 - r) cos theta: the floor end's load for sigma- = r mu c^2 (see the module)."""
    return 1.0 - (1.0 - tension_ratio) * math.cos(angle)


@dataclass(frozen=True)
class Scene:
    """The scene, in units c = mu = 1 and the chain's length (see the module)."""

    tension_ratio: float = 0.5  # r = sigma- / (mu c^2), in (0, 1)
    angle_deg: float = 45.0  # theta of the airborne side
    airborne: float = 0.7  # the airborne side's length at the start, of the chain's 1
    gravity: float = 0.1  # g (c^2 / length): holds the laid chain on the floor
    window: float = 0.05  # arclength over which the contact's jump and tension are read
    t_end: float = 0.5
    t_measure: float = 0.15  # records from here to t_end are measured

    def __post_init__(self):
        for name in ("angle_deg", "airborne", "window", "t_end", "t_measure"):
            object.__setattr__(self, name, positive(name, getattr(self, name), TautImpactError))
        g = float(self.gravity) if isinstance(self.gravity, (int, float)) and not isinstance(self.gravity, bool) \
            else math.nan
        if not (math.isfinite(g) and g >= 0):
            raise TautImpactError(f"gravity must be a finite number >= 0, got {self.gravity!r}")
        object.__setattr__(self, "gravity", g)
        r = positive("tension_ratio", self.tension_ratio, TautImpactError)
        if not r < 1:
            raise TautImpactError(f"tension_ratio must lie in (0, 1): at r >= 1 the impact is not supersonic, got {r}")
        if not self.angle_deg < 90:
            raise TautImpactError(f"angle_deg must lie in (0, 90), got {self.angle_deg}")
        if not self.airborne < 1:
            raise TautImpactError(f"airborne must be below the chain's length 1, got {self.airborne}")
        if not self.t_measure < self.t_end < self.airborne - 2 * self.window:
            raise TautImpactError("t_measure < t_end < airborne - 2 window: the run must end before the contact "
                                  f"reaches the drive, got {self.t_measure}, {self.t_end}, {self.airborne}")


def initial_state(scene: Scene, n_links: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions and velocities of the steady state at t = 0, and the drive's velocity."""
    th = math.radians(scene.angle_deg)
    s = np.linspace(0.0, 1.0, n_links + 1)
    laid = 1.0 - scene.airborne
    up = s > laid
    x = np.where(up, laid + (s - laid) * math.cos(th), s)
    y = np.where(up, (s - laid) * math.sin(th), 0.0)
    vd = np.array([1.0 - math.cos(th), -math.sin(th)])
    v = np.where(up[:, None], vd[None, :], 0.0)
    return np.column_stack([x, y]), v, vd


def run(scene: Scene, n_links: int, dt: float, record_dt: float = 0.005, max_halvings: int = 3) -> dict:
    """Lay the chain for ``scene.t_end``; the contact's series.  Raises :class:`TautImpactError` if
    the run fails."""
    dt, record_dt = positive("dt", dt, TautImpactError), positive("record_dt", record_dt, TautImpactError)
    x0, v0, vd = initial_state(scene, n_links)
    top = x0[-1].copy()

    def drive(t):
        return top[None, :] + np.asarray(t, float)[:, None] * vd[None, :]

    load = floor_load(scene.tension_ratio, math.radians(scene.angle_deg))
    m = ChainModel(n_links, length=1.0, gravity=scene.gravity).with_floor(0.0).with_drive(drive, end=-1)
    m = m.with_load((-load, 0.0), end=0)
    every = max(1, round(record_dt / dt))
    steps = max(1, round(scene.t_end / (dt * every))) * every
    start = time.perf_counter()
    r = simulate(m, m.state(x0, v0), steps * dt, dt, record_every=every, max_halvings=max_halvings)
    if not r.success:
        raise TautImpactError(f"the taut impact at N = {n_links}, dt = {dt} failed: {r.message}")
    series = measure(m, r.t, r.x, r.tension, r.contact_impulse, scene.window)
    return contact_points.run_summary(r, series, start)


def measure(m: ChainModel, t, x, tension, impulse, window: float) -> dict:
    """At every record, the contact (the last node on the floor): s0, jump, reaction, sigma-."""
    h, weight = m.h, m.mass * m.gravity
    interval = float(t[1] - t[0]) if len(t) > 1 else 1.0
    out = {k: np.full(len(t), np.nan) for k in ("s0", "jump", "force", "sigma")}
    reach = 2 * max(2, round(window / h))
    for k in range(len(t)):
        on = np.nonzero(x[k, :, 1] <= 1e-9)[0]
        if on.size == 0 or on[-1] >= m.n_links - reach:
            continue
        node = int(on[-1])
        out["s0"][k] = node * h
        out["jump"][k] = contact_points.contact_angle(x[k], node, 1, window, h)
        out["force"][k] = contact_points.floor_reaction(impulse[k], interval, node, 1, window, h, weight)
        out["sigma"][k] = contact_points.airborne_tension(tension[k], node, 1, window, h)
    out["t"] = np.asarray(t, float)
    return out


def classify(series: dict, t_measure: float, kink_deg: float, slack_tension: float) -> dict:
    """Over the records from ``t_measure``: the contact's speed |s0'| (one straight fit of s0(t)),
    the fractions of records slack (sigma- <= ``slack_tension``), kinked (jump > ``kink_deg``) and
    both taut and kinked; the means of sigma-/(mu s0'^2) and of the reaction over the prediction
    -(sigma- - mu s0'^2) sin(theta) and over its flux term alone, on all records and on the taut
    kinked ones (None where there are none)."""
    t = series["t"]
    sel = (t >= t_measure) & np.isfinite(series["s0"])
    if sel.sum() < 5:
        raise TautImpactError(f"only {int(sel.sum())} records with a contact after t = {t_measure}")
    speed = abs(float(np.polyfit(t[sel], series["s0"][sel], 1)[0]))
    sig, jump, force = (series[k][sel] for k in ("sigma", "jump", "force"))
    taut = sig > slack_tension
    kinked = np.degrees(jump) > kink_deg
    both = taut & kinked

    def means(mask):
        if not mask.any():
            return {"sigma_over_mu_speed_squared": None, "force_over_predicted": None,
                    "force_over_flux_term": None}
        f, s, th = force[mask].mean(), np.maximum(sig[mask], 0.0).mean(), jump[mask].mean()
        pred, flux = (speed**2 - s) * math.sin(th), speed**2 * math.sin(th)
        return {"sigma_over_mu_speed_squared": float(s / speed**2),
                "force_over_predicted": float(f / pred) if pred > 0 else None,
                "force_over_flux_term": float(f / flux) if flux > 0 else None}

    return {"records": int(sel.sum()), "speed": speed, "slack_fraction": float(np.mean(~taut)),
            "kinked_fraction": float(np.mean(kinked)), "taut_kinked_fraction": float(np.mean(both)),
            "all": means(np.ones_like(taut)), "taut_kinked": means(both)}
