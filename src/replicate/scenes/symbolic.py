"""Workflow tasks: the symbolic audit, and the mutation study of the audit."""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

from ..paper import load_paper
from ..provenance import provenance, read_json, write_csv, write_json
from ..symbolic.audit import VERDICTS, run_audit
from ..symbolic.mutations import MUTATION_FIELDS, run_mutations

CSV_FIELDS = (
    "label",
    "number",
    "section",
    "kind",
    "origin",
    "verdict",
    "conditions",
    "residual",
    "derived_from",
    "reads",
    "statement",
    "method",
    "seconds",
    "error",
    "read_by",
    "unchecked",
)


def run(paper: str | Path, out_json: str | Path, out_csv: str | Path, params: dict) -> dict:
    start = time.perf_counter()
    doc = load_paper(paper)
    records = [r.as_dict() for r in run_audit(doc)]
    wall = time.perf_counter() - start
    labels = {e.label for e in doc.equations}
    summary = {
        "n_records": len(records),
        "n_equations": len(labels),
        "n_prose": sum(r["label"].startswith("prose:") for r in records),
        "n_replication": sum(r["origin"] == "replication" for r in records),
        "equations_covered": sum(r["label"] in labels for r in records),
        "verdicts": {v: n for v, n in {**dict.fromkeys(VERDICTS, 0), **Counter(r["verdict"] for r in records)}.items()},
        "fails": [r["label"] for r in records if r["verdict"] == "fails"],
        "errors": [r["label"] for r in records if r["verdict"] == "error"],
        "unchecked": [r["label"] for r in records if r["unchecked"]],
    }
    prov = provenance(params, wall, paper=str(paper))
    write_json(out_json, {"summary": summary, "records": records}, prov)
    columns = {k: [("; ".join(r[k]) if isinstance(r[k], list) else r[k]) for r in records] for k in CSV_FIELDS}
    units = {k: ("s" if k == "seconds" else "") for k in CSV_FIELDS}
    write_csv(out_csv, columns, units, prov)
    return summary


def mutations(paper: str | Path, audit_json: str | Path, out_csv: str | Path, out_json: str | Path,
              params: dict) -> dict:
    """Plant typos in every derivable formula, rerun the checks that read it (as the audit's
    records say), and record the verdicts."""
    start = time.perf_counter()
    records = read_json(audit_json)["records"]
    rows, summary = run_mutations(load_paper(paper), records, per_label=int(params["mutations_per_formula"]),
                                  processes=int(params["processes"]))
    wall = time.perf_counter() - start
    prov = provenance(params, wall, paper=str(paper))
    columns = {k: [r[k] for r in rows] for k in MUTATION_FIELDS}
    write_csv(out_csv, columns, {k: ("s" if k == "seconds" else "") for k in MUTATION_FIELDS}, prov)
    write_json(out_json, summary, prov)
    return summary
