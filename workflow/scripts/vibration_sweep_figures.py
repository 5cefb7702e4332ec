"""Rule vibration_sweep_figures: the sweep map over (omega, A) and the records' reaction against the criterion."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.vibration_sweep import plot_all

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    plot_all(snakemake.input, figures)
    describe(figures, snakemake.rule, snakemake.input)
