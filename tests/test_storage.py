"""Storage kinds: a summary keeps the Poincare section of the full run exactly, and its
statistics are those of the samples (checked on a sine of known mean, rms and range)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from gearpipe import dataset, poincare, storage
from gearpipe import kernel as K
from gearpipe.config import job_config, load
from gearpipe.simulate import run


@pytest.fixture(scope="module")
def short_run() -> xr.Dataset:
    return run(job_config(load(["solver.t_end=0.1", "solver.t_keep=0.02",
                                "solver.progress=false"])))  # fmt: skip


def sine_run(a: float = 2e-6, c: float = 3e-6, f: float = 50.0) -> xr.Dataset:
    """Every coordinate a sin(2 pi f t) + c over whole periods, sampled at 10 kHz."""
    t = np.arange(0, 0.2, 1e-4)
    data = {}
    for name in K.COORDS:
        data[name] = ("time", c + a * np.sin(2 * np.pi * f * t), {"units": "m", "long_name": name})
        data[f"{name}_dot"] = ("time", a * 2 * np.pi * f * np.cos(2 * np.pi * f * t),
                               {"units": "m/s", "long_name": name})  # fmt: skip
    return xr.Dataset(data, coords={"time": ("time", t, {"units": "s", "long_name": "time"})},
                      attrs={"f2_Hz": 25.0})


def test_statistics_of_a_sine() -> None:
    a, c = 2e-6, 3e-6
    s = storage.summary(sine_run(a, c))
    for name in K.COORDS:
        assert float(s[f"{name}_mean"]) == pytest.approx(c, rel=1e-12)
        assert float(s[f"{name}_rms"]) == pytest.approx(a / np.sqrt(2), rel=1e-9)
        assert float(s[f"{name}_p2p"]) == pytest.approx(2 * a, rel=1e-9)  # peaks on samples
        assert s[f"{name}_rms"].attrs["units"] == "m"
    # once per 1/25 s of the 50 Hz sine: always the same phase, the mean c
    np.testing.assert_allclose(s["section_x1"].values, c, rtol=1e-6)
    assert "time" not in s.dims and s.attrs["store"] == "summary"


def test_sections_of_a_summary_equal_those_of_the_full_run(tmp_path: Path,
                                                          short_run: xr.Dataset) -> None:
    full = dataset.write(storage.kept(short_run, "full"), tmp_path / "full.nc")
    summ = dataset.write(storage.kept(short_run, "summary"), tmp_path / "summary.nc")
    a, b = storage.sections(full), storage.sections(summ)
    xr.testing.assert_identical(a, b)
    xr.testing.assert_identical(a, poincare.sample(short_run))
    assert a.sizes["section"] == 3  # kept 0.02 .. 0.0999 s, T = 30 ms: 0.03, 0.06, 0.09
    assert summ.stat().st_size < full.stat().st_size / 3
    with xr.open_dataset(summ) as lazy:  # lazily opened: nothing read until asked
        assert not lazy["section_x1"].variable._in_memory
        assert lazy.attrs["config"] == short_run.attrs["config"]
        for name in lazy.variables:
            assert {"units", "long_name"} <= set(lazy[name].attrs), name


def test_unknown_store_is_refused() -> None:
    with pytest.raises(ValueError, match=r"sweep\.store='everything'"):
        storage.check_kind("everything")
