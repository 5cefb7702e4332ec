"""The query language that names one value in a results file: the headlines of
``config/expected_results.yaml``, the claims of ``config/claims.yaml``, and the book's
``values.yml`` and ``tables.yml`` all use it.

A source is written in one of two forms.

* Compact, one string: ``scene/file.json#path.to.key`` walks the JSON keys (a key holding a dot
  goes in brackets, ``by_dt[0.00025]``; a number indexes a list);
  ``scene/file.csv#column[f=0.5]`` is the one row where every named column equals its number;
  ``scene/file.csv#max(column)`` is the largest value of a column of finite numbers.
* Long, a mapping: ``{json: scene/file.json, path: [path, to, key]}``,
  ``{csv: scene/file.csv, column: c, where: {f: 0.5}}`` or ``{csv: ..., column: c, reduce: max}``.

:func:`parse` turns either into the long form; :func:`extract` reads the value from the file a
name maps to.  The results file is named relative to the results folder; the caller maps names to
paths, so nothing here composes a results path.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from pathlib import Path

from replicate.infra.provenance import read_csv, read_json

Files = Mapping[str, "str | Path"]  # results files by their name relative to the results folder


class SourceError(ValueError):
    """A source that is malformed, or names a file, key or row that is not there."""


_SEGMENT = re.compile(r"\[([^\]]*)\]|([^.\[\]]+)")
_WHERE = re.compile(r"^([^\[\]()]+)\[([^\]]+)\]$")
_MAX = re.compile(r"^max\(([^()]+)\)$")


def _path(text: str, source: str) -> list[str]:
    """``a.b[0.5].c`` -> ``['a', 'b', '0.5', 'c']``."""
    out, pos = [], 0
    while pos < len(text):
        m = _SEGMENT.match(text, pos)
        if not m:
            raise SourceError(f"source {source!r}: cannot read the key path at {text[pos:]!r}")
        out.append(m.group(1) if m.group(1) is not None else m.group(2))
        pos = m.end()
        if pos < len(text) and text[pos] == ".":
            pos += 1
            if pos == len(text):
                raise SourceError(f"source {source!r}: the key path ends with a dot")
    if not out:
        raise SourceError(f"source {source!r}: no key path after '#'")
    return out


def _number(text: str, source: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise SourceError(f"source {source!r}: {text!r} is not a number") from None


def _parse_compact(source: str) -> dict:
    name, sep, rest = source.partition("#")
    if not sep or not name or not rest:
        raise SourceError(f"source {source!r}: write it as 'scene/file.json#path.to.key' or 'scene/file.csv#column'")
    if name.endswith(".json"):
        return {"json": name, "path": _path(rest, source)}
    if not name.endswith(".csv"):
        raise SourceError(f"source {source!r}: the file is neither .json nor .csv")
    if m := _MAX.match(rest):
        return {"csv": name, "column": m.group(1), "reduce": "max"}
    m = _WHERE.match(rest)
    if not m:
        raise SourceError(f"source {source!r}: a csv source takes a row, column[f=0.5], or max(column)")
    where = {}
    for cond in m.group(2).split(","):
        key, eq, value = cond.partition("=")
        if not eq or not key.strip():
            raise SourceError(f"source {source!r}: a row condition reads 'column=number', not {cond!r}")
        where[key.strip()] = _number(value.strip(), source)
    return {"csv": name, "column": m.group(1), "where": where}


def _parse_long(source: Mapping) -> dict:
    if "json" in source:
        path = source.get("path")
        if set(source) != {"json", "path"} or not isinstance(path, list) or not path:
            raise SourceError(f"source {dict(source)}: a json source names json + path (a list of keys)")
        return {"json": str(source["json"]), "path": [str(k) for k in path]}
    if "csv" in source and "column" in source:
        one_of = ("where" in source) != (source.get("reduce") == "max")
        if not one_of or not set(source) <= {"csv", "column", "where", "reduce"}:
            raise SourceError(f"source {dict(source)}: a csv source takes either 'where' or 'reduce: max'")
        if "where" in source and not isinstance(source["where"], Mapping):
            raise SourceError(f"source {dict(source)}: 'where' maps columns to numbers")
        return dict(source)
    raise SourceError(f"source {dict(source)}: a source names json + path or csv + column")


def parse(source) -> dict:
    """The long form of a source written in either form (see the module's docstring)."""
    if isinstance(source, str):
        return _parse_compact(source)
    if isinstance(source, Mapping):
        return _parse_long(source)
    raise SourceError(f"source {source!r}: neither a string 'file#key' nor a mapping")


def file_of(source) -> str:
    """The results file (``scene/file``) a source reads."""
    long = parse(source)
    return long.get("json") or long["csv"]


def _file(files: Files, name: str) -> Path:
    if name not in files:
        raise SourceError(f"{name} is not among the files given ({sorted(files)})")
    return Path(files[name])


def walk(node, path: list, where: str = ""):
    """The value at ``path`` in a parsed JSON document; a missing key names the path read so far."""
    for i, key in enumerate(path):
        if isinstance(node, list):
            try:
                node = node[int(key)]
            except (ValueError, IndexError):
                at = ".".join(map(str, path[:i])) or "the top"
                raise SourceError(f"{where}: no item {key!r} at {at}") from None
        elif isinstance(node, Mapping) and str(key) in node:
            node = node[str(key)]
        else:
            have = sorted(node)[:12] if isinstance(node, Mapping) else type(node).__name__
            raise SourceError(f"{where}: no key {key!r} at {'.'.join(map(str, path[:i])) or 'the top'} (has {have})")
    return node


def extract(files: Files, source):
    """The value a source names, from the file ``files`` maps its name to."""
    long = parse(source)
    if "json" in long:
        path = _file(files, long["json"])
        return walk(read_json(path), long["path"], long["json"])
    cols, _, _ = read_csv(_file(files, long["csv"]))
    if long["column"] not in cols:
        raise SourceError(f"{long['csv']}: no column {long['column']!r} (has {sorted(cols)})")
    values = list(cols[long["column"]])
    if "where" in long:
        for k in long["where"]:
            if k not in cols:
                raise SourceError(f"{long['csv']}: no column {k!r} to select a row by")
        rows = [i for i in range(len(values))
                if all(float(cols[k][i]) == float(v) for k, v in long["where"].items())]
        if len(rows) != 1:
            raise SourceError(f"{source}: {len(rows)} rows match")
        return _num(values[rows[0]])
    nums = [_num(v) for v in values]
    if not nums or any(not isinstance(v, float) or not math.isfinite(v) for v in nums):
        raise SourceError(f"{source}: the column is empty or holds a value that is not a finite number")
    return max(nums)


def _num(v):
    return float(v) if not isinstance(v, str) else v


def compact(source) -> str:
    """The compact form of a source (for rewriting a long-form file)."""
    long = parse(source)
    if "json" in long:
        segs = [f"[{k}]" if ("." in k or "[" in k or "#" in k) else k for k in long["path"]]
        text = ""
        for s in segs:
            text += s if (s.startswith("[") or not text) else "." + s
        return f"{long['json']}#{text}"
    if "where" in long:
        cond = ",".join(f"{k}={float(v)!r}" for k, v in long["where"].items())
        return f"{long['csv']}#{long['column']}[{cond}]"
    return f"{long['csv']}#max({long['column']})"
