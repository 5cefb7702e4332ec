# The sympy audit of every displayed equation and of the relations stated in prose.


rule audit:
    input:
        paper=config["paper"],
        code=code("audit"),
    output:
        json="results/symbolic/audit.json",
        csv="results/symbolic/audit.csv",
    params:
        cfg=job("audit"),
    log:
        "logs/symbolic/audit.log",
    benchmark:
        "results/benchmarks/snakemake/audit.tsv"
    script:
        "../scripts/audit.py"


rule audit_mutations:
    input:
        paper=config["paper"],
        audit="results/symbolic/audit.json",
        code=code("audit_mutations"),
    output:
        csv="results/symbolic/mutations.csv",
        json="results/symbolic/mutations.json",
    params:
        cfg=job("audit_mutations"),
        claims=lambda w: audit_claim_groups(),
    threads: workflow.cores
    log:
        "logs/symbolic/mutations.log",
    benchmark:
        "results/benchmarks/snakemake/audit_mutations.tsv"
    script:
        "../scripts/audit_mutations.py"
