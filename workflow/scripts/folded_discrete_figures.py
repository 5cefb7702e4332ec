"""Rule folded_discrete_figures: the discrete folded chain against the continuum f-family."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.folded_discrete import plot_all

with logged(snakemake.log[0]):
    out = snakemake.output
    figures = {k: v for k, v in out.items() if k not in ("meta", "animation")}
    plot_all(snakemake.input.fall, snakemake.input.frames, snakemake.input.shown, figures, out.animation,
             snakemake.input.gap)
    describe({**figures, "animation": out.animation}, snakemake.rule, snakemake.input)
