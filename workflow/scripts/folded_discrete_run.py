"""Rule folded_discrete_run: one release of the discrete folded chain."""
from replicate.infra.logs import logged
from replicate.tasks.folded_discrete import run_one

with logged(snakemake.log[0]):
    w = snakemake.wildcards
    run_one(int(w.N), float(w.gap), float(w.dt), w.scheme, snakemake.params.cfg, snakemake.output.json,
            snakemake.output.frames)
