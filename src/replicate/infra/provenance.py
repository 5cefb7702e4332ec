"""Provenance of every results file, and the tidy CSV/JSON writers that attach it.

A results file carries the config values it used, the package versions, the git commit and the
wall time of the computation.  CSV files keep it in ``#`` comment lines above the header
(``# units: ...``, ``# provenance: {json}`` and ``# rows: {"rows": n, "sha256": ...}``, the
number of data rows and a checksum of the header and rows), so one file is self-describing and
still loads with ``pandas.read_csv(..., comment='#')``.
:func:`read_csv` and :func:`read_json` check what they read: a file cut short or edited raises
:class:`ProvenanceError` naming it.
"""

from __future__ import annotations

import csv
import datetime as _dt
import hashlib
import io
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
ROOT = Path(__file__).resolve().parents[3]


class ProvenanceError(ValueError):
    """A results file that cannot be trusted as written: cut short, edited, or written before
    files carried their row count (rerun the rule that writes it)."""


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
    """Read a JSON results file; one cut short or not JSON raises :class:`ProvenanceError`."""
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ProvenanceError(
            f"{path}: not valid JSON ({exc.msg} at line {exc.lineno}, column {exc.colno}): the file is cut short "
            "or edited; rerun the rule that writes it"
        ) from None


ROWS = "# rows: "


def _digest(lines: Sequence[str]) -> str:
    """The checksum of the header and data lines, whatever their line ends."""
    return hashlib.sha256("\n".join(lines).encode("utf-8")).hexdigest()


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
    body = io.StringIO(newline="")
    w = csv.writer(body)
    w.writerow(names)
    for row in zip(*cols, strict=True):
        w.writerow([repr(v) if isinstance(v, float) else v for v in row])
    lines = body.getvalue().splitlines()
    with path.open("w", newline="", encoding="utf-8") as fh:
        fh.write("# units: " + json.dumps({n: units[n] for n in names}) + "\n")
        fh.write("# provenance: " + json.dumps(_jsonable(prov), allow_nan=False) + "\n")
        fh.write(ROWS + json.dumps({"rows": len(lines) - 1, "sha256": _digest(lines)}) + "\n")
        fh.write(body.getvalue())
    return path


def _check_rows(path, seal: dict | None, body: list[str], rows: list[list[str]]) -> None:
    """The data rows are those written: their number, their checksum and a field per column."""
    if seal is None:
        raise ProvenanceError(
            f"{path}: no '{ROWS.strip()}' line (a row count and checksum): written by an older version of the "
            "project or by hand; rerun the rule that writes it"
        )
    if not rows:
        raise ProvenanceError(f"{path}: no header line; the file is cut short; rerun the rule that writes it")
    found = len(rows) - 1
    if found != seal["rows"]:
        raise ProvenanceError(
            f"{path}: {found} data rows where {seal['rows']} were written: the file is cut short or edited; "
            "rerun the rule that writes it"
        )
    short = [i + 1 for i, r in enumerate(rows[1:]) if len(r) != len(rows[0])]
    if short:
        raise ProvenanceError(
            f"{path}: data row {short[0]} has a field count other than the header's {len(rows[0])}: the file is "
            "cut short or edited; rerun the rule that writes it"
        )
    if _digest(body) != seal["sha256"]:
        raise ProvenanceError(
            f"{path}: the data rows do not match their checksum: the file is cut short or edited; rerun the "
            "rule that writes it"
        )


def read_csv(path: str | Path) -> tuple[dict[str, np.ndarray | list], dict, dict]:
    """Read a CSV written by :func:`write_csv`: (columns, units, provenance).  A file whose rows
    are not those written (cut short, edited, or without their count) raises
    :class:`ProvenanceError` naming it."""
    units, prov, seal = {}, {}, None
    with Path(path).open(encoding="utf-8", newline="") as fh:
        text = fh.read()
    if text and not text.endswith("\n"):
        raise ProvenanceError(f"{path}: its last line has no line end: the file is cut short; rerun the rule that "
                              "writes it")
    lines = text.splitlines()
    body = []
    try:
        for line in lines:
            if line.startswith("# units: "):
                units = json.loads(line[len("# units: ") :])
            elif line.startswith("# provenance: "):
                prov = json.loads(line[len("# provenance: ") :])
            elif line.startswith(ROWS):
                seal = json.loads(line[len(ROWS) :])
            elif not line.startswith("#"):
                body.append(line)
    except json.JSONDecodeError as exc:
        raise ProvenanceError(f"{path}: a '#' line is not valid JSON ({exc.msg}); rerun the rule that writes it") \
            from None
    rows = list(csv.reader(body))
    _check_rows(path, seal, body, rows)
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
