# Modes and Campbell diagram (docs/model.md, "Modes and Campbell diagram"): part of `dynamics`.
#
#   snakemake -j2 results/modal/campbell.nc   # results/modal/modes.nc, campbell.nc and figures
#
# Settings: conf/dynamics/modal.yaml. The model is the base model (conf/model + overrides).

MODAL_SETTINGS = str(CONF_DIR / "dynamics" / "modal.yaml")
MODAL_FIGURES = [f"results/figures/{n}.{e}" for n in ("mode_shapes", "campbell_diagram")
                 for e in ("png", "pdf")]
DYNAMICS_FILES += ["results/modal/modes.nc", "results/modal/campbell.nc", *MODAL_FIGURES]


rule modal_modes:
    """Modes linearised at the static equilibrium over the cage angles (a few seconds)."""
    input:
        warm="results/.numba_cache/warm.txt",  # not ancient: docs/decisions.md D11
        settings=MODAL_SETTINGS,
        code=code_inputs("gearpipe.modal.modes_file"),
    output:
        "results/modal/modes.nc",
    params:
        model=lambda w: base_model(),
        version=VERSION,
    priority: 1000  # the report waits for it (see the figure rules)
    log:
        "results/logs/modal/modes.log",
    benchmark:
        "results/benchmarks/modal/modes.tsv"
    script:
        "../scripts/modal_modes.py"


rule modal_campbell:
    """Campbell diagram's data: bands, excitation lines and every crossing over n1."""
    input:
        modes="results/modal/modes.nc",
        settings=MODAL_SETTINGS,
        code=code_inputs("gearpipe.campbell.campbell_file"),
    output:
        "results/modal/campbell.nc",
    params:
        model=lambda w: base_model(),
        version=VERSION,
    priority: 1000  # the report waits for it (see the figure rules)
    log:
        "results/logs/modal/campbell.log",
    benchmark:
        "results/benchmarks/modal/campbell.tsv"
    script:
        "../scripts/modal_campbell.py"


rule modal_mode_shapes:
    """The mode shapes at cage angles 0 (PNG and PDF)."""
    input:
        modes="results/modal/modes.nc",
        code=code_inputs("gearpipe.views.modes.mode_shapes_files"),
    output:
        MODAL_FIGURES[0:2],
    params:
        version=VERSION,
    log:
        "results/logs/modal/mode_shapes.log",
    script:
        "../scripts/modal_mode_shapes.py"


rule modal_campbell_diagram:
    """The Campbell diagram with the crossings marked (PNG and PDF)."""
    input:
        campbell="results/modal/campbell.nc",
        settings=MODAL_SETTINGS,
        code=code_inputs("gearpipe.views.campbell.campbell_files"),
    output:
        MODAL_FIGURES[2:4],
    params:
        version=VERSION,
    log:
        "results/logs/modal/campbell_diagram.log",
    script:
        "../scripts/modal_campbell_diagram.py"
