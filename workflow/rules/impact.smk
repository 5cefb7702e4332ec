# The chain bubble's impact point read record by record, and its floor reaction converged in dt at the
# finest N: reads the bubble's runs (rule bubble_run makes them, the extra dt values too).


rule taut_impact:
    input:
        code=code("taut_impact"),
    output:
        csv="results/impact/taut.csv",
        json="results/impact/taut.json",
    params:
        cfg=job("taut_impact"),
    log:
        "logs/impact/taut.log",
    benchmark:
        "results/benchmarks/snakemake/taut_impact.tsv"
    script:
        "../scripts/taut_impact.py"


rule impact_summary:
    input:
        runs=impact_runs(".json"),
        series=impact_runs("_series.csv"),
        taut="results/impact/taut.json",
        code=code("impact_summary"),
    output:
        csv="results/impact/records.csv",
        json="results/impact/summary.json",
    params:
        cfg=job("impact_summary"),
    log:
        "logs/impact/summary.log",
    script:
        "../scripts/impact_summary.py"


rule impact_figures:
    input:
        summary="results/impact/summary.json",
        code=code("impact_figures"),
    output:
        **figures("impact", ["impact"]),
        meta=figure_meta("impact", ["impact"]),
    log:
        "logs/impact/figures.log",
    script:
        "../scripts/impact_figures.py"
