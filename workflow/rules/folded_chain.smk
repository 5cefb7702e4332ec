# Appendix B: the falling folded chain, one solve per dissipation parameter f.


rule folded_chain_solve:
    input:
        code=code("folded_chain.py", "scenes/folded_chain.py"),
    output:
        history="results/folded_chain/history_f{f}.csv",
        summary="results/folded_chain/summary_f{f}.json",
    params:
        task=TASK,
        cfg=lambda w: scene_params("folded_chain"),
    wildcard_constraints:
        f=r"[0-9.e+-]+",
    log:
        "logs/folded_chain/solve_f{f}.log",
    benchmark:
        "results/benchmarks/snakemake/folded_chain_solve_f{f}.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} folded-chain-solve --f {wildcards.f} --params {params.cfg:q} "
        "--history {output.history} --summary {output.summary} > {log} 2>&1"


rule folded_chain_summary:
    input:
        summaries=expand("results/folded_chain/summary_f{f}.json", f=f_tokens()),
    output:
        summary="results/folded_chain/summary.csv",
        curve="results/folded_chain/fall_time_vs_f.csv",
    params:
        task=TASK,
        cfg=lambda w: scene_params("folded_chain"),
    log:
        "logs/folded_chain/summary.log",
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} folded-chain-summary --params {params.cfg:q} --out {output.summary} "
        "--curve {output.curve} {input.summaries} > {log} 2>&1"


rule folded_chain_pareto:
    input:
        code=code("folded_chain.py", "scenes/folded_chain.py"),
    output:
        table="results/folded_chain/pareto.csv",
        choice="results/folded_chain/pareto_choice.json",
    params:
        task=TASK,
        cfg=lambda w: scene_params("folded_chain"),
        tolerances=lambda w: fidelity_tolerances("folded_chain"),
    log:
        "logs/folded_chain/pareto.log",
    benchmark:
        "results/benchmarks/snakemake/folded_chain_pareto.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} folded-chain-pareto --params {params.cfg:q} --tolerances {params.tolerances:q} "
        "--out {output.table} --choice {output.choice} > {log} 2>&1"


rule folded_chain_benchmark:
    threads: workflow.cores  # alone on the machine: the timings are not shared with other jobs
    input:
        code=code("folded_chain.py", "scenes/folded_chain.py"),
    output:
        "results/benchmarks/folded_chain.json",
    params:
        task=TASK,
        cfg=lambda w: scene_params("folded_chain"),
    log:
        "logs/folded_chain/benchmark.log",
    benchmark:
        "results/benchmarks/snakemake/folded_chain_benchmark.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} folded-chain-benchmark --params {params.cfg:q} --out {output} > {log} 2>&1"


rule folded_chain_figures:
    input:
        summary="results/folded_chain/summary.csv",
        curve="results/folded_chain/fall_time_vs_f.csv",
        pareto="results/folded_chain/pareto.csv",
        choice="results/folded_chain/pareto_choice.json",
        histories=expand("results/folded_chain/history_f{f}.csv", f=f_tokens()),
        code=code("plots/folded_chain.py", "plots/common.py"),
    output:
        figures=expand(
            "results/folded_chain/figures/{name}.png",
            name=["tip_drop", "tip_kinematics", "support_force", "fall_time", "energy", "pareto"],
        ),
    params:
        task=TASK,
        outdir=lambda w, output: os.path.dirname(output.figures[0]),
    log:
        "logs/folded_chain/figures.log",
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} folded-chain-figures --summary {input.summary} --curve {input.curve} "
        "--pareto {input.pareto} --choice {input.choice} --outdir {params.outdir} "
        "{input.histories} > {log} 2>&1"
