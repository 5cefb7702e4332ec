"""Rule lowering_threshold_figures: the thresholds against N, dt and the protocol; reaction against criterion."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.lowering_threshold import plot_all

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    plot_all(snakemake.input, figures)
    describe(figures, snakemake.rule, snakemake.input)
