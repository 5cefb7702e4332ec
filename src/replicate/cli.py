"""Command line of the workflow's tasks: ``replicate <task> ...``.  Each Snakemake rule calls one
task; every task reads its parameters as one JSON object (``--params``)."""

from __future__ import annotations

import argparse
import json
import sys


def _params(text: str) -> dict:
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise SystemExit(f"--params is not valid JSON: {exc}") from exc


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="replicate", description=__doc__)
    sub = ap.add_subparsers(dest="task", required=True)

    p = sub.add_parser("paper-extract", help="the project's extract of the paper's full LaTeX source")
    p.add_argument("source")
    p.add_argument("out")

    p = sub.add_parser("audit", help="the sympy audit of every equation")
    p.add_argument("--paper", required=True)
    p.add_argument("--json", required=True)
    p.add_argument("--csv", required=True)
    p.add_argument("--params", type=_params, default={})

    p = sub.add_parser("audit-mutations", help="typos planted in every derivable formula, audited")
    p.add_argument("--paper", required=True)
    p.add_argument("--audit", required=True)
    p.add_argument("--csv", required=True)
    p.add_argument("--json", required=True)
    p.add_argument("--params", type=_params, required=True)

    p = sub.add_parser("folded-chain-solve", help="appendix B for one f")
    p.add_argument("--f", type=float, required=True)
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--history", required=True)
    p.add_argument("--summary", required=True)

    p = sub.add_parser("folded-chain-summary", help="collect the per-f summaries")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--curve", required=True)
    p.add_argument("inputs", nargs="+")

    p = sub.add_parser("folded-chain-pareto", help="error against wall time for every route")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--tolerances", type=_params, required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--choice", required=True)

    p = sub.add_parser("folded-chain-benchmark", help="time the default route")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--out", required=True)

    p = sub.add_parser("folded-chain-figures", help="figures of appendix B from results")
    p.add_argument("--summary", required=True)
    p.add_argument("--curve", required=True)
    p.add_argument("--pareto", required=True)
    p.add_argument("--choice", required=True)
    p.add_argument("--outdir", required=True)
    p.add_argument("histories", nargs="+")

    p = sub.add_parser("peeling", help="appendix C: peel laws, limits and extremes")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--audit", required=True)
    p.add_argument("--outdir", required=True)

    p = sub.add_parser("peeling-figures", help="figures of appendix C from results")
    p.add_argument("--curves", required=True)
    p.add_argument("--gap", required=True)
    p.add_argument("--wave", required=True)
    p.add_argument("--outdir", required=True)

    p = sub.add_parser("admissibility", help="section VI: admissibility maps and the kink criterion")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--outdir", required=True)

    p = sub.add_parser("admissibility-figures", help="figures of section VI from results")
    p.add_argument("--diagrams", required=True)
    p.add_argument("--sign-map", required=True)
    p.add_argument("--kink-map", required=True)
    p.add_argument("--catenary", required=True)
    p.add_argument("--lowering", required=True)
    p.add_argument("--outdir", required=True)

    p = sub.add_parser("chain-validation", help="the discrete chain against exact answers")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--outdir", required=True)

    p = sub.add_parser("chain-benchmark", help="cost per step of the discrete chain")
    p.add_argument("--params", type=_params, required=True)
    p.add_argument("--csv", required=True)
    p.add_argument("--json", required=True)

    p = sub.add_parser("chain-figures", help="figures of the discrete chain from results")
    p.add_argument("--validation", required=True)
    p.add_argument("--benchmark", required=True)
    p.add_argument("--outdir", required=True)

    p = sub.add_parser("status", help="compare headline results with their expected values")
    p.add_argument("--results", required=True)
    p.add_argument("--expected", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--params", type=_params, default={})

    p = sub.add_parser("book", help="assemble and build the jupyter-book")
    p.add_argument("--src", required=True)
    p.add_argument("--results", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--params", type=_params, default={})

    p = sub.add_parser("check", help="exit 1 if a headline drifted or a claim fell below its verdict, 2 if unreadable")
    p.add_argument("--status", required=True)
    p.add_argument("--expected", required=True)
    p.add_argument("--results", required=True)

    a = ap.parse_args(argv)
    if a.task == "paper-extract":
        from pathlib import Path

        from .paper import extract

        Path(a.out).write_text(extract(Path(a.source).read_text(encoding="utf-8")), encoding="utf-8")
        print(a.out)
    elif a.task == "audit":
        from .scenes.symbolic import run

        s = run(a.paper, a.json, a.csv, a.params)
        print(json.dumps(s, indent=1))
    elif a.task == "audit-mutations":
        from .scenes.symbolic import mutations

        s = mutations(a.paper, a.audit, a.csv, a.json, a.params)
        print(json.dumps({k: v for k, v in s.items() if k != "survivors"}, indent=1))
    elif a.task == "folded-chain-solve":
        from .scenes.folded_chain import solve_one

        print(json.dumps(solve_one(a.f, a.params, a.history, a.summary), indent=1))
    elif a.task == "folded-chain-summary":
        from .scenes.folded_chain import fall_time_curve, summarize

        summarize(a.inputs, a.params, a.out)
        fall_time_curve(a.params, a.curve)
    elif a.task == "folded-chain-pareto":
        from .scenes.folded_chain import pareto

        print(json.dumps(pareto(a.params, a.tolerances, a.out, a.choice), indent=1))
    elif a.task == "folded-chain-benchmark":
        from .scenes.folded_chain import benchmark

        print(json.dumps(benchmark(a.params, a.out), indent=1))
    elif a.task == "folded-chain-figures":
        from .plots.folded_chain import plot_all

        for path in plot_all(a.summary, a.curve, a.histories, a.pareto, a.choice, a.outdir):
            print(path)
    elif a.task == "peeling":
        from .scenes.peeling import run

        out = run(a.params, a.audit, a.outdir)
        print(json.dumps({k: v for k, v in out.items() if k != "derivation"}, indent=1))
    elif a.task == "peeling-figures":
        from .plots.peeling import plot_all

        for path in plot_all(a.curves, a.gap, a.wave, a.outdir):
            print(path)
    elif a.task == "admissibility":
        from .scenes.admissibility import run

        print(json.dumps(run(a.params, a.outdir), indent=1))
    elif a.task == "admissibility-figures":
        from .plots.admissibility import plot_all

        for path in plot_all(a.diagrams, a.sign_map, a.kink_map, a.catenary, a.lowering, a.outdir):
            print(path)
    elif a.task == "chain-validation":
        from .scenes.chain import validate

        print(json.dumps(validate(a.params, a.outdir), indent=1))
    elif a.task == "chain-benchmark":
        from .scenes.chain import benchmark

        print(json.dumps(benchmark(a.params, a.csv, a.json), indent=1))
    elif a.task == "chain-figures":
        from .plots.chain import plot_all

        for path in plot_all(a.validation, a.benchmark, a.outdir):
            print(path)
    elif a.task == "status":
        from .status import run

        run(a.results, a.expected, a.out, a.params)
    elif a.task == "book":
        from .book import build

        build(a.src, a.results, a.out, a.params)
    elif a.task == "check":
        from .status import check

        return check(a.status, a.expected, a.results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
