"""Rule touchdown_figures: the lowered and the vibrated line, snapshots, Pareto and animations."""
from replicate.infra.logs import logged
from replicate.plots.common import describe
from replicate.plots.touchdown import plot_all

with logged(snakemake.log[0]):
    i, out = snakemake.input, snakemake.output
    figures = {k: v for k, v in out.items() if k not in ("meta", "lowering_animation", "vibration_animation")}
    plot_all(i, figures, out.lowering_animation, out.vibration_animation)
    gifs = {"lowering_animation": out.lowering_animation, "vibration_animation": out.vibration_animation}
    describe({**figures, **gifs}, snakemake.rule, snakemake.input)
