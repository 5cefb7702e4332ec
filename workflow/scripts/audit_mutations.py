"""Rule audit_mutations: typos planted in every derivable formula, each audited."""
from replicate.infra.logs import logged
from replicate.tasks.symbolic import mutations

with logged(snakemake.log[0]):
    cfg = {**snakemake.params.cfg, "processes": snakemake.threads}
    mutations(snakemake.input.paper, snakemake.input.audit, snakemake.output.csv, snakemake.output.json, cfg,
              snakemake.params.claims)
