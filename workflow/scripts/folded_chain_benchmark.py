"""Rule folded_chain_benchmark: the default route timed on the full history."""
from replicate.infra.logs import logged
from replicate.tasks.folded_chain import benchmark

with logged(snakemake.log[0]):
    benchmark(snakemake.params.cfg, snakemake.output.json)
