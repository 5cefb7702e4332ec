"""Rule audit: the sympy audit of every equation, read from the paper."""
from replicate.logs import logged
from replicate.scenes.symbolic import run

with logged(snakemake.log[0]):
    run(snakemake.input.paper, snakemake.output.json, snakemake.output.csv, snakemake.params.cfg)
