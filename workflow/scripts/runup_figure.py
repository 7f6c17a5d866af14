"""Rule runup_figure: the run-up spectrogram."""
from gearpipe import pipeline
from gearpipe.views import runup

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
runup.render(snakemake.input.data, [snakemake.output.png, snakemake.output.pdf])  # noqa: F821
