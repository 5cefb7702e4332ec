# The bubble's free pick-up against the axially moving string's characteristics: the predicted
# contact speed (the floor side's wave speed) and the kink's transport, run by run.


rule moving_string:
    input:
        runs=contact_runs("bubble", "results/bubble/runs/N{N}_dt{dt}.json"),
        series=contact_runs("bubble", "results/bubble/runs/N{N}_dt{dt}_series.csv"),
        frames=contact_runs("bubble", "results/bubble/runs/N{N}_dt{dt}_frames.csv"),
        code=code("moving_string"),
    output:
        json="results/bubble/characteristics.json",
    params:
        cfg=job("moving_string"),
    log:
        "logs/bubble/characteristics.log",
    benchmark:
        "results/benchmarks/snakemake/moving_string.tsv"
    script:
        "../scripts/moving_string.py"
