"""Export the results to the jupyter-book and build it offline.

The chapters in ``book/`` hold every word.  Numbers reach them as MyST substitutions
(``{{ name }}``) declared in ``book/values.yml``; tables as generated include files declared in
``book/tables.yml``.  A declaration names a results file and the value or rows in it, the same
way a headline of ``config/expected_results.yaml`` names its source (:mod:`replicate.infra.sources`, in
the compact ``file#path.to.key`` form or the long one), and how to show it.  Figures
are copied in, and each figure's rule and sources reach its caption from the metadata the rule
wrote beside it.  Nothing is computed here.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path

import yaml

from replicate.infra.provenance import provenance, read_csv, read_json, write_json
from replicate.infra.sources import SourceError, extract, file_of, parse, walk

Files = Mapping[str, "str | Path"]


class BookError(ValueError):
    """A declaration of values.yml or tables.yml that the results cannot satisfy."""


def files_read(src: str | Path) -> list[str]:
    """The results files (``scene/file``) that ``values.yml`` and ``tables.yml`` of ``src`` name."""
    src = Path(src)
    values = yaml.safe_load((src / "values.yml").read_text(encoding="utf-8"))
    tables = yaml.safe_load((src / "tables.yml").read_text(encoding="utf-8"))
    names = {file_of(_source(v)) for v in values.values()}
    names |= {file_of(t["source"]) if "source" in t else t.get("json") or t["csv"] for t in tables.values()}
    return sorted(names)


def _source(item):
    """A values.yml entry's source: the entry itself in the compact form (a string), else its ``source``."""
    return item if isinstance(item, str) else item["source"]


def show(value, style: str = "", fmt: str = "") -> str:
    """One value as the book shows it: formatted, then styled (code, math, bold, yes/no)."""
    if value is None:
        return "not measured"
    if isinstance(value, list):
        return ", ".join(show(v, style, fmt) for v in value) if value else "none"
    if isinstance(value, dict):
        return ", ".join(f"{k}: {show(v, style, fmt)}" for k, v in value.items()) if value else "none"
    if isinstance(value, bool) or style == "yesno":
        text = ("yes" if value else "no") if isinstance(value, bool) else str(value)
        return f"**{text}**" if style in ("bold", "yesno") else text
    text = format(value, fmt) if fmt and not isinstance(value, str) else str(value)
    text = " ".join(text.split())
    if not text:
        return "–"
    return {
        "code": "``" + text.replace("`", "'") + "``",
        "math": "{math}`" + text + "`",
        "bold": f"**{text}**",
        "percent": text + " %",
    }.get(style, text)


def substitutions(spec: Mapping[str, dict], files: Files) -> dict[str, str]:
    """Each declared value read from its results file, shown as declared."""
    out = {}
    for name, item in spec.items():
        try:
            value = extract(files, _source(item))
        except (KeyError, ValueError, OSError, IndexError, SourceError) as exc:
            raise BookError(f"values.yml: {name}: {exc}") from exc
        item = {} if isinstance(item, str) else item
        if "scale" in item and value is not None:
            value = value * item["scale"]
        out[name] = show(value, item.get("style", ""), item.get("format", ""))
    return out


def _rows(item: dict, files: Files) -> list[dict]:
    if "csv" in item:
        cols, _, _ = read_csv(files[item["csv"]])
        n = len(next(iter(cols.values())))
        rows = [{k: (v[i].item() if hasattr(v[i], "item") else v[i]) for k, v in cols.items()} for i in range(n)]
    else:
        src = parse(item["source"]) if "source" in item else {"json": item["json"], "path": item["path"]}
        node = walk(read_json(files[src["json"]]), src["path"], src["json"])
        if isinstance(node, dict):
            rows = [{"key": k, **v} if isinstance(v, dict) else {"key": k, "value": v} for k, v in node.items()]
        else:
            rows = list(node)
    for key, want in item.get("where", {}).items():
        rows = [r for r in rows if r.get(key) == want]
    for key in item.get("startswith", {}):
        rows = [r for r in rows if str(r.get(key, "")).startswith(item["startswith"][key])]
    return rows


def table(name: str, item: dict, files: Files) -> str:
    """A list-table of the declared rows and columns (or the declared text if there are no rows)."""
    rows = _rows(item, files)
    if not rows:
        return item.get("empty", "None.") + "\n"
    out = [":::{list-table}", ":header-rows: 1"]
    if "class" in item:
        out.append(f":class: {item['class']}")
    if "widths" in item:
        out.append(":widths: " + " ".join(map(str, item["widths"])))
    out.append("")
    columns = item["columns"]
    cells = [[c["header"] for c in columns]]
    known = set().union(*(r.keys() for r in rows))
    for c in columns:
        if c["field"].split(".")[0] not in known:
            where = item.get("source") or item.get("json") or item["csv"]
            raise BookError(f"tables.yml: {name}: no field {c['field']!r} in {where}")
    cells += [[_cell(r, c) for c in columns] for r in rows]
    for row in cells:
        out.append("* - " + row[0])
        out += ["  - " + c for c in row[1:]]
    out.append(":::")
    return "\n".join(out) + "\n"


def _cell(row: dict, column: dict) -> str:
    """One cell: the row's ``field`` (dotted for nested keys), or ``fallback`` (another field, shown
    plain) or ``default`` (a text) where it is empty, scaled and shown as declared."""
    value = row
    for key in column["field"].split("."):
        value = value.get(key) if isinstance(value, dict) else None
    if value in ("", None, "nan") or (isinstance(value, float) and value != value):
        if "fallback" in column and row.get(column["fallback"]):
            return show(row[column["fallback"]])
        if "default" in column:
            return column["default"]
    if "scale" in column and isinstance(value, (int, float)) and not isinstance(value, bool):
        value = value * column["scale"]
    if column.get("join") and isinstance(value, list):
        return ", ".join(show(v, column["join"]) for v in value) or "–"
    return show(value, column.get("style", ""), column.get("format", ""))


def figure_substitutions(figures: Files) -> dict[str, str]:
    """From the metadata each figure rule writes beside its figures: the rule and its sources."""
    out = {}
    for key, png in figures.items():
        meta = read_json(Path(png).with_suffix(".json"))
        tag = "fig_" + key.replace("/", "_")
        out[tag + "_rule"] = f"`{meta['rule']}`"
        out[tag + "_inputs"] = ", ".join(f"`{Path(p).name}`" for p in meta["inputs"]) or "the rule's parameters"
    return out


def assemble(src: Path, files: Files, figures: Files, dest: Path) -> list[str]:
    """Copy the book sources to ``dest``; write the declared tables, the substitutions and the
    figures.  ``files`` maps the name of each results file (``scene/file``) to its path;
    ``figures`` maps ``scene/name`` to each figure."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(src, dest, ignore=shutil.ignore_patterns("values.yml", "tables.yml"))
    gen = dest / "_generated"
    gen.mkdir()
    tables = yaml.safe_load((src / "tables.yml").read_text(encoding="utf-8"))
    for name, item in tables.items():
        (gen / f"{name}.md").write_text(table(name, item, files), encoding="utf-8")
    subs = substitutions(yaml.safe_load((src / "values.yml").read_text(encoding="utf-8")), files)
    subs.update(figure_substitutions(figures))
    for key, png in figures.items():
        target = dest / "figures" / f"{key}{Path(png).suffix}"  # a figure (.png) or an animation (.gif)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(png, target)
    cfg_path = dest / "_config.yml"
    cfg = yaml.safe_load(cfg_path.read_text(encoding="utf-8"))
    cfg["parse"]["myst_enable_extensions"] = [*cfg["parse"]["myst_enable_extensions"], "substitution"]
    cfg["parse"]["myst_substitutions"] = subs
    cfg_path.write_text(yaml.safe_dump(cfg, sort_keys=False), encoding="utf-8")
    return sorted(tables)


def build(src, files: Files, figures: Files, index_html, record_json, params: dict) -> Path:
    """Assemble and build the book with warnings as errors; the HTML ends up beside ``index_html``
    and what was generated is recorded in ``record_json``."""
    start = time.perf_counter()
    out = Path(index_html).parent
    with tempfile.TemporaryDirectory(prefix="replicate-book-") as tmp:
        stage = Path(tmp) / "book"
        pages = assemble(Path(src), files, figures, stage)
        exe = str(Path(sys.executable).with_name("jupyter-book"))
        cmd = [exe, "build", str(stage), "--path-output", str(Path(tmp) / "out"), "--warningiserror",
               "--keep-going", "--builder", "html"]
        proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
        sys.stdout.write(proc.stdout[-20000:])
        sys.stderr.write(proc.stderr[-20000:])
        if proc.returncode != 0:
            raise RuntimeError(f"jupyter-book build failed (exit {proc.returncode}); see the log above")
        if out.exists():
            shutil.rmtree(out)
        shutil.copytree(Path(tmp) / "out" / "_build" / "html", out)
    prov = provenance(params, time.perf_counter() - start)
    write_json(record_json, {"tables_generated": pages, "html": str(out)}, prov)
    return out
