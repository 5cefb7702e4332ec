"""Refinement studies: which runs a sweep holds, and what a series of them says.

A :class:`Sweep` refines a computation along named axes (the number of links ``N``, the step
``dt``, and any further parameter: a gap, a withdrawal time, a forcing frequency) about a fixed
point.  The series of an axis varies that axis alone, the others held at the fixed point; an axis
may be crossed with further axes (the N series repeated at every gap), and an axis given no fixed
value (a scheme) is crossed with every run.  A third axis is one more key, not another sweep.

A :func:`study` reads one quantity along the series (a :class:`Series` each, from
:meth:`Sweep.along`): the finest value of the first series; its Richardson extrapolate
(:func:`richardson`) where the values converge geometrically, with the order measured from the
three finest values, not assumed, and a :class:`Gate` deciding when an extrapolate is one; the
change over the last refinement along every axis (:func:`last_change`); and an error estimate.
:func:`order` measures the order of convergence of errors against an exact answer.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np


class RefinementError(ValueError):
    """An inadmissible sweep, series or gate: names the argument, the value and why."""


def _number(name: str, x, positive: bool = False) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float, np.integer, np.floating)):
        raise RefinementError(f"{name} must be a number, got {x!r}")
    if not math.isfinite(x) or (positive and not x > 0):
        raise RefinementError(f"{name} must be a {'positive ' if positive else ''}finite number, got {x!r}")
    return float(x)


def _monotone(name: str, xs: tuple[float, ...]) -> None:
    steps = [b - a for a, b in itertools.pairwise(xs)]
    if not (all(s > 0 for s in steps) or all(s < 0 for s in steps)):
        raise RefinementError(f"{name} = {list(xs)!r} must rise or fall strictly (a refinement)")


# ------------------------------------------------------------------------------------------
# measures of a series
# ------------------------------------------------------------------------------------------
def order(xs, errs, spread: float = 0.15) -> float | None:
    """The order of convergence of errors ``errs`` against an exact answer, measured at the
    resolutions ``xs`` (N rising or dt falling), only where it is stable; None where it is not.

    The local orders log(e_i+1/e_i)/log(x_i+1/x_i) of consecutive pairs are read from the
    finest pair back while they stay within ``spread`` of the finest one; with at least two
    such pairs (three points), the order is the least-squares slope of log e against log x
    over that range.  A pre-asymptotic coarse point, a single pair, or an error that is missing,
    zero or not finite gives no order.  Raises :class:`RefinementError` for ``xs`` that are
    not positive, finite and strictly monotone, or ``errs`` of another length.
    """
    xs = tuple(_number(f"xs[{i}]", x, positive=True) for i, x in enumerate(xs))
    _monotone("xs", xs)
    errs = list(errs)
    if len(errs) != len(xs):
        raise RefinementError(f"errs has {len(errs)} values for {len(xs)} resolutions xs")
    if len(xs) < 3 or any(e is None or isinstance(e, bool) for e in errs):
        return None
    e = np.asarray(errs, float)
    if not (np.all(np.isfinite(e)) and np.all(e > 0)):
        return None
    x = np.asarray(xs)
    local = np.diff(np.log(e)) / np.diff(np.log(x))
    k = local.size - 1
    while k > 0 and abs(local[k - 1] - local[-1]) <= spread:
        k -= 1
    if local.size - k < 2:
        return None
    return float(np.polyfit(np.log(x[k:]), np.log(e[k:]), 1)[0])


def last_change(values) -> float | None:
    """The change over the last refinement, |v[-1] - v[-2]|: the error estimate a series gets
    where Richardson does not apply (None for fewer than two values or a missing one)."""
    values = list(values)
    if len(values) < 2 or values[-1] is None or values[-2] is None:
        return None
    return float(abs(values[-1] - values[-2]))


def _extrapolate(v: Sequence[float], x: Sequence[float]) -> tuple[float | None, float | None, str | None]:
    """Richardson from three values at a constant ratio: (extrapolate, order, why not)."""
    (a, b, c), (xa, xb, xc) = v, x
    r = xc / xb
    if not math.isclose(xb / xa, r, rel_tol=1e-9):
        return None, None, f"the refinement ratio is not constant ({xb / xa:.6g}, then {r:.6g})"
    if (b - a) * (c - b) <= 0:
        return None, None, "the last two changes are not of one sign: the values do not converge monotonically"
    ratio = r if r > 1 else 1.0 / r  # dt falls: its refinement ratio is dt_i / dt_i+1
    p = math.log((b - a) / (c - b)) / math.log(ratio)
    if p == 0:
        return None, None, "the last two changes are equal: the values do not converge"
    try:
        correction = (c - b) / (ratio**p - 1.0)
    except OverflowError:  # an order so high that the finest value is the limit to roundoff
        correction = 0.0
    return float(c + correction), float(p), None


def richardson(ns, values) -> dict:
    """Extrapolate ``values`` measured at resolutions ``ns`` (N rising, or dt falling) to the limit.

    The order p comes from the three finest values, p = log(d1/d2)/log(r) with d the successive
    differences and r the (constant) refinement ratio, so the limit is not assumed; the error
    estimate is the change of the extrapolate when the triple is moved one step coarser (None
    with three values).  ``value`` and ``order`` are None where the ratio is not constant or the
    last two changes differ in sign (or are equal); ``reason`` says which (None where there is
    an extrapolate).  Raises :class:`RefinementError` for bad ``ns`` or ``values``.
    """
    s = Series("N", ns, values)
    if len(s.at) < 3:
        return {"value": None, "order": None, "error_estimate": None, "reason": "fewer than three values"}
    if any(v is None for v in s.values):
        return {"value": None, "order": None, "error_estimate": None, "reason": "a value is missing"}
    value, p, why = _extrapolate(s.values[-3:], s.at[-3:])
    prev = _extrapolate(s.values[-4:-1], s.at[-4:-1])[0] if len(s.at) >= 4 else None
    err = None if value is None or prev is None else float(abs(value - prev))
    return {"value": value, "order": p if value is not None else None, "error_estimate": err, "reason": why}


# ------------------------------------------------------------------------------------------
# a series and its study
# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Series:
    """One quantity along one axis: the axis's values ``at`` in refinement order (finest last)
    and the quantity's ``values`` there (None where a run has none)."""

    axis: str
    at: tuple[float, ...]
    values: tuple[float | None, ...]

    def __post_init__(self):
        if not isinstance(self.axis, str) or not self.axis:
            raise RefinementError(f"axis must be a name, got {self.axis!r}")
        at = tuple(_number(f"at[{i}]", x, positive=True) for i, x in enumerate(self.at))
        _monotone("at", at)
        vals = tuple(None if v is None else _number(f"values[{i}]", v) for i, v in enumerate(self.values))
        if len(vals) != len(at):
            raise RefinementError(f"values has {len(vals)} entries for {len(at)} points of {self.axis}")
        object.__setattr__(self, "at", at)
        object.__setattr__(self, "values", vals)


@dataclass(frozen=True)
class Gate:
    """When a Richardson extrapolate is reported: its measured order within [``order_min``,
    ``order_max``] and, where four values or more give it an error estimate, that estimate below
    ``error_fraction`` of the value.  Outside, the values are not converging geometrically and
    an extrapolate would mislead."""

    order_min: float
    order_max: float
    error_fraction: float

    def __post_init__(self):
        lo = _number("order_min", self.order_min, positive=True)
        hi = _number("order_max", self.order_max, positive=True)
        if not lo < hi:
            raise RefinementError(f"order_min = {lo!r} must lie below order_max = {hi!r}")
        _number("error_fraction", self.error_fraction, positive=True)


@dataclass(frozen=True)
class Study:
    """What a refinement says of one quantity (:func:`study`).

    ``finest``: the first series' finest value.  ``extrapolated`` and ``order``: its Richardson
    extrapolate and measured order, None where the gate refuses them, ``reason`` saying why
    (None where there is an extrapolate).  ``extrapolation_error``: the extrapolate's change as
    its triple moves one step coarser (None with three values).  ``changes``: the last
    refinement's change along every axis studied."""

    axis: str
    finest: float | None
    extrapolated: float | None
    order: float | None
    reason: str | None
    extrapolation_error: float | None
    changes: Mapping[str, float | None] = field(default_factory=dict)

    @property
    def change_in_n(self) -> float | None:
        return self.changes.get("N")

    @property
    def change_in_dt(self) -> float | None:
        return self.changes.get("dt")

    @property
    def error_estimate(self) -> float | None:
        """The extrapolate's own error estimate where it has one; else the largest last change
        over the axes (the finest value's error, to the first order of the refinement)."""
        if self.extrapolated is not None and self.extrapolation_error is not None:
            return self.extrapolation_error
        known = [c for c in self.changes.values() if c is not None]
        return max(known) if known else None

    @property
    def richardson(self) -> dict | None:
        """The extrapolate as ``{"value", "order", "error_estimate"}``, or None if there is none."""
        if self.extrapolated is None:
            return None
        return {"value": self.extrapolated, "order": self.order, "error_estimate": self.extrapolation_error}


def study(first: Series, *others: Series, gate: Gate | None) -> Study:
    """The study of a quantity along ``first`` (extrapolated: the N series) and ``others`` (the
    dt series, any further axis): see :class:`Study`.  ``gate=None`` reports every extrapolate
    Richardson gives, whatever its order."""
    series = (first, *others)
    for i, s in enumerate(series):
        if not isinstance(s, Series):
            raise RefinementError(f"series {i} must be a Series, got {s!r}")
    axes = [s.axis for s in series]
    if len(set(axes)) != len(axes):
        raise RefinementError(f"each axis may be studied once, got {axes!r}")
    if gate is not None and not isinstance(gate, Gate):
        raise RefinementError(f"gate must be a Gate or None, got {gate!r}")
    r = richardson(first.at, first.values)
    value, p, why = r["value"], r["order"], r["reason"]
    if value is not None and gate is not None:
        err = r["error_estimate"]
        if not gate.order_min <= p <= gate.order_max:
            value, why = None, f"the order {p:.4g} lies outside [{gate.order_min:g}, {gate.order_max:g}]"
        elif err is not None and not abs(err) < gate.error_fraction * abs(value):
            value, why = None, f"the error estimate {err:.4g} is not below {gate.error_fraction:g} of the value"
    return Study(
        axis=first.axis,
        finest=first.values[-1] if first.values else None,
        extrapolated=value,
        order=p if value is not None else None,
        reason=why,
        extrapolation_error=r["error_estimate"] if value is not None else None,
        changes=MappingProxyType({s.axis: last_change(s.values) for s in series}),
    )


# ------------------------------------------------------------------------------------------
# the sweep
# ------------------------------------------------------------------------------------------
def _same(a, b) -> bool:
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return math.isclose(a, b, rel_tol=1e-9, abs_tol=0.0)
    return a == b


@dataclass(frozen=True)
class Sweep:
    """The runs of a refinement study.

    ``axes``: name -> values in refinement order (N rising, dt falling, any further parameter in
    the order it is studied).  ``fixed``: the point every series passes through, one value per
    series axis (it need not be among the axis's values: the falling chain's N series is run at
    a finer dt than its dt series).  An axis without a fixed value has no series of its own and
    is crossed with every run (a scheme).  ``across``: series axis -> further axes its series is
    repeated over (the N series at every gap).  A run is a dict axis -> value, in the order of
    ``axes``."""

    axes: Mapping[str, Sequence]
    fixed: Mapping[str, object]
    across: Mapping[str, Sequence[str]] = field(default_factory=dict)

    def __post_init__(self):
        if not isinstance(self.axes, Mapping) or not self.axes:
            raise RefinementError(f"axes must map at least one axis name to its values, got {self.axes!r}")
        axes = {}
        for name, values in self.axes.items():
            if not isinstance(name, str) or isinstance(values, (str, bytes)) or not isinstance(values, Sequence):
                raise RefinementError(f"axes[{name!r}] must be a sequence of values, got {values!r}")
            vals = tuple(values)
            if not vals or any(_same(a, b) for a, b in itertools.combinations(vals, 2)):
                raise RefinementError(f"axes[{name!r}] = {list(vals)!r} must hold distinct values, at least one")
            axes[name] = vals
        if not isinstance(self.fixed, Mapping) or not set(self.fixed) <= set(axes) or not self.fixed:
            raise RefinementError(f"fixed = {self.fixed!r} must give a value to one or more of the axes {list(axes)}")
        if not isinstance(self.across, Mapping):
            raise RefinementError(f"across must map a series axis to the axes it is crossed with, got {self.across!r}")
        across = {}
        for name, crossed in self.across.items():
            crossed = (crossed,) if isinstance(crossed, str) else tuple(crossed)
            if name not in self.fixed or not set(crossed) <= set(axes) - {name}:
                raise RefinementError(f"across[{name!r}] = {list(crossed)!r}: {name!r} must be a series axis "
                                      f"{list(self.fixed)} and the axes crossed other axes of {list(axes)}")
            across[name] = crossed
        object.__setattr__(self, "axes", MappingProxyType(axes))
        object.__setattr__(self, "fixed", MappingProxyType({k: self.fixed[k] for k in axes if k in self.fixed}))
        object.__setattr__(self, "across", MappingProxyType(across))

    @property
    def crossed(self) -> tuple[str, ...]:
        """The axes crossed with every run: those without a fixed value."""
        return tuple(a for a in self.axes if a not in self.fixed)

    def _lines(self):
        for axis in self.fixed:
            over = [a for a in self.axes if a in self.across.get(axis, ()) or a in self.crossed]
            for value in self.axes[axis]:
                for combo in itertools.product(*(self.axes[a] for a in over)):
                    point = {**self.fixed, axis: value, **dict(zip(over, combo, strict=True))}
                    yield {a: point[a] for a in self.axes}

    def _rank(self, run: dict) -> tuple:
        """Sort key: the last axis varies slowest, the first fastest; coarse before fine."""
        key = []
        for a in reversed(self.axes):
            vals = self.axes[a]
            key.append(next((i for i, v in enumerate(vals) if _same(v, run[a])), len(vals)))
        return tuple(key)

    def runs(self) -> tuple[dict, ...]:
        """Every run the sweep holds, each once."""
        out = []
        for run in self._lines():
            if not any(all(_same(run[a], o[a]) for a in self.axes) for o in out):
                out.append(run)
        return tuple(sorted(out, key=self._rank))

    def holds(self, run: Mapping) -> bool:
        """Whether ``run`` (axis -> value) is one of :meth:`runs`."""
        return any(all(a in run and _same(run[a], r[a]) for a in self.axes) for r in self.runs())

    def series(self, axis: str, **at) -> tuple[dict, ...]:
        """The runs along ``axis`` in refinement order, the other axes at the fixed point or at
        ``at`` (a value for each crossed axis, or another value of an axis the series is
        crossed with).  Raises :class:`RefinementError` if the sweep holds no such series."""
        if axis not in self.fixed:
            raise RefinementError(f"axis = {axis!r} has no series: the series axes are {list(self.fixed)}")
        unknown = set(at) - (set(self.axes) - {axis})
        if unknown:
            raise RefinementError(f"at names {sorted(unknown)}: give values of the axes other than {axis!r}")
        missing = [a for a in self.crossed if a not in at]
        if missing:
            raise RefinementError(f"the {axis} series needs a value of {missing}: they are crossed with every run")
        point = {**self.fixed, **at}
        out = tuple({a: v if a == axis else point[a] for a in self.axes} for v in self.axes[axis])
        if not all(self.holds(r) for r in out):
            raise RefinementError(f"the sweep holds no {axis} series at {dict(at)!r}")
        return out

    def along(self, records: Sequence[Mapping], axis: str, quantity: Callable[[Mapping], object] | None = None,
              **at) -> list | Series:
        """The ``records`` (each holding a value for every axis) on the ``axis`` series, in its
        order; with ``quantity`` (record -> value), that quantity as a :class:`Series`.  Raises
        :class:`RefinementError` naming the run that no record holds."""
        picked = []
        for run in self.series(axis, **at):
            match = [r for r in records if all(a in r and _same(r[a], run[a]) for a in self.axes)]
            if not match:
                raise RefinementError(f"records hold no run at {run!r}")
            picked.append(match[0])
        if quantity is None:
            return picked
        return Series(axis, tuple(r[axis] for r in picked), tuple(quantity(r) for r in picked))


def sweep_of(settings: Mapping, **more: tuple[Sequence, object]) -> Sweep:
    """The sweep of a settings block as the project spells it: the N series ``n_values`` at
    ``dt_fixed`` and the dt series ``dt_values`` at ``n_fixed``; each further axis given as
    ``name=(values, fixed)`` (a withdrawal time, a gap, a forcing frequency), one more series
    through the same fixed point.  Raises :class:`RefinementError` naming a missing key."""
    missing = [k for k in ("n_values", "dt_values", "n_fixed", "dt_fixed") if k not in settings]
    if missing:
        raise RefinementError(f"settings lack {missing}: a sweep needs n_values, dt_values, n_fixed and dt_fixed")
    axes = {"N": settings["n_values"], "dt": settings["dt_values"]}
    fixed = {"N": settings["n_fixed"], "dt": settings["dt_fixed"]}
    for name, spec in more.items():
        if not (isinstance(spec, tuple) and len(spec) == 2):
            raise RefinementError(f"{name} must be given as (values, fixed), got {spec!r}")
        axes[name], fixed[name] = spec
    return Sweep(axes, fixed)
