"""Peak labels from the derived frequencies: which candidates sit on a real spectral peak.

The candidates are the paper's characteristic frequencies (rotational f1, f2; bearing
variable-compliance f3, f4; mesh fm) and the multiples and combinations it labels, all
computed from a run's derived frequencies (never typed numbers), named as the report names
them (:mod:`gearpipe.lines`). :func:`match` keeps a
candidate only where the spectrum has a local maximum within a few bins that stands above
its neighbourhood; :func:`place` stacks the surviving labels so that they do not overlap.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

from .. import lines

#: the line vocabulary is gearpipe.lines (shared with the report): the derived frequencies
#: f1..fm, the labelled candidates and their mathtext
BASE = lines.BASE
base_frequencies = lines.from_attrs
candidates = lines.candidates
tex = lines.tex


@dataclass(frozen=True)
class Peak:
    """A candidate that matched a spectral peak."""

    label: str  # candidate label, e.g. "f4+f2"
    target: float  # the candidate's frequency (Hz)
    frequency: float  # frequency of the matched spectral maximum (Hz)
    amplitude: float  # amplitude at that maximum (units of the spectrum)
    index: int  # bin of the maximum


# numpy forms of scipy.signal.find_peaks(x) and peak_prominences(x, peaks, wlen)[0]: the same
# integers and floats (tests/test_figure_speed.py compares them), without importing
# scipy.signal, which costs a figure job more start-up time than the peaks take to find.


def local_maxima(x: np.ndarray) -> np.ndarray:
    """Indices of the local maxima of ``x`` (as ``scipy.signal.find_peaks(x)[0]``).

    A maximum is a sample, or a flat run of equal samples (its middle index, rounded
    down), with a lower neighbour on both sides; the ends of ``x`` are never maxima.
    """
    x = np.asarray(x, dtype=float)
    if x.size < 3:
        return np.zeros(0, dtype=np.intp)
    change = np.flatnonzero(x[1:] != x[:-1]) + 1  # first index of each run of equal values
    starts = np.r_[0, change]
    ends = np.r_[change - 1, x.size - 1]
    v = x[starts]
    k = np.arange(1, starts.size - 1)
    k = k[(v[k - 1] < v[k]) & (v[k + 1] < v[k])]
    return ((starts[k] + ends[k]) // 2).astype(np.intp)


def prominences(x: np.ndarray, peaks: np.ndarray, wlen: int) -> np.ndarray:
    """Prominence of each of ``peaks`` in ``x`` within a window of ``wlen`` samples centred
    on it (as ``scipy.signal.peak_prominences(x, peaks, wlen)[0]``, for ``wlen`` >= 2).

    On each side the search walks away from the peak while samples are not higher than it;
    the prominence is the peak's height over the higher of the two lowest samples found.
    """
    x = np.asarray(x, dtype=float)
    peaks = np.asarray(peaks, dtype=np.intp)
    half = int(wlen) // 2
    wall = np.full(half, np.inf)  # outside x: ends the walk, like the window's edge
    win = sliding_window_view(np.r_[wall, x, wall], 2 * half + 1)[peaks]  # centred on a peak
    h = x[peaks][:, None]

    def lowest(side: np.ndarray) -> np.ndarray:
        stopped = np.cumsum(~(side <= h), axis=1) > 0  # from the first higher sample (or NaN)
        return np.min(np.where(stopped, np.inf, side), axis=1)

    return x[peaks] - np.maximum(lowest(win[:, half::-1]), lowest(win[:, half:]))


def match(
    freqs: np.ndarray,
    amps: np.ndarray,
    targets: Mapping[str, float],
    *,
    tol_bins: float = 2.0,
    min_height: float = 0.03,
    min_prominence: float = 0.5,
    window_bins: int = 15,
    fmax: float | None = None,
    ref: float | None = None,
) -> list[Peak]:
    """The candidates of ``targets`` (label -> Hz) that sit on a real local maximum.

    A candidate matches a local maximum of ``amps`` within ``tol_bins`` bins of its
    frequency whose height is at least ``min_height`` of the largest amplitude shown
    (``freqs <= fmax``; or of ``ref`` if given; so it is visible on a linear axis) and
    whose prominence within +-``window_bins`` bins is at least ``min_prominence`` of its
    height (it stands above its neighbourhood, not on the skirt of a larger peak). Each
    spectral peak carries at most one label: the nearest candidate (earlier in ``targets``
    on a tie). Sorted by frequency.
    """
    freqs = np.asarray(freqs, dtype=float)
    amps = np.asarray(amps, dtype=float)
    if freqs.size < 3:
        return []
    df = float(np.median(np.diff(freqs)))
    shown = freqs <= (np.inf if fmax is None else fmax)
    top = float(np.max(amps[shown])) if shown.any() else 0.0
    top = top if ref is None else ref
    if top <= 0 or not np.isfinite(top):
        return []
    idx = local_maxima(amps)
    idx = idx[shown[idx]]
    if idx.size == 0:
        return []
    prom = prominences(amps, idx, 2 * window_bins + 1)
    good = (amps[idx] >= min_height * top) & (prom >= min_prominence * amps[idx])
    idx = idx[good]
    best: dict[int, tuple[float, int, str, float]] = {}
    for order, (label, f) in enumerate(targets.items()):
        if idx.size == 0 or not np.isfinite(f) or f <= 0 or (fmax is not None and f > fmax):
            continue
        near = int(np.argmin(np.abs(freqs[idx] - f)))
        dist = abs(float(freqs[idx[near]]) - f)
        if dist > tol_bins * df:
            continue
        key = int(idx[near])
        if key not in best or (dist, order) < best[key][:2]:
            best[key] = (dist, order, label, f)
    peaks = [Peak(lab, f, float(freqs[i]), float(amps[i]), i) for i, (_, _, lab, f) in best.items()]
    return sorted(peaks, key=lambda p: p.frequency)


@dataclass(frozen=True)
class Box:
    """A label to place: centred at ``x``, bottom at least ``y``, size ``width`` x ``height``."""

    x: float
    y: float
    width: float
    height: float


def place(
    boxes: Sequence[Box], ytop: float, *, order: Sequence[int] | None = None
) -> list[float | None]:
    """Bottom of each box after stacking, or None where it would not fit below ``ytop``.

    Boxes are placed one by one (``order``, default as given: put the most important first);
    each starts at its own ``y`` and is lifted above any already-placed box it overlaps
    horizontally and vertically. A box whose top would pass ``ytop`` is dropped.
    """
    placed: list[tuple[float, float, float, float]] = []  # x0, x1, y0, y1
    out: list[float | None] = [None] * len(boxes)
    for i in order if order is not None else range(len(boxes)):
        b = boxes[i]
        x0, x1 = b.x - b.width / 2, b.x + b.width / 2
        y = b.y
        moved = True
        while moved:
            moved = False
            for px0, px1, py0, py1 in placed:
                if x0 < px1 and px0 < x1 and y < py1 and py0 < y + b.height:
                    y, moved = py1, True
        if y + b.height <= ytop:
            placed.append((x0, x1, y, y + b.height))
            out[i] = y
    return out
