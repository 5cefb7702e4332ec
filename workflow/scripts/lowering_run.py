"""Rule lowering_run: the line lowered at every configured speed, at one (N, dt)."""
from replicate.infra.logs import logged
from replicate.tasks.touchdown import lowering_one

with logged(snakemake.log[0]):
    w, out = snakemake.wildcards, snakemake.output
    lowering_one(int(w.N), float(w.dt), snakemake.params.cfg, out.series, out.frames, out.json)
