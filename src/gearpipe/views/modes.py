"""Figure ``mode_shapes``: the undamped mode shapes at cage angles 0, one panel per mode.

Each panel shows the 16 components of a mode (eq 14), angles times the base radius of their
gear (rb1 for theta_d and theta1, rb2 for theta2 and theta_l: the displacement they cause
along the line of action), normalised to the largest; the title gives the band of natural
frequencies over the cage angles and the mode's name."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ..figures.style import WIDTH, save

_TEX = {"theta_d": r"$\theta_d$", "theta1": r"$\theta_1$", "theta2": r"$\theta_2$",
        "theta_l": r"$\theta_l$"}  # fmt: skip


def draw(ds: xr.Dataset) -> Figure:
    """The figure from a modes dataset (``results/modal/modes.nc``)."""
    names = [str(c) for c in ds.coordinate_name.values]
    shapes = ds.shape_reference.values
    nmode = ds.sizes["mode"]
    ncol = 4
    nrow = math.ceil(nmode / ncol)
    fig = Figure(figsize=(WIDTH * 1.35, 1.75 * nrow + 0.6))
    axes = fig.subplots(nrow, ncol, sharex=True, sharey=True, squeeze=False)
    x = np.arange(len(names))
    torsional = np.array([n.startswith("theta") for n in names])
    for m in range(nrow * ncol):
        ax = axes.flat[m]
        if m >= nmode:
            ax.set_visible(False)
            continue
        v = shapes[m]
        ax.bar(x, v, color=np.where(torsional, "tab:red", "tab:blue"), width=0.75)
        ax.axhline(0.0, color="0.3", lw=0.5)
        lo, hi = float(ds.frequency_min[m]), float(ds.frequency_max[m])
        band = f"{lo:.1f} Hz" if hi - lo < 0.05 else f"{lo:.1f}-{hi:.1f} Hz"
        name = str(ds.mode_name.values[m])
        if len(name) > 34:
            cut = name.rfind(" ", 0, 34)
            name = name[:cut] + "\n" + name[cut + 1 :]
        ax.set_title(f"{m}: {band}\n{name}", fontsize=6.5)
        ax.set_ylim(-1.15, 1.15)
        ax.tick_params(labelsize=6)
    for ax in axes[-1]:
        ax.set_xticks(x, [_TEX.get(n, n) for n in names], rotation=90, fontsize=6)
    for ax in axes[:, 0]:
        ax.set_ylabel("normalised\namplitude (-)", fontsize=6.5)
    fig.suptitle("Mode shapes at cage angles 0 (blue: displacements; red: angles x base "
                 "radius)", fontsize=8)  # fmt: skip
    fig.tight_layout()
    return fig


def mode_shapes_files(modes_nc: str | Path, outputs: Sequence[str | Path]) -> None:
    """Rule modal_figures: the figure as PNG and PDF."""
    from ..dataset import read

    save(draw(read(modes_nc)), outputs)
