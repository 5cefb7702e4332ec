"""Shared by the contact scenes (bubble, lowering, vibration): tidy tables, the smooth/kinked call,
and the refinement gate of their summaries (``config.yaml``'s ``refinement`` block)."""

from __future__ import annotations

import itertools
import math

import numpy as np

from replicate.numerics.refinement import Gate


def finite_or_none(x):
    """A number, or None where it is not finite (a slack side's criterion is infinite)."""
    return float(x) if x is not None and np.isfinite(x) else None


def series_table(series: dict, force_unit: str, speed_unit: str) -> tuple[dict, dict]:
    """The per-record measurements as tidy columns with units (angles in degrees), for the
    records where the contact exists; a value that is not finite is left empty (the criterion
    where the airborne side is slack, the speed at the ends of a run)."""
    keep = np.isfinite(np.asarray(next(v for k, v in series.items() if k.endswith("jump")), float))
    cols, units = {}, {}
    for k, v in series.items():
        v = [finite_or_none(x) for x in np.asarray(v, float)[keep]]
        if k.endswith("jump"):
            cols[k + "_deg"], units[k + "_deg"] = [math.degrees(x) for x in v], "deg"
            continue
        cols[k] = v
        units[k] = ("1" if k.endswith("criterion") else force_unit if ("force" in k or "sigma" in k)
                    else speed_unit if ("speed" in k or k.endswith("vy")) else "")
    return cols, units


def frames_table(frames: dict) -> tuple[dict, dict]:
    """Node positions at every record, one row per (record, node)."""
    t, x, y = (np.asarray(frames[k], float) for k in ("t", "x", "y"))
    n = x.shape[1]
    cols = {"t": np.repeat(t, n), "node": np.tile(np.arange(n), t.size), "x": x.ravel(), "y": y.ravel()}
    return cols, {"t": "time unit", "node": "(every few nodes)", "x": "length unit", "y": "length unit"}


def classify(by_n: dict, smooth_deg: float, kink_deg: float, narrowing_orders=None,
             smooth_narrowing: float = 0.0, *, falling_ratio: float) -> dict:
    """A contact's tangent jump against N: ``smooth`` if the finest N reads below ``smooth_deg``,
    or below ``kink_deg`` with a bend that keeps its length as N grows (the finest of
    ``narrowing_orders`` below ``smooth_narrowing``; a kink's narrows at order 1); ``kinked`` if it
    reads above ``kink_deg`` and does not fall as N doubles (it is not tending to zero: the
    finest reads at least ``falling_ratio`` of the one before); else ``unclear``."""
    ns = sorted(by_n, key=float)
    vals = [abs(by_n[n]) for n in ns]
    finest = vals[-1]
    falling = len(vals) >= 2 and finest < falling_ratio * vals[-2]
    keeps = bool(narrowing_orders) and narrowing_orders[-1] < smooth_narrowing
    if finest < smooth_deg or (finest < kink_deg and keeps):
        call = "smooth"
    elif finest > kink_deg and not falling:
        call = "kinked"
    else:
        call = "unclear"
    return {"call": call, "finest_deg": finest, "falling_with_n": falling, "bend_keeps_its_length": keeps,
            "smooth_deg": smooth_deg, "kink_deg": kink_deg}


def contact_call(by_n: dict, thresholds: dict, narrowing_orders) -> dict:
    """:func:`classify` with a scene's ``thresholds`` block."""
    return classify(by_n, thresholds["smooth_deg"], thresholds["kink_deg"], narrowing_orders,
                    thresholds["smooth_narrowing"], falling_ratio=thresholds["falling_ratio"])


def gate(params: dict) -> Gate:
    """The refinement gate of a summary's ``params`` (``refinement``: order_min, order_max,
    error_fraction): when a Richardson extrapolate is reported (``refinement.study``)."""
    return Gate(**params["refinement"])


def narrowing(ns, bends) -> list[float] | None:
    """How fast a contact's bend length narrows as N grows: the local orders
    -log(b_i+1/b_i)/log(N_i+1/N_i) of consecutive refinements (``contact_points.bend_length``).
    A kink narrows with its links, at order 1; a smooth contact keeps its bend, order 0.  None if
    fewer than two lengths or one missing or not positive."""
    if len(ns) < 2 or any(b is None or not b > 0 for b in bends):
        return None
    return [float(-math.log(b1 / b0) / math.log(n1 / n0))
            for (n0, b0), (n1, b1) in itertools.pairwise(zip(ns, bends, strict=True))]
