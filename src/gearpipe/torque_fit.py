"""The input torque the paper does not give, fitted to its static levels (docs/decisions.md
D5): over a Td sweep, the window means of the signals against the paper's axis centres,
least squares in log space (a wrong sign counts as a factor 100 off).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import xarray as xr

from .claims import Claim


@dataclass(frozen=True)
class TorqueFit:
    """Window means of the sweep's runs against the paper's static levels."""

    signals: tuple[str, ...]
    paper: tuple[float, ...]
    td: np.ndarray  # the sweep's Td (N m)
    means: np.ndarray  # (len(td), len(signals))
    cost: np.ndarray  # sum of squared log ratios at each Td of the sweep
    best_td: float  # least squares over Td, means interpolated linearly between points
    best_cost: float
    default_td: float | None
    sources: tuple[str, ...] = ()


def log_misfit(ours: np.ndarray, paper: np.ndarray) -> np.ndarray:
    """Squared log ratios ln(ours/paper)^2; a wrong sign counts as a factor of 100 off."""
    ratio = ours / paper
    pos = np.where(ratio > 0, ratio, np.nan)
    return np.where(ratio > 0, np.log(pos) ** 2, (np.log(np.abs(ratio)) ** 2 + np.log(100.0) ** 2))


def torque_fit(w: xr.Dataset, signals: Mapping[str, float], default_td: float | None = None,
               sources: tuple[str, ...] = ()) -> TorqueFit:  # fmt: skip
    """Best-fitting input torque: least squares in log space over the paper's static levels
    (``signals``: name -> paper value) of the window means ``<name>_mean`` of a Td sweep."""
    names = tuple(signals)
    paper = np.array([signals[n] for n in names])
    td = w["Td"].values.astype(float)
    means = np.stack([w[f"{n}_mean"].values for n in names], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cost = log_misfit(means, paper).sum(axis=1)
        fine = np.linspace(td.min(), td.max(), 2001)
        interp = np.stack([np.interp(fine, td, means[:, j]) for j in range(len(names))], axis=1)
        fcost = log_misfit(interp, paper).sum(axis=1)
    j = int(np.nanargmin(fcost))
    return TorqueFit(names, tuple(paper), td, means, cost, float(fine[j]), float(fcost[j]),
                     default_td, sources)  # fmt: skip


def _fit_signals(claims: list[Claim], ids: list[str]) -> tuple[dict[str, float], tuple[str, ...]]:
    by = {c.id: c for c in claims}
    sig: dict[str, float] = {}
    src = []
    for cid in ids:
        c = by[cid]
        if c.paper_value is None:
            raise ValueError(f"torque_fit: claim {cid} has no paper.value")
        sig[str(c.check["signal"])] = c.paper_value
        src.append(cid)
    return sig, tuple(src)
