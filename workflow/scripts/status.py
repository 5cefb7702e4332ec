"""Rule status: headline results and claims of the paper against config/expected_results.yaml and config/claims.yaml."""
from replicate.infra.logs import logged
from replicate.reporting.status import run

with logged(snakemake.log[0]):
    files = dict(zip(snakemake.params.names, snakemake.input.files, strict=True))
    run(files, snakemake.input.expected, snakemake.input.claims, snakemake.output.json, snakemake.params.cfg)
