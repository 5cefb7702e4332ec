"""Rule peeling_figures: the figures of appendix C, from the results files."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.peeling import plot_all

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    plot_all(snakemake.input.curves, snakemake.input.gap, snakemake.input.wave, figures)
    describe(figures, snakemake.rule, snakemake.input)
