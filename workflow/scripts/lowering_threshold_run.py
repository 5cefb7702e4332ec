"""Rule lowering_threshold_run: one line lowered from rest at every configured speed."""
from replicate.infra.logs import logged
from replicate.tasks.lowering_threshold import threshold_one

with logged(snakemake.log[0]):
    w, out = snakemake.wildcards, snakemake.output
    threshold_one(int(w.N), float(w.dt), float(w.h0), float(w.L), float(w.T), snakemake.params.cfg, out.records,
                  out.json)
