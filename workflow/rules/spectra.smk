# Amplitude spectra of every run, a chunk per job (the chunks of the runs), and the
# waterfalls (3D spectra) of every sweep. A new spectrum window reruns only these.
# A summary experiment (sweep.store: summary) keeps no time series: its spectra come from
# its simulate chunks (a temporary waterfall per chunk, merged into the sweep's).


for (_group, _label), _pairs in RUN_CHUNKS.items():
    if STORE[_pairs[0][0]] == "summary":
        continue

    rule:
        # One-sided amplitude spectra of the 16 coordinates over each run's kept window.
        name:
            f"spectrum_{_group}_{_label}"
        group:
            f"chunk_{_group}_{_label}"  # one SLURM job with its runs (profiles/slurm)
        input:
            runs=[run_path(e, p) for e, p in _pairs],
            code=SPECTRUM_CODE,
        output:
            [spectrum_path(e, p) for e, p in _pairs],
        params:
            settings=SPECTRUM_SETTINGS,
            version=VERSION,
        priority: 1000 + len(_pairs)
        log:
            f"results/logs/spectrum/{_group}/{_label}.log",
        benchmark:
            f"results/benchmarks/spectrum/{_group}/{_label}.tsv"
        script:
            "../scripts/spectrum.py"


rule waterfall:
    """A sweep's spectra stacked along the swept parameter (a real coordinate with units)."""
    input:
        # a summary sweep's: the (temporary) waterfalls of its chunks, with their sidecars
        spectra=lambda w: waterfall_inputs(w.sweep),
        sidecars=lambda w: [f + ".sha256" for f in waterfall_inputs(w.sweep)]
        if STORE[w.sweep] == "summary" else [],
        code=code_inputs("gearpipe.pipeline.waterfall_file"),
    output:
        "results/waterfall/{sweep}.nc",
    params:
        axis=lambda w: experiments.sweep_axis(w.sweep),
        chunked=lambda w: STORE[w.sweep] == "summary",
        version=VERSION,
    # as soon as its spectra are there, before the figure jobs that are ready (1000): a
    # waterfall takes a second or two, and its figures must not be left for the end
    priority: 2000
    log:
        "results/logs/waterfall/{sweep}.log",
    benchmark:
        "results/benchmarks/waterfall/{sweep}.tsv"
    script:
        "../scripts/waterfall.py"
