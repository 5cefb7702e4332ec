"""Rule folded_discrete_summary: every release in one table, results/folded_discrete/fall.csv; the finite gap,
results/folded_discrete/gap_offsets.csv."""
from replicate.logs import logged
from replicate.scenes.folded_discrete import summarize

with logged(snakemake.log[0]):
    summarize(snakemake.input.runs, snakemake.params.cfg, snakemake.output.csv, snakemake.output.json,
              snakemake.input.gap_runs, snakemake.output.gap_csv)
