"""Rule folded_discrete_summary: every release in one table, results/folded_discrete/fall.csv, and
the folded chain at a finite gap, results/folded_discrete/gap_offsets.csv (the summary's finite_gap)."""
from replicate.infra.logs import logged
from replicate.tasks.folded_discrete import summarize
from replicate.tasks.folded_gap import summarize_gap

with logged(snakemake.log[0]):
    cfg, out = snakemake.params.cfg, snakemake.output
    gap = summarize_gap(snakemake.input.gap_runs, cfg, out.gap_csv)
    summarize(snakemake.input.runs, cfg, out.csv, out.json, blocks={"finite_gap": gap})
