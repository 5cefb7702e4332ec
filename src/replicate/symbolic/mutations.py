"""The audit's mutation study: typos planted in each derivable formula of the paper.

Each mutant changes one formula in one place (a sign flipped, a coefficient changed, a jump
swapped for a sum or a side for the other, a term dropped); the checks that read that formula
rerun on it.  A mutant is *killed* when one of those checks says ``fails`` (or cannot read it);
it *survives* when they all still pass, and is then listed for a reader to judge.
"""

from __future__ import annotations

import re
import time
from concurrent.futures import ProcessPoolExecutor

from ..paper import Paper
from . import audit  # noqa: F401  (registers every check)
from .checks.registry import CHECKS, Source, run_checks
from .shock import READABLE

MUTATION_FIELDS = ("formula", "record", "operator", "mutant", "verdict", "killed", "message", "seconds")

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
    """The formulas the study mutates: every equation and quoted formula that a check derives."""
    keys = [e.label for e in paper.equations] + sorted(paper.prose)
    return [k for k in keys if k not in INPUTS and not (k in CHECKS and CHECKS[k].posited)]


def _one(args):
    paper, key, records, op, mutant = args
    start = time.perf_counter()
    token = READABLE.set(False)  # only the verdict counts: a nonzero residual need not be simplified
    try:
        recs = run_checks(paper, records, {key: mutant})
        failed = [r.label for r in recs if r.verdict == "fails"]
        verdict = "fails" if failed else "passes"
        message = ", ".join(failed)
    except Exception as exc:  # a mutant the parser or a model cannot read: reported, and killed
        verdict, message = "error", f"{type(exc).__name__}: {exc}"[:300]
    finally:
        READABLE.reset(token)
    return {"formula": key, "record": "; ".join(records), "operator": op, "mutant": mutant,
            "verdict": verdict, "killed": verdict != "passes", "message": message,
            "seconds": time.perf_counter() - start}


def run_mutations(paper: Paper, records, per_label: int = 4, processes: int = 1):
    """Mutate every derivable formula ``per_label`` times and rerun the checks that read it, as
    the audit's ``records`` say; returns (rows, summary)."""
    if per_label < 1:
        raise ValueError(f"per_label must be at least 1, got {per_label}")
    users = readers(records)
    jobs = []
    for key in derivable(paper):
        records = sorted(users.get(key, []))
        if not records:
            raise RuntimeError(f"no audit check reads the formula {key!r}")
        tex = Source(paper).latex(key)
        for op, mutant in select(candidates(tex), per_label):
            jobs.append((paper, key, records, op, mutant))
    if processes > 1:
        with ProcessPoolExecutor(processes) as pool:
            rows = list(pool.map(_one, jobs, chunksize=4))
    else:
        rows = [_one(j) for j in jobs]
    killed = sum(r["killed"] for r in rows)
    survivors = [r for r in rows if not r["killed"]]
    summary = {
        "n_formulas": len({r["formula"] for r in rows}),
        "n_mutants": len(rows),
        "n_killed": killed,
        "n_errors": sum(r["verdict"] == "error" for r in rows),
        "kill_rate": killed / len(rows) if rows else float("nan"),
        "survivors": [{k: r[k] for k in ("formula", "operator", "mutant")} for r in survivors],
        "per_operator": {op: {"n": sum(r["operator"] == op for r in rows),
                              "killed": sum(r["killed"] for r in rows if r["operator"] == op)}
                         for op in sorted({r["operator"] for r in rows})},
    }
    return rows, summary
