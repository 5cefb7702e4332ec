"""Rule admissibility: section VI, admissibility diagrams and maps, arches and lowering."""
from replicate.infra.logs import logged
from replicate.tasks.admissibility import run

with logged(snakemake.log[0]):
    o = snakemake.output
    run(snakemake.params.cfg, o.diagrams, o.sign_map, o.kink_map, o.catenary, o.lowering, o.checks)
