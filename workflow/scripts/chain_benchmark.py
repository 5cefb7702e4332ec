"""Rule chain_benchmark: cost per step of the discrete chain against N."""
from replicate.infra.logs import logged
from replicate.tasks.chain import benchmark

with logged(snakemake.log[0]):
    benchmark(snakemake.params.cfg, snakemake.output.csv, snakemake.output.json)
