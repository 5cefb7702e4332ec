"""The status page and the CI gate: expectations, claims read from the scenes' entries, their
controls, the freshness of the files read, and the exit codes."""

import hashlib
import json
import math
import re
from pathlib import Path

import pytest
import yaml

from replicate.infra.provenance import write_csv, write_json
from replicate.reporting import claims as cl
from replicate.reporting import status

ROOT = Path(__file__).resolve().parents[1]
CI = {"fidelity": "ci"}


def test_the_expectations_and_claims_of_the_project_are_valid():
    data = status.load_expected(ROOT / "config/expected_results.yaml")
    defs = status.load_claims(ROOT / "config/claims.yaml")
    assert [c["id"] for c in defs] == list(data["claims"])
    assert len(data["headlines"]) >= 28
    groups = status.audit_groups(defs, "symbolic/mutations.json")
    assert len(groups) == 12
    assert groups["jump-conditions"] == {"sections": ["governing"]}


def test_status_holds_no_scene_key_threshold_or_sentence():
    """What decides a verdict is in config/: the status module names no results file, no number
    but 0 and 1, and writes no sentence about a scene."""
    text = (ROOT / "src/replicate/reporting/status.py").read_text()
    code = re.sub(r'"""(.|\n)*?"""', "", text).replace("utf-8", "")  # docstrings may name files
    defs = status.load_claims(ROOT / "config/claims.yaml")
    scenes = {s.split("/")[0] for c in defs for s in c["source"]}
    assert not [s for s in scenes if s in code]
    assert not [c["id"] for c in defs if c["id"] in code]
    numbers = set(re.findall(r"(?<![\w.])\d+\.?\d*(?:e-?\d+)?(?![\w.])", code))
    assert numbers <= {"0", "1", "2"}, numbers


@pytest.mark.parametrize(
    ("value", "expected", "tolerance", "ok"),
    [
        (1.0, 1.0, None, True),
        (1.0 + 1e-15, 1.0, None, False),
        (float("nan"), float("nan"), None, False),
        (1.0 + 1e-11, 1.0, {"rel": 1e-10}, True),
        (1.0 + 1e-9, 1.0, {"rel": 1e-10}, False),
        (-0.5 + 0.5e-3, -0.5, {"abs": 1e-3}, True),
        (-0.5 - 2e-3, -0.5, {"abs": 1e-3}, False),
        (1e-13, 0.0, {"min": 0.0, "max": 1e-12}, True),
        (-1e-13, 0.0, {"min": 0.0, "max": 1e-12}, False),
        (float("nan"), 0.0, {"min": 0.0, "max": 1e-12}, False),
        (float("inf"), 1.0, {"rel": 0.5}, False),
        (None, 1.0, {"abs": 0.5}, False),
        (True, 1.0, {"abs": 0.5}, False),
        ("3", 3.0, {"abs": 1.0}, False),
        (["a"], ["a"], None, True),
    ],
)
def test_compare(value, expected, tolerance, ok):
    assert status.compare(value, expected, tolerance) is ok


@pytest.fixture
def results(tmp_path):
    root = tmp_path / "results"
    made = {"created_utc": "2026-01-01T00:00:10+00:00"}
    write_json(root / "scene/checks.json", {"a": {"b": 0.25}, "flag": True}, made)
    write_csv(root / "scene/table.csv", {"f": [0.0, 0.5], "err": [1e-14, 3e-14]}, {"f": "1", "err": "1"}, {})
    # write_csv refuses a NaN; another tool may still write one, with the row count and checksum
    # that read_csv checks (a file edited by hand is refused as edited)
    lines = (root / "scene/table.csv").read_text().replace("1e-14", "nan").splitlines()
    body = [line for line in lines if not line.startswith("#")]
    seal = {"rows": len(body) - 1, "sha256": hashlib.sha256("\n".join(body).encode()).hexdigest()}
    lines = [f"# rows: {json.dumps(seal)}" if line.startswith("# rows: ") else line for line in lines]
    (root / "scene/nan.csv").write_text("\n".join(lines) + "\n")
    return root


def _files(results):
    return {p.relative_to(results).as_posix(): p for p in results.rglob("*.*")}


def test_extract_reads_json_paths_and_csv_rows(results):
    results = _files(results)
    assert status.extract(results, {"json": "scene/checks.json", "path": ["a", "b"]}) == 0.25
    assert status.extract(results, "scene/checks.json#a.b") == 0.25
    assert status.extract(results, {"csv": "scene/table.csv", "column": "err", "where": {"f": 0.5}}) == 3e-14
    assert status.extract(results, {"csv": "scene/table.csv", "column": "err", "reduce": "max"}) == 3e-14
    with pytest.raises(ValueError, match="0 rows"):
        status.extract(results, {"csv": "scene/table.csv", "column": "err", "where": {"f": 0.7}})


def test_a_nan_in_a_reduced_column_is_an_error_not_skipped(results):
    results = _files(results)
    assert status.extract(results, {"csv": "scene/nan.csv", "column": "err", "where": {"f": 0.5}}) == 3e-14
    with pytest.raises(ValueError, match="finite"):
        status.extract(results, {"csv": "scene/nan.csv", "column": "err", "reduce": "max"})


CLAIM = {"id": "c1", "section": "X", "statement": "a claim", "paper": "eq. 1", "source": "scene/entries.json#claims.c1"}


def _expected(tmp_path, headlines, claims=None, defs=None):
    defs = [CLAIM] if defs is None else defs
    claims = claims if claims is not None else {c["id"]: status.NOT for c in defs}
    path = tmp_path / "expected_results.yaml"
    path.write_text(yaml.safe_dump({"headlines": headlines, "claims": claims}))
    (tmp_path / "claims.yaml").write_text(yaml.safe_dump({"claims": defs}))
    return path


HEAD = {"id": "b", "source": {"json": "scene/checks.json", "path": ["a", "b"]}, "expected": 0.25}


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"tolerance": {"max": 1.0}}, "min \\+ max"),
        ({"tolerance": {"min": 2.0, "max": 3.0}}, "does not hold the expected"),
        ({"tolerance": {"ulp": 1}}, "not rel"),
        ({"source": {"csv": "scene/table.csv", "column": "err"}}, "either"),
        ({"source": {"json": "scene/checks.json"}}, "json \\+ path"),
        ({"source": "scene/checks.json"}, "write it as"),
        ({"expected": None, "id": None}, "id"),
        # a degenerate tolerance switches the headline off: refused
        ({"tolerance": {"rel": 1e300}}, "not in \\(0, 1\\)"),
        ({"tolerance": {"rel": 0.0}}, "not in \\(0, 1\\)"),
        ({"tolerance": {"abs": 0.25}}, "sign flip"),
        ({"tolerance": {"min": -math.inf, "max": math.inf}}, "finite"),
        ({"tolerance": {"min": 0.0, "max": math.nan}}, "finite"),
        ({"tolerance": {"abs": True}}, "finite"),
        ({"tolerance": 0.1}, "not rel"),
        ({"expected": "x", "tolerance": {"rel": 0.1}}, "finite number expected"),
    ],
)
def test_malformed_expectations_are_refused(tmp_path, change, match):
    with pytest.raises(status.StatusError, match=match):
        status.load_expected(_expected(tmp_path, [{**HEAD, **change}]))
    with pytest.raises(status.StatusError, match="repeated"):
        status.load_expected(_expected(tmp_path, [HEAD, HEAD]))
    with pytest.raises(status.StatusError, match="verdict"):
        status.load_expected(_expected(tmp_path, [HEAD], {"x": "fine"}))


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("headlines: null\nclaims: {}\n", "'headlines' is a list"),
        ("headlines: []\nclaims: [a, b]\n", "'claims' maps"),
        ("headlines: [just a string]\nclaims: {}\n", "a headline is a mapping"),
        ("- just a list\n", "two keys"),
    ],
)
def test_malformed_expectation_files_are_refused_not_a_traceback(tmp_path, text, match):
    path = tmp_path / "e.yaml"
    path.write_text(text)
    with pytest.raises(status.StatusError, match=match):
        status.load_expected(path)


def test_malformed_claims_are_refused(tmp_path):
    path = tmp_path / "claims.yaml"
    for text, match in [("claims: {a: 1}\n", "holding a list"), ("- x\n", "holding a list"),
                        (yaml.safe_dump({"claims": [{"id": "a"}]}), "has the keys"),
                        (yaml.safe_dump({"claims": [CLAIM, CLAIM]}), "repeated"),
                        (yaml.safe_dump({"claims": [{**CLAIM, "source": "x.json"}]}), "write it as"),
                        (yaml.safe_dump({"claims": [{**CLAIM, "kind": "theorem"}]}), "kind 'theorem'")]:
        path.write_text(text)
        with pytest.raises(status.StatusError, match=match):
            status.load_claims(path)


def _entry(call, ctrl_call=None, inputs=()):
    ctrl = cl.NO_CONTROL if ctrl_call is None else cl.control("the condition removed", {"x": 1}, ctrl_call)
    return cl.entry({"value": 0.5}, {"scene.thresholds.t": 0.1}, call, ctrl, inputs)


def _write_entries(results, when="2026-01-01T00:00:10+00:00", **entries):
    write_json(results / "scene/entries.json", {"claims": entries}, {"created_utc": when})


def test_claims_read_the_call_thresholds_and_control_from_the_entries(tmp_path, results):
    defs = [CLAIM, {**CLAIM, "id": "c2", "source": "scene/entries.json#claims.c2"},
            {**CLAIM, "id": "c3", "source": ["scene/entries.json#claims.c1", "scene/entries.json#claims.c3"]},
            {**CLAIM, "id": "c4", "source": "scene/entries.json#claims.nowhere"}]
    _write_entries(results, c1=_entry(cl.REPRODUCED, cl.NOT), c2=_entry(cl.REPRODUCED, cl.REPRODUCED),
                   c3=_entry(cl.NOT))
    rows = {r["id"]: r for r in status.claims(_files(results), defs)}
    assert rows["c1"]["verdict"] == cl.REPRODUCED
    assert rows["c1"]["thresholds"] == {"scene.thresholds.t": 0.1}
    assert rows["c1"]["control"]["differs"] is True
    assert rows["c2"]["control"]["differs"] is False  # the same call on the control: evidence of nothing
    assert rows["c3"]["verdict"] == cl.PARTLY  # one entry reproduced, one not
    assert rows["c4"]["verdict"] == cl.NOT
    assert "nowhere" in rows["c4"]["error"]
    out = status.run(_files(results), _expected(tmp_path, [HEAD], defs=defs), tmp_path / "claims.yaml",
                     tmp_path / "status.json", CI)
    summaries = {c["id"]: c["control_summary"] for c in out["claims"]}
    assert summaries["c1"] == "not reproduced: came out differently"
    assert "evidence of nothing" in summaries["c2"]
    assert summaries["c4"] == "none yet"
    assert out["counts"]["controls"] == 3
    assert out["counts"]["controls_differ"] == 2


@pytest.mark.parametrize(("call", "want", "verdict"), [
    (cl.REPRODUCED, cl.REPRODUCED, cl.REPRODUCED)])
def test_combine(call, want, verdict):
    assert status.combine([call, want]) == verdict
    assert status.combine([cl.NOT, cl.NOT]) == cl.NOT
    assert status.combine([cl.NOT, cl.PARTLY]) == cl.PARTLY


def test_headlines_report_a_missing_file_as_not_ok(tmp_path, results):
    missing = {"id": "m", "source": {"json": "nowhere.json", "path": ["x"]}, "expected": 1}
    heads = status.headlines(_files(results), status.load_expected(_expected(tmp_path, [HEAD, missing])))
    assert [h["ok"] for h in heads] == [True, False]
    assert "nowhere.json" in heads[1]["error"]
    # the library reads only the files it is given
    with pytest.raises(status.StatusError, match="not given"):
        status.run({}, _expected(tmp_path, [HEAD]), tmp_path / "claims.yaml", tmp_path / "status.json", CI)


def _page(tmp_path, results, exp, params=CI):
    out = tmp_path / "status.json"
    defs = status.load_claims(exp.with_name("claims.yaml"))
    files = {name: results / name for name in status.files_read(status.load_expected(exp), defs)}
    return out, status.run(files, exp, exp.with_name("claims.yaml"), out, params)


def test_check_exit_codes(tmp_path, results, capsys):
    exp = _expected(tmp_path, [HEAD])
    _write_entries(results, c1=_entry(cl.NOT))
    out, data = _page(tmp_path, results, exp)
    assert [c["verdict"] for c in data["claims"]] == [cl.NOT]
    assert status.check(out, exp, results) == 0
    # a headline that drifts after the status page was written: stale page and drift
    write_json(results / "scene/checks.json", {"a": {"b": 0.5}}, {})
    assert status.check(out, exp, results) == 1
    assert "stale" in capsys.readouterr().out
    write_json(results / "scene/checks.json", {"a": {"b": 0.25}}, {})
    # a headline missing from the status page
    page = json.loads(out.read_text())
    page["headlines"] = []
    out.write_text(json.dumps(page))
    assert status.check(out, exp, results) == 1
    assert "missing from the status page" in capsys.readouterr().out
    # a claim below its expected verdict
    _page(tmp_path, results, exp)
    high = _expected(tmp_path, [HEAD], {"c1": status.REPRODUCED})
    assert status.check(out, high, results) == 1
    assert "below the expected" in capsys.readouterr().out
    # a claim with no expectation
    partial = _expected(tmp_path, [HEAD], {})
    assert status.check(out, partial, results) == 1
    exp = _expected(tmp_path, [HEAD])
    # unreadable files
    assert status.check(tmp_path / "none.json", exp, results) == 2
    (tmp_path / "bad.yaml").write_text("- just a list\n")
    assert status.check(out, tmp_path / "bad.yaml", results, tmp_path / "claims.yaml") == 2
    (tmp_path / "broken.yaml").write_text("# a comment\n  key: value\nclaims: x\n")
    assert status.check(out, tmp_path / "broken.yaml", results, tmp_path / "claims.yaml") == 2


@pytest.mark.parametrize(
    "breakage",
    ["status []", "status headlines null", "status claims dict", "headlines null", "claims list",
     "string headline", "no results folder"],
)
def test_the_gate_says_2_for_what_it_cannot_read(tmp_path, results, capsys, breakage):
    """Each of these gave a traceback and exit 1."""
    exp = _expected(tmp_path, [HEAD])
    _write_entries(results, c1=_entry(cl.NOT))
    out, _ = _page(tmp_path, results, exp)
    page = json.loads(out.read_text())
    where = results
    if breakage == "status []":
        out.write_text("[]")
    elif breakage == "status headlines null":
        out.write_text(json.dumps({**page, "headlines": None}))
    elif breakage == "status claims dict":
        out.write_text(json.dumps({**page, "claims": {"c1": "reproduced"}}))
    elif breakage == "headlines null":
        exp.write_text("headlines: null\nclaims: {c1: not reproduced}\n")
    elif breakage == "claims list":
        exp.write_text(yaml.safe_dump({"headlines": [HEAD], "claims": ["c1"]}))
    elif breakage == "string headline":
        exp.write_text(yaml.safe_dump({"headlines": ["b"], "claims": {"c1": "not reproduced"}}))
    else:
        where = tmp_path / "no-results"
    assert status.check(out, exp, where) == 2
    assert "cannot check" in capsys.readouterr().out


def test_the_gate_applies_from_ci_up(tmp_path, results, capsys):
    """A draft run's coarse chains are not expected to meet the expectations: the gate says so
    (exit 2) instead of failing the headlines one by one."""
    exp = _expected(tmp_path, [HEAD])
    _write_entries(results, c1=_entry(cl.NOT))
    out, _ = _page(tmp_path, results, exp, {"fidelity": "draft"})
    assert status.check(out, exp, results) == 2
    assert "from ci up" in capsys.readouterr().out
    out, _ = _page(tmp_path, results, exp, {"fidelity": "publication"})
    assert status.check(out, exp, results) == 0


def test_a_gone_or_newer_input_and_a_missing_file_are_reported_by_name(tmp_path, results, capsys):
    exp = _expected(tmp_path, [HEAD])
    write_json(results / "scene/runs/N10.json", {"x": 1}, {"created_utc": "2026-01-01T00:00:00+00:00"})
    _write_entries(results, c1=_entry(cl.NOT, inputs=["runs/N10.json"]))
    out, data = _page(tmp_path, results, exp)
    assert data["freshness"] == []
    assert status.check(out, exp, results) == 0
    # the intermediate deleted (Snakemake does not remake it): said, not a failure
    (results / "scene/runs/N10.json").unlink()
    assert status.check(out, exp, results) == 0
    text = capsys.readouterr().out
    assert "scene/entries.json: input gone (runs/N10.json)" in text
    assert "--forcerun" in text
    _, data = _page(tmp_path, results, exp)
    assert [f["problem"] for f in data["freshness"]] == ["input gone"]
    # an input made after the file that was made from it: stale, a failure
    write_json(results / "scene/runs/N10.json", {"x": 2}, {"created_utc": "2026-01-01T00:00:11+00:00"})
    assert status.check(out, exp, results) == 1
    assert "scene/entries.json: stale (runs/N10.json)" in capsys.readouterr().out
    # a file the status reads that is gone
    (results / "scene/entries.json").unlink()
    assert status.check(out, exp, results) == 1
    assert "scene/entries.json: missing" in capsys.readouterr().out


def test_check_through_the_command_line(tmp_path, results):
    from replicate.cli import main

    exp = _expected(tmp_path, [HEAD])
    _write_entries(results, c1=_entry(cl.NOT))
    out, _ = _page(tmp_path, results, exp)
    args = ["check", "--status", str(out), "--expected", str(exp), "--results", str(results)]
    assert main(args) == 0
    assert main([*args, "--claims", str(tmp_path / "claims.yaml")]) == 0
    write_json(results / "scene/checks.json", {"a": {"b": math.pi}}, {})
    assert main(args) == 1


def test_an_identity_is_labelled_so_on_the_page(tmp_path, results):
    """A claim of kind identity keeps its verdict, labelled an identity verified numerically; the
    default kind is a reproduction, shown as its verdict alone."""
    defs = [CLAIM, {**CLAIM, "id": "c2", "source": "scene/entries.json#claims.c2", "kind": "identity"}]
    _write_entries(results, c1=_entry(cl.REPRODUCED, cl.NOT), c2=_entry(cl.REPRODUCED, cl.NOT))
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump({"claims": defs}))
    assert [c["kind"] for c in status.load_claims(path)] == ["reproduction", "identity"]
    out = status.run(_files(results), _expected(tmp_path, [HEAD], defs=defs), path, tmp_path / "status.json", CI)
    shown = {c["id"]: c["verdict_shown"] for c in out["claims"]}
    assert shown == {"c1": cl.REPRODUCED, "c2": "reproduced (identity)"}
    assert out["counts"]["identities"] == 1
