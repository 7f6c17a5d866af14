"""Motion classification from a Poincare section: periodic (with its period), quasi-periodic,
chaotic or unresolved.

A section is a sequence of N points P_0 ... P_{N-1} in d coordinates, each scaled by a
length of its own (the coordinate's peak-to-peak vibration over the kept window, or the
points' own range for a map), so every tolerance is a fraction of the vibration
(thresholds in ``conf/dynamics/classify.yaml``, method in ``docs/nonlinear.md``):

1. **periodic, period k**: the smallest k <= min(max_period, N / min_repeats) with
   max_i max_j |P_{i+k, j} - P_{i, j}| <= tol (every point comes back within tol after k
   sections, and each of the k points is seen at least min_repeats times);
2. otherwise, with fewer than ``min_sections`` points, **unresolved**;
3. otherwise the spectrum of the section sequence decides: with a Hann window and the mean
   removed, the share of the power in the ``lines`` strongest peaks (each +- line_halfwidth
   bins) is >= quasi_periodic_min for a discrete spectrum, **quasi-periodic** (points on a
   closed curve: a few lines incommensurate with the sampling), <= chaotic_max for a
   broadband one, **chaotic**; between the two, **unresolved**.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

#: the kinds, in the order of their integer codes (stored in the data as ``motion_code``)
KINDS = ("unresolved", "periodic", "quasi-periodic", "chaotic")


@dataclass(frozen=True)
class Motion:
    """The class of one section: ``kind`` (one of :data:`KINDS`), ``period`` (sections; 0
    unless periodic), ``return_error`` (the largest scaled |P_{i+k} - P_i| at that period,
    or the smallest over the periods tried), ``line_share`` (share of the power in the
    strongest spectral lines; NaN when not computed) and ``n`` (sections used)."""

    kind: str
    period: int
    return_error: float
    line_share: float
    n: int

    @property
    def code(self) -> int:
        return KINDS.index(self.kind)

    def label(self) -> str:
        return f"period {self.period}" if self.kind == "periodic" else self.kind


def settings(cfg: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The thresholds: ``conf/dynamics/classify.yaml``, with ``cfg``'s keys replacing them;
    an unknown key or a non-positive tolerance raises ValueError naming it."""
    import yaml

    from .config import CONF_DIR

    base = yaml.safe_load((CONF_DIR / "dynamics" / "classify.yaml").read_text())
    for key, value in (cfg or {}).items():
        if key not in base:
            raise ValueError(f"classify.{key}: unknown setting (known: {sorted(base)})")
        base[key] = value
    for key in ("tol", "max_period", "min_repeats", "min_sections", "lines"):
        if not base[key] > 0:
            raise ValueError(f"classify.{key}={base[key]!r}: must be positive")
    if not 0 <= base["chaotic_max"] < base["quasi_periodic_min"] <= 1:
        raise ValueError("classify.chaotic_max, quasi_periodic_min: need "
                         "0 <= chaotic_max < quasi_periodic_min <= 1")
    return base


def return_errors(x: np.ndarray, max_period: int, min_repeats: int) -> np.ndarray:
    """e_k = max_i max_j |x[i+k, j] - x[i, j]| for k = 1 ... K (K = min(max_period,
    N // min_repeats)); entry k - 1 of the result. ``x`` is (N, d), already scaled."""
    n = x.shape[0]
    kmax = min(int(max_period), n // int(min_repeats))
    return np.array([np.abs(x[k:] - x[:-k]).max() for k in range(1, kmax + 1)])


def line_share(x: np.ndarray, lines: int, halfwidth: int) -> float:
    """Share of the power of the sequences ``x`` (N, d; summed over the columns) in the
    ``lines`` strongest local maxima of their summed Hann-windowed power spectrum (mean
    removed, the zero-frequency bin left out), each taken with +- ``halfwidth`` bins."""
    n = x.shape[0]
    w = np.hanning(n)
    spec = (np.abs(np.fft.rfft((x - x.mean(axis=0)) * w[:, None], axis=0)) ** 2).sum(axis=1)
    spec = spec[1:]
    total = spec.sum()
    if not total > 0:
        return 1.0
    taken = np.zeros(spec.size, bool)
    padded = np.concatenate([[-np.inf], spec, [-np.inf]])
    peaks = np.flatnonzero((padded[1:-1] >= padded[:-2]) & (padded[1:-1] >= padded[2:]))
    for i in peaks[np.argsort(spec[peaks])[::-1]][: int(lines)]:
        taken[max(0, i - halfwidth) : i + halfwidth + 1] = True
    return float(spec[taken].sum() / total)


def classify(points: np.ndarray, scale: np.ndarray | float | None = None,
             cfg: Mapping[str, Any] | None = None) -> Motion:  # fmt: skip
    """The :class:`Motion` of a section ``points`` (N, d) (or (N,)), each column divided by
    ``scale`` (its length; None: the points' own range, for a map)."""
    s = settings(cfg)
    x = np.asarray(points, dtype=float)
    x = x[:, None] if x.ndim == 1 else x
    if not np.all(np.isfinite(x)):
        raise ValueError("classify: the section holds non-finite points")
    if scale is None:
        scale = np.ptp(x, axis=0)
    scale = np.broadcast_to(np.asarray(scale, dtype=float), (x.shape[1],)).copy()
    scale[~(scale > 0)] = 1.0  # a coordinate that does not move: any return is exact
    x = x / scale
    n = x.shape[0]
    errs = return_errors(x, s["max_period"], s["min_repeats"])
    hits = np.flatnonzero(errs <= s["tol"])
    if hits.size:
        k = int(hits[0]) + 1
        return Motion("periodic", k, float(errs[k - 1]), float("nan"), n)
    best = float(errs.min()) if errs.size else float("nan")
    if n < s["min_sections"]:
        return Motion("unresolved", 0, best, float("nan"), n)
    share = line_share(x, s["lines"], s["line_halfwidth"])
    if share >= s["quasi_periodic_min"]:
        kind = "quasi-periodic"
    elif share <= s["chaotic_max"]:
        kind = "chaotic"
    else:
        kind = "unresolved"
    return Motion(kind, 0, best, share, n)
