"""Rule peers_figures: error against wall time, this engine and MuJoCo."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.peers import plot_all

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    plot_all(snakemake.input.csv, figures)
    describe(figures, snakemake.rule, snakemake.input)
