"""Rule bubble_withdrawal_figures: the pick-up's turn width by N, by bending stiffness, and its plateau in time."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.withdrawal import plot_all

with logged(snakemake.log[0]):
    i, out = snakemake.input, snakemake.output
    figures = {k: v for k, v in out.items() if k != "meta"}
    plot_all(i.json, i.runs, figures)
    describe(figures, snakemake.rule, snakemake.input)
