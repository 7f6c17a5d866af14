# Helpers shared by the rules: the experiments and their points, paths, configurations.
# Everything here is cheap: the points of every experiment are expanded with Hydra's own
# parser (gearpipe.experiments) in about a second.
import os
import sys
from pathlib import Path

import gearpipe
import gearpipe.beyond
import gearpipe.figures
import gearpipe.params
from gearpipe import batch, experiments, integrity
from gearpipe.config import CONF_DIR
from gearpipe.provenance import code_inputs

# Snakemake config (--config / --configfile, e.g. conf/pipeline/tiny.yaml), over the
# settings of conf/pipeline/defaults.yaml:
#   overrides:  Hydra overrides applied to every run (e.g. [solver.t_end=0.3])
#   sweeps:     per experiment, overrides that replace a sweep's values
#               (e.g. {speed: [model.n1=200,600]}), exactly as on Hydra's command line
#   chunk_size: points per simulate job; threads: points a job integrates at once
configfile: str(CONF_DIR / "pipeline" / "defaults.yaml")


OVERRIDES = [str(o) for o in config.get("overrides", [])]
SWEEP_OVERRIDES = {str(k): [str(o) for o in v] for k, v in config.get("sweeps", {}).items()}

# numba's cache of the compiled kernel is numba's own, beside the source (src/gearpipe/
# __pycache__, per checkout, like the .pyc files; NUMBA_CACHE_DIR moves it): warmed once by
# rule warm_numba before the fan-out, kept when results/ is emptied (docs/decisions.md D16)
# each rule's code= input: the package modules the function its script calls imports,
# transitively (gearpipe.provenance); editing one reruns the rule (see also VERSION)
RUN_CODE = code_inputs("gearpipe.batch.simulate_chunk")
SUMMARY_CODE = code_inputs("gearpipe.batch.simulate_summary_chunk")
SPECTRUM_CODE = code_inputs("gearpipe.batch.spectrum_chunk")
VERSION = gearpipe.__version__


def overrides_for(experiment):
    return OVERRIDES + SWEEP_OVERRIDES.get(experiment, [])


EXPERIMENTS = experiments.names()
POINTS = {e: {p.id: p for p in experiments.points(e, overrides_for(e))} for e in EXPERIMENTS}
try:  # every point's values checked at parse time: a bad one ends the command in one line
    experiments.validate_points(p for ps in POINTS.values() for p in ps.values())
except gearpipe.params.ConfigError as e:
    sys.exit(f"gearpipe: error: {e}")
#: experiments built only on request (conf/pipeline/defaults.yaml: on_request): no figure,
#: no line of the report
ON_REQUEST = [e for e in EXPERIMENTS if e in config.get("on_request", [])]
#: every sweep (a waterfall each); SWEEPS, SINGLE: those of the figures and the report
ALL_SWEEPS = [e for e in EXPERIMENTS if experiments.sweep_axis(e)]
SWEEPS = [e for e in ALL_SWEEPS if e not in ON_REQUEST]
SINGLE = [e for e in EXPERIMENTS if not experiments.sweep_axis(e) and e not in ON_REQUEST]
SPECTRUM_SETTINGS = experiments.spectrum_settings(OVERRIDES)
STORE = {e: experiments.store(e) for e in EXPERIMENTS}  # full | summary (gearpipe.storage)
try:
    CHUNK_SIZE, THREADS = int(config["chunk_size"]), int(config["threads"])
    #: per experiment, its points in chunks of at most CHUNK_SIZE: one simulate job each
    CHUNKS = {e: batch.chunks(list(POINTS[e]), CHUNK_SIZE) for e in EXPERIMENTS}
    if THREADS < 1:
        raise ValueError(f"threads={THREADS}: not a positive integer")
except (ValueError, TypeError) as e:
    sys.exit(f"gearpipe: error: {e}")
#: the single runs of the figures and the report (one point each, full storage), chunked
#: together as a sweep's points are: one process for the paper's four runs (D15)
SHARED_SINGLES = [e for e in SINGLE if STORE[e] == "full"]
#: the chunks of runs, a simulate job and a spectrum job each: (experiment or "singles",
#: label) -> its (experiment, point) pairs; a sweep's own chunks, then the single runs'
RUN_CHUNKS = {(e, batch.label(ids)): [(e, p) for p in ids]
              for e in EXPERIMENTS if e not in SHARED_SINGLES for ids in CHUNKS[e]}
RUN_CHUNKS |= {("singles", batch.label(es)): [(e, p) for e in es for p in POINTS[e]]
               for es in batch.chunks(SHARED_SINGLES, CHUNK_SIZE)}
#: the chunk of each point: (experiment, point) -> the (experiment, point) pairs of its chunk
CHUNK_OF = {pair: pairs for pairs in RUN_CHUNKS.values() for pair in pairs}
FIGURES = {f.name: f for f in gearpipe.figures.FIGURES}
#: the figures drawn together, one job each (those reading the same files): label -> names
FIGURE_JOBS = gearpipe.figures.jobs()
#: the sections of "Beyond the paper" (conf/validation/beyond.yaml; rule beyond, the gallery)
BEYOND = gearpipe.beyond.load(gearpipe.beyond.REGISTRY)
# the gallery previews them too unless --config gallery_beyond=false (conf/pipeline/tiny.yaml:
# the analyses beyond the paper do not shrink with the tiny runs)
BEYOND_FIGURES = {f.stem: f for s in BEYOND for f in s.figures}
if not config.get("gallery_beyond", True):
    BEYOND_FIGURES = {}



wildcard_constraints:
    experiment="|".join(EXPERIMENTS),
    sweep="|".join(ALL_SWEEPS) or "(?!)",
    point=r"\d\d\d+",


def run_path(experiment, point):
    return f"results/runs/{experiment}/{point}.nc"


def spectrum_path(experiment, point):
    return f"results/spectra/{experiment}/{point}.nc"


def single_run(experiment):
    """The run of a single-run experiment (its only point)."""
    (point,) = POINTS[experiment]
    return run_path(experiment, point)


def single_spectrum(experiment):
    (point,) = POINTS[experiment]
    return spectrum_path(experiment, point)


def waterfall_inputs(sweep):
    """The spectra a sweep's waterfall stacks: one per point, or one waterfall per chunk
    of a summary sweep (gearpipe.stack.merge)."""
    if STORE[sweep] == "summary":
        return [spectrum_path(sweep, batch.label(ids)) for ids in CHUNKS[sweep]]
    return [spectrum_path(sweep, p) for p in POINTS[sweep]]


def waterfall_path(sweep):
    return f"results/waterfall/{sweep}.nc"


def point_config(wildcards):
    """Resolved configuration (YAML) of one run: a change in conf/ reruns what it changes."""
    return experiments.config_yaml(POINTS[wildcards.experiment][wildcards.point])


def base_model():
    """The resolved base model (conf/model + overrides), for the schematics and Table 1."""
    return experiments.config(experiments.points("fig04", OVERRIDES)[0])["model"]


def figure_inputs(names):
    """Named inputs of the figures ``names`` (one job, FIGURE_JOBS: they read the same
    files): run_<exp>, spectrum_<exp>, waterfall_<sweep>, code."""
    named = {}
    for spec in (FIGURES[n] for n in names):
        for e in spec.runs:
            named[f"run_{e}"] = single_run(e)
            named[f"spectrum_{e}"] = single_spectrum(e)
        for s in spec.waterfalls:
            named[f"waterfall_{s}"] = waterfall_path(s)
    named["code"] = code_inputs("gearpipe.pipeline.figure_job",
                                *(f"gearpipe.figures.{n}" for n in names))
    return named


def figure_files(names):
    """The PNG and PDF of each of the figures ``names``."""
    return [f"results/figures/{n}.{ext}" for n in names for ext in ("png", "pdf")]


FIGURE_FILES = figure_files(FIGURES)
TABLE_FILES = ["results/tables/table1.md", "results/tables/table1.csv"]
REPORT_FILES = ["results/report.md", "results/report.html"]
#: the outputs of the `dynamics` target; each rule file of an analysis beyond the paper
#: (workflow/rules/*.smk) appends its own
DYNAMICS_FILES = []
GALLERY_FILES = [f"docs/gallery/{name}.png" for name in [*FIGURES, *BEYOND_FIGURES]]
GALLERY_FILES += ["docs/gallery/README.md"]
REPORT_INPUTS = {single_run(e) for e in SINGLE} | {single_spectrum(e) for e in SINGLE}
REPORT_INPUTS |= {waterfall_path(s) for s in SWEEPS} | set(FIGURE_FILES[::2])  # the PNGs


def consumers(path):
    """The result files built directly from ``path`` (the edges of the rules below): a
    run's are the spectra of its chunk (one job), a summary chunk's none (its spectra are
    written beside it by the same job)."""
    kind, exp = (*Path(path).parts, "", "")[1:3]
    chunk = CHUNK_OF.get((exp, Path(path).stem), [])
    full = STORE.get(exp) == "full"
    out = [spectrum_path(e, p) for e, p in chunk] if kind == "runs" and full else []
    out += [waterfall_path(exp)] if kind == "spectra" and exp in ALL_SWEEPS else []
    for names in FIGURE_JOBS.values():
        if path in figure_inputs(names).values():
            out += figure_files(names)
    return out + (REPORT_FILES if path in REPORT_INPUTS else [])


# a damaged run, spectrum or waterfall (modified since its .sha256 sidecar was written and
# its SHA-256 differs, or it does not open) is named in one line and removed with everything
# built from it: all rebuilt now. --config verify=all hashes every file (bit rot).
DAMAGED = integrity.heal(workflow, consumers, deep=config.get("verify") == "all")
