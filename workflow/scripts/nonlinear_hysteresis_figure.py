"""Rule hysteresis_figure: amplitudes of the up and down sweeps against n1."""
from gearpipe import pipeline
from gearpipe.views import hysteresis

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
sweeps = {k: v for k, v in snakemake.input.items() if k != "code"}  # noqa: F821
hysteresis.figure_files(sweeps, list(snakemake.output))  # noqa: F821
