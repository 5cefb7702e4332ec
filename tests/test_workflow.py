"""The DAG: a dry run of rule all, the SLURM profile and lint; and, on a whole run that has just
finished (``.ci/run`` makes one at ci fidelity and names it in REPLICATE_RUN), its logs, its
provenance, its book, and what an edit reruns."""

import json
import os
import re
import subprocess
from html import unescape
from pathlib import Path

import pytest

from replicate.reporting.status import VERDICTS, load_expected
from replicate.symbolic.audit import CHECKS
from snakemake_forks import FORKS

ROOT = Path(__file__).resolve().parents[1]
RULES = {
    "chain_kernels",
    "chain_pickup",
    "bubble_run",
    "bubble_summary",
    "bubble_figures",
    "bubble_withdrawal_run",
    "bubble_withdrawal_summary",
    "bubble_withdrawal_figures",
    "lowering_threshold_run",
    "lowering_threshold_summary",
    "lowering_threshold_figures",
    "vibration_sweep",
    "vibration_sweep_figures",
    "taut_impact",
    "impact_summary",
    "impact_figures",
    "audit",
    "audit_mutations",
    "folded_chain_solve",
    "folded_chain_summary",
    "folded_chain_pareto",
    "folded_chain_benchmark",
    "folded_chain_figures",
    "peeling",
    "peeling_figures",
    "admissibility",
    "admissibility_figures",
    "chain_hanging",
    "chain_falling",
    "chain_energy",
    "chain_heap",
    "chain_validation",
    "chain_benchmark",
    "chain_figures",
    "folded_discrete_run",
    "folded_discrete_summary",
    "folded_discrete_figures",
    "moving_string",
    "peers_benchmark",
    "peers_figures",
    "status",
    "book",
    "all",
}

pytestmark = pytest.mark.workflow


def snakemake(*args, cwd=ROOT, check=True):
    out = FORKS.run(args, cwd)
    if check and out.returncode != 0:
        raise AssertionError(
            f"snakemake {' '.join(args)} failed:\n{out.stdout[-4000:]}\n{out.stderr[-4000:]}"
        )
    return out.stdout + out.stderr


def job_counts(text):
    block = text.split("Job stats:")[1].split("total")[0]
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s*$", block, re.M)}


def checked(run):
    if run.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(run.args[3:])} failed:\n{run.stdout[-4000:]}\n{run.stderr[-4000:]}")
    return run.stdout + run.stderr


@pytest.mark.snakemake("-n", "--forceall", "--cores", "2")
def test_dry_run_of_rule_all_is_complete(snakemake_run):
    counts = job_counts(checked(snakemake_run))
    assert set(counts) == RULES
    assert counts["folded_chain_solve"] == 5


@pytest.mark.snakemake("-n", "--forceall", "--profile", "workflow/profiles/slurm")
def test_slurm_profile_dry_run(snakemake_run):
    assert set(job_counts(checked(snakemake_run))) == RULES


@pytest.mark.snakemake("--lint")
def test_lint_is_clean(snakemake_run):
    # The one lint left asks for a conda environment or container per rule: the project's
    # software is the pinned virtual environment of the README (make install), not conda.
    text = snakemake_run.stdout + snakemake_run.stderr
    lints = set(re.findall(r"^\s+\* (.+?):?$", text, re.M))
    assert lints <= {"Specify a conda environment or container for each rule."}, lints


# the tests that dry-run the finished run after an edit (one edits a module in it for a while):
# one after another, on one worker (pyproject.toml: --dist loadgroup)
FINISHED_RUN_EDITS = pytest.mark.xdist_group("finished-run-edits")


@pytest.fixture(scope="module")
def scratch(finished_run):
    """The project folder of the finished run (a clone in CI: the tests below edit nothing in it
    for good, not even a file's time)."""
    return finished_run[0]


@pytest.fixture(scope="module")
def fidelity(finished_run):
    return finished_run[1]


def test_every_rule_logged(scratch):
    logs = {p.relative_to(scratch / "logs").as_posix() for p in (scratch / "logs").rglob("*.log")}
    assert {"symbolic/audit.log", "folded_chain/summary.log", "book/book.log"} <= logs


def test_results_carry_provenance(scratch, fidelity):
    audit = json.loads((scratch / "results/symbolic/audit.json").read_text())
    prov = audit["provenance"]
    assert {"config", "versions", "git_commit", "wall_time_s"} <= set(prov)
    head = (scratch / "results/folded_chain/summary.csv").read_text().splitlines()[:2]
    assert head[0].startswith("# units: ")
    assert head[1].startswith("# provenance: ")
    assert f'"fidelity": "{fidelity}"' in head[1]


def page_text_of(html):
    return " ".join(unescape(re.sub(r"<[^>]+>", " ", html)).replace("\xa0", " ").split())


def _plain(text):
    """Text as typed: Sphinx renders ' and " as typographic quotes, and $x$ as \\(x\\) for MathJax."""
    text = re.sub(r"\$([^$]+)\$", r"\\(\1\\)", text)
    for typographic, typed in (("\u2019", "'"), ("\u2018", "'"), ("\u201c", '"'), ("\u201d", '"')):
        text = text.replace(typographic, typed)
    text = " ".join(text.split())
    return re.sub(r"(?<!\\)\( ", "(", re.sub(r" ([.,;:)])", r"\1", text))  # the page's spaces around a formula


def page_text(path):
    return page_text_of(path.read_text())


def test_book_shows_the_audit_table_and_status(scratch):
    html = (scratch / "results/book/html/audit.html").read_text()
    text = page_text(scratch / "results/book/html/audit.html")
    for label in CHECKS:
        assert label in text, label
    # the status page, claim by claim: each row shows the verdict that status.json records, and
    # that verdict is no lower than the one the project expects
    page = (scratch / "results/book/html/status.html").read_text()
    rows = [
        [page_text_of(cell) for cell in re.findall(r"<td[^>]*>(.*?)</td>", row, re.S)]
        for row in re.findall(r"<tr[^>]*>(.*?)</tr>", page, re.S)
    ]
    data = json.loads((scratch / "results/status/status.json").read_text())
    expected = load_expected(scratch / "config/expected_results.yaml")["claims"]
    for claim in data["claims"]:
        shown = [r for r in rows if len(r) == 5 and _plain(r[2]) == _plain(claim["claim"])]
        assert len(shown) == 1, claim["id"]
        assert shown[0][1] == claim["verdict_shown"], claim["id"]
        assert VERDICTS.index(claim["verdict"]) >= VERDICTS.index(expected[claim["id"]]), claim["id"]
    appb = (scratch / "results/book/html/appB_folded_chain.html").read_text()
    assert "pareto.png" in appb
    # the caption names the rule that drew the figure, from the metadata it wrote beside it
    assert "Drawn by the rule folded_chain_figures from" in page_text(
        scratch / "results/book/html/appB_folded_chain.html"
    )
    # MathJax is served from the book itself
    assert "_static/mathjax/tex-chtml.js" in html
    assert not re.search(r'<script[^>]+src="https?://', html)


@FINISHED_RUN_EDITS
def test_changing_one_scene_reruns_that_scene_and_the_book_only(scratch, fidelity, tmp_path):
    import yaml

    cfg = yaml.safe_load((scratch / "config/config.yaml").read_text())
    cfg["folded_chain"]["length"] = 2.5
    cfg["fidelity"] = fidelity
    path = tmp_path / "changed.yaml"
    path.write_text(yaml.safe_dump(cfg))
    assert "Nothing to be done" in snakemake(
        "-n", "--cores", "2", "--config", f"fidelity={fidelity}", cwd=scratch
    )
    counts = job_counts(snakemake("-n", "--cores", "2", "--configfile", str(path), cwd=scratch))
    assert not {"audit", "peeling", "admissibility", "chain_validation"} & set(counts)
    assert {"folded_chain_solve", "folded_chain_summary", "book", "status"} <= set(counts)


def _touch_counts(scratch, fidelity, module):
    path = scratch / "src/replicate" / module
    original, stat = path.read_text(), path.stat()
    try:
        path.write_text(original + "\n")  # a change to the code, not to its meaning
        return job_counts(snakemake("-n", "--cores", "2", "--config", f"fidelity={fidelity}", "--rerun-triggers",
                                    "mtime", cwd=scratch))
    finally:
        path.write_text(original)
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))  # nothing to rerun afterwards


@FINISHED_RUN_EDITS
def test_editing_a_module_reruns_exactly_the_rules_that_import_it(scratch, fidelity):
    peel = set(_touch_counts(scratch, fidelity, "continuum/peeling.py"))
    assert peel == {"peeling", "peeling_figures", "status", "book", "all"}
    everything = set(_touch_counts(scratch, fidelity, "infra/provenance.py"))
    assert {"audit", "folded_chain_solve", "peeling", "admissibility", "chain_hanging", "status", "book"} <= everything
    assert "Nothing to be done" in snakemake("-n", "--cores", "2", "--config", f"fidelity={fidelity}",
                                             "--rerun-triggers", "mtime", cwd=scratch)


def test_a_mistyped_paper_is_an_error_when_results_exist(scratch, fidelity):
    out = FORKS.run(["-n", "--cores", "1", "--config", f"fidelity={fidelity}", "paper=missing.tex"], scratch)
    assert out.returncode != 0
    assert "config key 'paper' = 'missing.tex' is not allowed: no such file" in out.stdout + out.stderr
    assert "Nothing to be done" not in out.stdout + out.stderr


@pytest.mark.parametrize("cores", ["0", "-1", "two", ""])
def test_make_refuses_a_number_of_cores_below_one(cores):
    # snakemake --cores 0 would wait forever at "Select jobs to execute"
    out = subprocess.run(["make", "-s", "cores", f"CORES={cores}"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 2
    assert f"CORES={cores}: give a whole number of cores of at least 1" in out.stderr
    assert subprocess.run(["make", "-s", "cores", "CORES=2"], cwd=ROOT, capture_output=True).returncode == 0


FOLDED_CHAIN_TARGETS = ("results/folded_chain/summary.csv", "results/folded_chain/pareto_choice.json",
                        "results/benchmarks/folded_chain.json")


@FINISHED_RUN_EDITS
def test_adding_one_f_value_reruns_that_solve_and_the_summaries_only(scratch, fidelity, tmp_path):
    """On the finished run, a dry run with one more f value: one new solve and the summary, no
    other solve, neither the routes' study nor the benchmark (each job is given what it reads:
    config.job_params); a change of one preset's tolerance reruns the routes' study alone."""
    import yaml

    f_values = yaml.safe_load((scratch / "config/config.yaml").read_text())["folded_chain"]["f_values"]
    more = tmp_path / "more_f.yaml"
    more.write_text(yaml.safe_dump({"folded_chain": {"f_values": sorted([*f_values, 0.1])}}))
    counts = job_counts(snakemake("-n", "--cores", "2", "--configfile", str(more), "--config", f"fidelity={fidelity}",
                                  "--", *FOLDED_CHAIN_TARGETS, cwd=scratch))
    assert counts == {"folded_chain_solve": 1, "folded_chain_summary": 1}
    tolerance = tmp_path / "tolerance.yaml"
    tolerance.write_text(yaml.safe_dump({"fidelities": {fidelity: {"folded_chain": {"tolerance": 2e-6}}}}))
    counts = job_counts(snakemake("-n", "--cores", "2", "--configfile", str(tolerance), "--config",
                                  f"fidelity={fidelity}", "--", *FOLDED_CHAIN_TARGETS, cwd=scratch))
    assert counts == {"folded_chain_pareto": 1}
