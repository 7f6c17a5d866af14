"""The faster figure path draws the same images: the numpy peak finder gives scipy.signal's
peaks and prominences, the light NetCDF reader gives xarray's values, and figures rendered
through the new path (gearpipe.ncread + numpy peaks) and the old one (xarray + scipy.signal)
are the same bytes, PNG and PDF. "Same image" is meant exactly: identical files."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from scipy.signal import find_peaks, peak_prominences

from gearpipe import ncread as data
from gearpipe.figures import Inputs, mathcache, peaks, render

RNG = np.random.default_rng(7)


@pytest.mark.parametrize("trial", range(400))
def test_peaks_and_prominences_match_scipy(trial: int) -> None:
    n = int(RNG.integers(0, 80))
    x = RNG.integers(0, 5, n).astype(float) if trial % 2 else RNG.random(n)  # plateaus, ties
    if trial % 5 == 0 and n:
        x[RNG.integers(0, n)] = np.nan
    idx = find_peaks(x)[0]
    assert np.array_equal(peaks.local_maxima(x), idx)
    for wlen in (2, 3, 8, 31):
        if idx.size:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # scipy warns of zero prominences
                want = peak_prominences(x, idx, wlen=wlen)[0]
            assert np.array_equal(peaks.prominences(x, idx, wlen), want)


def _base_attrs() -> dict[str, float]:
    return {"f1_Hz": 8.3, "f2_Hz": 5.4, "f3_Hz": 41.0, "f4_Hz": 62.0, "fm_Hz": 208.0}


def _run_and_spectrum(d: Path) -> tuple[Path, Path]:
    """A synthetic run (sines at the derived frequencies) and its amplitude spectrum."""
    t = np.arange(4000) / 8000.0
    f = np.arange(0.0, 2000.0, 2.0)
    names = ("x1", "y1", "xb1", "yb1", "x2", "y2", "xb3", "yb3", "theta1", "theta2")
    scalars = {"n1": ((), 500.0, {"units": "r/min"}), "rho1": ((), 2e-6, {"units": "m"}),
               "rho2": ((), 2e-5, {"units": "m"})}  # fmt: skip
    run, spec = {}, {}
    for k, name in enumerate(names):
        amp = 1e-6 * (1 + k)
        tones = {v: amp / (1 + i) for i, v in enumerate(_base_attrs().values())}
        run[name] = ("time", sum(a * np.sin(2 * np.pi * v * t) for v, a in tones.items()),
                     {"units": "m", "long_name": name})  # fmt: skip
        line = sum(a * np.exp(-0.5 * ((f - v) / 2.0) ** 2) for v, a in tones.items())
        spec[name] = ("frequency", line + 1e-9 * RNG.random(f.size), {"units": "m"})
    rds = xr.Dataset(run, coords={"time": ("time", t, {"units": "s"}), **scalars},
                     attrs=_base_attrs())  # fmt: skip
    sds = xr.Dataset(spec, coords={"frequency": ("frequency", f, {"units": "Hz"}), **scalars},
                     attrs=_base_attrs())  # fmt: skip
    rp, sp = d / "run.nc", d / "spectrum.nc"
    rds.to_netcdf(rp, engine="netcdf4")
    sds.to_netcdf(sp, engine="netcdf4")
    return rp, sp


def _waterfall(d: Path) -> Path:
    """A synthetic speed sweep: five runs, peaks at f1..fm that move with n1."""
    n1 = np.array([300.0, 450.0, 600.0, 750.0, 900.0])
    f = np.arange(0.0, 2000.0, 2.0)
    base = {k[:-3]: np.array([v * n / 500.0 for n in n1]) for k, v in _base_attrs().items()}
    out = {k: ("n1", v, {"units": "Hz"}) for k, v in base.items()}
    for k, name in enumerate(("x1", "y1", "theta1", "x2", "y2", "theta2")):
        amp = np.stack([sum(1e-6 * (1 + k) / (1 + i) * np.exp(-0.5 * ((f - v[j]) / 3.0) ** 2)
                            for i, v in enumerate(base.values()))
                        for j in range(n1.size)])  # fmt: skip
        units = "rad" if "theta" in name else "m"
        out[name] = (("n1", "frequency"), amp + 1e-10, {"units": units})
    ds = xr.Dataset(out, coords={"n1": ("n1", n1, {"units": "r/min"}),
                                 "n2": ("n1", n1 * 0.8, {"units": "r/min"}),
                                 "frequency": ("frequency", f, {"units": "Hz"}),
                                 "rho1": ((), 2e-6, {"units": "m"})},
                    attrs={"sweep_axis": "n1"})  # fmt: skip
    p = d / "waterfall.nc"
    ds.to_netcdf(p, engine="netcdf4")
    return p


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("figure_speed")
    run, spectrum = _run_and_spectrum(d)
    return {"run": run, "spectrum": spectrum, "waterfall": _waterfall(d)}


def test_reader_gives_xarrays_values(files: dict[str, Path]) -> None:
    for path in files.values():
        with xr.open_dataset(path, engine="netcdf4") as ref:
            ref = ref.load()
        got = data.load(path)
        assert isinstance(got, data.Data)
        assert set(got) == set(ref.variables)
        assert set(got.coords) == set(ref.coords)
        assert dict(got.dims) == dict(ref.sizes)
        assert got.attrs == ref.attrs
        for name in ref.variables:
            assert got[name].dims == ref[name].dims
            assert got[name].attrs == ref[name].attrs
            np.testing.assert_array_equal(got[name].values, ref[name].values, strict=True)


def test_reader_hands_encoded_files_to_xarray(tmp_path: Path) -> None:
    p = tmp_path / "packed.nc"
    ds = xr.Dataset({"x1": ("time", np.linspace(0.0, 1.0, 11), {"units": "m"})})
    ds.to_netcdf(p, encoding={"x1": {"dtype": "int16", "scale_factor": 0.001, "_FillValue": -999}})
    got = data.load(p)
    assert isinstance(got, xr.Dataset)  # packed values need xarray's decoding
    np.testing.assert_allclose(got["x1"].values, ds["x1"].values, atol=1e-3)


def _old_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """The figures as they were: files through xarray, peaks through scipy.signal."""

    def xr_load(path: str | Path) -> xr.Dataset:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            return ds.load()

    monkeypatch.setattr(data, "load", xr_load)
    monkeypatch.setattr(peaks, "local_maxima", lambda x: find_peaks(x)[0])
    monkeypatch.setattr(peaks, "prominences",
                        lambda x, idx, wlen: peak_prominences(x, idx, wlen=wlen)[0])  # fmt: skip


@pytest.mark.slow
@pytest.mark.parametrize("name", ["fig04_lateral_base", "fig08_speed_spectra",
                                  "fig08_speed_spectra_map"])  # fmt: skip
def test_new_path_draws_the_same_files(name: str, files: dict[str, Path], tmp_path: Path,
                                       monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    inputs = Inputs(runs={"fig04": files["run"]}, spectra={"fig04": files["spectrum"]},
                    waterfalls={"speed": files["waterfall"]})  # fmt: skip
    new = [tmp_path / "new.png", tmp_path / "new.pdf"]
    render(name, inputs, new)
    with monkeypatch.context() as m:
        _old_path(m)
        old = [tmp_path / "old.png", tmp_path / "old.pdf"]
        render(name, inputs, old)
    for a, b in zip(old, new, strict=True):
        assert a.stat().st_size > 10_000
        assert a.read_bytes() == b.read_bytes(), f"{name}: {b.suffix} differs"


def test_the_shared_mathtext_cache_fits_the_locked_matplotlib() -> None:
    """If a matplotlib upgrade changes the method it replaces, this says so (the figures
    would still be drawn, through matplotlib's slower per-renderer caches)."""
    from matplotlib.mathtext import MathTextParser

    from gearpipe.figures import style  # noqa: F401  (every figure imports it)

    assert mathcache.supported()
    assert MathTextParser._parse_cached is mathcache._parse_cached  # installed by style


@pytest.mark.slow
def test_the_shared_mathtext_cache_draws_the_same_files_parsing_each_label_once(
        files: dict[str, Path], tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    from matplotlib.mathtext import MathTextParser

    from gearpipe.figures import style  # noqa: F401  (installs the shared cache)

    inputs = Inputs(runs={"fig04": files["run"]}, spectra={"fig04": files["spectrum"]})
    parsed: list[tuple[object, ...]] = []
    parse = mathcache._PARSE
    assert parse is not None

    def counting(self: MathTextParser, *key: object) -> object:
        parsed.append((self._output_type, *key))
        return parse(self, *key)

    mathcache._layout.cache_clear()
    monkeypatch.setattr(mathcache, "_PARSE", counting)
    shared = [tmp_path / "shared.png", tmp_path / "shared.pdf"]
    render("fig04_lateral_base", inputs, shared)
    assert len(parsed) > 100  # tick, axis and peak labels at three dpi
    assert len(set(parsed)) == len(parsed)  # none parsed twice
    assert {k[2] for k in parsed} == {72, 100, 200}  # PDF, layout, PNG dpi
    with monkeypatch.context() as m:
        m.setattr(MathTextParser, "_parse_cached", mathcache.ORIGINAL)  # matplotlib's own
        own = [tmp_path / "own.png", tmp_path / "own.pdf"]
        render("fig04_lateral_base", inputs, own)
    for a, b in zip(own, shared, strict=True):
        assert a.read_bytes() == b.read_bytes(), f"{b.suffix} differs"


_ALONE = r"""
import json, sys
from gearpipe import pipeline
names, inputs, outputs = json.loads(sys.argv[1])
pipeline.figure_job(names, inputs, {}, outputs)
"""


@pytest.mark.slow
def test_a_figure_drawn_after_its_partner_is_the_figure_drawn_alone(
        files: dict[str, Path], tmp_path: Path) -> None:  # fmt: skip
    """A figure job draws its figures one after another in one process (caches, rcParams
    and matplotlib's state carried over): each file is the one a process of its own draws."""
    import json
    import os
    import subprocess
    import sys

    inputs = {"run_fig04": str(files["run"]), "spectrum_fig04": str(files["spectrum"])}
    names = ["fig04_lateral_base", "fig05_torsional_base"]

    def job(names: list[str], tag: str) -> list[bytes]:
        outs = [[str(tmp_path / f"{tag}_{n}.{e}") for e in ("png", "pdf")] for n in names]
        r = subprocess.run([sys.executable, "-c", _ALONE, json.dumps([names, inputs, outs])],
                           capture_output=True, text=True, timeout=300,
                           env={**os.environ, "PYTHONHASHSEED": "random"})  # fmt: skip
        assert r.returncode == 0, r.stderr[-3000:]
        return [Path(p).read_bytes() for o in outs for p in o]

    together = job(names, "together")
    alone = job(names[1:], "alone")
    assert together[2:] == alone  # Figure 5's PNG and PDF
    assert together[0] != together[2]
