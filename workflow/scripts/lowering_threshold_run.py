"""Rule lowering_threshold_run: every line of the study lowered from rest at every configured speed."""
from replicate.infra.logs import logged
from replicate.tasks.lowering_threshold import threshold_runs

with logged(snakemake.log[0]):
    threshold_runs(snakemake.params.cfg, snakemake.output.records, snakemake.output.json)
