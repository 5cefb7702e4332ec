"""The sympy audit: every displayed equation of the paper and the relations it states in prose,
each read from the paper's LaTeX and checked in a model derived independently of it.

The checks live in :mod:`replicate.symbolic.checks`, one module per section of the paper; this
module gathers them into one registry and runs them.
"""

from __future__ import annotations

from replicate.infra.paper import Paper

from .checks import (  # noqa: F401  (each module registers its checks)
    admissibility,
    clausius_duhem,
    compatibility,
    conserving,
    falling,
    governing,
    heap,
    identities,
    invariance,
    peel,
)
from .checks.budget import CHECK_BUDGET_S
from .checks.registry import CHECKS, KINDS, ORIGINS, VERDICTS, AuditError, Outcome, Record, run_checks

__all__ = ["CHECKS", "CHECK_BUDGET_S", "KINDS", "ORIGINS", "VERDICTS", "AuditError", "Outcome", "Record", "run_audit"]


def run_audit(paper: Paper, labels=None, overrides=None, budget: float | None = CHECK_BUDGET_S) -> list[Record]:
    """Run every check (or those of ``labels``) on ``paper``, with formulas replaced by
    ``overrides`` (label: LaTeX) where given, each within ``budget`` CPU seconds (past it, its
    record is an ``error``; see :mod:`replicate.symbolic.checks.budget`)."""
    return run_checks(paper, labels, overrides, budget)
