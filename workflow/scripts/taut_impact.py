"""Rule taut_impact: the chain laid onto the floor with its airborne side under tension, every run."""
from replicate.infra.logs import logged
from replicate.tasks.taut_impact import run_all

with logged(snakemake.log[0]):
    run_all(snakemake.params.cfg, snakemake.output.csv, snakemake.output.json)
