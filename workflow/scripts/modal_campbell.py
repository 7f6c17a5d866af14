"""Rule modal_campbell: the Campbell diagram's data (results/modal/campbell.nc)."""
from gearpipe import campbell, integrity, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    campbell.campbell_file(snakemake.params.model, snakemake.input.modes,  # noqa: F821
                           snakemake.input.settings, snakemake.output[0])  # noqa: F821
