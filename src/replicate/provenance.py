"""Provenance of every results file, and the tidy CSV/JSON writers that attach it.

A results file carries the config values it used, the package versions, the git commit and the
wall time of the computation.  CSV files keep it in ``#`` comment lines above the header
(``# units: ...`` and ``# provenance: {json}``), so one file is self-describing and still
loads with ``numpy.genfromtxt(..., comments='#')`` or ``pandas.read_csv(..., comment='#')``.
"""

from __future__ import annotations

import csv
import datetime as _dt
import json
import math
import platform
import subprocess
from collections.abc import Mapping, Sequence
from functools import cache
from importlib import metadata
from pathlib import Path

import numpy as np

PACKAGES = (
    "replicate",
    "numpy",
    "scipy",
    "sympy",
    "mpmath",
    "matplotlib",
    "snakemake",
    "jupyter-book",
)
ROOT = Path(__file__).resolve().parents[2]


@cache
def versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


@cache
def git_state(root: Path = ROOT) -> dict[str, object]:
    """The commit of the checkout and whether its tracked files differ from it."""

    def git(*args):
        return subprocess.run(
            ["git", "-C", str(root), *args], capture_output=True, text=True, check=True, timeout=20
        ).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD")
        dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.SubprocessError):
        return {"git_commit": "unknown", "git_dirty": None}
    return {"git_commit": commit, "git_dirty": dirty}


def provenance(config: Mapping | None, wall_time_s: float, **extra) -> dict:
    """The provenance block of one results file."""
    return {
        "config": dict(config or {}),
        "versions": versions(),
        **git_state(),
        "platform": platform.platform(),
        "created_utc": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "wall_time_s": float(wall_time_s),
        **extra,
    }


def _jsonable(obj):
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, (np.floating, float)):
        x = float(obj)
        if not math.isfinite(x):
            raise ValueError(f"refusing to write a non-finite number ({x}) to a results file")
        return x
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    return obj


def write_json(path: str | Path, data: Mapping, prov: Mapping) -> Path:
    """Write ``{"provenance": ..., **data}``; non-finite numbers are refused, never written."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {"provenance": _jsonable(prov), **_jsonable(data)}
    path.write_text(json.dumps(payload, indent=1, allow_nan=False) + "\n", encoding="utf-8")
    return path


def read_json(path: str | Path) -> dict:
    return json.loads(Path(path).read_text(encoding="utf-8"))


def write_csv(
    path: str | Path,
    columns: Mapping[str, Sequence],
    units: Mapping[str, str],
    prov: Mapping,
) -> Path:
    """A tidy CSV: one column per variable, units and provenance in ``#`` lines on top."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    names = list(columns)
    missing = [n for n in names if n not in units]
    if missing:
        raise ValueError(f"units missing for columns {missing}")
    cols = [list(_jsonable(list(columns[n]))) for n in names]
    lengths = {len(c) for c in cols}
    if len(lengths) > 1:
        sizes = {n: len(c) for n, c in zip(names, cols, strict=True)}
        raise ValueError(f"columns of unequal length: {sizes}")
    with path.open("w", newline="", encoding="utf-8") as fh:
        fh.write("# units: " + json.dumps({n: units[n] for n in names}) + "\n")
        fh.write("# provenance: " + json.dumps(_jsonable(prov), allow_nan=False) + "\n")
        w = csv.writer(fh)
        w.writerow(names)
        for row in zip(*cols, strict=True):
            w.writerow([repr(v) if isinstance(v, float) else v for v in row])
    return path


def read_csv(path: str | Path) -> tuple[dict[str, np.ndarray | list], dict, dict]:
    """Read a CSV written by :func:`write_csv`: (columns, units, provenance)."""
    units, prov, rows = {}, {}, []
    with Path(path).open(encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    body = []
    for line in lines:
        if line.startswith("# units: "):
            units = json.loads(line[len("# units: ") :])
        elif line.startswith("# provenance: "):
            prov = json.loads(line[len("# provenance: ") :])
        elif not line.startswith("#"):
            body.append(line)
    rows = list(csv.reader(body))
    header, data = rows[0], rows[1:]
    out: dict[str, np.ndarray | list] = {}
    for j, name in enumerate(header):
        raw = [r[j] for r in data]
        try:
            out[name] = np.array([float(v) if v != "" else np.nan for v in raw])
        except ValueError:
            out[name] = raw
        if isinstance(out[name], np.ndarray) and raw and all(v == "" for v in raw):
            out[name] = raw
    return out, units, prov
