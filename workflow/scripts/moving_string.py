"""Rule moving_string: the bubble's free pick-up against the moving-string theory."""
from replicate.logs import logged
from replicate.scenes.moving_string import summarize

with logged(snakemake.log[0]):
    i = snakemake.input
    summarize(i.runs, i.series, i.frames, snakemake.params.cfg, snakemake.output.json)
