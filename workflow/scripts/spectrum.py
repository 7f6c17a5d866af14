"""Rule spectrum: amplitude spectra of one run."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.spectrum_file(snakemake.input.run, snakemake.params.settings, snakemake.output[0])  # noqa: F821
