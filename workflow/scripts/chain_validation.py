"""Rule chain_validation: the five studies of the discrete chain in one summary."""
from replicate.infra.logs import logged
from replicate.tasks.chain import summarize

with logged(snakemake.log[0]):
    i = snakemake.input
    summarize(i.hanging, i.falling, i.energy, i.heap, i.pickup, snakemake.output.summary)
