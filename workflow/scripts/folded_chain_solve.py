"""Rule folded_chain_solve: appendix B for one dissipation parameter f."""
from replicate.infra.logs import logged
from replicate.tasks.folded_chain import solve_one

with logged(snakemake.log[0]):
    solve_one(float(snakemake.wildcards.f), snakemake.params.cfg, snakemake.output.history, snakemake.output.summary)
