"""Rule simulate: one run from the resolved configuration in the rule's params."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.simulate_point(snakemake.params.config, snakemake.output[0])  # noqa: F821
