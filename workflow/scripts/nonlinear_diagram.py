"""Rule bifurcation: stack a diagram's chunks and classify every point."""
from gearpipe import bifurcation, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
bifurcation.diagram_file(snakemake.wildcards.axis, snakemake.input.chunks,  # noqa: F821
                         snakemake.params.overrides, snakemake.output[0])  # noqa: F821
