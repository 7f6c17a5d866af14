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
from scipy.signal import find_peaks, peak_prominences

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
    idx, _ = find_peaks(amps)
    idx = idx[shown[idx]]
    if idx.size == 0:
        return []
    prom = peak_prominences(amps, idx, wlen=2 * window_bins + 1)[0]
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
