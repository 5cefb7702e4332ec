# The discrete chain engine: validation against exact answers, and its cost per step.


rule chain_validation:
    input:
        code=code("chain/__init__.py", "chain/_kernels.py", "chain/validation.py", "scenes/chain.py"),
    output:
        summary="results/chain_validation/summary.json",
        tables=expand(
            "results/chain_validation/{name}.csv",
            name=["hanging_by_n", "hanging_by_dt", "falling_by_n", "falling_by_dt", "falling_force",
                  "energy_run", "energy_by_dt", "heap_by_n", "heap_by_dt"],
        ),
    params:
        task=TASK,
        cfg=lambda w: scene_params("chain"),
        outdir=lambda w, output: os.path.dirname(output.summary),
    log:
        "logs/chain/validation.log",
    benchmark:
        "results/benchmarks/snakemake/chain_validation.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} chain-validation --params {params.cfg:q} --outdir {params.outdir} > {log} 2>&1"


rule chain_benchmark:
    threads: workflow.cores  # alone on the machine: the timings are not shared with other jobs
    input:
        code=code("chain/__init__.py", "chain/_kernels.py", "chain/validation.py", "scenes/chain.py"),
    output:
        csv="results/benchmarks/chain_cost.csv",
        json="results/benchmarks/chain.json",
    params:
        task=TASK,
        cfg=lambda w: scene_params("chain"),
    log:
        "logs/chain/benchmark.log",
    benchmark:
        "results/benchmarks/snakemake/chain_benchmark.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} chain-benchmark --params {params.cfg:q} --csv {output.csv} --json {output.json} "
        "> {log} 2>&1"


rule chain_figures:
    input:
        rules.chain_validation.output.tables,
        summary="results/chain_validation/summary.json",
        bench="results/benchmarks/chain_cost.csv",
        code=code("plots/chain.py", "plots/common.py"),
    output:
        figures=expand(
            "results/chain_validation/figures/{name}.png",
            name=["hanging_modes", "falling", "energy", "heap", "cost"],
        ),
    params:
        task=TASK,
        indir=lambda w, input: os.path.dirname(input.summary),
        outdir=lambda w, output: os.path.dirname(output.figures[0]),
    log:
        "logs/chain/figures.log",
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} chain-figures --validation {params.indir} --benchmark {input.bench} "
        "--outdir {params.outdir} > {log} 2>&1"
