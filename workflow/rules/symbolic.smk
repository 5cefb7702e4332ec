# The sympy audit of every displayed equation and of the relations stated in prose.


rule audit:
    input:
        paper=config["paper"],
        code=code("paper.py", "symbolic"),
    output:
        json="results/symbolic/audit.json",
        csv="results/symbolic/audit.csv",
    params:
        task=TASK,
        cfg=lambda w: json.dumps({"paper": config["paper"]}),
    log:
        "logs/symbolic/audit.log",
    benchmark:
        "results/benchmarks/snakemake/audit.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} audit --paper {input.paper:q} --json {output.json} --csv {output.csv} "
        "--params {params.cfg:q} > {log} 2>&1"


rule audit_mutations:
    input:
        paper=config["paper"],
        audit="results/symbolic/audit.json",
        code=code("paper.py", "symbolic"),
    output:
        csv="results/symbolic/mutations.csv",
        json="results/symbolic/mutations.json",
    params:
        task=TASK,
        cfg=lambda w, threads: json.dumps(
            {**scene_settings(config, "symbolic"), "processes": threads}, sort_keys=True
        ),
    threads: workflow.cores
    log:
        "logs/symbolic/mutations.log",
    benchmark:
        "results/benchmarks/snakemake/audit_mutations.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} audit-mutations --paper {input.paper:q} --audit {input.audit:q} --csv {output.csv} --json {output.json} "
        "--params {params.cfg:q} > {log} 2>&1"
