# Section VI: pick-up and impact on a smooth plane, admissibility maps, the kink criterion.


rule admissibility:
    input:
        code=code("admissibility.py", "steady_arch.py", "scenes/admissibility.py"),
    output:
        diagrams="results/admissibility/diagrams.csv",
        sign_map="results/admissibility/sign_map.csv",
        kink_map="results/admissibility/kink_map.csv",
        catenary="results/admissibility/catenary_criterion.csv",
        lowering="results/admissibility/lowering.csv",
        checks="results/admissibility/checks.json",
    params:
        task=TASK,
        cfg=lambda w: scene_params("admissibility"),
        outdir=lambda w, output: os.path.dirname(output.checks),
    log:
        "logs/admissibility/admissibility.log",
    benchmark:
        "results/benchmarks/snakemake/admissibility.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} admissibility --params {params.cfg:q} --outdir {params.outdir} > {log} 2>&1"


rule admissibility_figures:
    input:
        diagrams="results/admissibility/diagrams.csv",
        sign_map="results/admissibility/sign_map.csv",
        kink_map="results/admissibility/kink_map.csv",
        catenary="results/admissibility/catenary_criterion.csv",
        lowering="results/admissibility/lowering.csv",
        code=code("plots/admissibility.py", "plots/common.py"),
    output:
        figures=expand(
            "results/admissibility/figures/{name}.png",
            name=["diagrams", "sign_map", "kink_map", "catenary_criterion", "lowering"],
        ),
    params:
        task=TASK,
        outdir=lambda w, output: os.path.dirname(output.figures[0]),
    log:
        "logs/admissibility/figures.log",
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} admissibility-figures --diagrams {input.diagrams} --sign-map {input.sign_map} "
        "--kink-map {input.kink_map} --catenary {input.catenary} --lowering {input.lowering} "
        "--outdir {params.outdir} > {log} 2>&1"
