"""Rule bubble_withdrawal_run: one run of the bubble's withdrawal study."""
from replicate.infra.logs import logged
from replicate.tasks.withdrawal import run_one

with logged(snakemake.log[0]):
    w = snakemake.wildcards
    run_one(float(w.tau), int(w.N), float(w.dt), float(w.B), float(w.R), snakemake.params.cfg, snakemake.output.json)
