"""Rule admissibility_figures: the figures of section VI, from the results files."""
from replicate.infra.logs import logged
from replicate.plots.admissibility import plot_all
from replicate.plots.common import describe

with logged(snakemake.log[0]):
    figures = {k: v for k, v in snakemake.output.items() if k != "meta"}
    i = snakemake.input
    plot_all(i.diagrams, i.sign_map, i.kink_map, i.catenary, i.lowering, figures)
    describe(figures, snakemake.rule, snakemake.input)
