"""Rule bubble_summary: the kinks of every bubble run, and their convergence."""
from replicate.infra.logs import logged
from replicate.tasks.bubble import summarize

with logged(snakemake.log[0]):
    summarize(snakemake.input.runs, snakemake.params.cfg, snakemake.output.csv, snakemake.output.json)
