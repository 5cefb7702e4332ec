"""Rule bubble_figures: snapshots, histories, convergence, Pareto and the animation of the bubble."""
from replicate.infra.logs import logged
from replicate.plots.bubble import plot_all
from replicate.plots.common import describe

with logged(snakemake.log[0]):
    i, out = snakemake.input, snakemake.output
    figures = {k: v for k, v in out.items() if k not in ("meta", "animation")}
    plot_all(i.kinks, i.summary, i.series, i.frames, snakemake.params.shown, figures, out.animation)
    describe({**figures, "animation": out.animation}, snakemake.rule, snakemake.input)
