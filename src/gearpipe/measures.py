"""Measures of one result: a line's amplitude and visibility in a spectrum, time-domain
statistics of a run, a line followed along a sweep, and the rank correlation of a trend.

A line is found within :func:`gearpipe.lines.line_tolerance` of its frequency (the largest
bin there); its *visibility* compares it with the panel's largest line and with the median
of the spectrum within 25 Hz around it (its background). Amplitudes carry the spectrum's
units (m or rad).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from .lines import frequencies as derived_frequencies
from .lines import frequency
from .lines import line_tolerance as _tol
from .resultfiles import Data, MissingData


def line_amplitude(freq: np.ndarray, amp: np.ndarray, f0: float) -> tuple[float, float]:
    """(amplitude, frequency) of the largest bin within the line tolerance around ``f0``."""
    sel = np.abs(freq - f0) <= _tol(freq, f0)
    if not sel.any():
        raise MissingData(f"{f0:.1f} Hz is outside the spectrum")
    i = np.flatnonzero(sel)[np.argmax(amp[sel])]
    return float(amp[i]), float(freq[i])


def line_visibility(freq: np.ndarray, amp: np.ndarray, f0: float, fmin: float,
                    fmax: float) -> dict[str, float]:  # fmt: skip
    """Amplitude of the line at ``f0``, relative to the panel's largest line and to the
    median of the spectrum within +-25 Hz outside the line itself (its background)."""
    a, fa = line_amplitude(freq, amp, f0)
    band = (freq >= fmin) & (freq <= fmax)
    ref = float(amp[band].max())
    tol = _tol(freq, f0)
    near = (np.abs(freq - f0) <= 25.0) & (np.abs(freq - f0) > tol + 2 * (freq[1] - freq[0]))
    near &= freq > 0
    bg = float(np.median(amp[near])) if near.any() else 0.0
    return {"amp": a, "f_line": fa, "rel": a / ref if ref > 0 else 0.0,
            "snr": a / bg if bg > 0 else math.inf, "ref": ref, "f_expected": f0}  # fmt: skip


def _stat(x: np.ndarray, stat: str) -> float:
    if stat == "mean":
        return float(np.mean(x))
    if stat == "p2p":
        return float(np.ptp(x))
    if stat == "std":
        return float(np.std(x))
    raise ValueError(f"unknown statistic {stat!r}")


def measure(data: Data, experiment: str, signal: str, stat: str) -> float:
    """A number of one run: ``mean``, ``p2p``, ``std`` (time domain) or ``line:<freq>``."""
    if stat.startswith("line:"):
        s = data.spectrum(experiment)
        f0 = frequency(stat[5:], derived_frequencies(s))
        return line_amplitude(s.frequency.values, s[signal].values, f0)[0]
    return _stat(data.run(experiment)[signal].values, stat)


def sweep_line(w: xr.Dataset, signal: str, expr: str) -> tuple[np.ndarray, np.ndarray]:
    """(axis values, amplitude of the ``expr`` line of ``signal`` at each point) of a sweep."""
    axis = str(w.attrs.get("sweep_axis", next(iter(w[signal].dims))))
    vals = w[axis].values
    freq = w.frequency.values
    rows = w[signal].transpose(axis, ...).values  # one spectrum per point
    out = np.empty(vals.size)
    for i in range(vals.size):
        f0 = frequency(expr, derived_frequencies(w, {axis: i}))
        out[i] = line_amplitude(freq, rows[i], f0)[0]
    return vals, out


def spearman(x: np.ndarray, y: np.ndarray) -> float:
    """Spearman rank correlation of two sequences (no ties expected)."""
    if len(x) < 3:
        return math.nan
    rx = np.argsort(np.argsort(x)).astype(float)
    ry = np.argsort(np.argsort(y)).astype(float)
    return float(np.corrcoef(rx, ry)[0, 1])


def fmt(x: float) -> str:
    """A number for the report: 3 significant digits, in exponent form outside 1e-3..1e4."""
    return f"{x:.3g}" if abs(x) >= 1e-3 and abs(x) < 1e4 else f"{x:.2e}"
