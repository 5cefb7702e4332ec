"""Rule vibration_summary: the touchdown against the phase of the motion."""
from replicate.infra.logs import logged
from replicate.tasks.touchdown import vibration_summary

with logged(snakemake.log[0]):
    vibration_summary(snakemake.input.runs, snakemake.params.cfg, snakemake.output.csv, snakemake.output.json,
                     snakemake.params.claims)
