"""Batched runs: a chunk of points in one process (and in threads) gives the data of one
process per point, variable by variable; the chunks are even; a failed point leaves no file;
the waterfall stacked from files equals gearpipe.spectra.waterfall; a job imports little."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from gearpipe import batch, dataset, integrity, pipeline, spectra, stack, storage
from gearpipe import experiments as E
from gearpipe.integrate import DivergenceError

TINY = ["solver.t_end=0.06", "solver.t_keep=0.03", "model.n1=300,600,900"]
SETTINGS = {"window": "hann", "detrend": True}


def assert_same_data(a: xr.Dataset, b: xr.Dataset, rtol: float = 1e-12) -> None:
    """Every variable and coordinate equal to ``rtol`` relative, attributes equal but the
    creation time (``history``)."""
    assert set(a.variables) == set(b.variables)
    for name in a.variables:
        x, y = a[name].values, b[name].values
        assert x.shape == y.shape and x.dtype == y.dtype, name
        if x.dtype.kind == "f":
            np.testing.assert_allclose(x, y, rtol=rtol, atol=0, err_msg=str(name))
        else:
            assert np.array_equal(x, y), name
        assert a[name].attrs == b[name].attrs, name
    assert set(a.attrs) == set(b.attrs)
    for key in set(a.attrs) - {"history"}:
        assert np.array_equal(a.attrs[key], b.attrs[key]), key


@pytest.fixture(scope="module")
def routes(tmp_path_factory: pytest.TempPathFactory) -> dict[str, list[Path]]:
    """The three points of a tiny speed sweep, by one call per point (the former route of a
    job per point) and by one chunk in two threads; their spectra by both routes."""
    root = tmp_path_factory.mktemp("routes")
    configs = [E.config_yaml(p) for p in E.points("speed", TINY)]
    one = [root / "one" / f"{i:03d}.nc" for i in range(3)]
    chunk = [root / "chunk" / f"{i:03d}.nc" for i in range(3)]
    for c, out in zip(configs, one, strict=True):
        pipeline.simulate_point(c, out)
    batch.simulate_chunk(configs, chunk, threads=2)
    spec_one = [root / "one" / f"s{i:03d}.nc" for i in range(3)]
    spec_chunk = [root / "chunk" / f"s{i:03d}.nc" for i in range(3)]
    for run, out in zip(one, spec_one, strict=True):
        pipeline.spectrum_file(run, SETTINGS, out)
    batch.spectrum_chunk(chunk, SETTINGS, spec_chunk)
    return {"one": one, "chunk": chunk, "spec_one": spec_one, "spec_chunk": spec_chunk,
            "configs": configs}  # fmt: skip


def test_chunk_gives_the_data_of_one_process_per_point(routes: dict) -> None:
    for a, b in zip(routes["one"], routes["chunk"], strict=True):
        assert_same_data(dataset.read(a), dataset.read(b))
    for a, b in zip(routes["spec_one"], routes["spec_chunk"], strict=True):
        assert_same_data(dataset.read(a), dataset.read(b))
    # each point keeps its own resolved configuration
    for c, f in zip(routes["configs"], routes["chunk"], strict=True):
        assert dataset.read(f).attrs["config"] == c
    n1 = [float(dataset.read(f).n1) for f in routes["chunk"]]
    assert n1 == [300.0, 600.0, 900.0]


def test_waterfall_from_files_equals_spectra_waterfall(routes: dict) -> None:
    files = routes["spec_chunk"][::-1]  # unsorted input: sorted along the axis
    a = spectra.waterfall([dataset.read(f) for f in files], "n1")
    b = stack.waterfall(files, "n1")
    a.attrs.pop("history"), b.attrs.pop("history")
    xr.testing.assert_identical(a, b)
    with pytest.raises(ValueError, match="share n1"):
        stack.waterfall(files[:1] * 2, "n1")


def test_waterfall_reads_a_file_needing_cf_decoding_through_xarray(routes: dict,
                                                                   tmp_path: Path) -> None:
    """The light reader hands a file with packed (scale_factor) data to xarray: the stack
    still equals xarray's waterfall of the decoded spectra."""
    from gearpipe import ncread

    files = list(routes["spec_chunk"])
    packed = tmp_path / "packed.nc"
    ds = dataset.read(files[1])
    ds.to_netcdf(packed, engine="netcdf4",
                 encoding={"x1": {"dtype": "int32", "scale_factor": 1e-12, "_FillValue": -1}})
    integrity.seal(packed, integrity.digest(packed))
    assert isinstance(ncread.load(packed), xr.Dataset)  # the fallback route is taken
    files[1] = packed
    a = spectra.waterfall([dataset.read(f) for f in files], "n1")
    b = stack.waterfall(files, "n1")
    a.attrs.pop("history"), b.attrs.pop("history")
    xr.testing.assert_identical(a, b)


def test_summary_chunk_keeps_sections_statistics_and_spectra(tmp_path: Path,
                                                            routes: dict) -> None:
    """A summary sweep's chunk file holds, per point, the Poincare section of the full run,
    its statistics and its configuration; the sweep's waterfall merged from chunk
    waterfalls (in any order, of uneven sizes) equals the waterfall of the per-point
    spectra, float32 rounding aside."""
    ids = ["000", "001", "002"]
    cfg = routes["configs"]
    parts = [(ids[:1], cfg[:1]), (ids[1:], cfg[1:])]
    outs, specs = [], []
    for j, (pid, c) in enumerate(parts):
        outs.append(tmp_path / f"run{j}.nc")
        specs.append(tmp_path / f"spec{j}.nc")
        batch.simulate_summary_chunk(c, pid, outs[-1], specs[-1], SETTINGS, "n1", threads=2)
    chunk = dataset.read(outs[1])
    assert chunk.sizes["point"] == 2 and list(chunk.point.values) == ["001", "002"]
    assert "time" not in chunk.dims and chunk.attrs["store"] == "summary"
    assert list(chunk.n1.values) == [600.0, 900.0] and chunk.n1.attrs["units"] == "rpm"
    for i, full in enumerate(routes["chunk"]):
        path, pid = (outs[0], "000") if i == 0 else (outs[1], ids[i])
        xr.testing.assert_identical(storage.sections(full), storage.sections(path, pid))
        s = dataset.read(path).sel(point=pid)
        run = dataset.read(full)
        assert float(s.x1_p2p) == float(run.x1.max() - run.x1.min())
        assert str(s.config.values) == cfg[i]
        assert float(s.f2_Hz) == run.attrs["f2_Hz"]
    with pytest.raises(ValueError, match="name the point"):
        storage.sections(outs[1])
    for name in chunk.variables:
        assert "long_name" in chunk[name].attrs, name
        if chunk[name].dtype.kind in "fiu":
            assert "units" in chunk[name].attrs, name
    got = stack.merge(specs[::-1], "n1")
    want = stack.waterfall(routes["spec_chunk"], "n1")
    assert got.x1.dtype == np.float32
    for w in (got, want):
        w.attrs.pop("history")
    xr.testing.assert_identical(got, batch._float32(want))
    assert got.attrs["configs"] == want.attrs["configs"]


def test_summary_chunk_with_a_failing_point_writes_nothing(tmp_path: Path, routes: dict) -> None:
    bad = routes["configs"][0].replace("n1: 300.0", "n1: 1.0e+9")
    out, spec = tmp_path / "run.nc", tmp_path / "spec.nc"
    with pytest.raises(Exception) as info:
        batch.simulate_summary_chunk([routes["configs"][1], bad], ["001", "000"], out, spec,
                                     SETTINGS, "n1")
    assert any("point 000" in n for n in getattr(info.value, "__notes__", []))
    assert list(tmp_path.iterdir()) == []


def test_chunks_are_even_and_contiguous() -> None:
    ids = [f"{i:03d}" for i in range(33)]
    parts = batch.chunks(ids, 25)
    assert [len(c) for c in parts] == [17, 16] and [p for c in parts for p in c] == ids
    assert batch.label(parts[1]) == "017_032"
    assert [len(c) for c in batch.chunks(ids, 100)] == [33]
    assert [len(c) for c in batch.chunks(ids, 1)] == [1] * 33
    with pytest.raises(ValueError, match="chunk_size=0"):
        batch.chunks(ids, 0)


def test_a_failed_point_leaves_no_file_of_its_chunk(tmp_path: Path) -> None:
    good = E.config_yaml(E.points("fig04", ["solver.t_end=0.02", "solver.t_keep=0.01"])[0])
    bad = E.config_yaml(E.points("fig04", ["solver.t_end=0.04", "solver.t_keep=0.02",
                                           "model.gear2.rho=1e-3",
                                           "solver.divergence_factor=1"])[0])  # fmt: skip
    outs = [tmp_path / "a.nc", tmp_path / "b.nc"]
    with pytest.raises(DivergenceError) as info:
        batch.simulate_chunk([good, bad], outs)
    assert "b.nc" in "".join(getattr(info.value, "__notes__", []))
    assert list(tmp_path.iterdir()) == []


def test_a_job_imports_only_what_it_uses() -> None:
    """The scripts' start-up (gearpipe.pipeline, gearpipe.batch) loads none of the heavy
    libraries: each is imported inside the function that uses it."""
    heavy = ("xarray", "numba", "scipy", "matplotlib", "hydra", "netCDF4", "pandas")
    code = ("import sys, gearpipe.pipeline, gearpipe.batch; "
            f"print(sorted({{m.split('.')[0] for m in sys.modules}} & set({heavy!r})))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout
