"""Rule gallery: small previews of every figure and their captions in docs/gallery/."""
from gearpipe import pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
pipeline.gallery_files(snakemake.params.names, list(snakemake.input.pngs), list(snakemake.output),  # noqa: F821
                       captions=dict(snakemake.params.captions))  # noqa: F821
