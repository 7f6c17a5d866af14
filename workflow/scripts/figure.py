"""Rule figure: one figure of gearpipe.figures.FIGURES as PNG and PDF."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.figure_files(
    snakemake.wildcards.figure,  # noqa: F821
    dict(snakemake.input.items()),  # noqa: F821
    snakemake.params.model,  # noqa: F821
    [snakemake.output.png, snakemake.output.pdf],  # noqa: F821
)
