"""The touchdown point of a hanging chain on the floor, as a discrete chain: lowering and vibration.

A chain of length L lies along the floor from its left end, held there by a constant horizontal
force H (a tensioner: H = mu g a fixes the catenary parameter a of the quasi-static line), to
its touchdown point, and hangs from its right end (the fairlead) as a catenary.  The fairlead,
at a fixed x, is moved:

- :func:`lowering_path`: lowered at a steady speed V (``lowering_critical_speed``: in the
  quasi-static line a kink at touchdown needs V > V_c = sqrt(g h) sqrt(q (1 + q)),
  q = a/(a + h); sqrt(3)/2 sqrt(g h) at a/h = 1);
- :func:`vibration_path`: up and down sinusoidally (Gobat & Grosenbaugh 2001's vibrated
  touchdown).

Units: lengths a, times sqrt(a/g), forces mu g a; so a = g = mu = 1 at the start.  Measured at
every record at the touchdown (:mod:`replicate.chain_scenes.contact_points`): the tangent jump over a fixed
window, the curvature there, the floor's concentrated reaction, sigma- on the suspended side, ds0/dt,
and the kink criterion |ds0/dt| / sqrt(sigma-/mu).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from replicate.chain import ChainModel, simulate
from replicate.chain_scenes import contact_points
from replicate.infra.validate import count, numbers, positive


class TouchdownError(ValueError):
    """An inadmissible line, or a run that failed."""


def _finite(name: str, v) -> float:
    x = numbers(name, v, TouchdownError)
    if x.ndim != 0 or not np.isfinite(x):
        raise TouchdownError(f"{name} must be a finite number, got {v!r}")
    return float(x)


def _representable(values: np.ndarray, what: str, a: float) -> np.ndarray:
    if not np.all(np.isfinite(values)):
        raise TouchdownError(f"the line's {what} overflow at a = {a:g}: scale the line so that a, the length and "
                             "the height are within a few hundred orders of one another")
    return values


def _suspended(n_links, length, height, a) -> tuple[int, float, float, float, float]:
    """The checked line (n_links, length, height, a) and the arclength of its suspended part."""
    n_links = count("n_links", n_links, 1, TouchdownError)
    length, height, a = (positive(k, v, TouchdownError) for k, v in (("length", length), ("height", height),
                                                                     ("a", a)))
    suspended = math.sqrt(height) * math.sqrt(height + 2 * a)
    if not length - suspended > 0:
        raise TouchdownError(f"a line of length {length} cannot reach height {height} with a = {a}: "
                             f"its suspended part alone is {suspended:.4g}")
    return n_links, length, height, a, suspended


def catenary_line(n_links: int, length: float, height: float, fairlead: float, a: float = 1.0) -> np.ndarray:
    """Node positions of the line of parameter a hanging from (``fairlead``, ``height``): along
    the floor up to its touchdown, then the catenary y = a (cosh(x'/a) - 1), with nodes at exact
    arclength (the catenary's chords are a hair shorter than a link)."""
    n_links, length, height, a, suspended = _suspended(n_links, length, height, a)
    fairlead = _finite("fairlead", fairlead)
    laid = length - suspended
    # acosh(1 + h/a) = asinh(L_s/a), L_s = sqrt(h (h + 2a)): the asinh form keeps its digits as h/a -> 0
    touchdown = fairlead - a * math.asinh(suspended / a)
    s = np.linspace(0.0, length, n_links + 1)
    u = np.maximum(s - laid, 0.0)  # arclength from the touchdown
    with np.errstate(over="ignore", invalid="ignore"):  # refused below
        x = np.where(s <= laid, touchdown - (laid - s), touchdown + a * np.arcsinh(u / a))
        y = np.sqrt(a * a + u * u) - a
    return _representable(np.column_stack([x, y]), "positions", a)


def lowering_velocity(n_links: int, length: float, height: float, speed: float, a: float = 1.0) -> np.ndarray:
    """Node velocities of the quasi-static lowering at ``speed``: -speed d/dh at fixed arclength
    of the lines of parameter a from a fixed fairlead.  The laid part slides toward the
    tensioner at speed h/L_s; a suspended point at arclength u from the touchdown moves at
    -speed (-a/L_s + (h + a)/(L_s sqrt(1 + u^2/a^2)), (h + a) u / (L_s sqrt(a^2 + u^2))); zero
    vertical velocity at the touchdown, zero horizontal at the fairlead."""
    n_links, length, height, a, suspended = _suspended(n_links, length, height, a)
    speed = _finite("speed", speed)
    s = np.linspace(0.0, length, n_links + 1)
    u = np.maximum(s - (length - suspended), 0.0)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):  # refused below
        root = np.sqrt(a * a + u * u)
        dx = -a / suspended + (height + a) / suspended * a / root
        dy = (height + a) / suspended * u / root
    return _representable(-speed * np.column_stack([dx, dy]), "velocities", a)


def lowering_path(fairlead: float, h0: float, speed: float) -> Callable:
    """The fairlead at x = ``fairlead`` lowered from ``h0`` at ``speed``."""
    fairlead = _finite("fairlead", fairlead)
    positive("h0", h0, TouchdownError)
    positive("speed", speed, TouchdownError)
    def path(t):
        t = np.asarray(t, float)
        hh = h0 - speed * t
        if np.any(hh <= 0):
            raise TouchdownError("the fairlead would reach the floor within the run")
        return np.column_stack([np.full_like(t, fairlead), hh])

    return path


def vibration_path(fairlead: float, h0: float, amplitude: float, omega: float, t_ramp: float) -> Callable:
    """The fairlead at x = ``fairlead`` moved as h0 - amplitude sin(omega t) (down first), the
    amplitude growing smoothly over ``t_ramp``."""
    fairlead = _finite("fairlead", fairlead)
    for name, v in (("h0", h0), ("amplitude", amplitude), ("omega", omega), ("t_ramp", t_ramp)):
        positive(name, v, TouchdownError)
    if not amplitude < h0:
        raise TouchdownError(f"an amplitude {amplitude} of at least the height {h0} would drive the fairlead "
                             "into the floor")
    def path(t):
        t = np.asarray(t, float)
        u = np.clip(t / t_ramp, 0.0, 1.0)
        return np.column_stack([np.full_like(t, fairlead), h0 - amplitude * u * u * (3 - 2 * u) * np.sin(omega * t)])

    return path


MAX_SPAN = 1.0e4  # a line's length, height and fairlead, in units of a: the schema's bound too


def at_most(name: str, v: float, most: float = MAX_SPAN) -> float:
    """``v``, refused unless at most ``most`` in size (units of a)."""
    if abs(v) > most:
        raise TouchdownError(f"{name} must be at most {most:g} in size (units of a), got {v!r}")
    return v


@dataclass(frozen=True)
class Line:
    """The line, in units a = g = mu = 1; its length, height and |fairlead| at most ``MAX_SPAN``
    and its window at most 0.5."""

    length: float = 6.0
    height: float = 1.5  # the fairlead's height at the start
    fairlead: float = 3.0  # the fairlead's x
    window: float = 0.05  # arclength over which the touchdown's tangent jump is read
    anchored: bool = False  # the floor end pinned (a mooring's anchor) instead of the tensioner

    def __post_init__(self):
        for name in ("length", "height", "window"):
            object.__setattr__(self, name, positive(name, getattr(self, name), TouchdownError))
        object.__setattr__(self, "fairlead", _finite("fairlead", self.fairlead))
        for name, most in (("length", MAX_SPAN), ("height", MAX_SPAN), ("fairlead", MAX_SPAN), ("window", 0.5)):
            at_most(name, getattr(self, name), most)
        if not isinstance(self.anchored, bool):
            raise TouchdownError(f"anchored must be True or False, got {self.anchored!r}")
        catenary_line(2, self.length, self.height, self.fairlead)  # the line must reach the fairlead


def run(line: Line, path: Callable, n_links: int, dt: float, t_end: float, record_dt: float = 0.01,
        max_halvings: int = 3, lowering_speed: float = 0.0) -> dict:
    """Move the fairlead along ``path`` from the line of parameter a = 1 (moving as in the
    quasi-static lowering at ``lowering_speed``, at rest for 0), its floor end held back by the
    tensioner H = 1 (or pinned: ``line.anchored``), and measure the touchdown at every record;
    raises :class:`TouchdownError` if the run fails."""
    dt = positive("dt", dt, TouchdownError)
    t_end, record_dt = positive("t_end", t_end, TouchdownError), positive("record_dt", record_dt, TouchdownError)
    lowering_speed = _finite("lowering_speed", lowering_speed)
    x0 = catenary_line(n_links, line.length, line.height, line.fairlead)
    v0 = lowering_velocity(n_links, line.length, line.height, lowering_speed)
    m = ChainModel(n_links, length=line.length, gravity=1.0).with_floor(0.0).with_drive(path, end=-1)
    m = m.with_pin(0) if line.anchored else m.with_load((-1.0, 0.0), end=0)
    every = max(1, round(record_dt / dt))
    steps = max(1, round(t_end / (dt * every))) * every  # a whole number of records
    start = time.perf_counter()
    r = simulate(m, m.state(x0, v0), steps * dt, dt, record_every=every, max_halvings=max_halvings)
    if not r.success:
        raise TouchdownError(f"the touchdown run at N = {n_links}, dt = {dt} failed: {r.message}")
    fair = path(r.t)
    series = measure(m, r.t, r.x, r.tension, r.contact_impulse, line.window)
    series["fairlead_x"], series["fairlead_y"] = fair[:, 0], fair[:, 1]
    series["floor_end_x"] = np.asarray(r.x)[:, 0, 0]  # the laid part's end (the tensioner's node)
    series["fairlead_vy"] = np.gradient(fair[:, 1], r.t)
    return contact_points.run_summary(r, series, start)


def measure(m: ChainModel, t, x, tension, impulse, window: float) -> dict:
    """The touchdown (the floor node before the first airborne one) at every record: the
    readings of :mod:`replicate.chain_scenes.contact_points` (airborne side toward +s), all
    records at once where the windows lie inside the chain (:func:`_readings`), one at a time
    through the scalar functions elsewhere and wherever a reading is not finite (they raise)."""
    h = m.h
    weight = m.mass * m.gravity
    interval = float(t[1] - t[0]) if len(t) > 1 else 1.0
    keys = ("touchdown_x", "touchdown_s", "jump", "bend", "curvature", "force", "sigma")
    out = {k: np.full(len(t), np.nan) for k in keys}
    x, tension, impulse = np.asarray(x, float), np.asarray(tension, float), np.asarray(impulse, float)
    air = x[:, :, 1] > 1e-9
    first = np.argmax(air, axis=1)  # the first airborne node (0 if none, or the tensioned end lifted)
    has = air.any(axis=1) & (first > 0)
    node = first - 1
    rows = np.nonzero(has)[0]
    out["touchdown_x"][rows] = x[rows, node[rows], 0]
    out["touchdown_s"][rows] = node[rows] * h
    n_links = x.shape[1] - 1
    m_win, m_bend, m_floor = max(2, round(window / h)), max(2, round(2.0 * window / h)), max(1, round(window / h))
    inside = has & (node + m_bend <= n_links) & (node >= m_floor)
    fast = np.nonzero(inside)[0]
    if fast.size:
        r = _readings(x[fast], tension[fast], impulse[fast], node[fast], h, m_win, m_bend, m_floor, weight, interval)
        for k, v in r.items():
            out[k][fast] = v
    finite = np.logical_and.reduce([np.isfinite(out[k]) for k in ("jump", "curvature", "force", "sigma")])
    for k in np.nonzero(has & ~(inside & finite))[0]:
        nd = int(node[k])
        out["jump"][k] = contact_points.contact_angle(x[k], nd, 1, window, h)
        out["bend"][k] = contact_points.bend_length_or_nan(x[k], nd, 1, window, h)
        out["curvature"][k] = contact_points.contact_curvature(x[k], nd, 1, window, h)
        out["force"][k] = contact_points.floor_reaction(impulse[k], interval, nd, 1, window, h, weight)
        out["sigma"][k] = contact_points.airborne_tension(tension[k], nd, 1, window, h)
    out["t"] = np.asarray(t, float)
    out["speed"] = contact_points.material_speed(out["t"], out["touchdown_s"], span=3)
    sig = np.maximum(out["sigma"], 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        out["criterion"] = np.abs(out["speed"]) / np.sqrt(sig)
    out["force_predicted"] = -(sig - out["speed"] ** 2) * np.sin(out["jump"])
    return out


def _line_fit(s: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares slope and intercept of each row of ``y`` against ``s``."""
    ds = s - s.mean()
    slope = (y - y.mean(axis=1, keepdims=True)) @ ds / (ds @ ds)
    return slope, y.mean(axis=1) - slope * s.mean()


def _readings(x, tension, impulse, node, h, m_win, m_bend, m_floor, weight, interval, min_angle=0.035) -> dict:
    """The contact_points readings at ``node`` of each record, for records whose windows lie
    inside the chain: the same arithmetic as contact_angle, bend_length, contact_curvature,
    airborne_tension and floor_reaction, over all records at once (NaN where bend_length finds no
    bend or no finite length)."""
    rows = np.arange(len(node))[:, None]
    ks = node[:, None] + np.arange(m_bend)
    d = x[rows, ks + 1] - x[rows, ks]
    angle = np.unwrap(np.arctan2(d[:, :, 1], d[:, :, 0]), axis=1)
    s_mid = (np.arange(m_bend) + 0.5) * h
    jump = angle[:, :m_win].mean(axis=1)
    curvature, _ = _line_fit(s_mid[:m_win], angle[:, :m_win])
    _, sigma = _line_fit(s_mid[:m_win], tension[rows, ks[:, :m_win]])
    floor = node[:, None] - np.arange(m_floor + 1)
    force = (impulse[rows, floor].sum(axis=1) - weight[floor].sum(axis=1) * interval) / interval
    bend = np.full(len(node), np.nan)
    if m_bend > m_win:
        with np.errstate(divide="ignore", invalid="ignore"):
            beyond = angle[:, m_win:].mean(axis=1)
            frac = np.column_stack([np.zeros(len(node)), angle / beyond[:, None]])
            s = np.r_[0.0, s_mid]
            i = np.argmax(frac >= 0.5, axis=1)
            fi, fj = frac[np.arange(len(node)), i - 1], frac[np.arange(len(node)), i]
            val = s[i - 1] + (0.5 - fi) * (s[i] - s[i - 1]) / (fj - fi)
        ok = (np.abs(beyond) >= min_angle) & np.isfinite(val)
        bend[ok] = val[ok]
    return {"jump": jump, "bend": bend, "curvature": curvature, "force": force, "sigma": sigma}
