"""Rule runup: simulate and analyse the run-up."""
from gearpipe import pipeline, runup

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
runup.run_file(snakemake.params.overrides, snakemake.output[0])  # noqa: F821
