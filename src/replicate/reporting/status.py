"""The replication status: headline results against their expected values, and each claim of
the paper with its verdict (reproduced, partly, not reproduced) and its negative control.

Nothing here knows a scene.  The headlines (``config/expected_results.yaml``) and the claims
(``config/claims.yaml``) name their values in the source syntax of :mod:`replicate.infra.sources`; a
claim's call, the values measured, the thresholds applied and its control are the entry a
scene's summary wrote (:mod:`replicate.reporting.claims`).  The status adds, for each claim, whether
its control came out differently, and for each file it reads, whether that file is there and
newer than every results file it was made from (its entries' ``inputs``).
"""

from __future__ import annotations

import datetime as dt
import math
import time
from collections.abc import Mapping
from pathlib import Path

import yaml

from replicate.infra.provenance import provenance, read_csv, read_json, write_json
from replicate.infra.sources import Files, SourceError, extract, file_of, parse
from replicate.reporting.claims import NO_CONTROL, NOT, PARTLY, REPRODUCED, VERDICTS

__all__ = ["NOT", "PARTLY", "REPRODUCED", "VERDICTS", "StatusError", "check", "claims", "compare",
           "extract", "files_read", "freshness", "headlines", "load_claims", "load_expected", "run"]

TOLERANCE_KEYS = {"rel", "abs", "max", "min"}
GATED_FROM = ("ci", "publication")  # the fidelities whose results the expectations describe


class StatusError(ValueError):
    """A malformed expectations or claims file, or a status page that cannot be read."""


def _yaml(path: str | Path):
    try:
        return yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise StatusError(f"{path}: not valid YAML: {exc}") from exc


def _number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _tolerance(where: str, tol, expected) -> None:
    """Refuse a tolerance that is not rel, abs or min + max, or that switches the headline off:
    a bound that is not a finite number, a relative one of 1 or more or an absolute one as wide
    as the value (either lets its sign flip), a range that does not hold the expected value."""
    if not isinstance(tol, Mapping):
        raise StatusError(f"{where}: tolerance {tol!r} is not rel, abs or min + max")
    keys = set(tol)
    if not keys or not keys <= TOLERANCE_KEYS or (keys & {"min", "max"} and keys != {"min", "max"}) or len(keys) > 2 \
            or keys == {"rel", "abs"}:
        raise StatusError(f"{where}: tolerance {dict(tol)} is not rel, abs or min + max")
    if not all(_number(v) for v in tol.values()):
        raise StatusError(f"{where}: tolerance {dict(tol)}: every bound is a finite number")
    if not _number(expected):
        raise StatusError(f"{where}: a tolerance needs a finite number expected, not {expected!r}")
    if "rel" in tol and not 0 < tol["rel"] < 1:
        raise StatusError(f"{where}: rel {tol['rel']} is not in (0, 1): it would let the value's sign flip")
    if "abs" in tol and not 0 < tol["abs"] < abs(expected):
        raise StatusError(f"{where}: abs {tol['abs']} is not in (0, |expected| = {abs(expected)}): "
                          "it would let the value's sign flip (a range min + max states a bound around 0)")
    if keys == {"min", "max"} and not tol["min"] <= expected <= tol["max"]:
        raise StatusError(f"{where}: the range [{tol['min']}, {tol['max']}] does not hold the expected {expected}")


def load_expected(path: str | Path) -> dict:
    """The expected headline values and claim verdicts, validated.

    ``headlines``: a list of ``{id, source, expected, tolerance?, description?}``; a tolerance is
    ``{rel: x}``, ``{abs: x}`` or a range ``{min: a, max: b}`` (a bound without its other side is
    refused, so that a negative error or a sign flip cannot pass; so is one that lets anything
    pass, see :func:`_tolerance`); no tolerance means exact equality.
    ``claims``: ``{claim id: lowest acceptable verdict}``.
    """
    data = _yaml(path)
    if not isinstance(data, dict) or set(data) != {"headlines", "claims"}:
        raise StatusError(f"{path}: expected the two keys 'headlines' and 'claims'")
    if not isinstance(data["headlines"], list):
        raise StatusError(f"{path}: 'headlines' is a list, not {type(data['headlines']).__name__}")
    if not isinstance(data["claims"], dict):
        raise StatusError(f"{path}: 'claims' maps claim ids to verdicts, not a {type(data['claims']).__name__}")
    seen = set()
    for h in data["headlines"]:
        if not isinstance(h, dict):
            raise StatusError(f"{path}: a headline is a mapping with id, source and expected, not {h!r}")
        hid = h.get("id")
        if hid in seen or not isinstance(hid, str):
            raise StatusError(f"{path}: headline id {hid!r} is missing or repeated")
        seen.add(hid)
        if not {"source", "expected"} <= set(h) or not set(h) <= {"id", "source", "expected", "tolerance",
                                                                   "description"}:
            raise StatusError(f"{path}: headline {hid} needs 'source' and 'expected' (and at most "
                              "'tolerance' and 'description')")
        try:
            parse(h["source"])
        except SourceError as exc:
            raise StatusError(f"{path}: headline {hid}: {exc}") from None
        if h.get("tolerance") is not None:
            _tolerance(f"{path}: headline {hid}", h["tolerance"], h["expected"])
    for cid, verdict in data["claims"].items():
        if verdict not in VERDICTS:
            raise StatusError(f"{path}: claim {cid}: verdict {verdict!r} is not one of {VERDICTS}")
    return data


CLAIM_KEYS = {"id", "section", "statement", "paper", "source"}
OPTIONAL_KEYS = {"labels", "sections", "kind"}
#: A claim's ``kind`` (default ``reproduction``): an ``identity`` is a relation the project evaluates
#: numerically on a grid of cases, which holds by construction and cannot fail; its verdict says the
#: evaluation agrees, not that a measurement reproduced the paper.
KINDS = {"reproduction": "", "identity": "identity"}


def load_claims(path: str | Path) -> list[dict]:
    """The claims of ``config/claims.yaml``, validated; each ``source`` becomes a list."""
    data = _yaml(path)
    if not isinstance(data, dict) or set(data) != {"claims"} or not isinstance(data["claims"], list):
        raise StatusError(f"{path}: expected one key 'claims' holding a list")
    out, seen = [], set()
    for c in data["claims"]:
        if not isinstance(c, dict) or not set(c) >= CLAIM_KEYS or not set(c) <= CLAIM_KEYS | OPTIONAL_KEYS:
            raise StatusError(f"{path}: a claim has the keys {sorted(CLAIM_KEYS)} (and labels or sections, "
                              f"kind): {c!r}")
        if c.get("kind", "reproduction") not in KINDS:
            raise StatusError(f"{path}: claim {c['id']}: kind {c['kind']!r} is not one of {sorted(KINDS)}")
        if c["id"] in seen:
            raise StatusError(f"{path}: claim id {c['id']!r} is repeated")
        seen.add(c["id"])
        sources = c["source"] if isinstance(c["source"], list) else [c["source"]]
        try:
            for s in sources:
                parse(s)
        except SourceError as exc:
            raise StatusError(f"{path}: claim {c['id']}: {exc}") from None
        out.append({**c, "source": sources, "kind": c.get("kind", "reproduction")})
    return out


def audit_groups(claim_defs: list[dict], audit_file: str) -> dict:
    """For the claims whose entries ``audit_file`` holds: the audit records each reads."""
    out = {}
    for c in claim_defs:
        if any(file_of(s) == audit_file for s in _sources(c)):
            if ("labels" in c) == ("sections" in c):
                raise StatusError(f"claim {c['id']}: an audit claim names either labels or sections")
            out[c["id"]] = {"labels": c["labels"]} if "labels" in c else {"sections": c["sections"]}
    return out


# ------------------------------------------------------------------------------------------
# headlines
# ------------------------------------------------------------------------------------------
def compare(value, expected, tolerance: dict | None) -> bool:
    """True if ``value`` meets ``expected`` within ``tolerance`` (see :func:`load_expected`)."""
    if isinstance(value, float) and not math.isfinite(value):
        return False
    if tolerance is None:
        return value == expected
    if isinstance(value, (bool, str, list, dict)) or value is None:
        return False
    v, e = float(value), float(expected)
    if not math.isfinite(v):
        return False
    if "rel" in tolerance:
        return abs(v - e) <= tolerance["rel"] * abs(e)
    if "abs" in tolerance:
        return abs(v - e) <= tolerance["abs"]
    return tolerance["min"] <= v <= tolerance["max"]


def headlines(files: Files, expected: dict) -> list[dict]:
    """Each expected headline with the value read now from ``files`` and its verdict."""
    out = []
    for item in expected["headlines"]:
        try:
            value = extract(files, item["source"])
            ok = compare(value, item["expected"], item.get("tolerance"))
            err = ""
        except (OSError, KeyError, ValueError, TypeError, IndexError) as exc:
            value, ok, err = None, False, f"{type(exc).__name__}: {exc}"
        out.append({"id": item["id"], "value": value, "expected": item["expected"],
                    "tolerance": item.get("tolerance"), "ok": ok, "error": err,
                    "description": item.get("description", "")})
    return out


# ------------------------------------------------------------------------------------------
# claims
# ------------------------------------------------------------------------------------------
def _sources(c: dict) -> list:
    return c["source"] if isinstance(c["source"], list) else [c["source"]]


def combine(calls: list[str]) -> str:
    """One verdict from several entries: reproduced if all are, not reproduced if none is
    reproduced or partly, else partly."""
    if all(c == REPRODUCED for c in calls):
        return REPRODUCED
    return NOT if all(c == NOT for c in calls) else PARTLY


def _entry(files: Files, source) -> dict:
    e = extract(files, source)
    if not isinstance(e, dict) or e.get("call") not in VERDICTS or "control" not in e:
        raise SourceError(f"{source}: not a claim entry (a mapping with a call among {VERDICTS} and a control)")
    return e


def _control(entries: list[dict]) -> dict | str:
    """The claim's controls, and whether each came out differently from its entry's call."""
    pairs = [(e, e["control"]) for e in entries if isinstance(e["control"], dict)]
    if not pairs:
        return NO_CONTROL
    return {"description": "; ".join(c["description"] for _, c in pairs),
            "measured": pairs[0][1]["measured"] if len(pairs) == 1 else [c["measured"] for _, c in pairs],
            "call": combine([c["call"] for _, c in pairs]),
            "differs": all(c["call"] != e["call"] for e, c in pairs)}


def claims(files: Files, claim_defs: list[dict]) -> list[dict]:
    """Each claim of ``claim_defs`` with the verdict, measured values, thresholds and control its
    entries hold; a claim whose entry cannot be read is not reproduced, and says why."""
    out = []
    for c in claim_defs:
        row = {"id": c["id"], "section": c["section"], "claim": c["statement"], "paper": c["paper"],
               "kind": c.get("kind", "reproduction")}
        row["source"] = _sources(c)
        try:
            entries = [_entry(files, s) for s in row["source"]]
        except (OSError, ValueError, TypeError) as exc:
            row.update(verdict=NOT, measured={}, thresholds={}, control=NO_CONTROL,
                       error=f"result missing ({type(exc).__name__}: {exc})")
            out.append(row)
            continue
        row["verdict"] = combine([e["call"] for e in entries])
        row["measured"] = entries[0]["measured"] if len(entries) == 1 else [e["measured"] for e in entries]
        row["thresholds"] = {k: v for e in entries for k, v in e["thresholds"].items()}
        row["control"] = _control(entries)
        row["error"] = ""
        out.append(row)
    return out


def files_read(expected: dict, claim_defs: list[dict]) -> list[str]:
    """The names (``scene/file``) of every results file the status reads: the claims' and the headlines'."""
    names = {file_of(s) for c in claim_defs for s in _sources(c)}
    names |= {file_of(h["source"]) for h in expected["headlines"]}
    return sorted(names)


# ------------------------------------------------------------------------------------------
# freshness: every file read is there, and newer than the results files it was made from
# ------------------------------------------------------------------------------------------
def _created(path: Path) -> dt.datetime:
    """When a results file was made: its provenance's ``created_utc``, else its mtime."""
    try:
        prov = read_json(path).get("provenance", {}) if path.suffix == ".json" else read_csv(path)[2]
        return dt.datetime.fromisoformat(prov["created_utc"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return dt.datetime.fromtimestamp(path.stat().st_mtime, dt.UTC).replace(microsecond=0)


def freshness(files: Files) -> list[dict]:
    """Each file read that is missing (``missing``), or whose recorded inputs (the ``inputs`` of
    the entries of its ``claims`` block, relative to its folder) are gone (``input gone``) or were
    made after it (``stale``).  A gone input leaves the file's values as they were made, but they
    can no longer be remade from what is there; a stale file no longer shows its inputs."""
    out = []
    for name in sorted(files):
        path = Path(files[name])
        if not path.is_file():
            out.append({"file": name, "problem": "missing", "input": "",
                        "remedy": f"remake it: snakemake <results folder>/{name}"})
            continue
        if path.suffix != ".json":
            continue
        try:
            block = read_json(path).get("claims", {})
        except (OSError, ValueError, AttributeError):
            continue
        inputs = sorted({i for e in block.values() if isinstance(e, dict) for i in e.get("inputs", [])}) \
            if isinstance(block, dict) else []
        made = _created(path)
        for rel in inputs:
            src = path.parent / rel
            if not src.is_file():
                out.append({"file": name, "problem": "input gone", "input": rel,
                            "remedy": f"remake {rel} (name it to snakemake) or --forcerun the rule that made {name}"})
            elif _created(src) > made:
                out.append({"file": name, "problem": "stale", "input": rel,
                            "remedy": f"{rel} was made after it: rerun the workflow"})
    return out


# ------------------------------------------------------------------------------------------
# the status page's data, and the gate
# ------------------------------------------------------------------------------------------
def _verdicts(rows: list[dict], expected: dict) -> None:
    for c in rows:
        c["expected"] = expected["claims"].get(c["id"])
        c["ok"] = c["expected"] is not None and VERDICTS.index(c["verdict"]) >= VERDICTS.index(c["expected"])


def run(files: Files, expected_yaml: str | Path, claims_yaml: str | Path, out_json: str | Path,
        params: dict) -> dict:
    """Headlines and claims, each with its verdict against the expectations, and the freshness of
    every file read, to ``out_json``.  ``files`` maps each name of :func:`files_read` to its path."""
    start = time.perf_counter()
    expected, claim_defs = load_expected(expected_yaml), load_claims(claims_yaml)
    missing = sorted(set(files_read(expected, claim_defs)) - set(files))
    if missing:
        raise StatusError(f"the status reads {missing}, which were not given")
    data = {"headlines": headlines(files, expected), "claims": claims(files, claim_defs),
            "freshness": freshness(files)}
    _verdicts(data["claims"], expected)
    for c in data["claims"]:
        note = KINDS[c["kind"]]
        c["verdict_shown"] = f"{c['verdict']} ({note})" if note else c["verdict"]
        ctrl = c["control"]
        c["control_summary"] = ("none yet" if ctrl == NO_CONTROL else
                                f"{ctrl['call']}: " + ("came out differently" if ctrl["differs"] else
                                                       "the same as the claim: evidence of nothing"))
    data["by_id"] = {c["id"]: {k: c[k] for k in ("verdict", "expected", "thresholds", "control_summary")}
                     for c in data["claims"]}
    data["all_headlines_ok"] = all(h["ok"] for h in data["headlines"])
    data["all_claims_ok"] = all(c["ok"] for c in data["claims"])
    data["counts"] = {
        "claims": len(data["claims"]),
        **{v.replace(" ", "_"): sum(c["verdict"] == v for c in data["claims"]) for v in VERDICTS},
        "headlines": len(data["headlines"]),
        "headlines_ok": sum(h["ok"] for h in data["headlines"]),
        "controls": sum(c["control"] != NO_CONTROL for c in data["claims"]),
        "identities": sum(c["kind"] == "identity" for c in data["claims"]),
        "controls_differ": sum(c["control"] != NO_CONTROL and c["control"]["differs"]
                               for c in data["claims"]),
        "files_stale_or_missing": sum(f["problem"] != "input gone" for f in data["freshness"]),
    }
    write_json(out_json, data, provenance(params, time.perf_counter() - start))
    return data


def _stored(status_json) -> dict:
    stored = read_json(status_json)
    if not isinstance(stored, dict) or not isinstance(stored.get("headlines"), list) \
            or not isinstance(stored.get("claims"), list) \
            or not all(isinstance(x, dict) and "id" in x for x in stored["headlines"] + stored["claims"]):
        raise StatusError(f"{status_json}: not a status page's data (headlines and claims, lists of items with an id)")
    return stored


def _check_files(files: Files) -> list[str]:
    problems = []
    for f in freshness(files):
        line = f"{f['file']}: {f['problem']}{' (' + f['input'] + ')' if f['input'] else ''}; {f['remedy']}"
        if f["problem"] == "input gone":
            print(f"note  {line}")
        else:
            problems.append(line)
    return problems


def _check_headlines(files: Files, expected: dict, stored: dict) -> list[str]:
    problems = []
    stored_heads = {h["id"]: h for h in stored["headlines"]}
    for h in headlines(files, expected):
        old = stored_heads.pop(h["id"], None)
        why = []
        if not h["ok"]:
            why.append(f"value {h['value']!r} misses expected {h['expected']!r} within {h['tolerance']} {h['error']}")
        if old is None:
            why.append("missing from the status page")
        elif old.get("value") != h["value"]:
            why.append(f"the status page holds {old.get('value')!r}: it is stale")
        problems += [f"{h['id']}: {w}" for w in why]
        print(f"{'FAIL ' if why else 'ok   '} headline {h['id']}: {h['value']!r}")
    return problems + [f"{hid}: on the status page but not expected" for hid in stored_heads]


def check(status_json: str | Path, expected_yaml: str | Path, results: str | Path,
          claims_yaml: str | Path | None = None) -> int:
    """The CI gate.  Re-reads every headline and claim from ``results``, compares them with the
    expectations and with what ``status_json`` recorded, and reports every file read that is
    missing or stale (or whose inputs are gone); prints one line per item and returns 0 if all
    pass, 1 if any failed, 2 if a file cannot be read or the results are of a fidelity the
    expectations do not describe (draft).  ``claims_yaml`` defaults to ``claims.yaml`` beside
    ``expected_yaml``."""
    claims_yaml = Path(expected_yaml).with_name("claims.yaml") if claims_yaml is None else claims_yaml
    try:
        expected, claim_defs = load_expected(expected_yaml), load_claims(claims_yaml)
        stored = _stored(status_json)
        if not Path(results).is_dir():
            raise StatusError(f"the results folder {results} does not exist")
    except (OSError, ValueError) as exc:
        print(f"cannot check: {exc}")
        return 2
    fidelity = (stored.get("provenance") or {}).get("config", {}).get("fidelity")
    if fidelity not in GATED_FROM:
        print(f"cannot check: the status page was made at fidelity {fidelity!r}; the expectations describe "
              f"{' and '.join(GATED_FROM)} (the gate applies from ci up)")
        return 2
    files = {name: Path(results) / name for name in files_read(expected, claim_defs)}
    problems = _check_files(files) + _check_headlines(files, expected, stored)
    stored_claims = {c["id"]: c for c in stored["claims"]}
    for c in claims(files, claim_defs):
        want, old = expected["claims"].get(c["id"]), stored_claims.pop(c["id"], None)
        why = []
        if want is None:
            why.append("has no expected verdict")
        elif VERDICTS.index(c["verdict"]) < VERDICTS.index(want):
            why.append(f"verdict {c['verdict']!r} is below the expected {want!r} {c['error']}")
        if old is None or old.get("verdict") != c["verdict"]:
            why.append(f"the status page says {None if old is None else old.get('verdict')!r}")
        problems += [f"claim {c['id']}: {w}" for w in why]
        print(f"{'FAIL ' if why else 'ok   '} claim {c['id']}: {c['verdict']}")
    missing = set(expected["claims"]) - {c["id"] for c in claim_defs}
    problems += [f"claim {cid}: expected but not in {claims_yaml}" for cid in sorted(missing)]
    problems += [f"claim {cid}: on the status page but not measured" for cid in stored_claims]
    for p in problems:
        print(f"FAIL {p}")
    print(f"{len(problems)} problems")
    return 1 if problems else 0
