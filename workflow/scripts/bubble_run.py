"""Rule bubble_run: one run of the chain bubble."""
from replicate.infra.logs import logged
from replicate.tasks.bubble import run_one

with logged(snakemake.log[0]):
    w, out = snakemake.wildcards, snakemake.output
    run_one(int(w.N), float(w.dt), snakemake.params.cfg, out.series, out.frames, out.json)
