import hashlib
import multiprocessing
import os
import pickle
import shutil
import sys
import tempfile
import time
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXTRACT = ROOT / "paper" / "singh-hanna-pickup-and-impact.extract.tex"
# The full LaTeX source, when the machine has it (CI sets this beside a copy of the paper).
FULL_SOURCE_ENV = "REPLICATE_PAPER_SOURCE"
# A project folder in which the whole workflow has just run (CI sets it after `make replicate`),
# and the fidelity it ran at: the workflow's own tests read that run instead of making another.
RUN_ENV, RUN_FIDELITY_ENV = "REPLICATE_RUN", "REPLICATE_RUN_FIDELITY"

_AUDIT, _SNAKEMAKE, _SHARED = pytest.StashKey(), pytest.StashKey(), pytest.StashKey()
# With pytest-xdist (``-n 2``), each worker collects every test but runs only some: one worker
# computes the audit and another runs the snakemake commands, and each result is handed to the
# workers whose tests read it through a file in a folder the controller makes (SHARED).
SHARED = "replicate_shared"
WAIT_S = 1200  # how long a worker waits for a result another worker computes


def _worker(config):
    """(index, count) of this xdist worker, or None outside xdist."""
    info = getattr(config, "workerinput", None)
    if info is None or SHARED not in info:
        return None
    return int(info["workerid"].removeprefix("gw")), int(info["workercount"])


def pytest_configure(config):
    if getattr(config, "workerinput", None) is None and config.pluginmanager.hasplugin("xdist") \
            and config.getoption("numprocesses", None):
        config.stash[_SHARED] = Path(tempfile.mkdtemp(prefix="replicate-tests-"))


@pytest.hookimpl(optionalhook=True)
def pytest_configure_node(node):
    """(xdist, in the controller) The folder through which the workers share the slow results."""
    node.workerinput[SHARED] = str(node.config.stash[_SHARED])


class _Handed:
    """A result that another worker computes and writes to ``path`` (a pickled (ok, value))."""

    def __init__(self, path: Path):
        self.path = path

    def ready(self):
        return self.path.is_file()

    def get(self):
        deadline = time.monotonic() + WAIT_S
        while not self.path.is_file():
            if time.monotonic() > deadline:
                raise TimeoutError(f"no other test worker wrote {self.path} in {WAIT_S} s")
            time.sleep(0.2)
        ok, value = pickle.loads(self.path.read_bytes())
        if not ok:
            raise value
        return value

    result = get


def _hand(path: Path, ok: bool, value):
    """Write a result for the other workers, whole or not at all (a rename)."""
    tmp = path.with_suffix(".part")
    tmp.write_bytes(pickle.dumps((ok, value)))
    tmp.replace(path)


def _command_file(shared: Path, command) -> Path:
    return Path(shared) / f"snakemake-{hashlib.sha1(repr(command).encode()).hexdigest()[:16]}.pickle"


@pytest.hookimpl(trylast=True)  # after -m and -k have deselected
def pytest_collection_modifyitems(session, config, items):
    """Slow reads start now, beside the tests: the snakemake commands of the tests marked
    ``snakemake`` (one after another, in a thread), and the whole audit in a second process
    (computed once per session; the tests that read it run last).  Under xdist the first
    worker computes the audit and the last runs the commands, for every worker."""
    worker = _worker(config)
    shared = Path(config.workerinput[SHARED]) if worker else None
    commands = {tuple(m.args) for item in items for m in item.iter_markers("snakemake")}
    if commands:
        if worker is None or worker[0] == worker[1] - 1:
            pool = ThreadPoolExecutor(1)
            runs = {c: pool.submit(_snakemake, c) for c in sorted(commands)}
            if worker is not None:
                for c, run in runs.items():
                    run.add_done_callback(lambda r, c=c: _hand(_command_file(shared, c), *_outcome(r)))
            config.stash[_SNAKEMAKE] = (pool, runs)
        else:
            config.stash[_SNAKEMAKE] = (None, {c: _Handed(_command_file(shared, c)) for c in commands})
    readers = [item for item in items if "audit" in getattr(item, "fixturenames", ())]
    if not readers:
        return
    items[:] = [item for item in items if item not in readers] + readers
    if worker is not None and worker[0] != 0:
        config.stash[_AUDIT] = (None, _Handed(shared / "audit.pickle"))
        return
    from replicate.infra.paper import load_paper
    from replicate.symbolic.audit import run_audit

    pool = multiprocessing.get_context("spawn").Pool(1)
    hand = {} if worker is None else {
        "callback": lambda records: _hand(shared / "audit.pickle", True, records),
        "error_callback": lambda exc: _hand(shared / "audit.pickle", False, exc),
    }
    config.stash[_AUDIT] = (pool, pool.apply_async(run_audit, (load_paper(EXTRACT),), **hand))


def _outcome(future):
    exc = future.exception()
    return (False, exc) if exc is not None else (True, future.result())


def _snakemake(args):
    from snakemake_forks import FORKS

    return FORKS.run(args, ROOT)


def pytest_unconfigure(config):
    shared = _worker(config) is not None  # other workers may still read what this one computes
    pool, pending = config.stash.get(_AUDIT, (None, None))
    if pool is not None:
        if shared:
            pending.wait()
            pool.close()
        else:
            pool.terminate()  # a session that read a few labels does not wait for the rest
        pool.join()
    threads, runs = config.stash.get(_SNAKEMAKE, (None, {}))
    if threads is not None:
        if not shared:
            for run in runs.values():
                run.cancel()
        threads.shutdown(wait=True)
    if "snakemake_forks" in sys.modules:
        sys.modules["snakemake_forks"].FORKS.close()
    folder = config.stash.get(_SHARED, None)
    if folder is not None:
        shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture
def snakemake_run(request):
    """The finished run (a CompletedProcess) of the command in the test's ``snakemake`` marker,
    ``python -m snakemake ARGS`` in the project's root, started at collection."""
    (marker,) = list(request.node.iter_markers("snakemake"))
    _, runs = request.config.stash[_SNAKEMAKE]
    return runs[tuple(marker.args)].result()


class AuditRecords(Mapping):
    """The audit's records by label.  Reading one label runs its check, unless the whole audit
    (``pending``, computed in another process) is ready; iterating takes the whole audit."""

    def __init__(self, paper, pending=None):
        self._paper, self._pending = paper, pending
        self._records, self._whole = {}, False

    def _all(self) -> dict:
        if not self._whole:
            from replicate.symbolic.audit import run_audit

            records = self._pending.get() if self._pending is not None else run_audit(self._paper)
            self._records, self._whole = {r.label: r for r in records}, True
        return self._records

    def __getitem__(self, label):
        if self._pending is not None and self._pending.ready():
            self._all()
        if label not in self._records and not self._whole:
            from replicate.symbolic.audit import CHECKS, run_audit

            if label not in CHECKS:
                raise KeyError(label)
            (self._records[label],) = run_audit(self._paper, [label])
        return self._records[label]

    def __contains__(self, label):
        return label in self._all()

    def __iter__(self):
        return iter(self._all())

    def __len__(self):
        return len(self._all())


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
    from replicate.infra.paper import load_paper

    return load_paper(paper_path)


@pytest.fixture(scope="session")
def equations(paper):
    return paper.equations


@pytest.fixture(scope="session")
def audit(request, paper):
    _, pending = request.config.stash.get(_AUDIT, (None, None))
    return AuditRecords(paper, pending)


@pytest.fixture(scope="session")
def finished_run():
    """(project folder, fidelity) of a whole workflow run that has just finished: `.ci/run` sets
    REPLICATE_RUN after `make replicate`; without it the tests of a run are skipped."""
    path = os.environ.get(RUN_ENV)
    if not path:
        pytest.skip(f"{RUN_ENV} does not name a project folder with a finished workflow run (.ci/run sets it)")
    root = Path(path).resolve()
    if not (root / "results" / "book" / "html" / "index.html").is_file():
        pytest.fail(f"{RUN_ENV}={root} holds no finished run (results/book/html/index.html is missing)")
    fidelity = os.environ.get(RUN_FIDELITY_ENV)
    if not fidelity:
        pytest.fail(f"{RUN_ENV} is set: set {RUN_FIDELITY_ENV} to the fidelity that run used")
    return root, fidelity
