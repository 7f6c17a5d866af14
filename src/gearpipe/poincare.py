"""Poincare sections of a run: the state sampled once per period of a forcing.

The stroboscopic section of a forced system samples the state at t_k = t_0 + k T. A run stores
every coordinate q and its rate q' at a fixed interval h, so q(t_k) is read off the cubic
Hermite interpolant through (q, q') at the two stored samples around t_k, whose error is
O(h^4 q'''') (exact for cubics): with h = 0.1 ms and T of tens of ms the sampled points carry
the accuracy of the stored data itself, not of the sampling.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import xarray as xr

from . import kernel as K


def _interval(t: np.ndarray, at: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each time in ``at``: the index i of the stored interval [t_i, t_i+1] holding it,
    the interval's length h (s) and the position s = (at - t_i)/h in it."""
    if at.size and (at.min() < t[0] or at.max() > t[-1]):
        raise ValueError("hermite: sample times outside the stored window")
    i = np.clip(np.searchsorted(t, at, side="right") - 1, 0, t.size - 2)
    h = t[i + 1] - t[i]
    return i, h, (at - t[i]) / h


def hermite(t: np.ndarray, y: np.ndarray, dy: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Cubic Hermite interpolation of samples ``y`` with rates ``dy`` at times ``t``
    (increasing), evaluated at ``at`` (inside [t[0], t[-1]]); same units as ``y``."""
    i, h, s = _interval(np.asarray(t, dtype=float), np.asarray(at, dtype=float))
    y, dy = np.asarray(y, dtype=float), np.asarray(dy, dtype=float)
    h00 = (1 + 2 * s) * (1 - s) ** 2
    h10 = s * (1 - s) ** 2
    h01 = s**2 * (3 - 2 * s)
    h11 = s**2 * (s - 1)
    return h00 * y[i] + h10 * h * dy[i] + h01 * y[i + 1] + h11 * h * dy[i + 1]


def hermite_rate(t: np.ndarray, y: np.ndarray, dy: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The time derivative of :func:`hermite`'s interpolant at ``at`` (units of ``y`` per
    second): the rate at the section, O(h^3) (exact for cubics)."""
    i, h, s = _interval(np.asarray(t, dtype=float), np.asarray(at, dtype=float))
    y, dy = np.asarray(y, dtype=float), np.asarray(dy, dtype=float)
    d00 = 6 * s * (s - 1) / h
    d10 = (1 - s) * (1 - 3 * s)
    d01 = -d00
    d11 = s * (3 * s - 2)
    return d00 * y[i] + d10 * dy[i] + d01 * y[i + 1] + d11 * dy[i + 1]


def section_times(t_start: float, t_stop: float, period: float, phase: float = 0.0) -> np.ndarray:
    """The times t_k = k T + phase T (s) inside [t_start, t_stop]."""
    if not period > 0:
        raise ValueError(f"section period must be positive, got {period!r}")
    k0 = np.ceil((t_start - phase * period) / period - 1e-9)
    k1 = np.floor((t_stop - phase * period) / period + 1e-9)
    at = (np.arange(k0, k1 + 1) + phase) * period
    return at[(at >= t_start) & (at <= t_stop)]  # the 1e-9 slack never leaves the window


def driven_period(ds: xr.Dataset) -> float:
    """One revolution of the driven gear, 60 / n2 (s), from the run's derived attributes."""
    return 1.0 / float(ds.attrs["f2_Hz"])


def sample(ds: xr.Dataset, period: float | None = None, names: Sequence[str] = K.COORDS,
           phase: float = 0.0) -> xr.Dataset:
    """Poincare section of run ``ds``: every coordinate in ``names`` at t_k = (k + phase) T
    inside the stored window; T defaults to one revolution of the driven gear. A name
    ``<q>_dot`` gives the rate of q at t_k, the derivative of q's Hermite interpolant
    (:func:`hermite_rate`; the run stores no accelerations). Dims ``section`` (the sample
    index k); coordinate ``section_time`` (s)."""
    T = driven_period(ds) if period is None else float(period)
    v = ds.variables  # xarray Variables: no DataArray built per access
    t = v["time"].values
    at = section_times(float(t[0]), float(t[-1]), T, phase)
    out: dict[str, tuple] = {}
    for name in names:
        rate = name.endswith("_dot") and f"{name}_dot" not in ds
        q = name.removesuffix("_dot") if rate else name
        y, dy = v[q].values, v[f"{q}_dot"].values
        value = (hermite_rate if rate else hermite)(t, y, dy, at)
        out[name] = ("section", value,
                     {"units": v[name].attrs["units"], "long_name": v[name].attrs["long_name"]
                      + " at the Poincare section"})
    coords = {"section_time": ("section", at, {"units": "s", "long_name":
                                               "time of the Poincare section"})}
    return xr.Dataset(out, coords=coords,
                      attrs={"section_period_s": T, "section_phase": phase})
