"""Rule folded_chain_figures: the figures of appendix B, from the results files."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.folded_chain import plot_all

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    i = snakemake.input
    plot_all(i.summary, i.curve, i.histories, i.pareto, i.choice, figures)
    describe(figures, snakemake.rule, snakemake.input)
