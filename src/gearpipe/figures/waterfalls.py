"""Shared layouts of the sweep figures (paper Figures 8, 11, 12) and their colour-map companions.

A sweep's waterfall (dims ``<axis>`` x ``frequency``) is drawn for the driving gear (x1, y1,
theta1: panels (a1) (b1) (c1)) against the swept parameter and for the driven gear (x2, y2,
theta2: panels (a2) (b2) (c2)) against its own parameter (n2 for the speed sweep, rho2 for
eccentricity, the shared gamma0 for clearance):

* :func:`waterfall_figure`: 3D waterfalls, one spectrum line per run stacked along the
  parameter axis (hidden lines removed), like the paper;
* :func:`map_figure`: amplitude as a log-scaled colour map over frequency x parameter, with the
  derived frequencies f1..fm of every run (they vary with speed) as labelled dashed lines.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import PolyCollection
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from mpl_toolkits.mplot3d import Axes3D, proj3d

from . import peaks
from .style import WIDTH, case_text, exponent, plain, scaled_label, symbol
from .waveforms import load

if TYPE_CHECKING:  # the files are read by .data (xarray's import is not paid)
    import xarray as xr

GEAR1 = ("x1", "y1", "theta1")  # driving gear, panels (a1) (b1) (c1)
GEAR2 = ("x2", "y2", "theta2")  # driven gear, panels (a2) (b2) (c2)
OVERLAYS = peaks.BASE  # derived frequencies drawn over the colour maps (variables f1..fm)
LABELLED_3D = ("f1", "f2", "f3", "2f3", "f4", "fm")  # components labelled on the 3D panels
FLOOR = 1e-4  # bottom of the colour scale, relative to each panel's largest amplitude
CMAP = "viridis"
LABEL_SIZE = 6.0
COLUMNS = 200  # frequency columns of a colour map (a little under its width in pixels at 200 dpi)

#: the driven gear's own parameter along the sweep axis, where the waterfall has one
_GEAR2_AXIS = {"n1": "n2", "rho1": "rho2"}


def sweep_dim(ds: xr.Dataset) -> str:
    """The swept dimension of a waterfall (its ``sweep_axis`` attribute, else the non-f dim)."""
    dim = ds.attrs.get("sweep_axis")
    return str(dim) if dim in ds.dims else next(d for d in ds.dims if d != "frequency")


def parameter(ds: xr.Dataset, gear: int) -> tuple[str, np.ndarray, str]:
    """Name, values and units of the parameter axis of ``gear`` (1 driving, 2 driven)."""
    dim = sweep_dim(ds)
    name = _GEAR2_AXIS.get(dim, dim) if gear == 2 else dim
    name = name if name in ds.coords else dim
    return name, np.asarray(ds[name].values, dtype=float), str(ds[name].attrs.get("units", ""))


def frequency_limit(ds: xr.Dataset, fmax: float | None) -> float:
    """``fmax`` (Hz), or when None 1.05 x the largest mesh frequency fm of the sweep, in 50 Hz."""
    if fmax is not None:
        return float(fmax)
    return float(np.ceil(1.05 * float(np.nanmax(ds["fm"].values)) / 50.0) * 50.0)


def _edges(c: np.ndarray) -> np.ndarray:
    """Cell edges around sorted centres ``c`` (midpoints; a lone centre gets +-50 %)."""
    if c.size == 1:
        half = 0.5 * abs(float(c[0])) or 0.5
        return np.array([max(c[0] - half, 0.0) if c[0] >= 0 else c[0] - half, c[0] + half])
    mid = 0.5 * (c[1:] + c[:-1])
    edges = np.concatenate([[2 * c[0] - mid[0]], mid, [2 * c[-1] - mid[-1]]])
    return np.maximum(edges, 0.0) if c[0] >= 0 else edges  # no negative clearance cells


def _span(p: np.ndarray) -> tuple[float, float]:
    lo, hi = float(np.min(p)), float(np.max(p))
    if hi > lo:
        return lo, hi
    half = 0.5 * abs(lo) or 0.5
    return lo - half, hi + half


def _units(ds: xr.Dataset, name: str) -> str:
    return str(ds[name].attrs.get("units", ""))


# --- 3D waterfalls -------------------------------------------------------------------------


def plot_waterfall(ax: Axes3D, ds: xr.Dataset, name: str, gear: int, fmax: float) -> None:
    """Waterfall of the amplitude spectra of ``name`` (its units) over f (Hz) x parameter."""
    f = ds["frequency"].values
    keep = f <= fmax
    fk = f[keep]
    pname, p, punits = parameter(ds, gear)
    pe = exponent(p, engineering=True)
    ps = p / 10.0**pe
    amp = np.atleast_2d(ds[name].transpose(sweep_dim(ds), "frequency").values)[:, keep]
    ae = exponent(amp)
    amp = amp / 10.0**ae
    order = np.argsort(ps)[::-1]  # back (largest parameter) first
    verts = [np.column_stack([np.r_[fk[0], fk, fk[-1]], np.r_[0.0, amp[i], 0.0]]) for i in order]
    rank = np.argsort(np.argsort(ps))  # colour by parameter: dark (small) to light (large)
    colours = plt.get_cmap(CMAP)(np.linspace(0.0, 0.85, len(ps)))[rank][order]
    poly = PolyCollection(verts, facecolors="white", edgecolors=colours, linewidths=0.45)
    ax.add_collection3d(poly, zs=ps[order], zdir="y")
    top = float(np.max(amp)) if amp.size else 1.0
    ax.set(xlim=(0, fmax), ylim=_span(ps), zlim=(0, 1.05 * top if top > 0 else 1.0))
    ax.set_xlabel("$f$ (Hz)", labelpad=-4)
    ax.set_ylabel(scaled_label(pname, punits, pe), labelpad=-4)
    ax.set_zlabel(scaled_label(name, _units(ds, name), ae, "amplitude"), labelpad=-5)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(plt.MaxNLocator(3))
        plain(axis)
        axis.pane.set_facecolor("none")
    ax.tick_params(labelsize=6, pad=-2)
    ax.view_init(elev=26, azim=-58)


def label_waterfall(ax: Axes3D, ds: xr.Dataset, name: str, gear: int, fmax: float) -> list[str]:
    """Label each component of LABELLED_3D at the run where its peak is largest (if real).

    Labels are projected to the screen and stacked so they do not overlap (call after layout).
    """
    f = ds["frequency"].values
    dim = sweep_dim(ds)
    _, p, _ = parameter(ds, gear)
    pe, amp = (
        exponent(p, engineering=True),
        np.atleast_2d(ds[name].transpose(dim, "frequency").values),
    )
    ae = exponent(amp)
    best: dict[str, peaks.Peak] = {}
    where: dict[str, float] = {}
    for i in range(amp.shape[0]):
        base = {k: float(np.atleast_1d(ds[k].values)[i]) for k in peaks.BASE}
        targets = {k: v for k, v in peaks.candidates(base).items() if k in LABELLED_3D}
        ref = float(np.max(amp[:, f <= fmax]))
        for pk in peaks.match(f, amp[i], targets, fmax=fmax, min_height=0.05, ref=ref):
            if pk.label not in best or pk.amplitude > best[pk.label].amplitude:
                best[pk.label], where[pk.label] = pk, float(p[i])
    if not best:
        return []
    fig = ax.get_figure()
    renderer = fig.canvas.get_renderer()  # type: ignore[union-attr]
    prop = FontProperties(size=LABEL_SIZE)
    items = sorted(best.values(), key=lambda q: -q.amplitude)
    boxes, anchors = [], []
    for q in items:
        xs, ys, _ = proj3d.proj_transform(
            q.frequency, where[q.label] / 10.0**pe, q.amplitude / 10.0**ae, ax.get_proj()
        )
        x, y = ax.transData.transform((xs, ys))
        w, h, _ = renderer.get_text_width_height_descent(peaks.tex(q.label), prop, ismath=True)
        boxes.append(peaks.Box(x, y + 2, w + 2, h + 2))
        anchors.append((q, x))
    bbox = ax.get_window_extent(renderer)
    drawn = []
    for (q, x), y in zip(anchors, peaks.place(boxes, bbox.y1)):
        if y is not None:
            xf, yf = fig.transFigure.inverted().transform((x, y))  # type: ignore[union-attr]
            fig.text(xf, yf, peaks.tex(q.label), fontsize=LABEL_SIZE, ha="center", va="bottom")
            drawn.append(q.label)
    return drawn


def waterfall_figure(path: str | Path, fmax: float | None = None) -> Figure:
    """3D waterfalls of x, y, theta of gear 1 (a1-c1, vs its parameter) and gear 2 (a2-c2)."""
    ds = load(path)
    fmax = frequency_limit(ds, fmax)
    fig = plt.figure(figsize=(WIDTH, 5.0))
    fig.subplots_adjust(left=0.0, right=0.96, bottom=0.03, top=0.95, wspace=0.1, hspace=0.04)
    panels = []
    for row, (gear, names) in enumerate(((1, GEAR1), (2, GEAR2))):
        for col, name in enumerate(names):
            ax = fig.add_subplot(2, 3, 3 * row + col + 1, projection="3d")
            ax.set_box_aspect(None, zoom=0.92)
            plot_waterfall(ax, ds, name, gear, fmax)
            ax.text2D(0.0, 0.95, f"({'abc'[col]}{gear})", transform=ax.transAxes)
            panels.append((ax, name, gear))
    fig.suptitle(case_text(ds, _header(ds)), fontsize=7)
    fig.draw_without_rendering()
    for ax, name, gear in panels:
        label_waterfall(ax, ds, name, gear, fmax)
    return fig


def _header(ds: xr.Dataset) -> tuple[str, ...]:
    """The fixed case parameters of a sweep (the scalar ones of n1, rho1, rho2, gamma0s)."""
    return tuple(n for n in ("n1", "rho1", "rho2", "gamma01", "gamma02") if n in ds.coords)


# --- colour maps ---------------------------------------------------------------------------


def _extend(p: np.ndarray, fv: np.ndarray, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """A derived-frequency line fv(p) extended linearly to the parameter edges lo, hi."""
    o = np.argsort(p)
    p, fv = p[o], fv[o]
    if p.size == 1:
        return np.array([lo, hi]), np.array([fv[0], fv[0]])
    s0 = (fv[1] - fv[0]) / (p[1] - p[0])
    s1 = (fv[-1] - fv[-2]) / (p[-1] - p[-2])
    return np.r_[lo, p, hi], np.r_[fv[0] + s0 * (lo - p[0]), fv, fv[-1] + s1 * (hi - p[-1])]


def _peak_hold(edges: np.ndarray, amp: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """At most ``n`` frequency columns, each the maximum of the bins it merges (so that a
    line one bin wide stays visible however many bins share a screen pixel)."""
    k = int(np.ceil(amp.shape[1] / n))
    if k <= 1:
        return edges, amp
    starts = np.arange(0, amp.shape[1], k)
    return np.r_[edges[starts], edges[-1]], np.maximum.reduceat(amp, starts, axis=1)


def plot_map(ax: Axes, ds: xr.Dataset, name: str, gear: int, fmax: float, panel: str) -> None:
    """Colour map of the amplitude of ``name`` (log scale, its units) over f (Hz) x parameter,
    with the run's derived frequencies f1..fm as dashed lines, labelled above the panel."""
    f = ds["frequency"].values
    keep = f <= fmax
    pname, p, punits = parameter(ds, gear)
    pe = exponent(p, engineering=True)
    ps = p / 10.0**pe
    o = np.argsort(ps)
    amp = np.atleast_2d(ds[name].transpose(sweep_dim(ds), "frequency").values)[o][:, keep]
    f_edges, amp = _peak_hold(_edges(f[keep]), amp, COLUMNS)
    top = float(np.max(amp)) if amp.size and np.max(amp) > 0 else 1.0
    norm = LogNorm(vmin=FLOOR * top, vmax=top)
    pe_edges = _edges(ps[o])
    mesh = ax.pcolormesh(f_edges, pe_edges, np.clip(amp, FLOOR * top, None), norm=norm,
                         cmap=CMAP, shading="flat", rasterized=True)  # fmt: skip
    cbar = ax.get_figure().colorbar(mesh, ax=ax, pad=0.02, fraction=0.08)  # type: ignore[union-attr]
    cbar.set_label(f"{symbol(name)} amplitude ({_units(ds, name)})")
    cbar.ax.tick_params(labelsize=6)
    lo, hi = float(pe_edges[0]), float(pe_edges[-1])
    for k in OVERLAYS:
        if k in ds:
            y, x = _extend(ps, np.atleast_1d(ds[k].values).astype(float), lo, hi)
            ax.plot(x, y, color="w", lw=0.6, ls=(0, (3, 2)), alpha=0.85)
    ax.set(xlim=(0, fmax), ylim=(lo, hi))
    plain(ax.xaxis)
    plain(ax.yaxis)
    ax.grid(False)
    ax.set_xlabel(f"({panel})  $f$ (Hz)")
    ax.set_ylabel(scaled_label(pname, punits, pe))


def label_map(ax: Axes, ds: xr.Dataset, gear: int) -> list[str]:
    """Write f1..fm above the panel where each dashed line leaves its top; the drawn labels.

    Labels are stacked above one another where they would overlap (call after layout).
    """
    _, p, _ = parameter(ds, gear)
    i = int(np.argmax(p))
    (x0, x1), bbox = ax.get_xlim(), ax.get_window_extent()
    fig = ax.get_figure()
    renderer = fig.canvas.get_renderer()  # type: ignore[union-attr]
    hz_pt = (x1 - x0) / bbox.width * fig.dpi / 72  # type: ignore[union-attr]
    prop = FontProperties(size=LABEL_SIZE)
    scale = 72 / fig.dpi  # type: ignore[union-attr]
    items, boxes = [], []
    for k in OVERLAYS:
        if k not in ds:
            continue
        fk = float(np.atleast_1d(ds[k].values)[i])
        if not x0 <= fk <= x1:
            continue
        w, h, _ = renderer.get_text_width_height_descent(peaks.tex(k), prop, ismath=True)
        items.append((k, fk))
        boxes.append(peaks.Box(fk, 0.0, (w * scale + 1) * hz_pt, h * scale + 1))
    drawn = []
    for (k, fk), y in zip(items, peaks.place(boxes, 3.8 * LABEL_SIZE)):
        if y is not None:
            ax.annotate(peaks.tex(k), (fk, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(0, y + 1), textcoords="offset points", fontsize=LABEL_SIZE,
                        ha="center", va="bottom", annotation_clip=False)  # fmt: skip
            drawn.append(k)
    return drawn


def map_figure(path: str | Path, fmax: float | None = None) -> Figure:
    """Colour maps of x, y, theta of gear 1 (a1-c1, vs its parameter) and gear 2 (a2-c2)."""
    ds = load(path)
    fmax = frequency_limit(ds, fmax)
    fig = plt.figure(figsize=(WIDTH, 4.6), layout="constrained")
    axes = fig.subplots(2, 3, squeeze=False)
    for row, (gear, names) in enumerate(((1, GEAR1), (2, GEAR2))):
        for col, name in enumerate(names):
            plot_map(axes[row, col], ds, name, gear, fmax, f"{'abc'[col]}{gear}")
    fig.suptitle(case_text(ds, _header(ds)), fontsize=7)
    fig.draw_without_rendering()
    for row, gear in enumerate((1, 2)):
        for ax in axes[row]:
            label_map(ax, ds, gear)
    return fig
