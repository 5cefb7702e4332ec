# Appendix B: the falling folded chain, one solve per dissipation parameter f.
FOLDED_FIGURES = ["tip_drop", "tip_kinematics", "support_force", "fall_time", "energy", "pareto"]


rule folded_chain_solve:
    input:
        code=code("folded_chain_solve"),
    output:
        history="results/folded_chain/history_f{f}.csv",
        summary="results/folded_chain/summary_f{f}.json",
    params:
        cfg=job("folded_chain_solve"),
    wildcard_constraints:
        f=r"[0-9.e+-]+",
    log:
        "logs/folded_chain/solve_f{f}.log",
    benchmark:
        "results/benchmarks/snakemake/folded_chain_solve_f{f}.tsv"
    script:
        "../scripts/folded_chain_solve.py"


rule folded_chain_summary:
    input:
        summaries=expand("results/folded_chain/summary_f{f}.json", f=f_tokens()),
        code=code("folded_chain_summary"),
    output:
        summary="results/folded_chain/summary.csv",
        curve="results/folded_chain/fall_time_vs_f.csv",
        claims="results/folded_chain/claims.json",
    params:
        cfg=job("folded_chain_summary"),
        claims=lambda w: claim_thresholds("folded_chain"),
    log:
        "logs/folded_chain/summary.log",
    script:
        "../scripts/folded_chain_summary.py"


rule folded_chain_pareto:
    input:
        code=code("folded_chain_pareto"),
    output:
        table="results/folded_chain/pareto.csv",
        choice="results/folded_chain/pareto_choice.json",
    params:
        cfg=job("folded_chain_pareto"),
    log:
        "logs/folded_chain/pareto.log",
    benchmark:
        "results/benchmarks/snakemake/folded_chain_pareto.tsv"
    script:
        "../scripts/folded_chain_pareto.py"


rule folded_chain_benchmark:
    threads: workflow.cores  # alone on the machine: the timings are not shared with other jobs
    input:
        code=code("folded_chain_benchmark"),
    output:
        json="results/benchmarks/folded_chain.json",
    params:
        cfg=job("folded_chain_benchmark"),
    log:
        "logs/folded_chain/benchmark.log",
    benchmark:
        "results/benchmarks/snakemake/folded_chain_benchmark.tsv"
    script:
        "../scripts/folded_chain_benchmark.py"


rule folded_chain_figures:
    input:
        summary="results/folded_chain/summary.csv",
        curve="results/folded_chain/fall_time_vs_f.csv",
        pareto="results/folded_chain/pareto.csv",
        choice="results/folded_chain/pareto_choice.json",
        histories=expand("results/folded_chain/history_f{f}.csv", f=f_tokens()),
        code=code("folded_chain_figures"),
    output:
        **figures("folded_chain", FOLDED_FIGURES),
        meta=figure_meta("folded_chain", FOLDED_FIGURES),
    log:
        "logs/folded_chain/figures.log",
    script:
        "../scripts/folded_chain_figures.py"
