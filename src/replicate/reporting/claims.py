"""The ``claims`` block a scene's summary writes: for every claim of the paper it measures, the
values measured, the thresholds applied (each named by its config key), the call, the negative
control, and the results files the measurement was made from.

The status page (:mod:`replicate.reporting.status`) reads the call where ``config/claims.yaml`` says; a
claim's control is the same measurement on a case where the paper's condition is removed, with
the verdict that measurement gave there (``"none yet"`` where the results hold no such case).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from pathlib import Path

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"
VERDICTS = (NOT, PARTLY, REPRODUCED)  # in rising order
NO_CONTROL = "none yet"


class ClaimError(ValueError):
    """A claim block that cannot be built from the values given."""


def verdict(ok: bool, partly: bool = False) -> str:
    """reproduced if ``ok``, else partly if ``partly``, else not reproduced."""
    return REPRODUCED if ok else PARTLY if partly else NOT


def contact_verdict(call: str, want: str) -> str:
    """A contact's call (smooth, kinked, unclear) against the one a claim states."""
    return REPRODUCED if call == want else PARTLY if call == "unclear" else NOT


def control(description: str, measured: Mapping, call: str) -> dict:
    """The negative control of a claim: the case, what was measured there, and the verdict the
    claim's own test gave on it."""
    if call not in VERDICTS:
        raise ClaimError(f"control call {call!r} is not one of {VERDICTS}")
    return {"description": description, "measured": dict(measured), "call": call}


def entry(measured: Mapping, thresholds: Mapping, call: str, ctrl: dict | str = NO_CONTROL,
          inputs: Iterable[str] = ()) -> dict:
    """One claim's entry of the block.  ``thresholds`` maps each config key (dotted) to the
    value applied; ``inputs`` are the results files made before this one that it was computed
    from, relative to this file's folder (see :func:`relative`)."""
    if call not in VERDICTS:
        raise ClaimError(f"call {call!r} is not one of {VERDICTS}")
    if ctrl != NO_CONTROL and not (isinstance(ctrl, dict) and set(ctrl) == {"description", "measured", "call"}):
        raise ClaimError(f"a control is {NO_CONTROL!r} or built by control(), not {ctrl!r}")
    return {"measured": dict(measured), "thresholds": dict(thresholds), "call": call, "control": ctrl,
            "inputs": sorted(inputs)}


def relative(paths: Iterable[str | Path], out: str | Path) -> list[str]:
    """The files ``paths`` as seen from the folder of ``out`` (so that the results folder can move)."""
    base = Path(out).resolve().parent
    return sorted(Path(os.path.relpath(Path(p).resolve(), base)).as_posix() for p in paths)


def lookup(config: Mapping, key: str):
    """``config['a']['b']`` for ``key = 'a.b'``, naming the key if it is missing."""
    node = config
    for part in key.split("."):
        if not isinstance(node, Mapping) or part not in node:
            raise ClaimError(f"config key {key!r} is missing: a claim's threshold reads it")
        node = node[part]
    return node
