"""Rule impact_figures: the bubble's impact, record by record and in dt."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.impact import plot_impact

with logged(snakemake.log[0]):
    i, out = snakemake.input, snakemake.output
    plot_impact(i.summary, out.impact)
    describe({"impact": out.impact}, snakemake.rule, snakemake.input)
