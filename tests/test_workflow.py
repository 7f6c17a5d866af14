"""The Snakemake workflow: the DAG plans every output, the SLURM profile plans it too, and a
tiny configuration runs end to end, produces every figure and table, and is then up to date."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr

from gearpipe import __version__, batch, integrity
from gearpipe import experiments as E
from gearpipe import figures as F
from gearpipe.figures import FIGURES, jobs

ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / "conf" / "pipeline" / "tiny.yaml"


def snakemake(*args: str, cwd: Path, timeout: float = 900, numba_cache: Path | None = None,
              env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    """Snakemake on the repository's Snakefile in ``cwd``; numba's cache is its default
    (beside the source, warmed by tests/conftest.py) unless ``numba_cache`` is given;
    ``env``: variables added to the environment."""
    env = {**os.environ, **(env or {})}
    env.pop("NUMBA_CACHE_DIR", None)
    if numba_cache is not None:
        env["NUMBA_CACHE_DIR"] = str(numba_cache)
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(cwd), *args]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, timeout=timeout)


#: the rules of one chunk of runs or spectra (workflow/rules/simulate.smk, spectra.smk): of a
#: sweep's points, or of single runs (simulate_singles_<first>_<last>, experiment names)
_NAMES = "|".join(E.names())
CHUNK_RULE = re.compile(
    rf"^(simulate|spectrum)_(({_NAMES})_\d+_\d+|singles_({_NAMES})_({_NAMES}))$")
#: the rules of the figure jobs (workflow/rules/figures.smk): figure_<label>, e.g. figure_fig04_05
FIGURE_RULE = re.compile(r"^(figure)_fig\d\d(_\d\d)?$")


def job_counts(out: str) -> dict[str, int]:
    """The 'Job stats' table of a dry run: rule -> number of jobs; the chunk rules
    ``simulate_<experiment>_<first>_<last>`` count as ``simulate`` (``spectrum`` alike),
    the figure jobs ``figure_<label>`` as ``figure``."""
    counts: dict[str, int] = {}
    m = re.search(r"Job stats:\n(.*?)\n\n", out, re.S)
    if m is None:
        return counts
    for line in m.group(1).splitlines()[2:]:
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit() and parts[0] != "total":
            chunk = CHUNK_RULE.match(parts[0]) or FIGURE_RULE.match(parts[0])
            name = chunk.group(1) if chunk else parts[0]
            counts[name] = counts.get(name, 0) + int(parts[1])
    return counts


#: the single runs of the figures (one point each), one chunk: simulate_singles_<first>_<last>
SINGLES = [e for e in E.names() if not E.sweep_axis(e) and E.store(e) == "full"]
SINGLES_LABEL = batch.label(SINGLES)


def n_chunks(experiments: list[str], size: int = 126) -> int:
    """Chunks of the experiments' points (conf/pipeline/defaults.yaml: 126 a chunk)."""
    return sum(len(batch.chunks([p.id for p in E.points(e)], size)) for e in experiments)


#: modules the workflow's parse must not import (each start of Snakemake, and of each of
#: its cluster jobs, would pay for them: 0.7 s for xarray and matplotlib together)
HEAVY = ("xarray", "matplotlib", "numba", "scipy", "netCDF4", "sympy")


@pytest.mark.workflow
def test_dry_run_plans_every_output(tmp_path: Path) -> None:
    """Every output planned, the single runs of the figures in one chunk (one process for
    the four paper runs, docs/decisions.md D15), and no heavy module imported to plan."""
    r = snakemake("-n", "figures", cwd=tmp_path, env={"PYTHONPROFILEIMPORTTIME": "1"})
    assert r.returncode == 0, r.stdout + r.stderr
    imported = {line.split("|")[-1].strip() for line in r.stderr.splitlines()
                if line.startswith("import time:")}
    assert "gearpipe.experiments" in imported  # the import log is there
    assert not imported & set(HEAVY), sorted(imported & set(HEAVY))
    counts = job_counts(r.stdout)
    paper = [e for e in E.names() if E.store(e) == "full"]  # speed_fine: not in figures
    sweeps = [e for e in paper if E.sweep_axis(e)]
    n_points = sum(len(E.points(e)) for e in paper)
    assert len(SINGLES) >= 4 and counts["warm_numba"] == 1
    assert f"simulate_singles_{SINGLES_LABEL}" in r.stdout
    assert counts["simulate"] == counts["spectrum"] == n_chunks(sweeps) + 1 < n_points
    assert n_points >= 3 + 33 + 11 + 31
    assert counts["waterfall"] == len(sweeps)
    # the figures that read the same files are one job each: 15 figures in 7 jobs
    assert counts["figure"] == len(jobs()) < len(FIGURES)
    assert "figure_fig04_05" in r.stdout and "figure_fig08" in r.stdout
    assert counts["table1"] == 1 and counts["report"] == 1
    # the report's Campbell citations (docs/decisions.md D17): the two modal jobs, no runs
    assert counts["modal_modes"] == counts["modal_campbell"] == 1


@pytest.mark.workflow
def test_slurm_profile_plans_the_dag(tmp_path: Path) -> None:
    r = snakemake("--profile", str(ROOT / "profiles" / "slurm"), "-n", "figures", cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert job_counts(r.stdout)["figure"] == len(jobs())


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A working directory in which the tiny pipeline (figures and gallery) has run once,
    with an empty numba cache of its own (``numba/``), so that the warm-up compiles."""
    tmp_path = tmp_path_factory.mktemp("tiny")
    r = snakemake("-j2", "figures", "gallery", "--configfile", str(TINY), cwd=tmp_path,
                  timeout=1800, numba_cache=tmp_path / "numba")  # about a minute alone
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return tmp_path


@pytest.mark.workflow
@pytest.mark.slow
def test_tiny_pipeline_end_to_end(tiny: Path) -> None:
    tmp_path = tiny
    res = tmp_path / "results"
    gallery = tmp_path / "docs" / "gallery"
    for spec in FIGURES:
        assert 5000 < (gallery / f"{spec.name}.png").stat().st_size < 200_000
        assert spec.caption in (gallery / "README.md").read_text()
    for spec in FIGURES:
        for ext in ("png", "pdf"):
            f = res / "figures" / f"{spec.name}.{ext}"
            assert f.stat().st_size > 5000, f
    assert (res / "tables" / "table1.md").read_text().count("|") > 50
    assert (res / "tables" / "table1.csv").read_text().startswith("parameter,")
    assert (res / "report.md").stat().st_size > 0 and (res / "report.html").stat().st_size > 0
    # the warm-up compiled the kernel and said so, with no warning
    warm = (res / "logs" / "warm_numba.log").read_text()
    assert "kernel ready" in warm and "WARNING" not in warm, warm
    ncs = sorted(res.glob("runs/*/*.nc")) + sorted(res.glob("spectra/*/*.nc"))
    ncs += sorted(res.glob("waterfall/*.nc"))
    assert len(ncs) > 20
    for f in ncs:
        with xr.open_dataset(f, engine="netcdf4") as ds:
            assert ds.attrs["gearpipe_version"] == __version__
            assert "model:" in ds.attrs.get("config", ds.attrs.get("configs", ""))
            for name in ds.variables:
                assert {"units", "long_name"} <= set(ds[name].attrs), (f, name)
    with xr.open_dataset(res / "waterfall" / "speed.nc", engine="netcdf4") as w:
        assert list(w.n1.values) == [300.0, 600.0, 900.0] and w.n1.attrs["units"] == "rpm"
    assert (res / "benchmarks" / "simulate" / "singles" / f"{SINGLES_LABEL}.tsv").exists()
    # numba compiled once, in warm_numba, into the cache it was given: no job wrote to the
    # cache after it
    warm = res / ".numba_cache" / "warm.txt"
    assert f"cache_dir {tmp_path / 'numba'}" in warm.read_text()
    cached = [f for f in (tmp_path / "numba").rglob("*") if f.suffix in (".nbi", ".nbc")]
    assert cached and all(f.stat().st_mtime <= warm.stat().st_mtime for f in cached)
    assert (res / "logs" / "simulate" / "singles" / f"{SINGLES_LABEL}.log").read_text().strip()

    # right after a full run nothing is left to do
    r = snakemake("-n", "figures", "--configfile", str(TINY), cwd=tmp_path)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout, r.stdout

    # one changed value reruns only what depends on it: the chunk of one clearance point
    changed = tmp_path / "changed.yaml"
    changed.write_text(TINY.read_text().replace("1.5e-5\"]", "1.4e-5\"]"))
    r = snakemake("-n", "figures", "--configfile", str(changed), cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    counts = job_counts(r.stdout)
    clearance_figs = sum(1 for names in jobs().values()  # the jobs of its figures
                         if any("clearance" in F.BY_NAME[n].waterfalls for n in names))
    expected = {"simulate": 1, "spectrum": 1, "waterfall": 1, "figure": clearance_figs,
                "report": 1, "figures": 1}
    assert counts == expected, counts


@pytest.mark.workflow
@pytest.mark.slow
def test_tiny_report_cites_the_campbell_crossing_of_the_f3_peak(tiny: Path) -> None:
    """The tiny pipeline's report: the Figure 8 f3 peak claim cites what the Campbell
    diagram that `figures` built says of the speed sweep's peak (gearpipe.crossings)."""
    from gearpipe import crossings, dataset
    from gearpipe.measures import sweep_line

    res = tiny / "results"
    x, y = sweep_line(dataset.read(res / "waterfall" / "speed.nc"), "x1", "f3")
    cite = crossings.cite(res / "modal" / "campbell.nc", "f3", x, y)
    assert cite.peak_n1 == x[y.argmax()]
    text = (res / "report.md").read_text()
    summary, rest = text.split("## Disagreements explained")
    row = next(r for r in summary.splitlines() if r.startswith("| `fig8-x1-f3-peak-900` |"))
    assert cite.text() in row and f"at n1 = {cite.peak_n1:.0f} (range" in row
    section = rest.split("## Sweep resonances and the Campbell diagram")[1]
    cited = cite.crossing.text() if cite.crossing else "none"
    assert f"| `fig8-x1-f3-peak-900` | f3 of x1 | {cite.peak_n1:.0f} | {cited}" in section


def mtimes(root: Path, pattern: str) -> dict[str, int]:
    return {str(p.relative_to(root)): p.stat().st_mtime_ns for p in sorted(root.glob(pattern))}


@pytest.mark.workflow
@pytest.mark.slow
def test_damaged_results_heal_in_one_invocation(tiny: Path) -> None:
    """A truncated and a garbled run are named in one line each, and one ``snakemake
    figures`` rebuilds them and everything built from them, and nothing else (it used to
    fail with an HDF error, and then have nothing to do with the damaged run in place)."""
    res = tiny / "results"
    truncated, garbled = res / "runs" / "speed" / "001.nc", res / "runs" / "torque" / "002.nc"
    data = truncated.read_bytes()
    truncated.write_bytes(data[: len(data) // 3])
    data = bytearray(garbled.read_bytes())
    mid = len(data) // 2
    data[mid: mid + 100] = bytes(b ^ 0xFF for b in data[mid: mid + 100])
    garbled.write_bytes(bytes(data))
    before = {**mtimes(tiny, "results/runs/*/*.nc"), **mtimes(tiny, "results/spectra/*/*.nc"),
              **mtimes(tiny, "results/waterfall/*.nc"), **mtimes(tiny, "results/figures/*.png"),
              **mtimes(tiny, "results/report.md")}

    r = snakemake("-j2", "figures", "--configfile", str(TINY), cwd=tiny, timeout=1800)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    named = [line for line in r.stderr.splitlines() if "damaged result" in line]
    assert len(named) == 2, named
    assert "results/runs/speed/001.nc" in named[0] and "results/runs/torque/002.nc" in named[1]
    assert "Traceback" not in r.stderr
    after = {**mtimes(tiny, "results/runs/*/*.nc"), **mtimes(tiny, "results/spectra/*/*.nc"),
             **mtimes(tiny, "results/waterfall/*.nc"), **mtimes(tiny, "results/figures/*.png"),
             **mtimes(tiny, "results/report.md")}
    assert set(after) == set(before)
    rebuilt = {k for k in after if after[k] != before[k]}
    sweep_figs = {f"results/figures/{f.name}.png" for f in FIGURES
                  if {"speed", "torque"} & set(f.waterfalls)}
    chunks = {f"results/{kind}/{e}/{p}.nc" for e in ("speed", "torque") for p in
              ("000", "001", "002") for kind in ("runs", "spectra")}  # one chunk each
    assert rebuilt == chunks | {
        "results/waterfall/speed.nc", "results/waterfall/torque.nc", "results/report.md",
    } | sweep_figs, sorted(rebuilt)
    for f in (truncated, garbled):
        assert integrity.problem(f) is None
        with xr.open_dataset(f, engine="netcdf4") as ds:
            assert ds.x1.size > 0 and bool(ds.x1.notnull().all())
    assert integrity.damaged(tiny) == []

    r = snakemake("-n", "figures", "--configfile", str(TINY), cwd=tiny)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout, r.stdout
    assert "damaged" not in r.stderr


@pytest.mark.workflow
@pytest.mark.slow
def test_tiny_summary_sweep_writes_a_file_per_chunk(tiny: Path) -> None:
    """The on-request fine sweep (summary storage) in the tiny tree: one run file per chunk
    with its points along ``point``, each with its configuration; its temporary chunk
    spectra are gone once merged; the waterfall has a row per point along n1; a second
    invocation has nothing to do."""
    target = "results/waterfall/speed_fine.nc"
    r = snakemake("-j2", "--configfile", str(TINY), "--", target, cwd=tiny, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    points = [p.id for p in E.points("speed_fine", ["model.n1=300,600,900"])]
    (label,) = [batch.label(ids) for ids in batch.chunks(points, 126)]
    runs = sorted((tiny / "results" / "runs" / "speed_fine").glob("*.nc"))
    assert [f.name for f in runs] == [f"{label}.nc"]
    with xr.open_dataset(runs[0]) as ds:
        assert ds.sizes["point"] == 3 and list(ds.n1.values) == [300.0, 600.0, 900.0]
        assert "time" not in ds.dims and ds.attrs["store"] == "summary"
        assert "n1: 300.0" in str(ds.config.values[0])
        assert int(ds.n_sections.min()) >= 1
    assert not list((tiny / "results" / "spectra").glob("speed_fine/*"))
    with xr.open_dataset(tiny / target) as w:
        assert list(w.n1.values) == [300.0, 600.0, 900.0] and w.x1.dims == ("n1", "frequency")
    r = snakemake("-n", "--configfile", str(TINY), "--", target, cwd=tiny)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout, r.stdout


def test_committed_gallery_has_every_figure_under_200_kB() -> None:
    gallery = ROOT / "docs" / "gallery"
    index = (gallery / "README.md").read_text()
    readme = (ROOT / "README.md").read_text()
    for spec in FIGURES:
        assert f"docs/gallery/{spec.name}.png" in readme, spec.name
        assert (gallery / f"{spec.name}.png").stat().st_size < 200_000, spec.name
        assert f"({spec.name}.png)" in index and spec.caption in index


@pytest.mark.workflow
def test_failed_job_leaves_no_output(tmp_path: Path) -> None:
    """A diverging run (rho2 = 1 mm) fails its job and leaves no NetCDF behind."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("overrides: [solver.t_end=0.04, solver.t_keep=0.02, model.gear2.rho=1e-3, "
                   "solver.divergence_factor=1]\n")
    r = snakemake("-j1", "results/runs/fig04/000.nc", "--configfile", str(bad), cwd=tmp_path)
    assert r.returncode != 0
    assert not (tmp_path / "results" / "runs" / "fig04" / "000.nc").exists()
    assert not list((tmp_path / "results" / "runs").glob("**/*.nc*"))
    log = (tmp_path / "results" / "logs" / "simulate" / "singles" / f"{SINGLES_LABEL}.log")
    log = log.read_text()
    assert "diverged" in log or "t =" in log, log
    shutil.rmtree(tmp_path / "results", ignore_errors=True)
