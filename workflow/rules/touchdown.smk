# The touchdown of a hanging line: lowered onto the floor (one job per (N, dt), all speeds) and
# vibrated (Gobat & Grosenbaugh 2001; one job per (N, dt)); tables, figures and animations.
TOUCHDOWN_FIGURES = ["lowering", "lowering_snapshots", "vibration", "vibration_snapshots", "pareto"]
TOUCHDOWN_ANIMATIONS = ["lowering_animation", "vibration_animation"]


rule lowering_run:
    input:
        code=code("lowering_run"),
    output:
        series="results/lowering/runs/N{N}_dt{dt}_series.csv",
        frames="results/lowering/runs/N{N}_dt{dt}_frames.csv",
        json="results/lowering/runs/N{N}_dt{dt}.json",
    params:
        cfg=job("lowering_run"),
    wildcard_constraints:
        N=r"\d+",
        dt=r"[0-9.e+-]+",
    log:
        "logs/lowering/N{N}_dt{dt}.log",
    benchmark:
        "results/benchmarks/snakemake/lowering_N{N}_dt{dt}.tsv"
    script:
        "../scripts/lowering_run.py"


rule lowering_summary:
    input:
        runs=contact_runs("lowering", "results/lowering/runs/N{N}_dt{dt}.json"),
        code=code("lowering_summary"),
    output:
        csv="results/lowering/touchdown.csv",
        json="results/lowering/summary.json",
    params:
        cfg=job("lowering_summary"),
        claims=lambda w: claim_thresholds("lowering"),
    log:
        "logs/lowering/summary.log",
    script:
        "../scripts/lowering_summary.py"


rule vibration_run:
    input:
        code=code("vibration_run"),
    output:
        series="results/vibration/runs/N{N}_dt{dt}_series.csv",
        frames="results/vibration/runs/N{N}_dt{dt}_frames.csv",
        json="results/vibration/runs/N{N}_dt{dt}.json",
    params:
        cfg=job("vibration_run"),
    wildcard_constraints:
        N=r"\d+",
        dt=r"[0-9.e+-]+",
    log:
        "logs/vibration/N{N}_dt{dt}.log",
    benchmark:
        "results/benchmarks/snakemake/vibration_N{N}_dt{dt}.tsv"
    script:
        "../scripts/vibration_run.py"


rule vibration_summary:
    input:
        runs=contact_runs("vibration", "results/vibration/runs/N{N}_dt{dt}.json"),
        code=code("vibration_summary"),
    output:
        csv="results/vibration/phases.csv",
        json="results/vibration/summary.json",
    params:
        cfg=job("vibration_summary"),
        claims=lambda w: claim_thresholds("vibration"),
    log:
        "logs/vibration/summary.log",
    script:
        "../scripts/vibration_summary.py"


rule touchdown_figures:
    input:
        lowering="results/lowering/touchdown.csv",
        lowering_summary="results/lowering/summary.json",
        lowering_series=lambda w: shown_run("lowering", "results/lowering/runs/N{N}_dt{dt}_series.csv"),
        lowering_frames=lambda w: shown_run("lowering", "results/lowering/runs/N{N}_dt{dt}_frames.csv"),
        vibration="results/vibration/phases.csv",
        vibration_summary="results/vibration/summary.json",
        vibration_series=lambda w: shown_run("vibration", "results/vibration/runs/N{N}_dt{dt}_series.csv"),
        vibration_frames=lambda w: shown_run("vibration", "results/vibration/runs/N{N}_dt{dt}_frames.csv"),
        lowering_runs=lambda w: contact_runs("lowering", "results/lowering/runs/N{N}_dt{dt}.json"),
        vibration_runs=lambda w: contact_runs("vibration", "results/vibration/runs/N{N}_dt{dt}.json"),
        code=code("touchdown_figures"),
    output:
        **figures("touchdown", TOUCHDOWN_FIGURES),
        **animations("touchdown", TOUCHDOWN_ANIMATIONS),
        meta=figure_meta("touchdown", TOUCHDOWN_FIGURES + TOUCHDOWN_ANIMATIONS),
    log:
        "logs/touchdown/figures.log",
    script:
        "../scripts/touchdown_figures.py"
