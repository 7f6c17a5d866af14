"""Rule modal_campbell_diagram: the Campbell diagram figure (PNG and PDF)."""
from gearpipe import integrity, pipeline
from gearpipe.views import campbell

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    campbell.campbell_files(snakemake.input.campbell, snakemake.input.settings,  # noqa: F821
                            list(snakemake.output))  # noqa: F821
