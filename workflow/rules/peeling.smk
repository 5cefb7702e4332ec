# Appendix C: peeling, Rivlin-Kendall and beyond.
PEELING_FIGURES = ["peel_force", "kendall_gap", "wave_speed"]


rule peeling:
    input:
        audit="results/symbolic/audit.json",
        code=code("peeling"),
    output:
        curves="results/peeling/force_curves.csv",
        gap="results/peeling/kendall_gap.csv",
        wave="results/peeling/wave_speed.csv",
        checks="results/peeling/checks.json",
    params:
        cfg=job("peeling"),
        claims=lambda w: claim_thresholds("peeling"),
    log:
        "logs/peeling/peeling.log",
    benchmark:
        "results/benchmarks/snakemake/peeling.tsv"
    script:
        "../scripts/peeling.py"


rule peeling_figures:
    input:
        curves="results/peeling/force_curves.csv",
        gap="results/peeling/kendall_gap.csv",
        wave="results/peeling/wave_speed.csv",
        code=code("peeling_figures"),
    output:
        **figures("peeling", PEELING_FIGURES),
        meta=figure_meta("peeling", PEELING_FIGURES),
    log:
        "logs/peeling/figures.log",
    script:
        "../scripts/peeling_figures.py"
