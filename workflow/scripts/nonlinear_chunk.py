"""Rule bifurcation_chunk: run one chunk of a bifurcation diagram's points."""
from gearpipe import bifurcation, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
bifurcation.chunk_file(snakemake.wildcards.axis, int(snakemake.wildcards.chunk),  # noqa: F821
                       snakemake.params.overrides, snakemake.output[0])  # noqa: F821
