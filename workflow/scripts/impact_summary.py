"""Rule impact_summary: the bubble's impact read record by record, and its reaction converged in dt."""
from replicate.infra.logs import logged
from replicate.tasks.impact import summarize

with logged(snakemake.log[0]):
    i, out = snakemake.input, snakemake.output
    summarize(i.runs, i.series, snakemake.params.cfg, out.csv, out.json, i.taut)
