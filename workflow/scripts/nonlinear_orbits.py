"""Rule orbits: orbits, phase portraits and Poincare sections of one of the paper's runs."""
from gearpipe import pipeline
from gearpipe.views import orbits

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
orbits.orbit_files(snakemake.input.run, snakemake.wildcards.case,  # noqa: F821
                   snakemake.output.nc, [snakemake.output.png, snakemake.output.pdf])  # noqa: F821
