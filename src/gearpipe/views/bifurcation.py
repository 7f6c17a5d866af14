"""Bifurcation diagrams: the Poincare points of x1, y1 and y2 (about their section mean over
the sweep) against the swept parameter, coloured by each point's motion class, with a strip
of the class and period underneath. Reads ``results/dynamics/bifurcation_<axis>.nc``."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from .. import classify as C
from ..bifurcation import NAMES, summary
from ..figures import style

COLOURS = {"unresolved": "0.6", "periodic": "C0", "quasi-periodic": "C2", "chaotic": "C3"}
SCALE = {"m": (1e6, "um"), "rpm": (1.0, "r/min")}


def draw(ds: xr.Dataset, axis: str) -> Figure:
    """The diagram of ``ds`` (dims ``axis``, ``section``)."""
    fig = Figure(figsize=(style.WIDTH, 6.4))
    axes = fig.subplots(len(NAMES) + 1, 1, sharex=True,
                        gridspec_kw={"height_ratios": [3] * len(NAMES) + [1]})  # fmt: skip
    f, unit = SCALE.get(ds[axis].attrs["units"], (1.0, ds[axis].attrs["units"]))
    v = f * ds[axis].values
    code = ds["motion_code"].values
    for ax, n in zip(axes, NAMES):
        y = 1e6 * ds[n].values
        for i, kind in enumerate(C.KINDS):
            sel = code == i
            if not sel.any():
                continue
            xs = np.repeat(v[sel], y.shape[1])
            ax.plot(xs, y[sel].ravel(), ",", color=COLOURS[kind], alpha=0.8, rasterized=True)
        s = style.SYMBOLS[n]
        ax.set_ylabel(rf"${s}$ at the section (um)")
    # class strip: period (log scale) for periodic points, markers for the others
    ax = axes[-1]
    per = ds["period"].values
    for i, kind in enumerate(C.KINDS):
        sel = code == i
        if sel.any():
            yv = per[sel] if kind == "periodic" else np.full(sel.sum(), 0.7)
            ax.plot(v[sel], yv, "|" if kind != "periodic" else ".", ms=3, color=COLOURS[kind],
                    label=f"{kind} ({int(sel.sum())})")  # fmt: skip
    ax.set_yscale("log")
    ax.set_ylim(0.5, 60)
    ax.set_ylabel("period (rev.)")
    ax.legend(loc="upper left", fontsize=6, ncol=4, markerscale=3)
    sym = style.SYMBOLS.get(axis, axis)
    ax.set_xlabel(rf"${sym}$ ({unit})")
    axes[0].set_title(f"Poincare points once per revolution of the driven gear, "
                      f"{ds.sizes['section']} revolutions after a {ds.attrs['transient_s']:g} s "
                      "transient")  # fmt: skip
    fig.tight_layout()
    return fig


def figure_files(diagram: str | Path, axis: str, outputs: list[str | Path]) -> None:
    """Rule ``bifurcation_figure``: draw ``results/figures/bifurcation_<axis>.{png,pdf}``."""
    from .. import dataset

    style.save(draw(dataset.read(diagram), axis), outputs)


def findings(diagrams: Mapping[str, str | Path]) -> list[str]:
    """Markdown lines of the report's "Bifurcation diagrams" part, from each diagram file
    (axis -> path)."""
    from .. import dataset

    lines = ["### Bifurcation diagrams", ""]
    for axis, path in diagrams.items():
        ds = dataset.read(path)
        s = summary(ds, axis)
        f, unit = SCALE.get(ds[axis].attrs["units"], (1.0, ds[axis].attrs["units"]))
        v = ds[axis].values
        lines.append(f"![bifurcation diagram against {axis}](figures/bifurcation_{axis}.png)")
        lines.append("")
        counts = ", ".join(f"{k} {n}" for k, n in s["counts"].items() if n)
        periods = ", ".join(f"period {k}: {n}" for k, n in s["periods"].items())
        lines.append(
            f"- **Against {axis}** ({v.size} points, {f * v[0]:g}-{f * v[-1]:g} {unit}, "
            f"{ds.sizes['section']} sections each): {counts}"
            + (f" ({periods})" if periods else "") + ".")
        other = [r for r in s["runs"] if r[0] != "period 36"]
        if other:
            shown = "; ".join(f"{lab} at {f * a:g}" + (f"-{f * b:g}" if b > a else "")
                              + f" {unit}" for lab, a, b, _ in other[:12])  # fmt: skip
            more = f" (and {len(other) - 12} more intervals)" if len(other) > 12 else ""
            lines.append(f"  Intervals not of period 36: {shown}{more}.")
        err = ds["return_error"].values[ds["motion_code"].values == 1]
        if err.size:
            lines.append(f"  Periodic points return within {np.median(err):.2g} (median) and "
                         f"{err.max():.2g} (worst) of their peak-to-peak vibration, against the "
                         f"tolerance {ds.attrs['classify_tol']:g}.")
    lines.append("")
    return lines
