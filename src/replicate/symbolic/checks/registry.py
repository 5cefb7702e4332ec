"""The audit's registry: one check per labelled equation of the paper (by its ``\\label``) or
prose relation (``prose:...``), and the verdicts they return.

A verdict is

``holds``       the printed relation, parsed from the paper, holds in the model derived for it;
``holds-if``    it holds under the extra conditions given (never silently assumed);
``fails``       it does not hold as printed; ``conditions`` says when it does;
``definition``  a definition, constitutive prescription or posited law: nothing to derive (a
                chain of equalities printed inside it is checked, link by link);
``error``       the check could not reach a verdict on the formula as printed (it reads a symbol
                its model lacks, or a construct the parser does not read): ``error`` names the
                label, the formula and the reason, and every other record keeps its own verdict;
                so is a check that spends more than its CPU budget (:mod:`.budget`), whose
                record says so.

A check reads the paper's formula through a :class:`Source`, so that a typo in the paper (or a
mutation planted in a copy) reaches the verdict.
"""

from __future__ import annotations

import inspect
import time
import zlib
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import sympy as sp
import sympy.core.random

from replicate.infra.paper import Paper

from ..evaluate import EvaluationError, FreeModel, Model, Relation, evaluate, value
from ..latex import LatexError, Statement, parse_statement
from ..shock import is_zero, simplify_residual
from .budget import CHECK_BUDGET_S, OverBudget, Spent, cpu_budget

HALF = sp.Rational(1, 2)
VERDICTS = ("holds", "holds-if", "fails", "definition", "error")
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
    unchecked: str = ""  # a posited formula that no check parses: what is not checked, and why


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
    seconds: float = 0.0  # wall time of its check
    cpu_seconds: float = 0.0  # CPU time of its check (its budget is in CPU time)
    error: str = ""  # verdict 'error': the label, the formula and why no verdict was reached
    read_by: list[str] = field(default_factory=list)  # the other records whose checks read its formula
    unchecked: str = ""  # nonempty when no formula of it is parsed and checked: what is not, and why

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
    """Register a definition, prescription or posited law: nothing to derive, but its formula is
    parsed, and a chain of equalities printed inside it (``a = b = c``: ``a = b`` is the
    definition) must hold link by link, its symbols free."""

    def posited(src):
        method = "posited by the paper"
        try:
            st = src.statement(label)
        except LatexError as exc:
            return Outcome("definition", "", "", method,
                           unchecked="no formula of it is checked: the parser does not read it "
                                     f"({str(exc).split(' (near')[0]})")
        if len(st.relations) < 2:
            return Outcome("definition", "", "", f"{method}; parsed")
        chain = Statement(st.members[1:], st.relations[1:])
        out = equalities_hold(evaluate(chain, FreeModel(label), src.lead(label)),
                              "the chain printed inside the definition, its symbols free")
        if out.verdict == "fails":
            return out
        return Outcome("definition", "", "", f"{method}; its further links hold ({out.method})")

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
    """The paper's formulas as the checks read them; ``overrides`` replaces some (a mutation).

    It records which formulas a check read, and which printed conditions (``\\text{if}``,
    ``\\text{for}``) it read through :meth:`condition`: a check that reads its own formula must
    read its condition too, or its record is an ``error``.
    """

    def __init__(self, paper: Paper, overrides: dict[str, str] | None = None):
        self.paper = paper
        self.overrides = dict(overrides or {})
        self.read: set[str] = set()  # the labels read since the last reset
        self.conditions_read: set[str] = set()

    def reset(self):
        self.read, self.conditions_read = set(), set()

    def latex(self, label: str) -> str:
        self.read.add(label)
        if label in self.overrides:
            return self.overrides[label]
        if label.startswith("prose:"):
            return self.paper.formula(label)
        return self.paper.equation(label).latex

    def lead(self, label: str) -> str:
        return "" if label.startswith("prose:") else self.paper.equation(label).lead

    def statement(self, label: str) -> Statement:
        return parse_statement(self.latex(label), label)

    def _evaluate(self, label: str, statement: Statement, model: Model, lead: str) -> list[Relation]:
        try:
            return evaluate(statement, model, lead)
        except EvaluationError as exc:
            raise EvaluationError(f"{label}: {exc}, in the formula {self.latex(label)!r}") from exc

    def relations(self, label: str, model: Model) -> list[Relation]:
        """The formula of ``label``, parsed and evaluated in ``model`` (its condition apart)."""
        return self._evaluate(label, self.statement(label), model, self.lead(label))

    def value(self, label: str, model: Model):
        """The printed expression of ``label`` (an expression, not a relation), in ``model``."""
        tex = self.latex(label)
        try:
            return value(tex, model, label)
        except EvaluationError as exc:
            raise EvaluationError(f"{label}: {exc}, in the formula {tex!r}") from exc

    def condition(self, label: str, model: Model) -> list[Relation] | None:
        """The printed condition of ``label`` (``\\text{if} ...``, ``\\text{for} ...``), evaluated
        in ``model``; None if the formula has none."""
        self.conditions_read.add(label)
        st = self.statement(label)
        return None if st.condition is None else self._evaluate(label, st.condition, model, "")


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


def _unread_condition(source: Source, label: str) -> str:
    """Why the record of ``label`` is an error if its check left its printed condition unread."""
    if label in source.conditions_read or label not in source.read:
        return ""
    try:
        st = source.statement(label)
    except LatexError:
        return ""
    if st.condition is None:
        return ""
    return f"{label}: the printed condition of {source.latex(label)!r} is read by no check"


def _run_one(c: Check, source: Source, budget: float | None = None) -> tuple[Outcome, str, float]:
    """The check's outcome, or an ``error`` outcome and its reason, and the CPU seconds it took;
    never an exception.  A check that spends more than ``budget`` CPU seconds is an error."""
    spent = Spent(budget)
    try:
        with cpu_budget(spent):
            out, why = _outcome(c, source)
    except OverBudget:
        pass
    if spent.over:
        return (Outcome("error", "", "no verdict: the check exceeded its time budget", "stopped at its time budget"),
                spent.reason(c.label), spent.seconds)
    return out, why, spent.seconds


def _outcome(c: Check, source: Source) -> tuple[Outcome, str]:
    source.reset()
    # sympy's factor (Wang's algorithm, inside simplify and solve) draws random evaluation points
    # from sympy's own generator, seeded afresh in every process: seeded here by the label, a check
    # draws the same points in every run, whatever ran before it
    sympy.core.random.seed(zlib.crc32(c.label.encode()))
    try:
        out = c.run(source)
    except Exception as exc:  # any failure of one check is its record's verdict
        reason = f"{type(exc).__name__}: {exc}"
        if not str(exc).startswith(c.label):
            tex = _formula_or_empty(source, c.label)
            reason = f"{c.label}" + (f" ({tex!r})" if tex else "") + f": {reason}"
        return Outcome("error", "", "no verdict: the check could not read the formula as printed",
                       "the check raised"), reason
    if out.verdict not in VERDICTS or out.verdict == "error":
        raise AuditError(f"{c.label}: bad verdict {out.verdict!r}")
    why = _unread_condition(source, c.label)
    if why:
        return Outcome("error", "", "no verdict: a printed condition is not checked", out.method), why
    return out, ""


def _formula_or_empty(source: Source, label: str) -> str:
    try:
        return source.latex(label)
    except Exception:  # a record with no formula of its own
        return ""


def run_checks(paper: Paper, labels=None, overrides: dict[str, str] | None = None,
               budget: float | None = CHECK_BUDGET_S) -> list[Record]:
    """Run the checks of ``labels`` (all, by default) on ``paper`` with optional replaced formulas.

    A check that raises, or spends more than ``budget`` CPU seconds (None: no budget; see
    :mod:`.budget`), gets the verdict ``error`` (its record says why); every other record gets
    its own verdict."""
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
        out, error, cpu = _run_one(c, source, budget)
        reads = sorted(source.read)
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
                cpu_seconds=cpu,
                error=error,
                unchecked=out.unchecked,
            )
        )
    for r in records:
        r.read_by = sorted(o.label for o in records if o.label != r.label and r.label in o.reads)
        if r.unchecked and r.read_by:  # parsed by the checks that read it
            r.unchecked = ""
        if CHECKS[r.label].posited and r.read_by:
            r.method += f"; read by {len(r.read_by)} checks"
    return records
