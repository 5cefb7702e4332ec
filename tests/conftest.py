from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAPER = (ROOT / ".." / "shared" / "paper" / "singh-hanna-pickup-and-impact.tex").resolve()


@pytest.fixture(scope="session")
def paper_path():
    if not PAPER.is_file():
        pytest.fail(f"the paper's source is expected at {PAPER}")
    return PAPER


@pytest.fixture(scope="session")
def equations(paper_path):
    from replicate.paper import load_equations

    return load_equations(paper_path)


@pytest.fixture(scope="session")
def audit(equations):
    from replicate.symbolic.audit import run_audit

    return {r.label: r for r in run_audit(equations)}
