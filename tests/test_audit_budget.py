"""No audit check can hang the audit: each runs within a CPU budget, and one that spends it is an
``error`` record; the check whose cost followed Python's hash seed takes one route under every seed."""

import contextlib
import multiprocessing
import signal
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from replicate.symbolic import audit as A
from replicate.symbolic.checks import registry
from replicate.symbolic.checks.budget import OVER, over_budget


def _spin(seconds):
    """A check that spends ``seconds`` of CPU time, then holds; it catches every Exception."""

    def run(src):
        start = time.process_time()
        while time.process_time() - start < seconds:
            with contextlib.suppress(Exception):  # a check's own handler must not swallow the stop
                for _ in range(100):  # nearly all the time inside the handler's reach
                    sum(i * i for i in range(1000))
        return registry.Outcome("holds", "0", "", "spun")

    return run


@pytest.fixture
def slow(monkeypatch):
    """Two registered checks: 'prose:test_slow' spends 8 s of CPU, 'prose:test_quick' 0.4 s."""
    for label, seconds in (("prose:test_slow", 8.0), ("prose:test_quick", 0.4)):
        monkeypatch.setitem(registry.CHECKS, label,
                            registry.Check(label, "derived", (), "", "governing", func=_spin(seconds)))


def test_a_check_over_its_budget_is_stopped_and_is_an_error_record(paper, slow):
    before = signal.getsignal(signal.SIGPROF)
    start = time.process_time()
    recs = {r.label: r for r in A.run_audit(paper, ["prose:test_slow", "prose:test_quick"], budget=1.0)}
    assert time.process_time() - start < 4
    rec = recs["prose:test_slow"]
    assert rec.verdict == "error"
    assert rec.error.startswith(f"prose:test_slow: {OVER} 1 s of CPU time (stopped")
    assert over_budget(rec.error)
    assert 0.9 <= rec.cpu_seconds < 3.0  # the timer ticks coarser than process_time
    assert recs["prose:test_quick"].verdict == "holds"  # the next check keeps its verdict
    assert 0.2 <= recs["prose:test_quick"].cpu_seconds < 1.0
    assert signal.getsignal(signal.SIGPROF) is before  # the handler and the timer are given back
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)


def test_a_check_within_its_budget_keeps_its_verdict(paper, slow):
    (rec,) = A.run_audit(paper, ["prose:test_quick"], budget=5.0)
    assert (rec.verdict, rec.error) == ("holds", "")
    assert 0.2 <= rec.cpu_seconds < 1.0
    with pytest.raises(ValueError, match="budget must be positive, got 0"):
        A.run_audit(paper, ["prose:test_quick"], budget=0)


def test_outside_the_main_thread_a_check_is_judged_after_it_ends(paper, slow):
    """A thread cannot take a signal: the check runs to its end, and its CPU time decides."""
    with ThreadPoolExecutor(1) as pool:
        (over,) = pool.submit(A.run_audit, paper, ["prose:test_quick"], None, 0.1).result()
        (within,) = pool.submit(A.run_audit, paper, ["prose:test_quick"], None, 5.0).result()
    assert over.verdict == "error"
    assert f"{OVER} 0.1 s of CPU time (finished after it" in over.error
    assert within.verdict == "holds"


def _slow_in_worker(paper):
    (rec,) = A.run_audit(paper, ["prose:test_slow"], budget=0.5)
    return rec


def test_a_process_pool_worker_stops_a_check_at_its_budget(paper, slow):
    """The mutation study's workers run a task in their own main thread: the timer stops it."""
    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("fork")) as pool:
        rec = pool.submit(_slow_in_worker, paper).result(timeout=60)
    assert rec.verdict == "error"
    assert "(stopped" in rec.error
    assert rec.cpu_seconds < 2.0


def test_a_mutant_whose_check_runs_out_of_time_is_not_killed(paper, slow):
    from replicate.symbolic.mutations import _one

    row = _one((paper, "prose:test_slow", ["prose:test_slow"], "sign", "x = x", "typo", 0.3))
    assert (row["verdict"], row["killed"]) == ("over-budget", False)
    assert OVER in row["message"]


# -- the check whose cost followed the hash seed ---------------------------------------------------

@settings(max_examples=30, deadline=None)
@given(st.fractions(min_value=-9, max_value=9, max_denominator=9).filter(bool),
       st.fractions(min_value=-9, max_value=9, max_denominator=9))
def test_linear_root_is_exact_and_refuses_what_is_not_linear(a, b):
    from replicate.symbolic.checks.common import linear_root

    x, y = sp.symbols("x alpha", real=True)
    a, b = sp.Rational(a.numerator, a.denominator), sp.Rational(b.numerator, b.denominator)
    assert linear_root(a * x + b * sp.cos(y), x) == -b * sp.cos(y) / a
    assert linear_root(a * x**2 + b, x) is None
    assert linear_root((sp.sin(y) ** 2 + sp.cos(y) ** 2 - 1) * x + b, x) is None  # a coefficient that is 0


_ONE_CHECK = """
import json, sys
from sympy.core.cache import clear_cache
import sympy.core.random
from replicate.infra.paper import load_paper
from replicate.symbolic.audit import run_audit

paper = load_paper(sys.argv[1])
out = []
for k in (0, 1):  # sympy's factor draws random evaluation points: its own seed too
    clear_cache()
    sympy.core.random.seed(k)
    (rec,) = run_audit(paper, ["prose:prescribing_E_folded_only"], budget=20.0)
    out.append({f: getattr(rec, f) for f in ("verdict", "residual", "conditions", "method", "error", "cpu_seconds")})
print(json.dumps(out))
"""


def test_the_check_whose_cost_followed_the_hash_seed_takes_one_route(tmp_path):
    """prose:prescribing_E_folded_only solved compatibility_relation for E with sympy's solve, whose
    simplify of the root follows the hash seed and sympy's random state; it now finds the root by
    linearity and the exact reduction: the same record, in about a second, under any seed."""
    import json
    import os
    import subprocess
    import sys

    extract = Path(__file__).resolve().parents[1] / "paper" / "singh-hanna-pickup-and-impact.extract.tex"
    env = {**os.environ, "PYTHONHASHSEED": "4"}
    done = subprocess.run([sys.executable, "-c", _ONE_CHECK, str(extract)], env=env, capture_output=True,
                          text=True, timeout=300, check=True)
    records = json.loads(done.stdout)
    for rec in records:
        assert rec["cpu_seconds"] < 5.0, rec
        assert (rec["verdict"], rec["residual"], rec["conditions"], rec["error"]) == (
            "holds-if", "0", "{t} != 0 off the fold", "")
        assert rec["method"] == ("folded: the relation does not involve E; "
                                 "general kink: E = sdot*(sigma_m - sigma_p)*(cos(alpha_m - alpha_p) - 1)/2")
