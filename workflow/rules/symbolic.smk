# The sympy audit of every displayed equation and of the relations stated in prose.


rule audit:
    input:
        paper=config["paper"],
        code=code("paper.py", "symbolic/audit.py", "symbolic/shock.py"),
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
