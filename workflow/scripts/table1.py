"""Rule table1: the parameter table of the base model as Markdown and CSV."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.table1_files(snakemake.params.model, snakemake.output.md, snakemake.output.csv)  # noqa: F821
