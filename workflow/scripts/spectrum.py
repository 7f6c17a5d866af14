"""Rules spectrum_<experiment>_<chunk> (and spectrum_singles_<first>_<last>): amplitude
spectra of a chunk's runs in one process (a damaged run ends the job in one line)."""
from gearpipe import batch, integrity, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    batch.spectrum_chunk(
        list(snakemake.input.runs),  # noqa: F821
        snakemake.params.settings,  # noqa: F821
        list(snakemake.output),  # noqa: F821
    )
