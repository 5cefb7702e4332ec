"""Rule vibration_run: the vibrated line at one (N, dt)."""
from replicate.infra.logs import logged
from replicate.tasks.touchdown import vibration_one

with logged(snakemake.log[0]):
    w, out = snakemake.wildcards, snakemake.output
    vibration_one(int(w.N), float(w.dt), snakemake.params.cfg, out.series, out.frames, out.json)
