"""What each Snakemake rule does, as one function of plain arguments (paths, YAML text).

The scripts in ``workflow/scripts/`` only unpack ``snakemake.input/params/output`` and call
one of these, so every rule can also be run, tested and debugged without Snakemake.
Every writer is atomic (temporary file, then rename): a failed job leaves no output.
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from .atomic import PathLike, write_bytes, write_text

log = logging.getLogger("gearpipe.pipeline")

def start_log(path: PathLike) -> None:
    """Send stderr and the package's logging to the job's log file (line-buffered)."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    sys.stderr = open(path, "w", buffering=1)  # lives as long as the job
    logging.basicConfig(stream=sys.stderr, level=logging.INFO, force=True,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")


def warm_numba(flag: PathLike) -> float:
    """Compile (or load from the cache) every kernel function with a short base-case run;
    write ``flag`` with the compile time and numba's cache directory. Returns seconds.

    One process: 6-7 s from an empty cache (D18), while Snakemake runs the jobs that need
    no kernel (the schematics, Table 1) beside it."""
    import numba

    from . import simulate
    from .config import job_config, load

    t0 = time.perf_counter()
    simulate.run(job_config(load(["solver.t_end=0.002", "solver.t_keep=0.001",
                                  "solver.progress=false"])))  # fmt: skip
    elapsed = time.perf_counter() - t0
    cache = numba.config.CACHE_DIR or "numba's default (the source's __pycache__, if writable)"
    write_text(flag, f"numba {numba.__version__}\ncache_dir {cache}\nwarm-up {elapsed:.2f} s\n")
    log.info("kernel ready in %.2f s (cache %s)", elapsed, cache)
    return elapsed


def simulate_point(config_yaml: str, output: PathLike) -> None:
    """One run from its resolved configuration (YAML of the model and solver sections)."""
    from . import simulate

    t0 = time.perf_counter()
    simulate.simulate_to_file(yaml.safe_load(config_yaml), output)
    log.info("wrote %s in %.2f s", output, time.perf_counter() - t0)


def spectrum_file(run: PathLike, settings: Mapping[str, Any], output: PathLike) -> None:
    """Amplitude spectra of one run (see :func:`gearpipe.spectra.spectrum`)."""
    from . import dataset, spectra

    dataset.write(spectra.spectrum(dataset.read(run), settings), output)


def waterfall_file(spectra_files: Sequence[PathLike], axis: str, output: PathLike,
                   chunked: bool = False) -> None:
    """A sweep's spectra stacked along ``axis`` (:func:`gearpipe.spectra.waterfall`, from
    the files one at a time: :func:`gearpipe.stack.waterfall`); ``chunked``: the files are
    the waterfalls of a summary sweep's chunks (:func:`gearpipe.stack.merge`)."""
    from . import dataset, stack

    merge = stack.merge if chunked else stack.waterfall
    dataset.write(merge(spectra_files, axis), output)


def figure_files(name: str, named_inputs: Mapping[str, PathLike], model: Mapping[str, Any],
                 outputs: Sequence[PathLike]) -> None:
    """Draw figure ``name`` from inputs named ``run_<exp>``, ``spectrum_<exp>``,
    ``waterfall_<sweep>`` (others, such as ``code``, are ignored)."""
    from .figures import Inputs, render

    groups: dict[str, dict[str, Path]] = {"run": {}, "spectrum": {}, "waterfall": {}}
    for key, path in named_inputs.items():
        kind, _, label = key.partition("_")
        if kind in groups and label:
            groups[kind][label] = Path(path)
    inputs = Inputs(runs=groups["run"], spectra=groups["spectrum"],
                    waterfalls=groups["waterfall"], model=dict(model))
    render(name, inputs, list(outputs))


def figure_job(names: Sequence[str], named_inputs: Mapping[str, PathLike],
               model: Mapping[str, Any], outputs: Sequence[Sequence[PathLike]]) -> None:
    """The figures of one job (:func:`gearpipe.figures.jobs`: those that read the same
    inputs), each to its own ``outputs`` (PNG and PDF), one after another in this process."""
    if len(names) != len(outputs):
        raise ValueError("figure_job: one list of outputs per figure")
    for name, paths in zip(names, outputs, strict=True):
        figure_files(name, named_inputs, model, paths)


def table1_files(model: Mapping[str, Any], md: PathLike, csv: PathLike) -> None:
    """Table 1 of the paper from the resolved model."""
    from . import table1

    table1.write(model, md, csv)


def gallery_files(names: Sequence[str], pngs: Sequence[PathLike], outputs: Sequence[PathLike],
                  width: int = 1000, max_bytes: int = 200_000,
                  captions: Mapping[str, str] | None = None) -> None:  # fmt: skip
    """Previews of the figures (``width`` px wide, palette PNG under ``max_bytes``) and a
    ``README.md`` beside them with each preview and the paper's caption; ``captions``: the
    figures beyond the paper (not in :data:`gearpipe.figures.FIGURES`) by stem, listed after
    the paper's under their own heading."""
    import io

    from PIL import Image

    from .figures import BY_NAME

    out_pngs = [Path(p) for p in outputs if str(p).endswith(".png")]
    (index,) = [Path(p) for p in outputs if str(p).endswith(".md")]
    rows = ["# Gallery", "",
            "Previews of the figures `snakemake -j2 figures` writes to `results/figures/` "
            "(PNG at 200 dpi and PDF there), beside the paper's captions. "
            "Regenerated by `snakemake -j2 gallery`.", ""]
    beyond_seen = False
    for name, src, dst in zip(names, pngs, out_pngs, strict=True):
        with Image.open(src) as im:
            im = im.convert("RGB")
            w = width
            while True:
                small = im.resize((w, max(1, round(im.height * w / im.width))),
                                  Image.Resampling.LANCZOS).quantize(colors=64)
                buf = io.BytesIO()
                small.save(buf, format="PNG", optimize=True)
                if buf.tell() <= max_bytes or w <= 300:
                    break
                w = int(w * 0.85)
        write_bytes(dst, buf.getvalue())
        if name in BY_NAME:
            spec = BY_NAME[name]
            rows += [f"## Figure {spec.number}: `{name}`", "", f"![{name}]({dst.name})", "",
                     f"*{spec.caption}*", ""]
            continue
        if not beyond_seen:
            beyond_seen = True
            rows += ["## Beyond the paper", "",
                     "Figures of the analyses the paper does not make (`snakemake -j2 "
                     "dynamics`; results/beyond.html holds them with their findings).", ""]
        rows += [f"### `{name}`", "", f"![{name}]({dst.name})", "",
                 f"*{(captions or {})[name]}*", ""]
    write_text(index, "\n".join(rows))


def mesh_run_file(overrides: Sequence[str], output: PathLike) -> None:
    """One run of the mesh-option comparison: the base model with ``overrides``."""
    from .config import load
    from .simulate import simulate_to_file

    simulate_to_file(load(list(overrides)), output)


def mesh_figure_files(model: Mapping[str, Any], off: PathLike, on: PathLike,
                      outputs: Sequence[PathLike]) -> None:
    """The TVMS wave against the mesh position (``outputs[0:2]``, PNG and PDF) and the
    base case with the TVMS off and on (``outputs[2:4]``)."""
    from . import dataset, mesh_figures
    from .figures import style

    out = list(outputs)
    style.save(mesh_figures.tvms_wave(model), out[0:2])
    style.save(mesh_figures.tvms_comparison(dataset.read(off), dataset.read(on)), out[2:4])


def impact_map_files(chunks: Sequence[PathLike], overrides: Sequence[str], nc: PathLike,
                     png: PathLike) -> None:  # fmt: skip
    """The impact-regime map (n1 x backlash): its chunks stacked into NetCDF, drawn as PNG
    and the PDF beside it (:func:`gearpipe.impact_map.map_files`)."""
    from . import impact_map

    impact_map.map_files(chunks, overrides, nc, png)
