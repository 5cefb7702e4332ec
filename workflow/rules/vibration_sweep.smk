# The taut vibrated touchdown: the forcing swept over (omega, A omega) with A omega^2 < g, a control
# beyond A omega^2 = g and the pick-up's turn width along N, all in one job (replicate.tasks.vibration_sweep).
VIBRATION_SWEEP_FIGURES = ["vibration_sweep", "vibration_records"]


rule vibration_sweep:
    input:
        code=code("vibration_sweep"),
    output:
        csv="results/vibration/sweep.csv",
        records="results/vibration/sweep_records.csv",
        json="results/vibration/sweep.json",
    params:
        cfg=job("vibration_sweep"),
    log:
        "logs/vibration/sweep.log",
    benchmark:
        "results/benchmarks/snakemake/vibration_sweep.tsv"
    script:
        "../scripts/vibration_sweep.py"


rule vibration_sweep_figures:
    input:
        csv="results/vibration/sweep.csv",
        records="results/vibration/sweep_records.csv",
        json="results/vibration/sweep.json",
        code=code("vibration_sweep_figures"),
    output:
        **figures("touchdown", VIBRATION_SWEEP_FIGURES),
        meta=figure_meta("touchdown", VIBRATION_SWEEP_FIGURES),
    log:
        "logs/touchdown/vibration_sweep_figures.log",
    script:
        "../scripts/vibration_sweep_figures.py"
