"""Rule book: the jupyter-book from book/ and the results files, built offline."""
from replicate.reporting.book import build
from replicate.infra.logs import logged

with logged(snakemake.log[0]):
    files = dict(zip(snakemake.params.names, snakemake.input.files, strict=True))
    figures = dict(zip(snakemake.params.figure_names, snakemake.input.figures, strict=True))
    build(snakemake.params.src, files, figures, snakemake.output.html, snakemake.output.record, snakemake.params.cfg)
