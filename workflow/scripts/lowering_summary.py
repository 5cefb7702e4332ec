"""Rule lowering_summary: the touchdown against the lowering speed, and the thresholds."""
from replicate.infra.logs import logged
from replicate.tasks.touchdown import lowering_summary

with logged(snakemake.log[0]):
    lowering_summary(snakemake.input.runs, snakemake.params.cfg, snakemake.output.csv, snakemake.output.json,
                     snakemake.params.claims)
