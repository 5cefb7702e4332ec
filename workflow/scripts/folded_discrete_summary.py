"""Rule folded_discrete_summary: every release in one table, results/folded_discrete/fall.csv."""
from replicate.logs import logged
from replicate.scenes.folded_discrete import summarize

with logged(snakemake.log[0]):
    summarize(snakemake.input.runs, snakemake.params.cfg, snakemake.output.csv, snakemake.output.json)
