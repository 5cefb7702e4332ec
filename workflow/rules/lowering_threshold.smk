# The lowering threshold from rest (replicate.tasks.lowering_threshold): every line of the study
# (N, dt, initial height, length, ramp time) over the grid of lowering speeds in one job (the
# lines are short: one job spares a process start per line); the summary, its figures.
LOWERING_THRESHOLD_FIGURES = ["threshold", "records", "state", "laid"]


rule lowering_threshold_run:
    input:
        code=code("lowering_threshold_run"),
    output:
        records="results/lowering/threshold/records.csv",
        json="results/lowering/threshold/lines.json",
    params:
        cfg=job("lowering_threshold_run"),
    log:
        "logs/lowering/threshold_run.log",
    benchmark:
        "results/benchmarks/snakemake/lowering_threshold_run.tsv"
    script:
        "../scripts/lowering_threshold_run.py"


rule lowering_threshold_summary:
    input:
        lines="results/lowering/threshold/lines.json",
        code=code("lowering_threshold_summary"),
    output:
        csv="results/lowering/threshold.csv",
        tally="results/lowering/threshold_tally.csv",
        json="results/lowering/threshold_summary.json",
    params:
        cfg=job("lowering_threshold_summary"),
        claims=lambda w: claim_thresholds("lowering_threshold"),
    log:
        "logs/lowering/threshold_summary.log",
    script:
        "../scripts/lowering_threshold_summary.py"


rule lowering_threshold_figures:
    input:
        summary="results/lowering/threshold_summary.json",
        records="results/lowering/threshold/records.csv",
        tally="results/lowering/threshold_tally.csv",
        code=code("lowering_threshold_figures"),
    output:
        **figures("lowering", LOWERING_THRESHOLD_FIGURES),
        meta=figure_meta("lowering", LOWERING_THRESHOLD_FIGURES),
    log:
        "logs/lowering/threshold_figures.log",
    script:
        "../scripts/lowering_threshold_figures.py"
