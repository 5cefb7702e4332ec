"""Rule lowering_threshold_summary: the thresholds of every line, the per-record tally, the claim."""
from replicate.infra.logs import logged
from replicate.tasks.lowering_threshold import threshold_summary

with logged(snakemake.log[0]):
    out = snakemake.output
    threshold_summary(snakemake.input.lines, snakemake.params.cfg, out.csv, out.tally, out.json,
                      snakemake.params.claims)
