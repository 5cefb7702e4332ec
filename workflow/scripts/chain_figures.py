"""Rule chain_figures: the figures of the discrete chain, from the results files."""
from replicate.infra.logs import logged
from replicate.plots.chain import plot_all
from replicate.plots.common import describe

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    plot_all({k: v for k, v in snakemake.input.items() if k != "code"}, figures)
    describe(figures, snakemake.rule, snakemake.input)
