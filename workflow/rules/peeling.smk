# Appendix C: peeling, Rivlin-Kendall and beyond.


rule peeling:
    input:
        audit="results/symbolic/audit.json",
        code=code("peeling.py", "scenes/peeling.py"),
    output:
        curves="results/peeling/force_curves.csv",
        gap="results/peeling/kendall_gap.csv",
        wave="results/peeling/wave_speed.csv",
        checks="results/peeling/checks.json",
    params:
        task=TASK,
        cfg=lambda w: scene_params("peeling"),
        outdir=lambda w, output: os.path.dirname(output.checks),
    log:
        "logs/peeling/peeling.log",
    benchmark:
        "results/benchmarks/snakemake/peeling.tsv"
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} peeling --params {params.cfg:q} --audit {input.audit} --outdir {params.outdir} "
        "> {log} 2>&1"


rule peeling_figures:
    input:
        curves="results/peeling/force_curves.csv",
        gap="results/peeling/kendall_gap.csv",
        wave="results/peeling/wave_speed.csv",
        code=code("plots/peeling.py", "plots/common.py"),
    output:
        figures=expand(
            "results/peeling/figures/{name}.png", name=["peel_force", "kendall_gap", "wave_speed"]
        ),
    params:
        task=TASK,
        outdir=lambda w, output: os.path.dirname(output.figures[0]),
    log:
        "logs/peeling/figures.log",
    conda:
        "../envs/replicate.yaml"
    shell:
        "{params.task} peeling-figures --curves {input.curves} --gap {input.gap} --wave {input.wave} "
        "--outdir {params.outdir} > {log} 2>&1"
