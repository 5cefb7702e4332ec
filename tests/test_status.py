"""The status page and the CI gate: expectations, extraction, comparison, and the exit codes."""

import hashlib
import json
import math
from pathlib import Path

import pytest
import yaml

from replicate import status
from replicate.provenance import write_csv, write_json

ROOT = Path(__file__).resolve().parents[1]


def test_the_expectations_of_the_project_are_valid():
    data = status.load_expected(ROOT / "config/expected_results.yaml")
    assert {c.id for c in status.CLAIMS} == set(data["claims"])
    assert len(data["headlines"]) >= 28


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
        (float("inf"), 1.0, {"rel": 1.0}, False),
        (None, 1.0, {"abs": 1.0}, False),
        (True, 1.0, {"abs": 1.0}, False),
        ("3", 3.0, {"abs": 1.0}, False),
        (["a"], ["a"], None, True),
    ],
)
def test_compare(value, expected, tolerance, ok):
    assert status.compare(value, expected, tolerance) is ok


@pytest.fixture
def results(tmp_path):
    root = tmp_path / "results"
    write_json(root / "scene/checks.json", {"a": {"b": 0.25}, "flag": True}, {})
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
    assert status.extract(results, {"csv": "scene/table.csv", "column": "err", "where": {"f": 0.5}}) == 3e-14
    assert status.extract(results, {"csv": "scene/table.csv", "column": "err", "reduce": "max"}) == 3e-14
    with pytest.raises(status.StatusError, match="0 rows"):
        status.extract(results, {"csv": "scene/table.csv", "column": "err", "where": {"f": 0.7}})


def test_a_nan_in_a_reduced_column_is_an_error_not_skipped(results):
    results = _files(results)
    assert status.extract(results, {"csv": "scene/nan.csv", "column": "err", "where": {"f": 0.5}}) == 3e-14
    with pytest.raises(status.StatusError, match="finite"):
        status.extract(results, {"csv": "scene/nan.csv", "column": "err", "reduce": "max"})


def _expected(tmp_path, headlines, claims=None):
    claims = claims if claims is not None else {c.id: status.NOT for c in status.CLAIMS}
    path = tmp_path / "expected.yaml"
    path.write_text(yaml.safe_dump({"headlines": headlines, "claims": claims}))
    return path


HEAD = {"id": "b", "source": {"json": "scene/checks.json", "path": ["a", "b"]}, "expected": 0.25}


@pytest.mark.parametrize(
    ("change", "match"),
    [
        ({"tolerance": {"max": 1.0}}, "min \\+ max"),
        ({"tolerance": {"min": 2.0, "max": 1.0}}, "above max"),
        ({"tolerance": {"ulp": 1}}, "not rel"),
        ({"source": {"csv": "scene/table.csv", "column": "err"}}, "either"),
        ({"source": {"json": "scene/checks.json"}}, "json \\+ path"),
        ({"expected": None, "id": None}, "id"),
    ],
)
def test_malformed_expectations_are_refused(tmp_path, change, match):
    with pytest.raises(status.StatusError, match=match):
        status.load_expected(_expected(tmp_path, [{**HEAD, **change}]))
    with pytest.raises(status.StatusError, match="repeated"):
        status.load_expected(_expected(tmp_path, [HEAD, HEAD]))
    with pytest.raises(status.StatusError, match="verdict"):
        status.load_expected(_expected(tmp_path, [HEAD], {"x": "fine"}))


def test_headlines_report_a_missing_file_as_not_ok(tmp_path, results):
    missing = {"id": "m", "source": {"json": "nowhere.json", "path": ["x"]}, "expected": 1}
    heads = status.headlines(_files(results), status.load_expected(_expected(tmp_path, [HEAD, missing])))
    assert [h["ok"] for h in heads] == [True, False]
    assert "nowhere.json" in heads[1]["error"]
    # the library reads only the files it is given
    with pytest.raises(status.StatusError, match="not given"):
        status.run({}, _expected(tmp_path, [HEAD]), tmp_path / "status.json", {})


def test_check_exit_codes(tmp_path, results, capsys):
    exp = _expected(tmp_path, [HEAD])
    out = tmp_path / "status.json"
    files = {name: results / name for name in status.files_read(status.load_expected(exp))}
    data = status.run(files, exp, out, {})
    assert all(c["verdict"] == status.NOT for c in data["claims"])  # no scene results here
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
    status.run(files, exp, out, {})
    high = _expected(tmp_path, [HEAD], {c.id: status.REPRODUCED for c in status.CLAIMS})
    assert status.check(out, high, results) == 1
    assert "below the expected" in capsys.readouterr().out
    # a claim with no expectation
    partial = _expected(tmp_path, [HEAD], {})
    assert status.check(out, partial, results) == 1
    # unreadable files
    assert status.check(tmp_path / "none.json", exp, results) == 2
    (tmp_path / "bad.yaml").write_text("- just a list\n")
    assert status.check(out, tmp_path / "bad.yaml", results) == 2
    (tmp_path / "broken.yaml").write_text("# a comment\n  key: value\nclaims: x\n")
    assert status.check(out, tmp_path / "broken.yaml", results) == 2


def test_check_through_the_command_line(tmp_path, results):
    from replicate.cli import main

    exp = _expected(tmp_path, [HEAD])
    out = tmp_path / "status.json"
    status.run({name: results / name for name in status.files_read(status.load_expected(exp))}, exp, out, {})
    args = ["check", "--status", str(out), "--expected", str(exp), "--results", str(results)]
    assert main(args) == 0
    write_json(results / "scene/checks.json", {"a": {"b": math.pi}}, {})
    assert main(args) == 1
