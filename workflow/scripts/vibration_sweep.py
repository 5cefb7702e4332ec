"""Rule vibration_sweep: the taut vibrated touchdown over the forcing, its control and its N series."""
from replicate.infra.logs import logged
from replicate.tasks.vibration_sweep import sweep

with logged(snakemake.log[0]):
    out = snakemake.output
    sweep(snakemake.params.cfg, out.csv, out.records, out.json)
