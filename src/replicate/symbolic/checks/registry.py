"""The audit's registry: one check per labelled equation of the paper (by its ``\\label``) or
prose relation (``prose:...``), and the verdicts they return.

A verdict is

``holds``       the printed relation, parsed from the paper, holds in the model derived for it;
``holds-if``    it holds under the extra conditions given (never silently assumed);
``fails``       it does not hold as printed; ``conditions`` says when it does;
``definition``  a definition, constitutive prescription or posited law: nothing to check.

A check reads the paper's formula through a :class:`Source`, so that a typo in the paper (or a
mutation planted in a copy) reaches the verdict.
"""

from __future__ import annotations

import inspect
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import sympy as sp

from ...paper import Paper
from ..evaluate import Model, Relation, formula
from ..shock import is_zero, simplify_residual

HALF = sp.Rational(1, 2)
VERDICTS = ("holds", "holds-if", "fails", "definition")
KINDS = ("definition", "derived", "assumption", "inequality")
# who states the relation: the paper, or this replication (a derivation of its own)
ORIGINS = ("paper", "replication")


class AuditError(RuntimeError):
    """A check could not reach a verdict (a model that cannot be built, an unknown label)."""


@dataclass
class Outcome:
    verdict: str
    residual: str = "0"
    conditions: str = ""
    method: str = ""


@dataclass
class Record:
    label: str
    kind: str
    verdict: str
    conditions: str
    residual: str
    derived_from: list[str]
    statement: str
    method: str
    origin: str = "paper"
    number: str = ""
    section: str = ""
    latex: str = ""
    reads: list[str] = field(default_factory=list)  # the formulas of the paper its check read
    seconds: float = 0.0

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass
class Check:
    label: str
    kind: str
    derived_from: tuple[str, ...]
    statement: str
    section: str
    origin: str = "paper"
    func: Callable | None = field(default=None, repr=False)
    posited: bool = False  # a definition or posited law: nothing to derive

    def run(self, source: Source) -> Outcome:
        return self.func(source)


CHECKS: dict[str, Check] = {}


def check(label: str, kind: str, derived_from=(), statement: str = "", *, section: str = "",
          origin: str = "paper"):
    """Register the check of one equation (by its \\label) or prose relation (``prose:``)."""
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r}")
    if origin not in ORIGINS:
        raise ValueError(f"unknown origin {origin!r}")

    def register(func):
        sec = section or inspect.getmodule(func).SECTION
        CHECKS[label] = Check(label, kind, tuple(derived_from), statement, sec, origin, func)
        return func

    return register


def definition(label: str, kind: str, statement: str, derived_from=(), *, section: str):
    def posited(_source):
        return Outcome("definition", residual="", method="posited by the paper")

    CHECKS[label] = Check(label, kind, tuple(derived_from), statement, section, "paper", posited, posited=True)


def equality(label: str, derived_from, statement: str, model: Callable, method: str, conditions: str = "",
             *, section: str) -> None:
    """Register a check that the printed formula of ``label`` is an equality that holds in
    ``model(source)``: the common case, one line per equation."""

    def run(src):
        return equalities_hold(src.relations(label, model(src)), method, conditions)

    run.__name__ = run.__qualname__ = "check_" + label.replace("prose:", "prose_").replace(" ", "_")
    check(label, "derived", derived_from, statement, section=section)(run)


class Source:
    """The paper's formulas as the checks read them; ``overrides`` replaces some (a mutation)."""

    def __init__(self, paper: Paper, overrides: dict[str, str] | None = None):
        self.paper = paper
        self.overrides = dict(overrides or {})
        self.read: set[str] = set()  # the labels read since the last reset

    def latex(self, label: str) -> str:
        self.read.add(label)
        if label in self.overrides:
            return self.overrides[label]
        if label.startswith("prose:"):
            return self.paper.formula(label)
        return self.paper.equation(label).latex

    def lead(self, label: str) -> str:
        return "" if label.startswith("prose:") else self.paper.equation(label).lead

    def relations(self, label: str, model: Model) -> list[Relation]:
        """The formula of ``label``, parsed and evaluated in ``model``."""
        return formula(self.latex(label), model, label, self.lead(label))


def _fmt(expr) -> str:
    if isinstance(expr, sp.MatrixBase):
        return str(list(expr)) if not is_zero(expr) else "0"
    return str(expr)


def _verdict(residual, method: str, conditions: str = "", expected_zero=True) -> Outcome:
    """'holds' (or 'holds-if' when conditions are given) if the residual is zero, else 'fails'."""
    residual = simplify_residual(residual)
    if is_zero(residual) == expected_zero:
        return Outcome("holds-if" if conditions else "holds", _fmt(residual), conditions, method)
    return Outcome("fails", _fmt(residual), conditions or "not established", method)


def _all_hold(*outcomes: Outcome) -> Outcome:
    """Combine several sub-checks of one relation."""
    bad = [o for o in outcomes if o.verdict == "fails"]
    if bad:
        return bad[0]
    conds = "; ".join(dict.fromkeys(o.conditions for o in outcomes if o.conditions))
    method = "; ".join(dict.fromkeys(o.method for o in outcomes if o.method))
    return Outcome("holds-if" if conds else "holds", "0", conds, method)


def _verdict_with(outcome: Outcome, conditions: str) -> Outcome:
    if outcome.verdict == "fails":
        return outcome
    return Outcome("holds-if", outcome.residual, conditions, outcome.method)


def equalities_hold(relations: list[Relation], method: str, conditions: str = "",
                    transform=None) -> Outcome:
    """Every relation is an equality whose two sides agree in the model."""
    outs = []
    for r in relations:
        if r.op != "=":
            return Outcome("fails", f"relation {r.op!r}", "the paper's relation is not an equality", method)
        res = r.residual if transform is None else transform(r.residual)
        outs.append(_verdict(res, method, conditions))
    return _all_hold(*outs)


def run_checks(paper: Paper, labels=None, overrides: dict[str, str] | None = None) -> list[Record]:
    """Run the checks of ``labels`` (all, by default) on ``paper`` with optional replaced formulas."""
    source = Source(paper, overrides)
    by_label = {e.label: e for e in paper.equations}
    missing = [e.label for e in paper.equations if e.label not in CHECKS]
    if missing:
        raise AuditError(f"no audit check for the paper's equation labels: {missing}")
    order = [e.label for e in paper.equations] + [k for k in CHECKS if k not in by_label]
    if labels is not None:
        unknown = set(labels) - set(CHECKS)
        if unknown:
            raise AuditError(f"no audit check for {sorted(unknown)}")
        order = [k for k in order if k in set(labels)]
    records = []
    for label in order:
        c = CHECKS[label]
        start = time.perf_counter()
        source.read = set()
        out = c.run(source)
        reads = sorted(source.read)
        if out.verdict not in VERDICTS:
            raise AuditError(f"{label}: bad verdict {out.verdict!r}")
        eq = by_label.get(label)
        latex = source.latex(label) if (eq or label in paper.prose or label in source.overrides) else ""
        records.append(
            Record(
                label=label,
                kind=c.kind,
                verdict=out.verdict,
                conditions=out.conditions,
                residual=out.residual,
                derived_from=list(c.derived_from),
                statement=c.statement,
                method=out.method,
                origin=c.origin,
                number=eq.number if eq else "",
                section=eq.section if eq else c.section,
                latex=latex,
                reads=reads,
                seconds=time.perf_counter() - start,
            )
        )
    return records
