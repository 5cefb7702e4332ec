"""Contact points of a discrete chain with the floor y = 0, measured from its nodes.

Nodes run along +x on the floor as s (the node index) grows.  A contact point is a floor node
next to an airborne one; its airborne side lies toward +s (``direction`` = +1) or -s (-1).  At a
contact point we measure what section VI of the paper speaks of:

- :func:`contact_angle`: the jump in tangent angle across it (a kink), as the mean angle from the
  floor of the airborne side's links within a fixed physical ``window`` of arclength: a smooth
  contact of curvature kappa reads kappa window / 2, a kink theta + kappa window / 2, and the value
  converges as N grows at a fixed window; :func:`bend_length`, the arclength over which the
  tangent turns, tells the two apart: it shrinks with the links at a kink, not at a smooth contact;
- :func:`floor_reaction`: the floor's concentrated reaction there, P.N (``projection_momentum``):
  the contact impulse on the floor nodes within the window, less the weight they rest under, per
  unit time;
- :func:`airborne_tension`: the tension sigma- on the airborne side, read the same way;
- :func:`contact_curvature`: the airborne side's curvature at the contact, the slope of its links'
  angle against arclength over the window;
- :func:`material_speed`: ds0/dt, the material speed of the contact point, record by record;
  :func:`window_speed`: the same from one smooth fit over a window, for what depends on its
  square.

The kink criterion of ``projection_momentum`` then reads |ds0/dt| > sqrt(sigma-/mu).
"""

from __future__ import annotations

import math
import time
import warnings

import numpy as np

from replicate.infra.validate import count, numbers, positive


class ContactError(ValueError):
    """A measurement that cannot be made: a window without links, or too few records."""


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Runs (first, last) of consecutive True entries."""
    edges = np.diff(np.concatenate([[0], np.asarray(mask).astype(np.int8), [0]]))
    return [(int(a), int(b)) for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1, strict=True)]


def _array(name: str, v, ndim: int, columns: int | None = None) -> np.ndarray:
    """A float array of ``ndim`` dimensions (and ``columns`` columns), refused by name otherwise."""
    a = numbers(name, v, ContactError)
    if a.ndim != ndim or (columns is not None and a.shape[-1] != columns):
        want = f"({'n, ' + str(columns) if columns else 'n'})"
        raise ContactError(f"{name} must be an array of shape {want}, got shape {a.shape}")
    return a


def _scalar(name: str, v) -> float:
    x = numbers(name, v, ContactError)
    if x.ndim != 0 or not np.isfinite(x):
        raise ContactError(f"{name} must be a finite number, got {v!r}")
    return float(x)


def _finite_out(value: float, what: str) -> float:
    if not math.isfinite(value):
        raise ContactError(f"{what} is not finite ({value}): check the positions, window and h")
    return value


def airborne_runs(y: np.ndarray, height: float = 0.0, tol: float = 1e-9) -> list[tuple[int, int]]:
    """Runs (first, last) of consecutive nodes above the floor by more than ``tol``."""
    y = _array("y", y, 1)
    return _runs(y > _scalar("height", height) + _scalar("tol", tol))


def _window_size(contact, direction, window, h, n_nodes: int) -> int:
    """window / h rounded, after checking the contact node, the direction, the window and the link
    length h, each by name."""
    if isinstance(direction, bool) or not isinstance(direction, (int, np.integer)) or direction not in (1, -1):
        raise ContactError(f"direction must be +1 or -1, got {direction!r}")
    contact = count("contact", contact, 0, ContactError)
    if contact >= n_nodes:
        raise ContactError(f"contact must be a node index below {n_nodes}, got {contact}")
    window, h = positive("window", window, ContactError), positive("h", h, ContactError)
    if not window / h < 1e9:
        raise ContactError(f"a window of {window:g} holds more than 1e9 links of h = {h:g}")
    return round(window / h)


def _window_links(contact: int, direction: int, window: float, h: float, n_links: int) -> np.ndarray:
    """The links within arclength ``window`` of node ``contact`` on its airborne side."""
    m = max(2, _window_size(contact, direction, window, h, n_links + 1))
    ks = np.arange(contact, contact + m) if direction > 0 else np.arange(contact - 1, contact - 1 - m, -1)
    ks = ks[(ks >= 0) & (ks < n_links)]
    if ks.size < 2:
        raise ContactError(f"fewer than two links within {window} of node {contact}: take a wider window or more links")
    return ks


def _read_at_contact(ks: np.ndarray, values: np.ndarray, h: float) -> float:
    s = (np.arange(ks.size) + 0.5) * h  # the link midpoints' arclength from the contact node
    return float(np.polyval(np.polyfit(s, values, 1), 0.0))


def _link_angles(x: np.ndarray, ks: np.ndarray, direction: int) -> np.ndarray:
    """The angles (rad, positive upward, unwrapped along the links) of links ``ks`` from the
    floor, each leaving the contact point on the airborne side: toward +s the tangent is the link
    d, toward -s it is -d, measured from the floor's direction."""
    d = x[ks + 1] - x[ks]
    return np.unwrap(np.arctan2(direction * d[:, 1], d[:, 0]))


def contact_angle(x: np.ndarray, contact: int, direction: int, window: float, h: float) -> float:
    """Mean angle (rad, positive upward) between the floor and the airborne side's links within
    ``window`` of node ``contact``, both leaving the contact point on the airborne side."""
    x = _array("x", x, 2, columns=2)
    ks = _window_links(contact, direction, window, h, len(x) - 1)
    return _finite_out(float(np.mean(_link_angles(x, ks, direction))), "the contact angle")


def contact_curvature(x: np.ndarray, contact: int, direction: int, window: float, h: float) -> float:
    """The curvature (1/length, positive where the airborne side bends away from the floor) at
    node ``contact``: the least-squares slope of the airborne side's link angles, measured as in
    :func:`contact_angle`, against their midpoints' arclength within ``window``.  A catenary of
    parameter a touching down smoothly reads 1/a as the window shrinks."""
    x = _array("x", x, 2, columns=2)
    ks = _window_links(contact, direction, window, h, len(x) - 1)
    s = (np.arange(ks.size) + 0.5) * h
    return _finite_out(float(np.polyfit(s, _link_angles(x, ks, direction), 1)[0]), "the contact curvature")


def bend_length(x: np.ndarray, contact: int, direction: int, window: float, h: float,
                min_angle: float = 0.035) -> float:
    """Arclength from node ``contact`` at which the airborne side has turned half-way to its angle
    beyond the window (the mean link angle over [window, 2 window]).  A kink reads h/4 (it turns
    within the first link), so it shrinks as N grows; a smooth contact of curvature kappa reads
    3 window / 4 at any N.  Raises :class:`ContactError` where there is no bend (that angle below
    ``min_angle`` rad) or no link beyond the window."""
    x = _array("x", x, 2, columns=2)
    min_angle = _scalar("min_angle", min_angle)
    ks = _window_links(contact, direction, 2.0 * positive("window", window, ContactError), h, len(x) - 1)
    m = max(2, round(window / h))
    if ks.size <= m:
        raise ContactError(f"no link beyond the window {window} of node {contact} to read the bend against")
    angle = _link_angles(x, ks, direction)
    beyond = float(np.mean(angle[m:]))
    if not abs(beyond) >= min_angle:
        raise ContactError(f"no bend at node {contact}: the chain beyond the window lies at {beyond:.3g} rad")
    s = np.r_[0.0, (np.arange(ks.size) + 0.5) * h]  # the contact node itself lies at angle 0
    frac = np.r_[0.0, angle / beyond]
    i = int(np.argmax(frac >= 0.5))
    return _finite_out(float(s[i - 1] + (0.5 - frac[i - 1]) * (s[i] - s[i - 1]) / (frac[i] - frac[i - 1])),
                       "the bend length")


def bend_length_or_nan(x: np.ndarray, contact: int, direction: int, window: float, h: float) -> float:
    """:func:`bend_length` for a series: NaN on a record where there is no bend to read."""
    try:
        return bend_length(x, contact, direction, window, h)
    except ContactError:
        return math.nan


def airborne_tension(tension: np.ndarray, contact: int, direction: int, window: float, h: float) -> float:
    """The link tensions of the airborne side over the window, extrapolated to the contact."""
    tension = _array("tension", tension, 1)
    ks = _window_links(contact, direction, window, h, len(tension))
    return _finite_out(_read_at_contact(ks, tension[ks], h), "the airborne tension")


def floor_reaction(impulse: np.ndarray, interval: float, contact: int, direction: int, window: float, h: float,
                   weight: np.ndarray) -> float:
    """Concentrated floor reaction (a force) at the contact point: the contact impulses over the
    last ``interval`` on the contact node and the floor nodes within ``window`` behind it (away
    from the airborne side), less their ``weight`` (per node) times the interval."""
    interval = positive("interval", interval, ContactError)
    impulse, weight = _array("impulse", impulse, 1), _array("weight", weight, 1)
    if weight.shape != impulse.shape:
        raise ContactError(f"weight must have one entry per node of impulse, got {weight.shape} and {impulse.shape}")
    m = max(1, _window_size(contact, direction, window, h, len(impulse)))
    nodes = np.arange(contact, contact - direction * (m + 1), -direction)
    nodes = nodes[(nodes >= 0) & (nodes < len(impulse))]
    with np.errstate(over="ignore", invalid="ignore"):
        force = float((impulse[nodes].sum() - weight[nodes].sum() * interval) / interval)
    return _finite_out(force, "the floor reaction, impulse over interval,")


def material_speed(t: np.ndarray, s0: np.ndarray, span: int = 2) -> np.ndarray:
    """ds0/dt by least-squares slopes over ``span`` records either side (the contact point moves
    from node to node, so s0(t) is a staircase and a difference of two records is noisy), over
    each run of records where the contact exists (s0 finite); NaN elsewhere and on a run shorter
    than 2 span + 1 records."""
    span = count("span", span, 1, ContactError)
    try:
        t, s0 = np.asarray(t, float), np.asarray(s0, float)
    except (TypeError, ValueError) as exc:
        raise ContactError(f"t and s0 must be arrays of numbers: {exc}") from exc
    if t.ndim != 1 or t.shape != s0.shape:
        raise ContactError(f"t and s0 must be 1-D arrays of one length, got {t.shape} and {s0.shape}")
    if t.size < 2 * span + 1:
        raise ContactError(f"{t.size} records are too few for slopes over {2 * span + 1}")
    out = np.full_like(s0, np.nan)
    for lo, last in _runs(np.isfinite(s0)):
        hi = last + 1
        if hi - lo < 2 * span + 1:
            continue
        for i in range(lo, hi):
            a, b = max(lo, i - span), min(hi, i + span + 1)
            out[i] = np.polyfit(t[a:b], s0[a:b], 1)[0]
    return out


def window_speed(t: np.ndarray, s0: np.ndarray, degree: int = 2) -> np.ndarray:
    """ds0/dt at the times ``t`` of a window from one least-squares polynomial of ``degree``
    through s0(t) over the window's own records.  A local slope (:func:`material_speed`) also
    reaches records just outside the window, where the contact point may jump (a stretch of chain
    landing at once); squared, as in ``projection_momentum``'s mu (ds0/dt)^2, such an error
    biases the mean upward.  Raises :class:`ContactError` if s0 is not finite over the window
    or it holds too few records."""
    degree = count("degree", degree, 1, ContactError)
    try:
        t, s0 = np.asarray(t, float), np.asarray(s0, float)
    except (TypeError, ValueError) as exc:
        raise ContactError(f"t and s0 must be arrays of numbers: {exc}") from exc
    if t.ndim != 1 or t.shape != s0.shape or t.size < degree + 2:
        raise ContactError(f"a fit of degree {degree} needs at least {degree + 2} records of t and s0 alike, "
                           f"got {t.shape} and {s0.shape}")
    if not np.all(np.isfinite(t)) or not np.all(np.diff(t) > 0):
        raise ContactError("the times t must be finite and increasing")
    if not np.all(np.isfinite(s0)):
        raise ContactError("the contact point must exist on every record of the window (s0 finite)")
    with warnings.catch_warnings():
        warnings.simplefilter("error", np.exceptions.RankWarning)
        try:
            c = np.polynomial.Polynomial.fit(t, s0, degree)
        except np.exceptions.RankWarning as exc:
            raise ContactError(f"a fit of degree {degree} over these times t is ill-conditioned (they cluster): "
                               f"{exc}") from exc
    return c.deriv()(t)


def _of_finite(reduce, x: np.ndarray) -> float | None:
    x = numbers("x", x, ContactError)
    x = x[np.isfinite(x)]
    return float(reduce(x)) if x.size else None


def finite_mean(x: np.ndarray) -> float | None:
    """The mean of the finite values; None if there are none."""
    return _of_finite(np.mean, x)


def finite_median(x: np.ndarray) -> float | None:
    """The median of the finite values; None if there are none.  For the bend length, where a
    record on which a stretch of chain lands at once reads a turn ten times wider than the rest."""
    return _of_finite(np.median, x)


def criterion_median(x: np.ndarray) -> float | None:
    """The median of a criterion over records, NaN (no contact) left out; None where it is
    infinite (the airborne side slack most of the time, so there is no wave speed)."""
    x = numbers("x", x, ContactError)
    m = float(np.median(x[~np.isnan(x)]))
    return m if np.isfinite(m) else None


COST_KEYS = ("steps", "substepped_pieces", "length_error", "engine_wall_time_s", "ns_per_link_step", "wall_time_s")


def run_summary(result, series: dict, wall_start: float, max_nodes: int = 600) -> dict:
    """A contact scene's run as the workflow writes it: the per-record ``series``, frames of the
    chain (every few nodes, at most ``max_nodes``) and the run's cost (from the engine's result)."""
    stride = max(1, (result.x.shape[1] - 1) // max_nodes)
    return {
        "series": series,
        "frames": {"t": result.t, "x": result.x[:, ::stride, 0], "y": result.x[:, ::stride, 1]},
        "steps": result.steps,
        "substepped_pieces": result.substepped_pieces,
        "length_error": float(result.length_error.max()),
        "engine_wall_time_s": result.wall_time_s,
        "ns_per_link_step": result.ns_per_link_step,
        "wall_time_s": time.perf_counter() - wall_start,
    }
