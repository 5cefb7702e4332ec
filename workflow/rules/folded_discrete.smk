# Issue scene 1: the falling folded chain as a discrete chain, against the continuum f-family of
# appendix B. One rule per release (N x gap x dt x scheme wildcards), run in parallel.
FOLDED_DISCRETE_FIGURES = ["fall", "snapshots", "pareto", "gap"]
FOLDED_DISCRETE_ANIMATIONS = ["animation"]


rule folded_discrete_run:
    input:
        code=code("folded_discrete_run"),
    output:
        json="results/folded_discrete/runs/N{N}_gap{gap}_dt{dt}_{scheme}.json",
        frames="results/folded_discrete/runs/N{N}_gap{gap}_dt{dt}_{scheme}_frames.csv",
    params:
        cfg=job("folded_discrete_run"),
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
        gap_runs=folded_discrete_gap_runs(),
        code=code("folded_discrete_summary"),
    output:
        csv="results/folded_discrete/fall.csv",
        json="results/folded_discrete/summary.json",
        gap_csv="results/folded_discrete/gap_offsets.csv",
    params:
        cfg=job("folded_discrete_summary"),
    log:
        "logs/folded_discrete/summary.log",
    script:
        "../scripts/folded_discrete_summary.py"


rule folded_discrete_figures:
    input:
        fall="results/folded_discrete/fall.csv",
        gap="results/folded_discrete/gap_offsets.csv",
        frames=lambda w: folded_discrete_frames_run("_frames.csv"),
        shown=lambda w: folded_discrete_frames_run(".json"),
        code=code("folded_discrete_figures"),
    output:
        **figures("folded_discrete", FOLDED_DISCRETE_FIGURES),
        **animations("folded_discrete", FOLDED_DISCRETE_ANIMATIONS),
        meta=figure_meta("folded_discrete", FOLDED_DISCRETE_FIGURES + FOLDED_DISCRETE_ANIMATIONS),
    log:
        "logs/folded_discrete/figures.log",
    script:
        "../scripts/folded_discrete_figures.py"


rule peers_benchmark:
    threads: workflow.cores  # alone on the machine: the timings are not shared with other jobs
    input:
        code=code("peers_benchmark"),
    output:
        csv="results/benchmarks/peers.csv",
        json="results/benchmarks/peers.json",
    params:
        cfg=job("peers_benchmark"),
    log:
        "logs/folded_discrete/peers.log",
    benchmark:
        "results/benchmarks/snakemake/peers.tsv"
    script:
        "../scripts/peers_benchmark.py"


rule peers_figures:
    input:
        csv="results/benchmarks/peers.csv",
        code=code("peers_figures"),
    output:
        **figures("peers", ["peers"]),
        meta=figure_meta("peers", ["peers"]),
    log:
        "logs/folded_discrete/peers_figures.log",
    script:
        "../scripts/peers_figures.py"
