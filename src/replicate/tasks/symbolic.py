"""Workflow tasks: the symbolic audit, and the mutation study of the audit."""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

from replicate.infra.config import AUDIT_BUDGET
from replicate.infra.paper import load_paper
from replicate.infra.provenance import provenance, read_json, write_csv, write_json
from replicate.reporting import claims as cl
from replicate.symbolic.audit import CHECK_BUDGET_S, VERDICTS, run_audit
from replicate.symbolic.mutations import MUTATION_FIELDS, run_mutations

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
    "cpu_seconds",
    "error",
    "read_by",
    "unchecked",
)


def _budget(params: dict) -> float:
    """The CPU seconds one check may spend (config key :data:`replicate.infra.config.AUDIT_BUDGET`)."""
    return float(params.get(AUDIT_BUDGET, CHECK_BUDGET_S))


def run(paper: str | Path, out_json: str | Path, out_csv: str | Path, params: dict) -> dict:
    start = time.perf_counter()
    doc = load_paper(paper)
    records = [r.as_dict() for r in run_audit(doc, budget=_budget(params))]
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
    units = {k: ("s" if k in ("seconds", "cpu_seconds") else "") for k in CSV_FIELDS}
    write_csv(out_csv, columns, units, prov)
    return summary


def mutations(paper: str | Path, audit_json: str | Path, out_csv: str | Path, out_json: str | Path,
              params: dict, groups: dict) -> dict:
    """Plant typos in every derivable formula, rerun the checks that read it (as the audit's
    records say), and record the verdicts; then the claims block of the audit's claims
    (``groups``: each claim's ``labels`` or ``sections``, from config/claims.yaml)."""
    start = time.perf_counter()
    records = read_json(audit_json)["records"]
    rows, summary = run_mutations(load_paper(paper), records, per_label=int(params["mutations_per_formula"]),
                                  processes=int(params["processes"]), budget=_budget(params))
    wall = time.perf_counter() - start
    prov = provenance(params, wall, paper=str(paper))
    columns = {k: [r[k] for r in rows] for k in MUTATION_FIELDS}
    write_csv(out_csv, columns, {k: ("s" if k == "seconds" else "") for k in MUTATION_FIELDS}, prov)
    summary["claims"] = claims(records, rows, groups, cl.relative([audit_json], out_json))
    write_json(out_json, summary, prov)
    return summary


def claims(records: list[dict], rows: list[dict], groups: dict, inputs: list[str]) -> dict:
    """Each audit claim: the verdicts of its records (a claim whose record fails as printed is
    partly reproduced); its control, the mutation study's typos in the formulas those records
    read: caught when one of the claim's records then fails (or cannot read the formula).  The
    control's call is the claim's on the typed paper: not reproduced if every typo is caught,
    partly if some are, reproduced (the check cannot tell) if none is."""
    by_label = {r["label"]: r for r in records}
    out = {}
    for cid, group in sorted(groups.items()):
        if "sections" in group:
            mine = [r for r in records if r["section"] in group["sections"]]
            counts = {v: sum(r["verdict"] == v for r in mine) for v in ("holds", "holds-if", "fails", "definition")}
            measured = {"counts": counts, "equations": len(mine)}
        else:
            missing = [lab for lab in group["labels"] if lab not in by_label]
            if missing:
                raise ValueError(f"claim {cid}: the audit has no record {missing}")
            mine = [by_label[lab] for lab in group["labels"]]
            measured = {"verdicts": {r["label"]: r["verdict"] for r in mine}}
        labels = {r["label"] for r in mine}
        fails = [r["label"] for r in mine if r["verdict"] == "fails"]
        planted = [m for m in rows if labels & set(m["record"].split("; "))]
        caught = [m for m in planted if m["verdict"] == "error" or labels & set(m["message"].split(", "))]
        if planted:
            ctrl = cl.control(
                "a typo planted in each formula the claim's checks read (the mutation study)",
                {"typos": len(planted), "caught": len(caught),
                 "survivors": [f"{m['formula']}: {m['mutant']}" for m in planted if m not in caught]},
                cl.NOT if len(caught) == len(planted) else cl.PARTLY if caught else cl.REPRODUCED)
        else:
            ctrl = cl.NO_CONTROL
        out[cid] = cl.entry(measured, {}, cl.verdict(not fails, True), ctrl, inputs)
    return out
