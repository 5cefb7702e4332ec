"""Argument checks shared by the models: each names the argument and raises the model's own error."""

from __future__ import annotations

import numpy as np


def numbers(name: str, v, error: type[Exception] = ValueError) -> np.ndarray:
    """``v`` as a float array; bools, strings and other non-numbers are refused by name."""
    try:
        arr = np.asarray(v)
    except (TypeError, ValueError) as exc:  # ragged nested sequences
        raise error(f"{name} must be a number or an array of numbers, got {v!r}") from exc
    if arr.dtype == bool or not (np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)):
        raise error(f"{name} must be a number or an array of numbers, got {v!r}")
    return arr.astype(float)


def positive(name: str, v, error: type[Exception] = ValueError) -> float:
    """A positive finite scalar."""
    x = numbers(name, v, error)
    if x.ndim != 0 or not (np.isfinite(x) and x > 0):
        raise error(f"{name} must be a positive finite number, got {v!r}")
    return float(x)


def count(name: str, v, least: int, error: type[Exception] = ValueError) -> int:
    """An integer of at least ``least``; 2.9 or True is refused, not rounded."""
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < least:
        raise error(f"{name} must be an integer >= {least}, got {v!r}")
    return int(v)
