"""Rule warm_numba: compile the kernel once into the shared numba cache."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.warm_numba(snakemake.output[0])  # noqa: F821
