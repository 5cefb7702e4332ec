"""Start-up cost of a workflow job: a task module loads only the libraries its job computes with.

Every job is a fresh Python process; scipy.optimize alone costs it about half a CPU-second, sympy
and scipy.integrate a third each, jsonschema a tenth.  Each module below is imported in a clean
interpreter and the heavy modules it must not load are looked up in ``sys.modules``.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from replicate.infra.result import Result

SRC = Path(__file__).resolve().parents[1] / "src"
SCIPY = ("scipy.optimize", "scipy.integrate", "scipy.linalg", "scipy.special", "scipy.stats")
SYMBOLIC = ("sympy", "mpmath")
EVERY = (*SCIPY, *SYMBOLIC, "jsonschema", "matplotlib")

#: module: the heavy modules importing it must not load
LIGHT = {
    "replicate.chain.engine": EVERY,
    "replicate.tasks.chain": EVERY,  # the hanging chain's study imports scipy's linalg and special itself
    "replicate.tasks.kernels": EVERY,
    "replicate.tasks.bubble": EVERY,
    "replicate.tasks.withdrawal_summary": EVERY,  # and the runs': moving_string's laws, not its sympy
    "replicate.tasks.lowering_threshold": EVERY,
    "replicate.tasks.vibration_sweep": EVERY,
    "replicate.tasks.taut_impact": EVERY,
    "replicate.infra.config": EVERY,  # jsonschema only where the config is validated
    "replicate.continuum.moving_string": EVERY,
    # the closed form needs scipy.special; solve_ivp is loaded by the ODE routes that call it
    "replicate.tasks.folded_chain": ("scipy.optimize", "scipy.integrate", "scipy.linalg", "sympy", "jsonschema"),
    # a release needs brentq (the folded start) and the closed form, not the ODE routes
    "replicate.tasks.folded_discrete": ("scipy.integrate", "sympy", "jsonschema", "matplotlib"),
}


def loaded(module: str, heavy) -> list[str]:
    """The modules of ``heavy`` in sys.modules after ``import module`` in a fresh interpreter."""
    code = f"import sys, json, {module}; print(json.dumps([m for m in {list(heavy)!r} if m in sys.modules]))"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(SRC), os.environ.get("PYTHONPATH", "")])}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("module", sorted(LIGHT))
def test_task_module_loads_no_heavy_library_it_does_not_use(module):
    assert loaded(module, LIGHT[module]) == []


def test_the_check_sees_a_heavy_import():
    """The control: a module that does import scipy.optimize is seen to."""
    assert loaded("replicate.continuum.steady_arch", ("scipy.optimize", "sympy")) == ["scipy.optimize"]


def test_result_reads_keys_as_attributes_and_pickles():
    import pickle

    import numpy as np

    r = Result(t=np.arange(20.0), success=True, message="reached t_end", steps=3)
    assert r.t is r["t"]
    assert r.steps == 3
    assert list(r.keys()) == ["t", "success", "message", "steps"]
    r.extra = 1.5
    assert r["extra"] == 1.5
    del r.extra
    assert "extra" not in r
    with pytest.raises(AttributeError, match="nothing"):
        _ = r.nothing
    with pytest.raises(KeyError):
        r["nothing"]
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is Result
    assert back.keys() == r.keys()
    assert np.array_equal(back.t, r.t)
    assert sorted(dir(r)) == sorted(r)
    # readable: message, success first, one key a line, a long array abbreviated
    lines = repr(r).splitlines()
    assert [ln.split(":")[0].strip() for ln in lines] == ["message", "success", "t", "steps"]
    assert "..." in repr(r)
    assert repr(Result()) == "Result()"


ONE_LINE = st.text(st.characters(blacklist_categories=("Cc", "Zl", "Zp")), max_size=5)  # no line break


@given(st.dictionaries(st.from_regex(r"[a-z][a-z0-9_]{0,11}", fullmatch=True),
                       st.one_of(st.integers(), st.floats(allow_nan=False), ONE_LINE, st.booleans())))
def test_result_is_the_dict_it_was_given(d):
    import pickle

    r = Result(d)
    assert r == d
    assert list(r.keys()) == list(d)
    for k, v in d.items():
        assert getattr(r, k) == v
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is Result
    assert back == d
    assert len(repr(r).splitlines()) == max(len(d), 1)  # one key a line
