"""One-sided amplitude spectra of a run's kept window, and their stacking into waterfalls.

For samples x_n, n = 0 .. N-1, at rate fs over the kept window, tapered by a window w_n,

    A(f_k) = c_k |sum_n w_n x_n exp(-2 pi i k n / N)| / sum_n w_n,   f_k = k fs / N,

with c_k = 2 for 0 < f_k < fs/2 and 1 at f = 0 and at the Nyquist bin: a sine of amplitude
a whose frequency falls on a bin reads A = a exactly, whatever the window (dividing by
sum w is the window's coherent-gain correction). Off-bin, the Hann window reads up to 15 %
low (scalloping); the flat-top window less than 0.1 %. The resolution is 1/(N / fs) Hz:
1.667 Hz for the paper's 0.6 s window. Amplitudes keep the units of the signal.
"""

from __future__ import annotations

import datetime as _dt
import functools
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr
import yaml

from . import __version__
from .coordinates import COORDS
from .dataset import CONVENTIONS
from .lines import BASE as FREQUENCY_NAMES  # the derived frequencies (attributes <name>_Hz)

#: sweep axes: the waterfall coordinate and the run coordinates that must all equal it
AXES: dict[str, tuple[str, ...]] = {
    "n1": ("n1",),
    "rho1": ("rho1",),
    "gamma0": ("gamma01", "gamma02"),
    "Td": ("Td",),
}
_AXIS_LONG = {"gamma0": "radial clearance of both bearing sets"}


#: cosine-sum coefficients a_k of w_n = sum_k (-1)^k a_k cos(2 pi k n / N) (scipy's values)
_COSINE_SUMS = {
    "boxcar": (1.0,),
    "hann": (0.5, 0.5),
    "flattop": (0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368),
}


@functools.lru_cache(maxsize=8)
def window(name: str, n: int) -> np.ndarray:
    """Periodic (DFT-even) window of ``n`` samples: ``hann``, ``boxcar`` or ``flattop``
    (as ``scipy.signal.get_window(name, n)``, without importing scipy.signal's 0.6 s).
    Computed once per (name, n) and read-only: the 16 spectra of a run share it."""
    try:
        coefficients = _COSINE_SUMS[name]
    except KeyError:
        raise ValueError(f"window {name!r}: not one of {sorted(_COSINE_SUMS)}") from None
    phase = 2.0 * np.pi * np.arange(n) / n
    w = sum((-1) ** k * a * np.cos(k * phase) for k, a in enumerate(coefficients))
    w.flags.writeable = False
    return w


def amplitude_spectrum(
    x: np.ndarray, fs: float, window_name: str = "hann", detrend: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies (Hz) and one-sided amplitudes (units of ``x``) of the samples ``x``.

    ``detrend`` subtracts the mean first, so that a large static level does not leak into
    the lowest lines through the window.
    """
    x = np.asarray(x, dtype=float)
    n = x.size
    if n < 2:
        raise ValueError("a spectrum needs at least two samples")
    if detrend:
        x = x - x.mean()
    w = window(window_name, n)
    amp = np.abs(np.fft.rfft(w * x)) / w.sum()
    amp[1:] *= 2.0
    if n % 2 == 0:
        amp[-1] /= 2.0  # the Nyquist bin has no mirror image
    return np.fft.rfftfreq(n, d=1.0 / fs), amp


def spectrum(run: xr.Dataset, settings: Mapping[str, Any]) -> xr.Dataset:
    """Amplitude spectra of the 16 coordinates of one run over its kept window.

    ``settings`` is the ``spectrum`` section of the configuration (``window``, ``detrend``).
    The result has dim ``frequency`` (Hz), one variable per coordinate (units carried
    over), ``<name>_mean`` (the mean over the window), the run's variables without time
    (``<name>_static``), its scalar coordinates and attributes, and the window, resolution and
    sample rate in its attributes.
    """
    t = run.time.values
    if t.size < 2:
        raise ValueError("the run holds fewer than two samples")
    dt = float(np.median(np.diff(t)))
    if not np.allclose(np.diff(t), dt, rtol=1e-6, atol=1e-12):
        raise ValueError("the run's samples are not evenly spaced")
    fs = 1.0 / dt
    win, detrend = str(settings["window"]), bool(settings["detrend"])
    data: dict[str, Any] = {}
    freqs = np.array([])
    variables = run.variables  # xarray Variables: no DataArray built per access
    for name in COORDS:
        signal = variables[name]
        freqs, amp = amplitude_spectrum(signal.values, fs, win, detrend)
        units, long_name = signal.attrs.get("units", "1"), signal.attrs["long_name"]
        data[name] = ("frequency", amp, {
            "units": units, "long_name": "one-sided amplitude spectrum of the " + long_name,
        })
        data[f"{name}_mean"] = ((), float(signal.values.mean()), {
            "units": units, "long_name": "mean over the kept window of the " + long_name,
        })
    coords: dict[str, Any] = {
        "frequency": ("frequency", freqs, {"units": "Hz", "long_name": "frequency"}),
    }
    for name in run.coords:
        if variables[name].ndim == 0:
            coords[str(name)] = variables[name]
    for name in run.data_vars:  # fields without time (<name>_static) ride along
        if "time" not in variables[name].dims and name not in data:
            data[str(name)] = variables[name]
    n = t.size
    attrs = dict(run.attrs)
    attrs.update({
        "Conventions": CONVENTIONS,
        "title": "One-sided amplitude spectra of " + str(run.attrs.get("title", "a run")),
        "spectrum_window": win,
        "spectrum_detrend": "mean removed" if detrend else "none",
        "spectrum_amplitude": "2 |rfft(w x)| / sum(w) (1x at 0 Hz and Nyquist): a sine on a "
        "bin reads its amplitude (coherent-gain correction)",
        "window_coherent_gain": float(window(win, n).mean()),
        "resolution_Hz": fs / n,
        "sample_rate_Hz": fs,
        "n_samples": n,
        "t_start_s": float(t[0]),
        "t_stop_s": round(float(t[0] + n * dt), 12),
    })
    return xr.Dataset(data, coords=coords, attrs=attrs)


def waterfall(spectra: Sequence[xr.Dataset], axis: str) -> xr.Dataset:
    """Spectra of a sweep stacked along the swept parameter ``axis`` (see :data:`AXES`).

    The parameter becomes a real, sorted dimension coordinate with its units; the derived
    frequencies (f1 .. fm, Hz) become variables along it; for the speed sweep ``n2`` (rpm)
    rides along as a second coordinate. The attribute ``configs`` is one YAML document: the
    list of the runs' resolved configurations in the order of the sorted axis, so that
    ``yaml.safe_load(w.attrs["configs"])[i]`` is the configuration of row ``i``.
    """
    if axis not in AXES:
        raise ValueError(f"sweep axis {axis!r}: not one of {sorted(AXES)}")
    if not spectra:
        raise ValueError("a waterfall needs at least one spectrum")
    first = spectra[0]
    for s in spectra[1:]:
        if s.frequency.size != first.frequency.size or not np.allclose(
            s.frequency, first.frequency
        ):
            raise ValueError("the spectra of a sweep must share one frequency grid")
    members = AXES[axis]
    values = []
    for s in spectra:
        v = [float(s[m]) for m in members]
        if not np.allclose(v, v[0], rtol=1e-12, atol=0):
            raise ValueError(f"{' and '.join(members)} differ in one run: {v}")
        values.append(v[0])
    if len(set(values)) != len(values):
        raise ValueError(f"two runs of the sweep share {axis} = a value")
    ref = first[members[0]].attrs
    stacked = []
    for s, v in zip(spectra, values):
        s = s.drop_vars([m for m in members if m in s.coords])
        extra = {f"{f}": ((), float(s.attrs[f"{f}_Hz"])) for f in FREQUENCY_NAMES}
        stacked.append(s.assign(extra).expand_dims({axis: [v]}))
    # scalar coordinates the runs do not share (other than the axis) become variables
    out = xr.concat(stacked, dim=axis, data_vars="all", coords="different",
                    compat="equals", join="exact", combine_attrs="drop_conflicts")
    out = out.sortby(axis)
    order = np.argsort(values, kind="stable")
    configs = [yaml.safe_load(str(spectra[i].attrs["config"])) for i in order]
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's: the same text, faster
    return finish_waterfall(out, axis, ref, len(spectra),
                            yaml.dump(configs, Dumper=dumper, sort_keys=False))


def finish_waterfall(out: xr.Dataset, axis: str, axis_attrs: Mapping[str, Any], n: int,
                     configs: str) -> xr.Dataset:
    """The attributes of a waterfall of ``n`` spectra sorted along ``axis``: units and long
    names of the axis and the per-run frequencies (Hz), the driven speed n2 (rpm) beside n1,
    history, title, CF version, and ``configs``, one YAML document: the list of the runs'
    resolved configurations in the axis' order."""
    out[axis].attrs = {"units": axis_attrs.get("units", "1"),
                       "long_name": _AXIS_LONG.get(axis, axis_attrs.get("long_name", axis))}
    for f in FREQUENCY_NAMES:
        out[f].attrs = {"units": "Hz", "long_name": f"derived frequency {f} of each run"}
        out.attrs.pop(f"{f}_Hz", None)
    if axis == "n1":  # n2 = n1 z1/z2 = n1 f2/f1
        n2_attrs = {"units": axis_attrs.get("units", "rpm"), "long_name": "driven speed n1 z1/z2"}
        n2 = np.round(out[axis].values * out["f2"].values / out["f1"].values, 9)
        out = out.assign_coords(n2=(axis, n2, n2_attrs))
    for k in ("config", "derived"):
        out.attrs.pop(k, None)
    out.attrs["history"] = f"{_dt.datetime.now(_dt.UTC).isoformat(timespec='seconds')}: " \
        f"waterfall of {n} spectra by gearpipe {__version__}"
    out.attrs["title"] = f"Amplitude spectra versus {axis}"
    out.attrs["sweep_axis"] = axis
    out.attrs["Conventions"] = CONVENTIONS
    out.attrs["configs"] = configs
    out.attrs["configs_note"] = f"one YAML document: the list of the runs' resolved "\
        f"configurations in the order of {axis}; yaml.safe_load(attrs['configs'])[i] is row i"
    return out

