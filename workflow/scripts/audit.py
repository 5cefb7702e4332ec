"""Rule audit: the sympy audit of every equation, read from the paper."""
from replicate.infra.logs import logged
from replicate.tasks.symbolic import run

with logged(snakemake.log[0]):
    run(snakemake.input.paper, snakemake.output.json, snakemake.output.csv, snakemake.params.cfg)
