"""Rule peers_benchmark: this engine and MuJoCo on the same folded chain, MuJoCo's runs one per core."""
from replicate.infra.logs import logged
from replicate.tasks.peers import benchmark

with logged(snakemake.log[0]):
    benchmark({**snakemake.params.cfg, "processes": snakemake.threads}, snakemake.output.csv, snakemake.output.json)
