# Nonlinear dynamics beyond the paper (docs/nonlinear.md), part of the `dynamics` target:
#   results/figures/orbits_<case>.{png,pdf}          orbits, phase portraits, Poincare points
#   results/dynamics/sections_<case>.nc              their sections, classified
#   results/dynamics/bifurcation_<axis>.nc           Poincare sections against n1 / gamma0
#   results/figures/bifurcation_<axis>.{png,pdf}
#   results/dynamics/hysteresis_<sweep>.nc           up and down speed sweeps (continuation)
#   results/figures/hysteresis_speed.{png,pdf}
import yaml

from gearpipe.views.orbits import CASES as ORBIT_CASES

NONLINEAR_CONF = CONF_DIR / "dynamics"
BIFURCATION_AXES = ["n1", "gamma0"]
BIFURCATION_CHUNKS = {
    a: int(yaml.safe_load((NONLINEAR_CONF / f"bifurcation_{a}.yaml").read_text())["chunks"])
    for a in BIFURCATION_AXES
}
CONTINUATION_SWEEPS = list(
    yaml.safe_load((NONLINEAR_CONF / "continuation.yaml").read_text())["sweeps"]
)


def _figure_pair(name):
    return [f"results/figures/{name}.{ext}" for ext in ("png", "pdf")]


NONLINEAR_FILES = (
    [f"results/dynamics/sections_{c}.nc" for c in ORBIT_CASES]
    + [f for c in ORBIT_CASES for f in _figure_pair(f"orbits_{c}")]
    + [f"results/dynamics/bifurcation_{a}.nc" for a in BIFURCATION_AXES]
    + [f for a in BIFURCATION_AXES for f in _figure_pair(f"bifurcation_{a}")]
    + [f"results/dynamics/hysteresis_{s}.nc" for s in CONTINUATION_SWEEPS]
    + _figure_pair("hysteresis_speed")
)
DYNAMICS_FILES.extend(NONLINEAR_FILES)


rule nonlinear:
    """Only the nonlinear-dynamics part of `dynamics`."""
    input:
        NONLINEAR_FILES,


rule orbits:
    """Orbits and phase portraits of one of the paper's runs, with its Poincare points."""
    input:
        run=lambda w: single_run(ORBIT_CASES[w.case][0]),
        warm="results/.numba_cache/warm.txt",
        conf=str(NONLINEAR_CONF / "orbits.yaml"),
        classify=str(NONLINEAR_CONF / "classify.yaml"),
        code=code_inputs("gearpipe.views.orbits.orbit_files"),
    output:
        nc="results/dynamics/sections_{case}.nc",
        png="results/figures/orbits_{case}.png",
        pdf="results/figures/orbits_{case}.pdf",
    wildcard_constraints:
        case="|".join(ORBIT_CASES),
    params:
        version=VERSION,
    log:
        "results/logs/nonlinear/orbits_{case}.log",
    benchmark:
        "results/benchmarks/nonlinear/orbits_{case}.tsv"
    script:
        "../scripts/nonlinear_orbits.py"


rule bifurcation_chunk:
    """One chunk of a bifurcation diagram's points: runs and their Poincare sections."""
    input:
        warm="results/.numba_cache/warm.txt",
        conf=str(NONLINEAR_CONF / "bifurcation_{axis}.yaml"),
        code=code_inputs("gearpipe.bifurcation.chunk_file"),
    output:
        "results/dynamics/bifurcation_{axis}/chunk_{chunk}.nc",
    wildcard_constraints:
        axis="|".join(BIFURCATION_AXES),
        chunk=r"\d+",
    params:
        overrides=OVERRIDES,
        version=VERSION,
    log:
        "results/logs/nonlinear/bifurcation_{axis}_{chunk}.log",
    benchmark:
        "results/benchmarks/nonlinear/bifurcation_{axis}_{chunk}.tsv"
    script:
        "../scripts/nonlinear_chunk.py"


rule bifurcation:
    """A bifurcation diagram: the chunks stacked, every point classified."""
    input:
        chunks=lambda w: [f"results/dynamics/bifurcation_{w.axis}/chunk_{i}.nc"
                          for i in range(BIFURCATION_CHUNKS[w.axis])],
        classify=str(NONLINEAR_CONF / "classify.yaml"),
        code=code_inputs("gearpipe.bifurcation.diagram_file"),
    output:
        "results/dynamics/bifurcation_{axis}.nc",
    wildcard_constraints:
        axis="|".join(BIFURCATION_AXES),
    params:
        overrides=OVERRIDES,
        version=VERSION,
    log:
        "results/logs/nonlinear/bifurcation_{axis}.log",
    script:
        "../scripts/nonlinear_diagram.py"


rule bifurcation_figure:
    input:
        diagram="results/dynamics/bifurcation_{axis}.nc",
        code=code_inputs("gearpipe.views.bifurcation.figure_files"),
    output:
        _figure_pair("bifurcation_{axis}"),
    wildcard_constraints:
        axis="|".join(BIFURCATION_AXES),
    params:
        version=VERSION,
    log:
        "results/logs/nonlinear/bifurcation_figure_{axis}.log",
    script:
        "../scripts/nonlinear_bifurcation_figure.py"


rule continuation:
    """One up and down speed sweep: each point starts from the previous one's final state."""
    input:
        warm="results/.numba_cache/warm.txt",
        conf=str(NONLINEAR_CONF / "continuation.yaml"),
        code=code_inputs("gearpipe.continuation.sweep_file"),
    output:
        "results/dynamics/hysteresis_{sweep}.nc",
    wildcard_constraints:
        sweep="|".join(CONTINUATION_SWEEPS),
    params:
        overrides=OVERRIDES,
        version=VERSION,
    log:
        "results/logs/nonlinear/continuation_{sweep}.log",
    benchmark:
        "results/benchmarks/nonlinear/continuation_{sweep}.tsv"
    script:
        "../scripts/nonlinear_continuation.py"


rule hysteresis_figure:
    input:
        **{s: f"results/dynamics/hysteresis_{s}.nc" for s in CONTINUATION_SWEEPS},
        code=code_inputs("gearpipe.views.hysteresis.figure_files"),
    output:
        _figure_pair("hysteresis_speed"),
    params:
        version=VERSION,
    log:
        "results/logs/nonlinear/hysteresis_figure.log",
    script:
        "../scripts/nonlinear_hysteresis_figure.py"
