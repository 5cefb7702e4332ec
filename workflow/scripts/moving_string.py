"""Rule moving_string: the bubble's free pick-up against the moving-string theory."""
from replicate.infra.logs import logged
from replicate.tasks.moving_string import summarize

with logged(snakemake.log[0]):
    i = snakemake.input
    summarize(i.runs, i.series, i.frames, snakemake.params.cfg, snakemake.output.json)
