# Section VI: pick-up and impact on a smooth plane, admissibility maps, the kink criterion.
ADMISSIBILITY_FIGURES = ["diagrams", "sign_map", "kink_map", "catenary_criterion", "lowering"]


rule admissibility:
    input:
        code=code("admissibility"),
    output:
        diagrams="results/admissibility/diagrams.csv",
        sign_map="results/admissibility/sign_map.csv",
        kink_map="results/admissibility/kink_map.csv",
        catenary="results/admissibility/catenary_criterion.csv",
        lowering="results/admissibility/lowering.csv",
        checks="results/admissibility/checks.json",
    params:
        cfg=job("admissibility"),
    log:
        "logs/admissibility/admissibility.log",
    benchmark:
        "results/benchmarks/snakemake/admissibility.tsv"
    script:
        "../scripts/admissibility.py"


rule admissibility_figures:
    input:
        diagrams="results/admissibility/diagrams.csv",
        sign_map="results/admissibility/sign_map.csv",
        kink_map="results/admissibility/kink_map.csv",
        catenary="results/admissibility/catenary_criterion.csv",
        lowering="results/admissibility/lowering.csv",
        code=code("admissibility_figures"),
    output:
        **figures("admissibility", ADMISSIBILITY_FIGURES),
        meta=figure_meta("admissibility", ADMISSIBILITY_FIGURES),
    log:
        "logs/admissibility/figures.log",
    script:
        "../scripts/admissibility_figures.py"
