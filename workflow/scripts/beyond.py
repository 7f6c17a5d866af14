"""Rule beyond: the "Beyond the paper" report from the registry's sections."""
from gearpipe import beyond, integrity, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
with integrity.one_line_errors():
    beyond.build(snakemake.input.registry, snakemake.output.md, snakemake.output.html)  # noqa: F821
