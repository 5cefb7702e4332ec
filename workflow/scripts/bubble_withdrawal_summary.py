"""Rule bubble_withdrawal_summary: the table of the withdrawal runs, their studies and claims."""
from replicate.infra.logs import logged
from replicate.tasks.withdrawal_summary import summarize

with logged(snakemake.log[0]):
    summarize(snakemake.input.runs, snakemake.params.cfg, snakemake.output.csv, snakemake.output.json)
