"""Rules simulate_<experiment>_<chunk> (and simulate_singles_<first>_<last>, the single runs):
the points of a chunk in one process (gearpipe.batch); for a summary experiment
(sweep.store: summary) also their spectra."""
from gearpipe import batch, pipeline

pipeline.start_log(snakemake.log[0])  # noqa: F821 - injected by Snakemake
params, output = snakemake.params, snakemake.output  # noqa: F821
if params.store == "summary":
    batch.simulate_summary_chunk(params.configs, params.ids, output.runs[0], output.spectra[0],
                                 params.settings, params.axis,
                                 threads=snakemake.threads)  # noqa: F821
else:
    batch.simulate_chunk(params.configs, list(output.runs), params.store,
                         threads=snakemake.threads)  # noqa: F821
