"""Rules chain_hanging, chain_falling, chain_energy, chain_heap, chain_pickup: one validation study each."""
from replicate.infra.logs import logged
from replicate.tasks import chain

with logged(snakemake.log[0]):
    study = getattr(chain, snakemake.params.study)
    study(snakemake.params.cfg, **dict(snakemake.output.items()))
