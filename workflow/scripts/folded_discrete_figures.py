"""Rule folded_discrete_figures: the discrete folded chain against the continuum f-family."""
from replicate.logs import logged
from replicate.plots.common import describe
from replicate.plots.folded_discrete import plot_all

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    plot_all(snakemake.input.fall, figures)
    describe(figures, snakemake.rule, snakemake.input)
