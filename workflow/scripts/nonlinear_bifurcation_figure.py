"""Rule bifurcation_figure: draw one bifurcation diagram."""
from gearpipe import pipeline
from gearpipe.views import bifurcation

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
bifurcation.figure_files(snakemake.input.diagram, snakemake.wildcards.axis,  # noqa: F821
                         list(snakemake.output))  # noqa: F821
