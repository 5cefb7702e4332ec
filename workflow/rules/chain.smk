# The discrete chain engine: five validation studies against exact answers (one rule each, run
# in parallel), their summary, and the cost per step.
CHAIN_FIGURES = ["hanging_modes", "falling", "energy", "heap", "cost"]


rule chain_kernels:  # every rule whose code steps a chain reads its output (common.smk: code)
    priority: 50  # first: the jobs that step a chain wait for it
    input:
        code=code("chain_kernels"),
    output:
        json=KERNELS,
    log:
        "logs/chain/kernels.log",
    benchmark:
        "results/benchmarks/snakemake/chain_kernels.tsv"
    script:
        "../scripts/chain_kernels.py"


rule chain_hanging:
    input:
        code=code("chain_study"),
    output:
        by_n_csv="results/chain_validation/hanging_by_n.csv",
        by_dt_csv="results/chain_validation/hanging_by_dt.csv",
        out_json="results/chain_validation/hanging.json",
    params:
        study="hanging",
        cfg=job("chain_hanging"),
    log:
        "logs/chain/hanging.log",
    benchmark:
        "results/benchmarks/snakemake/chain_hanging.tsv"
    script:
        "../scripts/chain_study.py"


rule chain_falling:
    input:
        code=code("chain_study"),
    output:
        by_n_csv="results/chain_validation/falling_by_n.csv",
        by_dt_csv="results/chain_validation/falling_by_dt.csv",
        force_csv="results/chain_validation/falling_force.csv",
        out_json="results/chain_validation/falling.json",
    params:
        study="falling",
        cfg=job("chain_falling"),
    log:
        "logs/chain/falling.log",
    benchmark:
        "results/benchmarks/snakemake/chain_falling.tsv"
    script:
        "../scripts/chain_study.py"


rule chain_energy:
    input:
        code=code("chain_study"),
    output:
        run_csv="results/chain_validation/energy_run.csv",
        by_dt_csv="results/chain_validation/energy_by_dt.csv",
        out_json="results/chain_validation/energy.json",
    params:
        study="energy",
        cfg=job("chain_energy"),
    log:
        "logs/chain/energy.log",
    benchmark:
        "results/benchmarks/snakemake/chain_energy.tsv"
    script:
        "../scripts/chain_study.py"


rule chain_heap:
    input:
        code=code("chain_study"),
    output:
        by_n_csv="results/chain_validation/heap_by_n.csv",
        by_dt_csv="results/chain_validation/heap_by_dt.csv",
        out_json="results/chain_validation/heap.json",
    params:
        study="heap",
        cfg=job("chain_heap"),
    log:
        "logs/chain/heap.log",
    benchmark:
        "results/benchmarks/snakemake/chain_heap.tsv"
    script:
        "../scripts/chain_study.py"


rule chain_pickup:
    input:
        code=code("chain_study"),
    output:
        by_dt_csv="results/chain_validation/pickup_by_dt.csv",
        energy_csv="results/chain_validation/pickup_energy_by_dt.csv",
        out_json="results/chain_validation/pickup.json",
    params:
        study="pickup",
        cfg=job("chain_pickup"),
    log:
        "logs/chain/pickup.log",
    benchmark:
        "results/benchmarks/snakemake/chain_pickup.tsv"
    script:
        "../scripts/chain_study.py"


rule chain_validation:
    input:
        hanging="results/chain_validation/hanging.json",
        falling="results/chain_validation/falling.json",
        energy="results/chain_validation/energy.json",
        heap="results/chain_validation/heap.json",
        pickup="results/chain_validation/pickup.json",
        code=code("chain_validation"),
    output:
        summary="results/chain_validation/summary.json",
    log:
        "logs/chain/validation.log",
    script:
        "../scripts/chain_validation.py"


rule chain_benchmark:
    threads: workflow.cores  # alone on the machine: the timings are not shared with other jobs
    input:
        code=code("chain_benchmark"),
    output:
        csv="results/benchmarks/chain_cost.csv",
        json="results/benchmarks/chain.json",
    params:
        cfg=job("chain_benchmark"),
    log:
        "logs/chain/benchmark.log",
    benchmark:
        "results/benchmarks/snakemake/chain_benchmark.tsv"
    script:
        "../scripts/chain_benchmark.py"


rule chain_figures:
    input:
        hanging_by_n="results/chain_validation/hanging_by_n.csv",
        hanging_by_dt="results/chain_validation/hanging_by_dt.csv",
        falling_force="results/chain_validation/falling_force.csv",
        falling_by_n="results/chain_validation/falling_by_n.csv",
        falling_by_dt="results/chain_validation/falling_by_dt.csv",
        energy_run="results/chain_validation/energy_run.csv",
        heap_by_n="results/chain_validation/heap_by_n.csv",
        heap_by_dt="results/chain_validation/heap_by_dt.csv",
        cost="results/benchmarks/chain_cost.csv",
        code=code("chain_figures"),
    output:
        **figures("chain_validation", CHAIN_FIGURES),
        meta=figure_meta("chain_validation", CHAIN_FIGURES),
    log:
        "logs/chain/figures.log",
    script:
        "../scripts/chain_figures.py"
