# Run-up (docs/model.md, "Run-up"; gearpipe.runup): the base model driven through a ramped
# speed set point, 200 -> 1000 r/min in 20 s (conf/runup/runup.yaml), its spectrograms
# against speed with the order lines and the resonance passages. Part of `dynamics`.
#
#   snakemake -j2 results/figures/runup_spectrogram.png
#
# The run-up sets its own time span: of the pipeline's overrides (--configfile) it takes all
# but solver.t_end and solver.t_keep; config key runup_overrides adds its own
# (e.g. --config 'runup_overrides=["model.driver.ramp_duration=2","solver.t_end=2.5"]').

RUNUP_OVERRIDES = [o for o in OVERRIDES
                   if not o.split("=")[0].lstrip("+~") in ("solver.t_end", "solver.t_keep")]
RUNUP_OVERRIDES += [str(o) for o in config.get("runup_overrides", [])]
RUNUP_FILES = ["results/dynamics/runup.nc"] + [
    f"results/figures/runup_spectrogram.{ext}" for ext in ("png", "pdf")
]
DYNAMICS_FILES += RUNUP_FILES


rule runup:
    """Simulate and analyse the run-up (one job, about half a minute)."""
    input:
        warm="results/.numba_cache/warm.txt",
        settings=str(CONF_DIR / "runup" / "runup.yaml"),
        code=code_inputs("gearpipe.runup.run_file"),
    output:
        "results/dynamics/runup.nc",
    params:
        overrides=RUNUP_OVERRIDES,
        version=VERSION,
    log:
        "results/logs/dynamics/runup.log",
    script:
        "../scripts/runup.py"


rule runup_figure:
    """The run-up spectrogram against speed."""
    input:
        data="results/dynamics/runup.nc",
        code=code_inputs("gearpipe.views.runup.render"),
    output:
        png="results/figures/runup_spectrogram.png",
        pdf="results/figures/runup_spectrogram.pdf",
    params:
        version=VERSION,
    log:
        "results/logs/dynamics/runup_figure.log",
    script:
        "../scripts/runup_figure.py"
