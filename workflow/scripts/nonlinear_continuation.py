"""Rule continuation: one up and down speed sweep."""
from gearpipe import continuation, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
continuation.sweep_file(snakemake.wildcards.sweep, snakemake.params.overrides,  # noqa: F821
                        snakemake.output[0])  # noqa: F821
