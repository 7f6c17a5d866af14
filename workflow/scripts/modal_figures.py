"""Rule modal_figures: mode shapes and Campbell diagram (PNG and PDF)."""
from gearpipe import integrity, pipeline
from gearpipe.views import campbell, modes

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    out = list(snakemake.output)  # noqa: F821
    modes.mode_shapes_files(snakemake.input.modes, out[0:2])  # noqa: F821
    campbell.campbell_files(snakemake.input.campbell, snakemake.input.settings,  # noqa: F821
                            out[2:4])
