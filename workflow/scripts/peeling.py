"""Rule peeling: appendix C, peel laws, their limits and extremes."""
from replicate.infra.logs import logged
from replicate.tasks.peeling import run

with logged(snakemake.log[0]):
    o = snakemake.output
    run(snakemake.params.cfg, snakemake.input.audit, o.curves, o.gap, o.wave, o.checks, snakemake.params.claims)
