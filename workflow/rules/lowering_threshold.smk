# The lowering threshold from rest (replicate.tasks.lowering_threshold): one job per line (N, dt,
# initial height, length, ramp time) over the grid of lowering speeds; the summary, its figures.
from replicate.tasks.lowering_threshold import sweep as lowering_threshold_sweep, tag as lowering_threshold_tag

LOWERING_THRESHOLD_FIGURES = ["threshold", "records"]


def lowering_threshold_runs(suffix):
    """The lines of the study: the N and dt series and the three protocol series, each once."""
    lines = lowering_threshold_sweep(job_params(config, "lowering_threshold_summary")).runs()
    return [f"results/lowering/threshold/runs/{lowering_threshold_tag(r)}{suffix}" for r in lines]


rule lowering_threshold_run:
    input:
        code=code("lowering_threshold_run"),
    output:
        records="results/lowering/threshold/runs/N{N}_dt{dt}_h{h0}_L{L}_T{T}_records.csv",
        json="results/lowering/threshold/runs/N{N}_dt{dt}_h{h0}_L{L}_T{T}.json",
    params:
        cfg=job("lowering_threshold_run"),
    wildcard_constraints:
        N=r"\d+",
        dt=r"[0-9.e+-]+",
        h0=r"[0-9.]+",
        L=r"[0-9.]+",
        T=r"[0-9.]+",
    log:
        "logs/lowering/threshold/N{N}_dt{dt}_h{h0}_L{L}_T{T}.log",
    benchmark:
        "results/benchmarks/snakemake/lowering_threshold_N{N}_dt{dt}_h{h0}_L{L}_T{T}.tsv"
    script:
        "../scripts/lowering_threshold_run.py"


rule lowering_threshold_summary:
    input:
        runs=lowering_threshold_runs(".json"),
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
        csv="results/lowering/threshold.csv",
        summary="results/lowering/threshold_summary.json",
        records=lowering_threshold_runs("_records.csv"),
        code=code("lowering_threshold_figures"),
    output:
        **figures("lowering", LOWERING_THRESHOLD_FIGURES),
        meta=figure_meta("lowering", LOWERING_THRESHOLD_FIGURES),
    log:
        "logs/lowering/threshold_figures.log",
    script:
        "../scripts/lowering_threshold_figures.py"
