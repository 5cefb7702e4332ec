"""Rule folded_chain_summary: the per-f summaries in one table, and the fall time against f."""
from replicate.infra.logs import logged
from replicate.tasks.folded_chain import summarize

with logged(snakemake.log[0]):
    o = snakemake.output
    summarize(snakemake.input.summaries, snakemake.params.cfg, o.summary, o.curve, o.claims, snakemake.params.claims)
