"""The turn at a contact point read from the tangent profile: its plateau angle and its width.

:mod:`replicate.chain_scenes.contact_points` reads a contact's jump as a mean angle over one window
of arclength, which mixes the kink with the turn's width (a window wider than the turn reads the
plateau, a narrower one a fraction of it).  Here the airborne side's tangent angle psi(s) is read
against the arclength s from the contact node, link by link (:func:`tangent_profile`; the contact
node lies on the floor, psi(0) = 0, and each link's angle sits at its midpoint), and two numbers
are taken from it (:func:`measure_turn`):

- the **plateau** P: the angle of the airborne side beyond the turn, from a least-squares line
  through psi over a ``band`` of arclength beyond the turn, extrapolated back to the contact (the
  outer, string-like solution's angle there; the arch's own curvature is removed by the line);
- the **width**: the arclength over which psi first rises from 10 % to 90 % of that line (the
  first crossings of psi / line going out from the contact, linear between the profile's points).  A lattice kink (the
  whole turn in the first link) reads 0.4 h, falling with the links; a linear ramp of width w reads
  0.8 w; the exponential layer P (1 - exp(-s/ell)) reads ell ln 9, at any N;
- the **deficit width** int_0^S (1 - psi/P_line) ds up to the band's far end S: the arclength the
  turn is missing against an immediate one (h/4 for a lattice kink, w/2 for a linear ramp, ell for
  the exponential layer); it averages the lattice's ripples behind a turn, which the crossings do
  not see.
"""

from __future__ import annotations

import math

import numpy as np

from replicate.chain_scenes.contact_points import ContactError
from replicate.infra.validate import count, numbers, positive

LOW, HIGH = 0.1, 0.9  # the fractions of the plateau between which the width is read


def _band(band) -> tuple[float, float]:
    b = numbers("band", band, ContactError)
    if b.shape != (2,) or not np.all(np.isfinite(b)) or not 0 < b[0] < b[1]:
        raise ContactError(f"band must be an interval (near, far) of arclength with 0 < near < far, got {band!r}")
    return float(b[0]), float(b[1])


def tangent_profile(x: np.ndarray, contact: int, direction: int, h: float, extent: float) -> tuple[np.ndarray,
                                                                                                  np.ndarray]:
    """The airborne side's tangent angle (rad, positive upward from the floor) against arclength
    from node ``contact``, out to ``extent``: s = 0 at the contact node (angle 0, on the floor),
    then each link's midpoint.  ``direction`` = +1 if the airborne side lies toward +s, -1 toward
    -s.  Raises :class:`ContactError` for fewer than two links within ``extent``."""
    x = numbers("x", x, ContactError)
    if x.ndim != 2 or x.shape[1] != 2 or not np.all(np.isfinite(x)):
        raise ContactError(f"x must be a finite array of node positions (n, 2), got shape {x.shape}")
    if isinstance(direction, bool) or direction not in (1, -1):
        raise ContactError(f"direction must be +1 or -1, got {direction!r}")
    contact = count("contact", contact, 0, ContactError)
    if contact >= len(x):
        raise ContactError(f"contact must be a node index below {len(x)}, got {contact}")
    h, extent = positive("h", h, ContactError), positive("extent", extent, ContactError)
    m = int(min(extent / h, 1e9))
    ks = np.arange(contact, contact + m) if direction > 0 else np.arange(contact - 1, contact - 1 - m, -1)
    ks = ks[(ks >= 0) & (ks < len(x) - 1)]
    if ks.size < 2:
        raise ContactError(f"fewer than two links within {extent:g} of node {contact} (h = {h:g})")
    d = x[ks + 1] - x[ks]
    angle = np.unwrap(np.arctan2(direction * d[:, 1], d[:, 0]))
    return np.r_[0.0, (np.arange(ks.size) + 0.5) * h], np.r_[0.0, angle]


def _check_profile(s, angle) -> tuple[np.ndarray, np.ndarray]:
    s, angle = numbers("s", s, ContactError), numbers("angle", angle, ContactError)
    if s.ndim != 1 or s.shape != angle.shape or s.size < 3:
        raise ContactError(f"s and angle must be 1-D arrays of one length, at least 3, got {s.shape}, {angle.shape}")
    if not (np.all(np.isfinite(s)) and np.all(np.isfinite(angle)) and np.all(np.diff(s) > 0)):
        raise ContactError("s must rise strictly and s and angle be finite")
    return s, angle


def plateau_line(s, angle, band) -> tuple[float, float]:
    """(intercept, slope) of the least-squares line through the profile over ``band``: the
    airborne side beyond the turn.  Raises :class:`ContactError` for fewer than two points in it."""
    s, angle = _check_profile(s, angle)
    lo, hi = _band(band)
    sel = (s >= lo) & (s <= hi)
    if sel.sum() < 2:
        raise ContactError(f"fewer than two points of the profile within the band {(lo, hi)}: take more links "
                           "or a wider band")
    slope, intercept = np.polyfit(s[sel], angle[sel], 1)
    return float(intercept), float(slope)


def crossing(s, angle, level: float) -> float:
    """The first arclength at which the profile reaches ``level`` (going out from the contact),
    linear between points; raises :class:`ContactError` if it never does or starts above it.
    (A ratio psi / line is 0/0-free: the line is nonzero where it is read.)"""
    s, angle = _check_profile(s, angle)
    level = float(numbers("level", level, ContactError))
    sign = 1.0 if level >= 0 else -1.0
    a = sign * angle
    above = np.nonzero(a >= sign * level)[0]
    if above.size == 0:
        raise ContactError(f"the profile never reaches {level:.4g} rad")
    i = int(above[0])
    if i == 0:
        raise ContactError(f"the profile starts at or beyond {level:.4g} rad: no turn to cross")
    return float(s[i - 1] + (sign * level - a[i - 1]) * (s[i] - s[i - 1]) / (a[i] - a[i - 1]))


def measure_turn(s, angle, band, min_angle: float = math.radians(2.0)) -> dict:
    """The turn of a profile (:func:`tangent_profile`): ``plateau`` (rad), ``width`` (10 % to
    90 % of the plateau line), ``s_low``, ``s_high`` (the crossings) and ``deficit_width`` (see the module).
    Raises :class:`ContactError` if the plateau is below ``min_angle`` (no turn) or a crossing
    lies beyond the band's near end (the band is not beyond the turn)."""
    s, angle = _check_profile(s, angle)
    lo, hi = _band(band)
    intercept, slope = plateau_line(s, angle, (lo, hi))
    if not abs(intercept) >= min_angle:
        raise ContactError(f"no turn: the plateau is {math.degrees(intercept):.3g} deg, below "
                           f"{math.degrees(min_angle):.3g}")
    line = intercept + slope * s
    reach = s <= hi
    if not np.all(line[reach] * intercept > 0):
        raise ContactError("the plateau line changes sign within the band: the airborne side is not a turn")
    ratio = angle[reach] / line[reach]  # the turn as a fraction of the airborne side's line
    s_low, s_high = crossing(s[reach], ratio, LOW), crossing(s[reach], ratio, HIGH)
    if s_high > lo:
        raise ContactError(f"the turn reaches 90 % of its plateau only at s = {s_high:.4g}, beyond the band's near "
                           f"end {lo:g}: the band does not lie beyond the turn")
    sel = s <= hi
    deficit = float(np.trapezoid(1.0 - angle[sel] / line[sel], s[sel]))
    return {"plateau": intercept, "width": s_high - s_low, "s_low": s_low, "s_high": s_high,
            "deficit_width": deficit}


def measure_or_none(s, angle, band) -> dict | None:
    """:func:`measure_turn` for a series: None on a record with no turn to read."""
    try:
        return measure_turn(s, angle, band)
    except ContactError:
        return None
