"""The lowering threshold from a start the dynamics can reach.

The line of :mod:`replicate.chain_scenes.touchdown` (units a = g = mu = 1, the tensioner
H = mu g a) starts **at rest** as the static catenary, an equilibrium of the chain, and the
fairlead's lowering speed is ramped from 0 to V over ``ramp_time`` T (:func:`ramped_path`: the
speed V S(t/T) with S the C2 smootherstep, so the fairlead's acceleration and jerk are
bounded).  The touchdown is measured record by record while the fairlead passes the measuring
height h_m (a/h_m = 1) within ``band``, long after the ramp ends.

Each record is decided by ``projection_momentum``'s criterion c = |ds0/dt|/sqrt(sigma-/mu)
and the floor's concentrated reaction P.N (:func:`replicate.chain_scenes.kink_records.tally`,
slack records apart): a record with a reaction above ``reaction_min`` is kinked.  The
threshold of a line is the lowering speed at which half of its taut measuring records are
kinked (:func:`rising_crossing` over a grid of speeds); the criterion's threshold, the speed at
which half have c > 1.  Both are measurements of the discrete chain; sqrt(3)/2 sqrt(g a) at
a/h = 1 (``replicate.continuum.admissibility.lowering_critical_speed``) is this project's
quasi-static estimate, not the paper's.

A smooth touchdown cannot meet the criterion (:func:`smooth_touchdown_balance`): there
(sigma- - mu ds0/dt^2) kappa = mu g, so c^2 = 1 - mu g/(sigma- kappa) < 1.  Each run's band is
therefore also read as one state (:func:`band_state`: the touchdown's material speed as one slope
over the band, sigma- as its median), and a line's ``lock_onset`` is the speed at which that
state's criterion first rises through a level, onto a plateau just under 1 (:func:`lock_onset`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from replicate.chain_scenes import contact_points, kink_records, touchdown
from replicate.infra.validate import count, numbers, positive

TouchdownError = touchdown.TouchdownError


def _smootherstep_integral(u: np.ndarray) -> np.ndarray:
    """The integral from 0 to u of S(u) = 6u^5 - 15u^4 + 10u^3 (1/2 at u = 1)."""
    return u**6 - 3 * u**5 + 2.5 * u**4


def ramped_path(fairlead: float, h0: float, speed: float, ramp_time: float) -> Callable:
    """The fairlead at x = ``fairlead`` lowered from ``h0`` at rest, its speed ramped to
    ``speed`` over ``ramp_time``: h = h0 - V T I(t/T) for t < T (I the integral of the
    smootherstep), h0 - V (t - T/2) after."""
    path0 = touchdown.lowering_path(fairlead, h0, speed)  # checks fairlead, h0 and speed
    speed, ramp_time = float(speed), positive("ramp_time", ramp_time, TouchdownError)

    def path(t):
        t = np.asarray(t, float)
        u = np.clip(t / ramp_time, 0.0, 1.0)
        drop = np.where(t < ramp_time, speed * ramp_time * _smootherstep_integral(u), speed * (t - ramp_time / 2))
        hh = h0 - drop
        if np.any(hh <= 0):
            raise TouchdownError("the fairlead would reach the floor within the run")
        return np.column_stack([path0(np.zeros_like(t))[:, 0], hh])

    return path


def measuring_time(h0: float, speed: float, ramp_time: float, height: float, band: float) -> float:
    """The time the fairlead passes ``height``; refused unless the ramp has ended before the
    fairlead enters the measuring band (h0 - V T/2 > height + band)."""
    h0, speed, ramp_time, height, band = (positive(k, v, TouchdownError) for k, v in (
        ("h0", h0), ("speed", speed), ("ramp_time", ramp_time), ("height", height), ("band", band)))
    if not h0 - speed * ramp_time / 2 > height + band:
        raise TouchdownError(f"ramp_time = {ramp_time:g} at speed {speed:g} lowers the fairlead by "
                             f"{speed * ramp_time / 2:g} before the ramp ends: from h0 = {h0:g} it would still be "
                             f"ramping inside the measuring band {height:g} +- {band:g}")
    return (h0 - height) / speed + ramp_time / 2


def lower(line: touchdown.Line, n_links: int, dt: float, speed: float, ramp_time: float, height: float,
          band: float, record_dt: float = 0.01, max_halvings: int = 3) -> dict:
    """One ramped lowering from rest, run until the fairlead is ``band`` below ``height``: the
    touchdown's series (:func:`replicate.chain_scenes.touchdown.run`) with ``in_band`` (the
    measuring records) and ``after_ramp`` masks, and the run's cost."""
    t_m = measuring_time(line.height, speed, ramp_time, height, band)
    path = ramped_path(line.fairlead, line.height, speed, ramp_time)
    r = touchdown.run(line, path, n_links, dt, t_m + 1.5 * band / speed, record_dt=record_dt,
                      max_halvings=max_halvings, lowering_speed=0.0)
    s = r["series"]
    s["in_band"] = np.abs(s["fairlead_y"] - height) <= band
    s["after_ramp"] = s["t"] >= ramp_time
    return r


def tally_of(series: dict, mask: np.ndarray, reaction_min: float, slack_tension: float) -> dict:
    """:func:`kink_records.tally` of the records ``mask``, with the fractions of the taut
    records that are kinked (a reaction) and that meet the criterion (c > 1)."""
    m = np.asarray(mask, bool)
    t = kink_records.tally(series["force"][m], series["criterion"][m], series["sigma"][m], reaction_min,
                           slack_tension)
    taut = t["taut"]
    t["kinked_fraction"] = (t["above_with_reaction"] + t["below_with_reaction"]) / taut if taut else None
    t["criterion_fraction"] = (t["above_with_reaction"] + t["above_without_reaction"]) / taut if taut else None
    return t


def noise_floor(series: dict, quantile: float = 0.99) -> float | None:
    """The ``quantile`` of |P.N| over the taut records after the ramp of a slowly lowered line:
    the floor's reaction the discrete chain reads where no kink can form."""
    m = series["after_ramp"] & np.isfinite(series["force"]) & np.isfinite(series["criterion"])
    return float(np.quantile(np.abs(series["force"][m]), quantile)) if m.any() else None


def rising_crossing(xs: Sequence[float], ys: Sequence[float | None], level: float) -> float | None:
    """The first x where y rises through ``level`` (linear between the grid's points; a missing
    y breaks the grid), or None if it never does."""
    for i in range(len(xs) - 1):
        a, b = ys[i], ys[i + 1]
        if a is None or b is None:
            continue
        if a <= level < b:
            return float(xs[i] + (level - a) * (xs[i + 1] - xs[i]) / (b - a))
    return None


def relative_spread(values: Sequence[float | None], reference: float | None) -> float | None:
    """max |v/reference - 1| over ``values``; None if any is missing (no threshold found)."""
    if reference is None or any(v is None for v in values) or reference == 0:
        return None
    return float(max(abs(v / reference - 1.0) for v in values))


def surge_period(height: float, length: float) -> float:
    """This project's estimate of the period of the line's slowest mode, the laid part surging
    on the catenary under the constant tension H = mu g a (a = 1): moving the laid part's end by
    dx changes the catenary's parameter by da = dx / (dX/da - dL_s/da) (X the catenary's span,
    L_s its length, at a fixed fairlead), so the tension at the touchdown by mu g da; with the
    laid part's mass mu (L - L_s) alone (the suspended part's share of the inertia neglected, a
    lower bound), T = 2 pi sqrt((L - L_s) (dX/da - dL_s/da)).  Undamped on a smooth floor: a
    start that is not slow compared with it leaves it ringing."""
    _, length, height, a, suspended = touchdown._suspended(2, length, height, 1.0)
    r = height / a
    dspan = math.acosh(1 + r) - r / math.sqrt(r * r + 2 * r)  # dX/da
    return 2 * math.pi * math.sqrt((length - suspended) * (dspan - height / suspended))


def laid_part_tension(t, floor_end_x, laid_length, hold: float = 1.0, half: int = 5) -> np.ndarray:
    """The tension the laid part's momentum balance puts at the touchdown, H + mu s0 x0'' (mu = 1).

    On a smooth, flat floor the laid part is straight, taut and inextensible: it slides as one body
    with the floor end x0, of mass mu s0 (``laid_length``, the touchdown's material coordinate),
    held back by the tensioner ``hold`` = H and pulled by the tension sigma+ on its side of the
    touchdown.  The material it gains lands with the laid part's own velocity (velocity is
    continuous across the touchdown), so the momentum it brings, mu ds0/dt dx0/dt, cancels the
    growth of the mass and sigma+ = H + mu s0 x0'', at a kink too.  Where the touchdown is also
    smooth (no turn, no concentrated reaction) sigma+ = sigma-.  Read apart from sigma- (the links'
    impulses), from the positions alone: x0'' is the second derivative of the least-squares
    quadratic through the 2 ``half`` + 1 records about each record (Savitzky-Golay), NaN within
    ``half`` records of either end and where ``laid_length`` is NaN (no touchdown).  The records
    must be evenly spaced in t; the lumped end node's half mass is left out (a bias of h/(2 s0))."""
    from scipy.signal import savgol_filter

    t, x0, s0 = (numbers(k, v, TouchdownError) for k, v in (("t", t), ("floor_end_x", floor_end_x),
                                                               ("laid_length", laid_length)))
    hold = touchdown._finite("hold", hold)
    half = count("half (records each side)", half, 1, TouchdownError)
    if not (t.ndim == 1 and t.shape == x0.shape == s0.shape):
        raise TouchdownError(f"t, floor_end_x and laid_length must be 1-D of one length, got {t.shape}, {x0.shape} "
                             f"and {s0.shape}")
    if np.any(np.isinf(s0)) or np.any(s0 < 0):
        raise TouchdownError("laid_length must be >= 0 and finite (NaN where there is no touchdown)")
    if t.size < 2 * half + 1:
        raise TouchdownError(f"{t.size} records cannot hold a fit over 2 half + 1 = {2 * half + 1} of them")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x0))):
        raise TouchdownError("t and floor_end_x must be finite")
    step = np.diff(t)
    even = 64 * np.finfo(float).eps * float(np.max(np.abs(t)))  # the spacing's roundoff far from t = 0
    if not (step[0] > 0 and np.allclose(step, step[0], rtol=1e-6, atol=even)):
        raise TouchdownError("t must rise in even steps")
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        acc = savgol_filter(x0, 2 * half + 1, 2, deriv=2, delta=1.0, mode="interp") / float(step[0]) ** 2
        out = hold + s0 * acc
    out[:half] = out[-half:] = np.nan
    inner = np.isfinite(s0[half:-half])
    if not np.all(np.isfinite(out[half:-half][inner])):
        raise TouchdownError(f"the floor end's acceleration is not representable at a record step of {step[0]:.3g}")
    return out


def _quasi_static_line(height: float, length: float) -> tuple[float, float, float]:
    """The checked (height, length) of a quasi-static estimate, each at most ``touchdown.MAX_SPAN``,
    and the suspended length L_s = sqrt(h (h + 2)) (a = 1)."""
    _, length, height, _, suspended = touchdown._suspended(2, length, height, 1.0)
    return touchdown.at_most("height", height), touchdown.at_most("length", length), suspended


def _laid_speed_slope(height: float) -> float:
    """d/dh of the laid part's speed over the lowering speed, d/dh (h/L_s) = 1/(sqrt(h) (h + 2)^(3/2))
    (a = 1)."""
    return 1.0 / (math.sqrt(height) * (height + 2.0) * math.sqrt(height + 2.0))


def quasi_static_laid_tension(height: float, speed: float, length: float) -> float:
    """This project's estimate of sigma- with the laid part's inertia on the quasi-static path
    (a = 1, the fairlead at ``height`` lowered at ``speed``): the laid part slides toward the
    tensioner at V h/L_s, which slows as h falls, so sigma- = H + mu (L - L_s) V^2 d/dh(h/L_s)
    (``lowering_velocity``'s laid speed differentiated along the path).  Not self-consistent: it
    keeps the catenary of a = 1 and leaves out the suspended part's inertia."""
    height, length, suspended = _quasi_static_line(height, length)
    speed = positive("speed", speed, TouchdownError)
    out = 1.0 + (length - suspended) * speed * speed * _laid_speed_slope(height)
    if not math.isfinite(out):
        raise TouchdownError(f"speed = {speed!r} puts the estimate beyond floating point")
    return out


def quasi_static_onset(level: float, height: float, length: float) -> float | None:
    """This project's estimate of the lowering speed at which the quasi-static criterion
    c = V k / sqrt(sigma-), k = (h + 1)/L_s, reaches ``level``, with sigma- of
    :func:`quasi_static_laid_tension`: c^2 = V^2 k^2 / (1 + (L - L_s) g' V^2), so
    V = level (L_s/(h + 1)) / sqrt(1 - level^2 (L - L_s) g/(h + 1)^2), g = h/L_s.  None where the
    criterion never reaches ``level`` (sqrt(sigma-) grows as fast as V: c tends to k/sqrt((L - L_s) g')
    from below).  With a massless laid part it is level L_s/(h + 1), :func:`quasi_static_threshold`
    at level 1."""
    level = positive("level", level, TouchdownError)
    height, length, suspended = _quasi_static_line(height, length)
    g = math.sqrt(height / (height + 2.0))
    rest = 1.0 - level * level * (length - suspended) * g / (height + 1.0) ** 2
    return float(level * (suspended / (height + 1.0)) / math.sqrt(rest)) if rest > 0 else None


def surge(line: touchdown.Line, n_links: int, dt: float, duration: float, kick: float,
          record_dt: float = 0.01) -> dict:
    """The laid part's surge, measured: the line at rest as the static catenary with its fairlead
    held at ``line.height``, started with the velocities of the quasi-static lowering at speed
    ``kick`` (small: a push along the slow mode, which the held fairlead then leaves free), run
    for ``duration``.  ``period`` is twice the mean time between the sign changes of the floor
    end's offset from its mean (None, with a ``reason``, under three of them); ``amplitude_first``
    and ``amplitude_last``, the offset's largest size over the first and the last period, and
    ``decay`` their ratio (1 if nothing damps it); ``estimate``, :func:`surge_period` (a lower
    bound: it leaves out the suspended part's inertia); the run's cost."""
    kick = positive("kick", kick, TouchdownError)
    duration = positive("duration", duration, TouchdownError)
    fair = np.array([line.fairlead, line.height])

    def held(t):
        return np.broadcast_to(fair, (np.asarray(t, float).size, 2)).copy()

    r = touchdown.run(line, held, n_links, dt, duration, record_dt=record_dt, lowering_speed=kick)
    t, x0 = r["series"]["t"], r["series"]["floor_end_x"]
    off = x0 - x0.mean()
    cross = t[:-1][np.diff(np.sign(off)) != 0]
    out = {"estimate": surge_period(line.height, line.length), "crossings": int(cross.size),
           "sigma_min": float(np.nanmin(r["series"]["sigma"])), "sigma_max": float(np.nanmax(r["series"]["sigma"])),
           "wall_time_s": r["wall_time_s"], "period": None, "amplitude_first": None, "amplitude_last": None,
           "decay": None, "reason": None}
    if cross.size < 3:
        out["reason"] = f"{cross.size} sign changes of the floor end's offset in {duration:g}: too few for a period"
        return out
    period = 2.0 * float(np.mean(np.diff(cross)))
    first, last = np.abs(off[t <= t[0] + period]).max(), np.abs(off[t >= t[-1] - period]).max()
    return {**out, "period": period, "amplitude_first": float(first), "amplitude_last": float(last),
            "decay": float(last / first) if first > 0 else None}


def quasi_static_threshold(height: float) -> float:
    """This project's quasi-static estimate of the threshold at the fairlead height ``height``
    (a = 1): V_c = sqrt(h) sqrt(q (1 + q)), q = 1/(1 + h) (``lowering_critical_speed``)."""
    from replicate.continuum.admissibility import lowering_critical_speed

    h = positive("height", height, TouchdownError)
    return float(lowering_critical_speed(1.0 / h) * math.sqrt(h))


def band_state(series: dict, mask: np.ndarray, slack_tension: float) -> dict:
    """The touchdown's state over the records ``mask`` (the measuring band) as one reading:
    ``touchdown_speed``, ds0/dt as one least-squares slope of s0(t) over the band (a record's own
    speed hops with the nodes, and its square biases the criterion upward), ``sigma``, the median
    sigma- over the band, and ``criterion``, |ds0/dt| / sqrt(sigma).  ``slack`` is True where
    sigma is at or below ``slack_tension`` (the criterion is then None: no wave speed); a band
    with fewer than three records with a touchdown has no state (all None, ``slack`` None)."""
    slack_tension = positive("slack_tension", slack_tension, TouchdownError)
    t, s0, sig = (numbers(k, series[k], TouchdownError) for k in ("t", "touchdown_s", "sigma"))
    m = np.asarray(mask)
    if not (t.ndim == 1 and t.shape == s0.shape == sig.shape == m.shape and m.dtype == bool):
        raise TouchdownError(f"the series' t, touchdown_s and sigma and the mask must be 1-D of one length, the mask "
                             f"boolean: got {t.shape}, {s0.shape}, {sig.shape} and {m.shape} ({m.dtype})")
    m = m & np.isfinite(s0) & np.isfinite(sig) & np.isfinite(t)
    if m.sum() < 3:
        return {"touchdown_speed": None, "sigma": None, "criterion": None, "slack": None, "records": int(m.sum())}
    try:
        speed = float(contact_points.window_speed(t[m], s0[m], degree=1)[0])
    except contact_points.ContactError as exc:
        raise TouchdownError(f"the band's touchdown speed cannot be read: {exc}") from exc
    sigma = float(np.median(sig[m]))
    slack = not sigma > slack_tension
    crit = None if slack else abs(speed) / math.sqrt(sigma)
    return {"touchdown_speed": speed, "sigma": sigma, "criterion": crit, "slack": slack, "records": int(m.sum())}


def smooth_touchdown_balance(curvature, sigma, speed):
    """kappa (sigma- - mu ds0/dt^2) / (mu g) (mu = g = 1): 1 at any smooth touchdown, steady or not.

    On a flat, horizontal floor, a shape twice differentiable above a smooth touchdown puts a
    point at arclength xi = s - s0(t) at y = kappa xi^2/2 + O(xi^3); at xi = 0 its vertical
    acceleration is kappa ds0/dt^2 (the terms in d/dt of kappa and in s0'' carry a factor xi),
    and the vertical balance mu y'' = d/ds(sigma dy/ds) - mu g, from the airborne side, reads
    mu kappa ds0/dt^2 = sigma- kappa - mu g.  It holds unsteady, for laying and pick-up alike,
    because y and dy/ds vanish at the touchdown at every instant.  The paper's steady catenary
    sigma = mu T2^2 - g.n/kappa (written for pick-up) takes this form at a touchdown, n pointing
    up; that step and the unsteady derivation are this project's.  Hence sigma- > mu ds0/dt^2: a
    smooth touchdown never meets the kink criterion.  Elementwise; NaN where an input is."""
    k, s, v = (np.asarray(a, float) for a in (curvature, sigma, speed))
    return k * (s - v * v)


def lock_onset(speeds: Sequence[float], states: Sequence[dict], level: float) -> dict:
    """Where the bands' criterion (``states``: :func:`band_state`, one per speed, rising) first
    rises through ``level``: ``onset``, read linearly between the two grid speeds that bracket the
    crossing, ``bracket``, those two speeds (the onset lies between them; the criterion may jump
    there), and ``rise``, the criterion's change across them.  A slack band, or one without a
    state, breaks the grid where it lies.  ``onset`` is None, with a ``reason``, where the grid
    does not show the crossing: the slowest band already at or above ``level`` (not measured), or
    no band rising through it."""
    level = positive("level", level, TouchdownError)
    xs = numbers("speeds", speeds, TouchdownError)
    if xs.ndim != 1 or len(xs) != len(states) or not np.all(np.isfinite(xs)) or np.any(np.diff(xs) <= 0):
        raise TouchdownError(f"speeds must be finite, rise, and come with one band state each, got {speeds!r} and "
                             f"{len(states)} states")
    xs = [float(x) for x in xs]
    try:
        crit = [None if st["criterion"] is None else float(st["criterion"]) for st in states]
    except (KeyError, TypeError, ValueError) as exc:
        raise TouchdownError(f"each state must be a band_state with a criterion (a number or None): {exc!r}") from exc
    if any(c is not None and not math.isfinite(c) for c in crit):
        raise TouchdownError(f"a band's criterion must be finite or None, got {crit}")
    if crit and crit[0] is not None and crit[0] >= level:
        return {"onset": None, "bracket": None, "rise": None,
                "reason": "at or above the level at the slowest speed: not measured"}
    for i in range(len(xs) - 1):
        a, b = crit[i], crit[i + 1]
        if a is not None and b is not None and a < level <= b:
            onset = float(xs[i] + (level - a) * (xs[i + 1] - xs[i]) / (b - a))
            return {"onset": onset, "bracket": [xs[i], xs[i + 1]], "rise": float(b - a), "reason": None}
    return {"onset": None, "bracket": None, "rise": None, "reason": "no band's criterion rises through the level"}
