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


# The free pick-up after withdrawals of several durations, on the ideal chain and on stiffer ones
# (bending stiffness B, joints that lock at a least radius R): one job per run, the table and the
# claims, the figures (replicate.infra.config.withdrawal_runs; withdrawal_files in common.smk).


rule bubble_withdrawal_run:
    input:
        code=code("bubble_withdrawal_run"),
    output:
        json="results/bubble/withdrawal/tau{tau}_N{N}_dt{dt}_B{B}_R{R}.json",
    params:
        cfg=job("bubble_withdrawal_run"),
    wildcard_constraints:
        tau=r"[0-9.e+-]+",
        N=r"\d+",
        dt=r"[0-9.e+-]+",
        B=r"[0-9.e+-]+",
        R=r"[0-9.e+-]+",
    log:
        "logs/bubble/withdrawal/tau{tau}_N{N}_dt{dt}_B{B}_R{R}.log",
    benchmark:
        "results/benchmarks/snakemake/bubble_withdrawal_tau{tau}_N{N}_dt{dt}_B{B}_R{R}.tsv"
    script:
        "../scripts/bubble_withdrawal_run.py"


rule bubble_withdrawal_summary:
    input:
        runs=withdrawal_files(),
        code=code("bubble_withdrawal_summary"),
    output:
        csv="results/bubble/withdrawal.csv",
        json="results/bubble/withdrawal.json",
    params:
        cfg=job("bubble_withdrawal_summary"),
    log:
        "logs/bubble/withdrawal_summary.log",
    script:
        "../scripts/bubble_withdrawal_summary.py"


WITHDRAWAL_FIGURES = ["withdrawal_width", "withdrawal_stiffness", "withdrawal_plateau"]


rule bubble_withdrawal_figures:
    input:
        json="results/bubble/withdrawal.json",
        runs=withdrawal_files(),
        code=code("bubble_withdrawal_figures"),
    output:
        **figures("bubble", WITHDRAWAL_FIGURES),
        meta=figure_meta("bubble", WITHDRAWAL_FIGURES),
    log:
        "logs/bubble/withdrawal_figures.log",
    script:
        "../scripts/bubble_withdrawal_figures.py"
