"""Amplitude spectra against synthetic signals of known content, and waterfall assembly."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr
import yaml

from gearpipe import kernel as K
from gearpipe import spectra

FS = 10_000.0  # Hz, the pipeline's storage rate
N = 6_000  # 0.6 s, the paper's window: resolution 1/0.6 s = 1.667 Hz


def sines(t: np.ndarray, lines: dict[float, float], offset: float = 0.0) -> np.ndarray:
    return offset + sum(a * np.sin(2 * np.pi * f * t + 0.3 * f) for f, a in lines.items())


@pytest.mark.parametrize("window", ["hann", "boxcar", "flattop"])
def test_on_bin_sines_read_their_amplitudes(window: str) -> None:
    t = np.arange(N) / FS
    lines = {8.333333333333334 * 1: 3e-6, 50.0: 1e-6, 833.3333333333334: 2e-7}
    # 8.33 Hz and 833.3 Hz are on bins of a 0.6 s window (5 and 500 cycles)
    f, a = spectra.amplitude_spectrum(sines(t, lines, offset=-6e-5), FS, window)
    assert f[1] == pytest.approx(FS / N)
    for freq, amp in lines.items():
        k = round(freq * N / FS)
        assert f[k] == pytest.approx(freq, rel=1e-12)
        assert a[k] == pytest.approx(amp, rel=1e-9), (window, freq)
    assert a[0] < 1e-18  # mean removed


@pytest.mark.parametrize("name", ["hann", "boxcar", "flattop"])
@pytest.mark.parametrize("n", [8, 6000, 6001])
def test_windows_are_scipys_periodic_windows(name: str, n: int) -> None:
    import scipy.signal

    np.testing.assert_allclose(spectra.window(name, n),
                               scipy.signal.get_window(name, n, fftbins=True), atol=1e-15)


def test_unknown_window_is_named() -> None:
    with pytest.raises(ValueError, match="window 'kaiser'"):
        spectra.window("kaiser", 16)


def test_window_correction_is_the_coherent_gain() -> None:
    """Without the 1/sum(w) correction a Hann-windowed line reads half its amplitude."""
    t = np.arange(N) / FS
    x = 2.0 * np.cos(2 * np.pi * 100.0 * t)
    w = spectra.window("hann", N)
    raw = 2 * np.abs(np.fft.rfft(w * x))[60] / N
    assert raw == pytest.approx(1.0, rel=1e-9)  # coherent gain of Hann is 1/2
    _, a = spectra.amplitude_spectrum(x, FS, "hann")
    assert a[60] == pytest.approx(2.0, rel=1e-12)


def test_off_bin_sine_within_scalloping_bounds() -> None:
    """Half a bin off: Hann reads 2/pi*... about 0.85 of the amplitude, flat-top within 0.1 %."""
    t = np.arange(N) / FS
    f0 = 51.85185185185185  # f3 of the base case: 31.1 cycles in the window
    x = 1e-6 * np.sin(2 * np.pi * f0 * t)
    _, hann = spectra.amplitude_spectrum(x, FS, "hann")
    _, flat = spectra.amplitude_spectrum(x, FS, "flattop")
    assert 0.84e-6 < hann.max() <= 1.0e-6
    assert flat.max() == pytest.approx(1e-6, rel=2e-3)
    assert np.argmax(hann) == round(f0 * N / FS)


def test_nyquist_and_dc_are_not_doubled() -> None:
    t = np.arange(8) / 8.0
    x = np.cos(np.pi * 8 * t)  # alternating +1, -1: the Nyquist line, amplitude 1
    _, a = spectra.amplitude_spectrum(x, 8.0, "boxcar", detrend=False)
    assert a[-1] == pytest.approx(1.0)
    _, a = spectra.amplitude_spectrum(np.full(8, 2.5), 8.0, "boxcar", detrend=False)
    assert a[0] == pytest.approx(2.5)


def fake_run(n1: float = 500.0, gamma0: float = 2e-7, n: int = 2400) -> xr.Dataset:
    t = 1.0 + np.arange(n) / FS
    data = {}
    for i, name in enumerate(K.COORDS):
        unit = "rad" if name.startswith("theta") else "m"
        data[name] = ("time", sines(t, {n1 / 60.0: 1e-6 * (i + 1)}, offset=1e-5 * i),
                      {"units": unit, "long_name": name})
    coords = {
        "time": ("time", t, {"units": "s"}),
        "n1": ((), n1, {"units": "rpm"}),
        "rho1": ((), 2e-6, {"units": "m"}),
        "rho2": ((), 2e-5, {"units": "m"}),
        "gamma01": ((), gamma0, {"units": "m", "long_name": "clearance I"}),
        "gamma02": ((), gamma0, {"units": "m"}),
        "Td": ((), 800.0, {"units": "N m"}),
    }
    attrs = {"title": "fake",
             "config": f"model: {{n1: {n1}, gear1: {{z: 100}}, gear2: {{z: 25}}}}\n"}
    # the base model's ratios to n1/60: f2 = 4 f1 (z1/z2 = 4), f3, f4, fm = z1 f1
    for f, ratio in zip(spectra.FREQUENCY_NAMES, (1.0, 4.0, 6.22, 17.78, 100.0)):
        attrs[f"{f}_Hz"] = n1 / 60.0 * ratio
    return xr.Dataset(data, coords=coords, attrs=attrs)


def test_spectrum_dataset_is_self_describing() -> None:
    s = spectra.spectrum(fake_run(), {"window": "hann", "detrend": True})
    assert s.frequency.attrs["units"] == "Hz"
    assert s.attrs["resolution_Hz"] == pytest.approx(FS / 2400)  # 0.24 s: 2 cycles of f1
    assert s.attrs["spectrum_window"] == "hann"
    assert s.attrs["t_start_s"] == 1.0 and s.attrs["t_stop_s"] == pytest.approx(1.24)
    for i, name in enumerate(K.COORDS):
        assert s[name].attrs["units"] == ("rad" if name.startswith("theta") else "m")
        assert "long_name" in s[name].attrs
        assert float(s[name].sel(frequency=500 / 60.0, method="nearest")) == pytest.approx(
            1e-6 * (i + 1), rel=1e-9)  # on the bin k = 2
        assert float(s[f"{name}_mean"]) == pytest.approx(1e-5 * i, rel=1e-9, abs=1e-18)
    assert float(s.n1) == 500.0 and s.n1.attrs["units"] == "rpm"


def test_a_run_of_two_samples_has_a_spectrum_and_one_sample_is_refused() -> None:
    """The shortest run :func:`spectra.spectrum` accepts is two samples (0 Hz and the
    Nyquist bin fs/2, boxcar amplitude |x0 - x1| / 2); one sample is refused by name.
    Kills ``t.size < 2`` -> ``<= 2`` and ``< 3`` (mutation testing, module spectra)."""
    run = fake_run(n=2)
    s = spectra.spectrum(run, {"window": "boxcar", "detrend": True})
    np.testing.assert_allclose(s.frequency.values, [0.0, FS / 2])
    x = run["x1"].values
    assert float(s["x1"][-1]) == pytest.approx(abs(x[0] - x[1]) / 2, rel=1e-12)
    assert s.attrs["n_samples"] == 2
    with pytest.raises(ValueError, match="fewer than two samples"):
        spectra.spectrum(run.isel(time=[0]), {"window": "boxcar", "detrend": True})


def test_fields_without_time_ride_along_and_time_series_do_not() -> None:
    """A run's variables without time (``<name>_static``, read by the report from the
    spectra) are copied with their attributes; other time series (here a contact count
    per bearing) are not, so the spectrum has no time dimension. Kills the three mutants
    of ``"time" not in v.dims and name not in data`` (``in``, ``name in data``, ``or``)."""
    run = fake_run(n=64)
    run["x1_static"] = ((), 3e-6, {"units": "m", "long_name": "static x1"})
    run["contacts"] = (("time", "bearing"), np.ones((64, 2)), {"units": "1",
                                                               "long_name": "contacts"})
    s = spectra.spectrum(run, {"window": "hann", "detrend": True})
    assert float(s["x1_static"]) == 3e-6 and s["x1_static"].attrs["units"] == "m"
    assert "contacts" not in s and "time" not in s.dims
    assert s["x1"].dims == ("frequency",) and s["x1"].attrs["units"] == "m"


def test_uneven_sampling_is_refused() -> None:
    run = fake_run()
    run = run.assign_coords(time=run.time.values ** 1.01)
    with pytest.raises(ValueError, match="evenly"):
        spectra.spectrum(run, {"window": "hann", "detrend": True})


def test_waterfall_stacks_along_a_sorted_real_coordinate() -> None:
    speeds = [700.0, 300.0, 500.0]
    specs = [spectra.spectrum(fake_run(n1=v), {"window": "boxcar", "detrend": True})
             for v in speeds]
    w = spectra.waterfall(specs, "n1")
    assert list(w.n1.values) == [300.0, 500.0, 700.0]
    assert w.n1.attrs["units"] == "rpm"
    assert w.x1.dims == ("n1", "frequency")
    assert list(w.n2.values) == [1200.0, 2000.0, 2800.0] and w.n2.attrs["units"] == "rpm"
    np.testing.assert_allclose(w.f1.values, np.array([300.0, 500.0, 700.0]) / 60.0)
    # each row is the spectrum of its own run
    np.testing.assert_allclose(w.y1.sel(n1=500.0).values, specs[2].y1.values, rtol=1e-15)
    assert w.attrs["sweep_axis"] == "n1"


def test_waterfall_configs_are_one_yaml_list_in_axis_order() -> None:
    """``yaml.safe_load(attrs["configs"])[i]`` is the configuration of row i of the sorted axis
    (the attribute used to be several YAML documents, which safe_load refuses)."""
    specs = [spectra.spectrum(fake_run(n1=v), {"window": "hann", "detrend": True})
             for v in (700.0, 300.0, 500.0)]
    w = spectra.waterfall(specs, "n1")
    configs = yaml.safe_load(w.attrs["configs"])
    assert [c["model"]["n1"] for c in configs] == list(w.n1.values) == [300.0, 500.0, 700.0]
    assert configs[0]["model"]["gear1"]["z"] == 100


def test_clearance_waterfall_needs_both_sets_equal() -> None:
    specs = [spectra.spectrum(fake_run(gamma0=g), {"window": "hann", "detrend": True})
             for g in (0.0, 5e-6)]
    w = spectra.waterfall(specs, "gamma0")
    assert list(w.gamma0.values) == [0.0, 5e-6] and w.gamma0.attrs["units"] == "m"
    assert "gamma01" not in w.coords
    bad = specs[1].assign_coords(gamma02=1e-6)
    with pytest.raises(ValueError, match="differ"):
        spectra.waterfall([specs[0], bad], "gamma0")


def test_waterfall_refuses_mismatched_grids_and_duplicates() -> None:
    a = spectra.spectrum(fake_run(n=2400), {"window": "hann", "detrend": True})
    b = spectra.spectrum(fake_run(n1=600.0, n=1000), {"window": "hann", "detrend": True})
    with pytest.raises(ValueError, match="frequency grid"):
        spectra.waterfall([a, b], "n1")
    with pytest.raises(ValueError, match="share"):
        spectra.waterfall([a, a], "n1")
    with pytest.raises(ValueError, match="sweep axis"):
        spectra.waterfall([a], "speed")


def test_the_shared_window_cannot_be_changed_by_a_caller() -> None:
    """The window is computed once per (name, length) and shared by every spectrum of that
    length: it is read-only, so a caller that wrote into it could not corrupt the spectra
    computed after it."""
    from gearpipe.spectra import window

    w = window("hann", 16)
    assert window("hann", 16) is w
    with pytest.raises(ValueError, match="read-only"):
        w[0] = 1.0
