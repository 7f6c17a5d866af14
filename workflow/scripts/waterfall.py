"""Rule waterfall: a sweep's spectra stacked along the swept parameter."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.waterfall_file(list(snakemake.input.spectra), snakemake.params.axis, snakemake.output[0])  # noqa: F821
