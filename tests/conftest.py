import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXTRACT = ROOT / "paper" / "singh-hanna-pickup-and-impact.extract.tex"
# The full LaTeX source, when the machine has it (CI sets this beside a copy of the paper).
FULL_SOURCE_ENV = "REPLICATE_PAPER_SOURCE"


@pytest.fixture(scope="session")
def paper_path():
    return EXTRACT


@pytest.fixture(scope="session")
def full_source():
    path = os.environ.get(FULL_SOURCE_ENV)
    if not path:
        pytest.skip(f"{FULL_SOURCE_ENV} does not name the paper's full source")
    path = Path(path)
    if not path.is_file():
        pytest.fail(f"{FULL_SOURCE_ENV}={path} is not a file")
    return path


@pytest.fixture(scope="session")
def paper(paper_path):
    from replicate.paper import load_paper

    return load_paper(paper_path)


@pytest.fixture(scope="session")
def equations(paper):
    return paper.equations


@pytest.fixture(scope="session")
def audit(paper):
    from replicate.symbolic.audit import run_audit

    return {r.label: r for r in run_audit(paper)}
