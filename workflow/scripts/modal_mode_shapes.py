"""Rule modal_mode_shapes: the mode shapes figure (PNG and PDF)."""
from gearpipe import integrity, pipeline
from gearpipe.views import modes

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    modes.mode_shapes_files(snakemake.input.modes, list(snakemake.output))  # noqa: F821
