"""Rule modal_modes: the modes over the cage angles (results/modal/modes.nc)."""
from gearpipe import integrity, modal, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    modal.modes_file(snakemake.params.model, snakemake.input.settings,  # noqa: F821
                     snakemake.output[0])  # noqa: F821
