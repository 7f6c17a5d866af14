"""Rules figure_<label>: the figures of one job (gearpipe.figures.jobs) as PNG and PDF (a
damaged input ends the job in one line naming it)."""
from gearpipe import integrity, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    integrity.verify_all(snakemake.input)  # noqa: F821
    out = list(snakemake.output)  # noqa: F821 - PNG and PDF of each figure, in turn
    pipeline.figure_job(
        snakemake.params.names,  # noqa: F821
        dict(snakemake.input.items()),  # noqa: F821
        snakemake.params.model,  # noqa: F821
        [out[i:i + 2] for i in range(0, len(out), 2)],
    )
