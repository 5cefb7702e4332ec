"""Rule chain_kernels: the chain's stepping kernels, compiled once before the jobs that step a chain."""
from replicate.infra.logs import logged
from replicate.tasks.kernels import compile_kernels

with logged(snakemake.log[0]):
    compile_kernels(snakemake.output.json)
