# The replication status (headline results against expected values) and the rendered book.


rule status:
    input:
        "results/symbolic/audit.json",
        "results/folded_chain/summary.csv",
        "results/peeling/checks.json",
        "results/admissibility/checks.json",
        "results/chain_validation/summary.json",
        "results/benchmarks/chain.json",
        expected=EXPECTED,
        code=code("status.py"),
    output:
        "results/status/status.json",
    params:
        task=TASK,
    log:
        "logs/book/status.log",
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} status --results results --expected {input.expected} --out {output} > {log} 2>&1"


rule book:
    input:
        "results/symbolic/audit.json",
        "results/symbolic/mutations.json",
        "results/status/status.json",
        "results/folded_chain/summary.csv",
        "results/folded_chain/pareto_choice.json",
        "results/benchmarks/folded_chain.json",
        rules.folded_chain_figures.output.figures,
        rules.peeling_figures.output.figures,
        rules.admissibility_figures.output.figures,
        rules.chain_figures.output.figures,
        "results/benchmarks/chain.json",
        "results/peeling/checks.json",
        "results/admissibility/checks.json",
        sources=sorted(str(p) for p in Path("book").rglob("*") if p.is_file()),
        code=code("book.py", "status.py"),
    output:
        "results/book/html/index.html",
    params:
        task=TASK,
        cfg=lambda w: json.dumps({"fidelity": config["fidelity"]}),
    log:
        "logs/book/book.log",
    benchmark:
        "results/benchmarks/snakemake/book.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} book --src book --results results --out results/book/html --params {params.cfg:q} "
        "> {log} 2>&1"
