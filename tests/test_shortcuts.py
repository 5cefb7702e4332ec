"""The shortcuts that make the workflow and the tests cheaper give the answers of the long way:
the mutation study's test of a varying ratio, the cached import closures of the rules, and the
kernels compiled once before the chain jobs."""

import json

import sympy as sp

from replicate.infra.dependencies import closure
from replicate.symbolic.checks.common import _ratio_varies, proportional
from replicate.symbolic.shock import READABLE

s, t = sp.symbols("s t", real=True)
mu = sp.Symbol("mu", positive=True)
X = sp.Function("X")(s, t)


def test_a_ratio_of_fields_that_varies_is_seen_to_vary_and_a_constant_one_is_not():
    assert _ratio_varies(X.diff(s) * X, X.diff(t))
    assert _ratio_varies(sp.sin(t) + mu, mu)
    assert not _ratio_varies(mu * X.diff(s), -X.diff(s))  # -mu: a constant, mu being a positive parameter
    assert not _ratio_varies(3 * mu * X.diff(s) ** 2, mu * X.diff(s) ** 2)
    assert not _ratio_varies(2 * (sp.sin(t) ** 2 + sp.cos(t) ** 2) * X, X)  # a constant, written otherwise
    assert not _ratio_varies(X, sp.Integer(0))  # no value: left to simplify


def test_proportional_gives_the_same_verdict_with_and_without_the_shortcut():
    sdot = sp.Symbol("sdot", real=True)  # of unknown sign: no constant of proportionality
    cases = [(X.diff(s) * X, X.diff(t)), (2 * mu * X.diff(t), mu * X.diff(t)), (mu * X.diff(s), -X.diff(s)),
             (sdot * X.diff(s), X.diff(s))]
    for num, den in cases:
        long = proportional(num, den, "m", "c").verdict
        token = READABLE.set(False)
        try:
            short = proportional(num, den, "m", "c").verdict
        finally:
            READABLE.reset(token)
        assert short == long, (num, den)
    assert [proportional(n, d, "m", "c").verdict for n, d in cases] == ["fails", "holds-if", "holds-if", "fails"]


def test_a_closure_follows_an_edit_of_a_module_it_has_read_before(tmp_path):
    pkg = tmp_path / "replicate"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from . import b\n")
    (pkg / "b.py").write_text("")
    (pkg / "c.py").write_text("")
    script = tmp_path / "script.py"
    script.write_text("import replicate.a\n")
    assert closure(script, pkg) == sorted(str(pkg / n) for n in ("__init__.py", "a.py", "b.py"))
    (pkg / "b.py").write_text("from replicate import c  # now b reads c\n")
    assert str(pkg / "c.py") in closure(script, pkg)


def test_the_kernels_task_steps_each_method(tmp_path):
    from replicate.tasks.kernels import METHODS, compile_kernels

    data = compile_kernels(tmp_path / "kernels.json")
    written = json.loads((tmp_path / "kernels.json").read_text())
    assert set(data["seconds"]) == set(METHODS) == set(written["seconds"]) == {"rattle", "moreau"}
    assert all(v > 0 for v in written["seconds"].values())
    assert "provenance" in written
