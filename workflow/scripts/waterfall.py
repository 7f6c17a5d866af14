"""Rule waterfall: a sweep's spectra stacked along the swept parameter (a damaged spectrum
ends the job in one line)."""
from gearpipe import integrity, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    pipeline.waterfall_file(
        list(snakemake.input.spectra),  # noqa: F821
        snakemake.params.axis,  # noqa: F821
        snakemake.output[0],  # noqa: F821
        chunked=snakemake.params.chunked,  # noqa: F821
    )
