# Issue scene 1: the falling folded chain as a discrete chain, against the continuum f-family of
# appendix B. One rule per release (N x gap x dt x scheme wildcards), run in parallel.
FOLDED_DISCRETE_FIGURES = ["fall"]


def folded_discrete_runs():
    p = numerics_block("folded_discrete")
    return expand(
        "results/folded_discrete/runs/N{N}_gap{gap}_dt{dt}_{scheme}.json",
        N=p["n_values"],
        gap=[f"{g:g}" for g in p["gaps"]],
        dt=[f"{d:g}" for d in p["dt_values"]],
        scheme=p["schemes"],
    )


rule folded_discrete_run:
    input:
        code=code("folded_discrete_run"),
    output:
        json="results/folded_discrete/runs/N{N}_gap{gap}_dt{dt}_{scheme}.json",
    params:
        cfg=lambda w: {"max_halvings": numerics_block("folded_discrete")["max_halvings"]},
    wildcard_constraints:
        N=r"\d+",
        gap=r"[0-9.e+-]+",
        dt=r"[0-9.e+-]+",
        scheme=r"moreau|moreau-rigid|rattle",
    log:
        "logs/folded_discrete/N{N}_gap{gap}_dt{dt}_{scheme}.log",
    benchmark:
        "results/benchmarks/snakemake/folded_discrete_N{N}_gap{gap}_dt{dt}_{scheme}.tsv"
    script:
        "../scripts/folded_discrete_run.py"


rule folded_discrete_summary:
    input:
        runs=folded_discrete_runs(),
        code=code("folded_discrete_summary"),
    output:
        csv="results/folded_discrete/fall.csv",
        json="results/folded_discrete/summary.json",
    params:
        cfg=lambda w: numerics_block("folded_discrete"),
    log:
        "logs/folded_discrete/summary.log",
    script:
        "../scripts/folded_discrete_summary.py"


rule folded_discrete_figures:
    input:
        fall="results/folded_discrete/fall.csv",
        code=code("folded_discrete_figures"),
    output:
        **figures("folded_discrete", FOLDED_DISCRETE_FIGURES),
        meta=figure_meta("folded_discrete", FOLDED_DISCRETE_FIGURES),
    log:
        "logs/folded_discrete/figures.log",
    script:
        "../scripts/folded_discrete_figures.py"
