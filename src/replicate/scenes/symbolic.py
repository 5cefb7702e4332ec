"""Workflow task: the symbolic audit, written to ``results/symbolic/audit.{json,csv}``."""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

from ..paper import load_equations
from ..provenance import provenance, write_csv, write_json
from ..symbolic.audit import run_audit

CSV_FIELDS = (
    "label",
    "number",
    "section",
    "kind",
    "verdict",
    "conditions",
    "residual",
    "derived_from",
    "statement",
    "method",
    "seconds",
)


def run(paper: str | Path, out_json: str | Path, out_csv: str | Path, params: dict) -> dict:
    start = time.perf_counter()
    equations = load_equations(paper)
    records = [r.as_dict() for r in run_audit(equations)]
    wall = time.perf_counter() - start
    labels = {e.label for e in equations}
    summary = {
        "n_records": len(records),
        "n_equations": len(labels),
        "n_prose": sum(r["label"].startswith("prose:") for r in records),
        "equations_covered": sum(r["label"] in labels for r in records),
        "verdicts": dict(Counter(r["verdict"] for r in records)),
        "fails": [r["label"] for r in records if r["verdict"] == "fails"],
    }
    prov = provenance(params, wall, paper=str(paper))
    write_json(out_json, {"summary": summary, "records": records}, prov)
    columns = {k: [("; ".join(r[k]) if k == "derived_from" else r[k]) for r in records] for k in CSV_FIELDS}
    units = {k: ("s" if k == "seconds" else "") for k in CSV_FIELDS}
    write_csv(out_csv, columns, units, prov)
    return summary
