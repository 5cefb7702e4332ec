"""The audit's mutation study: typos planted in each derivable formula of the paper.

Each mutant changes one formula in one place (a sign flipped, a coefficient changed, a jump
swapped for a sum or a side for the other, a term dropped, a sum started one index early, a
speed squared typeset as an acceleration, the range of a condition changed); the checks that
read that formula rerun on it.  A mutant is *killed* when the audit writes the record of one of
those checks with the verdict ``fails`` or ``error`` (it could not read the formula); it
*survives* when they all still pass, and is then listed for a reader to judge.  An exception
that escapes the audit (no record written) is a ``crash``, and kills nothing; so is a check that
exceeds its time budget (``over-budget``: its record is an error, but it did not catch the typo).

Each mutant belongs to a *family*: ``definition`` (a formula the paper posits, such as a chain
printed inside a definition), ``inline`` (a formula in the text that a check once built for
itself), ``condition`` (a change inside a printed ``\\text{if}``/``\\text{for}`` clause),
``abort`` (a change that makes a formula read a quantity its model lacks), ``typo`` (the rest).
"""

from __future__ import annotations

import re
import time
from concurrent.futures import ProcessPoolExecutor

from replicate.infra.paper import Paper

from . import audit  # noqa: F401  (registers every check)
from .checks.budget import CHECK_BUDGET_S, over_budget
from .checks.registry import CHECKS, Source, run_checks
from .shock import READABLE

MUTATION_FIELDS = ("formula", "record", "operator", "mutant", "verdict", "killed", "message", "seconds", "family")
FAMILIES = ("typo", "abort", "condition", "definition", "inline")
# the operators that make a formula read a quantity no model defines
ABORT_OPERATORS = ("sum-start", "speed^2/acceleration")
# inline formulas that checks read where they had built their own version
INLINE = {
    "prose:impact_angle",
    "prose:peel_angle",
    "prose:driving_traction",
    "prose:driving_traction_reduced",
    "prose:rivlin_no_peel_angle",
    "prose:rivlin_no_adhesion",
}

# prose formulas that are inputs of a model (the velocities the text posits, a force it names),
# not relations the paper derives: they are read, not mutated
INPUTS = {
    "prose:impact_velocity_minus",
    "prose:impact_velocity_plus",
    "prose:pickup_velocity_minus",
    "prose:pickup_velocity_plus",
    "prose:peel_force_association",
}

_SWAPS = [
    ("jump-for-sum", r"\\jump\{", r"\\add{"),
    ("sum-for-jump", r"\\add\{", r"\\jump{"),
    ("side +/-", r"\^\+", "^-"),
    ("side -/+", r"\^-", "^+"),
    ("pm/mp", r"\\pm\b", r"\\mp"),
    ("mp/pm", r"\\mp\b", r"\\pm"),
    ("d_s/d_t", r"\\partial_s", r"\\partial_t"),
    ("d_t/d_s", r"\\partial_t(?!\^)", r"\\partial_s"),
    ("le/ge", r"\\le\b", r"\\ge"),
    ("ge/le", r"\\ge\b", r"\\le"),
    ("lt/gt", r"(?<![\\a-z])<", ">"),
    ("gt/lt", r"(?<![\\a-z])>", "<"),
]


def _occurrences(pattern: str, tex: str):
    return [m.span() for m in re.finditer(pattern, tex)]


def _depth_map(tex: str) -> list[int]:
    depth, out = 0, []
    for ch in tex:
        if ch in "{([":
            depth += 1
        out.append(depth)
        if ch in "})]":
            depth -= 1
    return out


_CONDITION = re.compile(r"\\text\{(if|for)\}")
_RELATION = re.compile(r"\\le\b|\\ge\b|\\ne\b|(?<![\\a-z])[<>=]")


def _condition_start(tex: str) -> int:
    """Where the printed condition of a formula starts (len(tex) if it has none)."""
    m = _CONDITION.search(tex)
    return m.end() if m else len(tex)


def _range_mutants(tex: str) -> list[str]:
    """A changed range: the bounds of a printed condition swapped, or each member set to 0."""
    start = _condition_start(tex)
    if start == len(tex):
        return []
    cond = tex[start:]
    tail = re.search(r"(\\,|\\quad|,|\.|\s|\\mathrm\{or\})*$", cond)
    body, end = cond[: tail.start()], cond[tail.start():]
    cuts = [m.span() for m in _RELATION.finditer(body)]
    if not cuts:
        return []
    bounds = [0] + [x for c in cuts for x in c] + [len(body)]
    members = [re.sub(r"^(\\quad|\\,|\s)+", "", body[bounds[i]:bounds[i + 1]]) for i in range(0, len(bounds), 2)]
    ops = [body[a:b] for a, b in cuts]

    def join(ms):
        text = " ".join(m.strip() + " " + o for m, o in zip(ms, [*ops, ""], strict=True))
        return tex[:start] + " " + text.strip() + end

    out = []
    if len(members) >= 3:
        out.append(join([members[-1], *members[1:-1], members[0]]))
    for i, mem in enumerate(members):
        if mem.strip() != "0":
            out.append(join([*members[:i], "0", *members[i + 1:]]))
    return out


def family(key: str, tex: str, operator: str, mutant: str) -> str:
    """The family of a mutant of the formula ``key`` (see the module's docstring)."""
    if key in CHECKS and CHECKS[key].posited:
        return "definition"
    if key in INLINE:
        return "inline"
    if operator in ABORT_OPERATORS:
        return "abort"
    site = next((i for i, (a, b) in enumerate(zip(tex, mutant, strict=False)) if a != b),
                min(len(tex), len(mutant)))
    return "condition" if site >= _condition_start(tex) else "typo"


def family_candidates(tex: str) -> list[tuple[str, str]]:
    """The mutants of the families the typos of :func:`candidates` leave out: a sum started one
    index early or late, a speed squared typeset as an acceleration, a changed range of a
    printed condition (planted besides those, so that the typos stay the same)."""
    out = []
    for m in re.finditer(r"\\sum_\{([a-z])=(\d+)\}", tex):
        k = int(m.group(2))
        for new in (k - 1, k + 1):
            if new >= 0:
                out.append(("sum-start", tex[: m.start(2)] + str(new) + tex[m.end(2):]))
    # a speed squared typeset as an acceleration
    for m in re.finditer(r"\(\\partial_t s_0\)\^2|\\partial_t s_0\^2", tex):
        out.append(("speed^2/acceleration", tex[: m.start()] + "\\partial^2_t s_0" + tex[m.end():]))
    out += [("range", m) for m in _range_mutants(tex)]
    return out


def candidates(tex: str) -> list[tuple[str, str]]:
    """Every single-site mutation of a formula, as (operator, mutated LaTeX), in a fixed order."""
    out: list[tuple[str, str]] = []
    # a sign flipped
    for i, ch in enumerate(tex):
        if ch in "+-" and not (i > 0 and tex[i - 1] in "^\\"):
            out.append(("sign", tex[:i] + ("-" if ch == "+" else "+") + tex[i + 1 :]))
    # a coefficient changed
    for m in re.finditer(r"(?<![_a-zA-Z\\{])(\d)(?![\d}]*\}\{)", tex):
        d = int(m.group(1))
        out.append(("coefficient", tex[: m.start()] + str(d + 1) + tex[m.end() :]))
    for m in re.finditer(r"\\tfrac\{1\}\{(\d)\}", tex):
        d = int(m.group(1))
        out.append(("coefficient", tex[: m.start()] + f"\\tfrac{{1}}{{{d + 1}}}" + tex[m.end() :]))
    # a jump swapped for a sum, a side for the other, an inequality reversed
    for name, pattern, repl in _SWAPS:
        for a, b in _occurrences(pattern, tex):
            out.append((name, tex[:a] + re.sub(pattern, repl, tex[a:b]) + tex[b:]))
    # a term dropped: a top-level '+ ...' or '- ...' up to the next top-level sign or relation
    depth = _depth_map(tex)
    for i, ch in enumerate(tex):
        if ch in "+-" and depth[i] == 0 and i > 0 and tex[i - 1] not in "^\\=":
            j = i + 1
            while j < len(tex) and not (depth[j] == 0 and (tex[j] in "+-=<>" or tex.startswith("\\le", j)
                                                           or tex.startswith("\\ge", j))):
                j += 1
            mutant = tex[:i] + tex[j:]
            if mutant.strip() and not mutant.rstrip().endswith(("=", "\\le", "\\ge")):
                out.append(("drop-term", mutant))
    seen, unique = set(), []
    for op, m in out:
        if m != tex and m not in seen:
            seen.add(m)
            unique.append((op, m))
    return unique


def select(cands: list[tuple[str, str]], n: int) -> list[tuple[str, str]]:
    """Up to ``n`` mutants, taken in turn from each operator so that every kind is tried."""
    by_op: dict[str, list] = {}
    for op, m in cands:
        by_op.setdefault(op, []).append((op, m))
    picked: list[tuple[str, str]] = []
    while len(picked) < n and any(by_op.values()):
        for op in list(by_op):
            if by_op[op] and len(picked) < n:
                picked.append(by_op[op].pop(0))
    return picked


def readers(records) -> dict[str, list[str]]:
    """For each formula, the audit's checks that read it (the ``reads`` of the audit's records)."""
    out: dict[str, list[str]] = {}
    for r in records:
        for key in r["reads"]:
            out.setdefault(key, []).append(r["label"])
    return out


def derivable(paper: Paper) -> list[str]:
    """The formulas the study mutates: every equation and quoted formula, posited ones included
    (a chain inside a definition, a general form a later relation specialises), but not the
    inputs of a model."""
    keys = [e.label for e in paper.equations] + sorted(paper.prose)
    return [k for k in keys if k not in INPUTS]


def _one(args):
    """Rerun the checks that read a mutated formula, its own first, until one of them kills it."""
    paper, key, records, op, mutant, fam, budget = args
    start = time.perf_counter()
    token = READABLE.set(False)  # only the verdict counts: a nonzero residual need not be simplified
    order = sorted(records, key=lambda label: label != key)
    try:
        failed, errors, slow = [], [], []
        for label in order:
            (rec,) = run_checks(paper, [label], {key: mutant}, budget)
            if rec.verdict == "error" and over_budget(rec.error):
                slow.append(rec.error)  # no verdict in time: it caught nothing, the next reader may
                continue
            failed += [rec.label] if rec.verdict == "fails" else []
            errors += [rec.error] if rec.verdict == "error" else []
            if failed or errors:
                break
        verdict = "fails" if failed else ("error" if errors else ("over-budget" if slow else "passes"))
        message = ", ".join(failed) if failed else "; ".join(errors or slow)[:300]
    except Exception as exc:  # escaped the audit: no record was written, so nothing is killed
        verdict, message = "crash", f"{type(exc).__name__}: {exc}"[:300]
    finally:
        READABLE.reset(token)
    return {"formula": key, "record": "; ".join(records), "operator": op, "mutant": mutant,
            "verdict": verdict, "killed": verdict in ("fails", "error"), "message": message,
            "seconds": time.perf_counter() - start, "family": fam}


def jobs_for(paper: Paper, records, per_label: int = 4, budget: float | None = CHECK_BUDGET_S) -> list[tuple]:
    """The mutants to run: ``per_label`` of each derivable formula (taken in turn from each
    operator), with the audit's checks that read it."""
    if per_label < 1:
        raise ValueError(f"per_label must be at least 1, got {per_label}")
    users = readers(records)
    jobs = []
    for key in derivable(paper):
        readers_of = sorted(users.get(key, []))
        if not readers_of:
            raise RuntimeError(f"no audit check reads the formula {key!r}")
        tex = Source(paper).latex(key)
        typos = select(candidates(tex), per_label)
        extra = [c for c in family_candidates(tex) if c[1] != tex and c not in typos]
        for op, mutant in typos + select(extra, per_label):
            jobs.append((paper, key, readers_of, op, mutant, family(key, tex, op, mutant), budget))
    return jobs


def _tally(rows, field: str) -> dict:
    return {v: {"n": sum(r[field] == v for r in rows), "killed": sum(r["killed"] for r in rows if r[field] == v),
                "kill_rate": (sum(r["killed"] for r in rows if r[field] == v) / sum(r[field] == v for r in rows))}
            for v in sorted({r[field] for r in rows})}


def run_mutations(paper: Paper, records, per_label: int = 4, processes: int = 1,
                  budget: float | None = CHECK_BUDGET_S):
    """Mutate every derivable formula ``per_label`` times and rerun the checks that read it, as
    the audit's ``records`` say, each within ``budget`` CPU seconds (the workers of a process
    pool stop a check at it as the main process does); returns (rows, summary)."""
    jobs = jobs_for(paper, records, per_label, budget)
    if processes > 1:
        with ProcessPoolExecutor(processes) as pool:
            rows = list(pool.map(_one, jobs, chunksize=4))
    else:
        rows = [_one(j) for j in jobs]
    killed = sum(r["killed"] for r in rows)
    survivors = [r for r in rows if not r["killed"]]
    per_operator = {op: {k: v for k, v in t.items() if k != "kill_rate"} for op, t in _tally(rows, "operator").items()}
    summary = {
        "n_formulas": len({r["formula"] for r in rows}),
        "n_mutants": len(rows),
        "n_killed": killed,
        "n_errors": sum(r["verdict"] == "error" for r in rows),
        "n_crashes": sum(r["verdict"] == "crash" for r in rows),
        "n_over_budget": sum(r["verdict"] == "over-budget" for r in rows),
        "kill_rate": killed / len(rows) if rows else float("nan"),
        "survivors": [{k: r[k] for k in ("formula", "operator", "mutant", "family")} for r in survivors],
        "per_operator": per_operator,
        "per_family": _tally(rows, "family"),
    }
    return rows, summary
