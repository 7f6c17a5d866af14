# The runs of every experiment, a chunk of points per job: results/runs/<experiment>/<point>.nc
#
# A chunk (CHUNK_SIZE points of one experiment, conf/pipeline/defaults.yaml; --config
# chunk_size=N) is one job, one process: the kernel is loaded once for its points
# (gearpipe.batch). Each chunk is a rule of its own, simulate_<experiment>_<first>_<last>,
# whose params hold its points' resolved configurations: editing one point reruns its chunk.
# The single runs of the figures share chunks: simulate_singles_<first>_<last> (experiments).


rule warm_numba:
    """Compile the numba kernel once into the shared cache before the runs fan out
    (parallel processes compiling the same cached function can corrupt the cache)."""
    input:
        code=code_inputs("gearpipe.pipeline.warm_numba"),
    output:
        "results/.numba_cache/warm.txt",
    log:
        "results/logs/warm_numba.log",
    benchmark:
        "results/benchmarks/warm_numba.tsv"
    params:
        version=VERSION,
    # first of all, beside the jobs that need no kernel (D18)
    priority: 10000
    script:
        "../scripts/warm_numba.py"


for (_group, _label), _pairs in RUN_CHUNKS.items():
    _exp = _pairs[0][0]  # a summary chunk's, or the first run's
    _summary = STORE[_exp] == "summary"  # then all its points are of _exp, labelled _label
    _ids = [p for _, p in _pairs]

    rule:
        # Static equilibrium, RK4 integration and the NetCDF of each point of a chunk;
        # a summary experiment's chunk: one file of its points' summaries and one of
        # their spectra (the time series is not kept), gearpipe.storage
        name:
            f"simulate_{_group}_{_label}"
        group:
            f"chunk_{_group}_{_label}"  # one SLURM job with its spectra (profiles/slurm)
        input:
            warm="results/.numba_cache/warm.txt",  # not ancient: see docs/decisions.md D11
            code=SUMMARY_CODE if _summary else RUN_CODE,
        output:
            # a summary chunk: one file of its points, and its spectra's waterfall
            runs=[run_path(_exp, _label)] if _summary else [run_path(e, p) for e, p in _pairs],
            spectra=[temp(spectrum_path(_exp, _label))] if _summary else [],
            sidecars=[temp(spectrum_path(_exp, _label) + ".sha256")] if _summary else [],
        params:
            # a function: written out only for the chunks of the jobs planned (the
            # on-request sweep's 1001 points are not, in `figures`)
            configs=lambda w, _pairs=_pairs: [experiments.config_yaml(POINTS[e][p])
                                              for e, p in _pairs],
            ids=_ids,
            store=STORE[_exp],
            axis=experiments.sweep_axis(_exp),
            settings=SPECTRUM_SETTINGS if _summary else {},
            version=VERSION,
        threads: THREADS
        # the longest chains first (a large chunk -> its spectra -> waterfall -> figure);
        # then what their results wait for (rules figure, waterfall: 1000)
        priority: 1000 + len(_pairs)
        log:
            f"results/logs/simulate/{_group}/{_label}.log",
        benchmark:
            f"results/benchmarks/simulate/{_group}/{_label}.tsv"
        resources:
            mem_mb=1000,
            runtime=lambda wildcards, input, threads, _n=len(_pairs): 5 + _n // (20 * threads),
        script:
            "../scripts/simulate.py"
