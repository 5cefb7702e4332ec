"""Rule folded_chain_pareto: error against wall time for every route, and the cheapest per fidelity."""
from replicate.infra.logs import logged
from replicate.tasks.folded_chain import pareto

with logged(snakemake.log[0]):
    cfg = snakemake.params.cfg
    pareto(cfg, cfg["tolerances"], snakemake.output.table, snakemake.output.choice)
