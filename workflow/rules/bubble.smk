# The chain bubble of the paper's Fig. 5: one run per (N, dt) as wildcards, run in parallel; the
# table of kinks; the figures and the animation.
BUBBLE_FIGURES = ["snapshots", "history", "convergence", "pareto"]
BUBBLE_ANIMATIONS = ["animation"]


rule bubble_run:
    input:
        code=code("bubble_run"),
    output:
        series="results/bubble/runs/N{N}_dt{dt}_series.csv",
        frames="results/bubble/runs/N{N}_dt{dt}_frames.csv",
        json="results/bubble/runs/N{N}_dt{dt}.json",
    params:
        cfg=job("bubble_run"),
    wildcard_constraints:
        N=r"\d+",
        dt=r"[0-9.e+-]+",
    log:
        "logs/bubble/N{N}_dt{dt}.log",
    benchmark:
        "results/benchmarks/snakemake/bubble_N{N}_dt{dt}.tsv"
    script:
        "../scripts/bubble_run.py"


rule bubble_summary:
    input:
        runs=contact_runs("bubble", "results/bubble/runs/N{N}_dt{dt}.json"),
        code=code("bubble_summary"),
    output:
        csv="results/bubble/kinks.csv",
        json="results/bubble/summary.json",
    params:
        cfg=job("bubble_summary"),
    log:
        "logs/bubble/summary.log",
    script:
        "../scripts/bubble_summary.py"


rule bubble_figures:
    input:
        kinks="results/bubble/kinks.csv",
        summary="results/bubble/summary.json",
        series=lambda w: contact_runs("bubble", "results/bubble/runs/N{N}_dt{dt}_series.csv"),
        frames=lambda w: shown_run("bubble", "results/bubble/runs/N{N}_dt{dt}_frames.csv"),
        code=code("bubble_figures"),
    output:
        **figures("bubble", BUBBLE_FIGURES),
        **animations("bubble", BUBBLE_ANIMATIONS),
        meta=figure_meta("bubble", BUBBLE_FIGURES + BUBBLE_ANIMATIONS),
    params:
        shown=lambda w: shown_run("bubble", "results/bubble/runs/N{N}_dt{dt}_series.csv"),
    log:
        "logs/bubble/figures.log",
    script:
        "../scripts/bubble_figures.py"
