"""The vibrated touchdown swept over the forcing: which records are taut, which kinked.

The line of :mod:`replicate.chain_scenes.touchdown` (units a = g = mu = 1) has its fairlead moved
as h0 - A sin(omega t) (:func:`touchdown.vibration_path`), the amplitude ramped in over
``ramp_periods`` periods and the touchdown measured over the ``measure_periods`` after it (the
start forgotten).  Every record is classified as the paper's ``projection_momentum`` asks
(:func:`replicate.chain_scenes.kink_records.tally`): slack (sigma- at or below ``slack_tension``:
no wave speed, never a kink), or taut with the criterion |ds0/dt|/sqrt(sigma-/mu) above or below
1 and the floor's concentrated reaction above ``reaction_min`` or not.  A taut record with the
criterion above 1 and a reaction is a kinked record.

Records are split by the touchdown's own motion, not the fairlead's: laying (ds0/dt > 0, chain
landing: an impact point) and pick-up (ds0/dt < 0).  The criterion is a statement about the
touchdown's material speed against the wave speed at it; the fairlead's speed A omega is the
forcing that produces it (Gobat & Grosenbaugh 2001 report kinks "during sufficiently rapid
downward motion" of the fairlead).

:func:`turn_width` is the arclength from the touchdown over which the airborne side's tangent
reaches a fixed angle: a smooth pick-up of curvature kappa reads angle / kappa at any N, a kink
steeper than the angle reads less than a link, so it shrinks with the links.
"""

from __future__ import annotations

import math

import numpy as np

from replicate.chain_scenes import touchdown
from replicate.chain_scenes.kink_records import tally
from replicate.infra.validate import count, numbers, positive

TouchdownError = touchdown.TouchdownError
STILL = 1e-9  # |ds0/dt| below this is a touchdown at rest (the slope of a constant staircase, to roundoff)


def turn_width(x: np.ndarray, y: np.ndarray, contact: int, spacing: float, angle: float) -> float:
    """Arclength from node ``contact`` (on the floor) along +s at which the chords between the
    nodes ``x``, ``y`` (1-D, spaced ``spacing`` in arclength) first reach the tangent ``angle``
    (rad) above the floor, interpolated linearly between chord midpoints (the contact node at
    angle 0); NaN where the airborne side never turns that far."""
    x, y = numbers("x", x, TouchdownError), numbers("y", y, TouchdownError)
    if x.ndim != 1 or x.shape != y.shape:
        raise TouchdownError(f"x and y must be 1-D arrays of one length, got {x.shape} and {y.shape}")
    contact = count("contact", contact, 0, TouchdownError)
    if contact >= x.size - 1:
        raise TouchdownError(f"contact must be a node with one after it, below {x.size - 1}, got {contact}")
    spacing, angle = positive("spacing", spacing, TouchdownError), positive("angle", angle, TouchdownError)
    if not angle < math.pi / 2:
        raise TouchdownError(f"angle must lie below pi/2 (a tangent reached before the vertical), got {angle}")
    a = np.unwrap(np.arctan2(np.diff(y[contact:]), np.diff(x[contact:])))
    s = np.r_[0.0, (np.arange(a.size) + 0.5) * spacing]
    a = np.r_[0.0, a]
    reached = np.nonzero(a >= angle)[0]
    if reached.size == 0:
        return math.nan
    i = int(reached[0])
    return float(s[i - 1] + (angle - a[i - 1]) * (s[i] - s[i - 1]) / (a[i] - a[i - 1]))


def run_point(line: touchdown.Line, omega: float, amplitude: float, n_links: int, dt: float, *,
              ramp_periods: float, measure_periods: float, record_dt: float, max_halvings: int,
              turn_angle: float) -> dict:
    """One forcing (omega, amplitude) at (N, dt): the touchdown's series over the measured
    periods (``touchdown.run``'s, with ``turn_width`` per record and ``phase`` of the forcing),
    the run's cost and the link length ``h``."""
    omega, amplitude = positive("omega", omega, TouchdownError), positive("amplitude", amplitude, TouchdownError)
    ramp, measured = (positive(k, v, TouchdownError) for k, v in (("ramp_periods", ramp_periods),
                                                                    ("measure_periods", measure_periods)))
    period = 2 * math.pi / omega
    path = touchdown.vibration_path(line.fairlead, line.height, amplitude, omega, ramp * period)
    r = touchdown.run(line, path, n_links, dt, period * (ramp + measured), record_dt=record_dt,
                      max_halvings=max_halvings)
    s, f = r["series"], r["frames"]
    columns = f["x"].shape[1]  # the frames keep every stride-th node
    stride = next(st for st in range(1, n_links + 1) if len(range(0, n_links + 1, st)) == columns)
    h = line.length / n_links
    width = np.full(s["t"].size, np.nan)
    for k in range(s["t"].size):
        if np.isfinite(s["touchdown_s"][k]):
            node = round(float(s["touchdown_s"][k]) / h) // stride
            if node < f["x"].shape[1] - 1:
                width[k] = turn_width(f["x"][k], f["y"][k], node, stride * h, turn_angle)
    keep = s["t"] >= ramp * period - 1e-9
    series = {k: np.asarray(v)[keep] for k, v in s.items()}
    series["turn_width"] = width[keep]
    series["floor_end_x"] = np.asarray(f["x"][:, 0], float)[keep]
    series["phase"] = (omega * series["t"]) % (2 * math.pi)
    cost = {k: r[k] for k in ("steps", "substepped_pieces", "length_error", "engine_wall_time_s", "wall_time_s")}
    return {"series": series, "cost": cost, "h": h, "period": period}


def laid_tension(series: dict, tension: float = 1.0) -> np.ndarray:
    """sigma- as the laid part's momentum balance gives it: the laid chain (length s0 from the
    tensioned end, frictionless floor) is straight and moves as one, pulled back by the tensioner
    ``tension`` and forward by sigma- at a smooth touchdown (the landing chain joins it at its own
    velocity), so sigma- = H + mu s0 d^2x_0/dt^2 with x_0 the tensioned end (mu = 1).  The
    acceleration is read from the records by second differences."""
    t, x0 = np.asarray(series["t"], float), np.asarray(series["floor_end_x"], float)
    if t.size < 3:
        raise TouchdownError(f"{t.size} records are too few for an acceleration")
    accel = np.gradient(np.gradient(x0, t, edge_order=2), t, edge_order=2)
    return positive("tension", tension, TouchdownError) + np.asarray(series["touchdown_s"], float) * accel


def classify(series: dict, reaction_min: float, slack_tension: float) -> dict:
    """The records of one run: ``tally`` over all of them, over the laying records (ds0/dt > 0)
    and over the pick-up records (ds0/dt < 0; a touchdown at rest, |ds0/dt| <= ``STILL``, is
    neither); the taut fraction (sigma- above ``slack_tension``)
    of the records with a touchdown; the kinked records' share of the laying ones that are taut."""
    sigma, speed = np.asarray(series["sigma"], float), np.asarray(series["speed"], float)
    reaction, crit = np.asarray(series["force"], float), np.asarray(series["criterion"], float)
    contact = np.isfinite(sigma) & np.isfinite(speed) & np.isfinite(reaction)
    out = {}
    for name, sel in (("all", contact), ("laying", contact & (speed > STILL)), ("pickup", contact & (speed < -STILL))):
        out[name] = tally(reaction[sel], crit[sel], sigma[sel], reaction_min, slack_tension)
    n = int(contact.sum())
    out["records"] = n
    out["taut_fraction"] = out["all"]["taut"] / n if n else None
    lay = out["laying"]
    out["laying_kinked_fraction"] = lay["above_with_reaction"] / lay["taut"] if lay["taut"] else None
    taut = contact & (sigma > slack_tension)
    c = crit[taut & (speed > STILL)]
    out["laying_criterion_median"] = float(np.median(c)) if c.size else None
    out["laying_criterion_max"] = float(np.max(c)) if c.size else None
    out["criterion_median"] = float(np.median(crit[taut])) if taut.any() else None
    return out
