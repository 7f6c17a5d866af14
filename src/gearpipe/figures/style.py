"""Shared look of the figures and their reproducible saving (Agg backend, no timestamps)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np

matplotlib.use("Agg")

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ..atomic import replacing
from . import mathcache

DPI = 200  #: raster resolution of the PNG files (dots per inch)

RC = {
    "font.size": 8,
    "axes.titlesize": 8,
    "axes.labelsize": 8,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "legend.fontsize": 7,
    "lines.linewidth": 0.8,
    "axes.grid": True,
    "grid.linewidth": 0.3,
    "grid.alpha": 0.5,
    "savefig.bbox": "tight",
    "axes.formatter.limits": (-3, 3),
    "axes.formatter.use_mathtext": True,
}
plt.rcParams.update(RC)
mathcache.install()  # each label laid out once per dpi, not once per renderer

#: metadata that would make two renderings of the same data differ is left out
_METADATA = {
    "png": {"Software": None},
    "pdf": {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None},
}


def save(fig: Figure, outputs: Sequence[str | os.PathLike[str]]) -> None:
    """Save ``fig`` to each path (format from the suffix; PNG at :data:`DPI`), atomically.
    The layout (constrained layout) is computed by the first save and kept for the others,
    so that every format shows the same arrangement (and it is not solved twice)."""
    for i, out in enumerate(outputs):
        fmt = Path(out).suffix.lstrip(".").lower()
        with replacing(out, suffix=f".{fmt}") as tmp:
            fig.savefig(tmp, format=fmt, dpi=DPI, metadata=_METADATA.get(fmt))
        if i == 0:
            fig.set_layout_engine("none")
    plt.close(fig)


# --- helpers shared by the data figures (Figures 4-12) ---------------------------------------

WIDTH = 7.2  #: full journal-page width of a figure (in)

#: mathtext symbol of each coordinate, swept parameter and time/frequency
SYMBOLS = {
    "theta_d": r"\theta_d",
    "theta_l": r"\theta_l",
    "theta1": r"\theta_1",
    "theta2": r"\theta_2",
    "x1": "x_1",
    "y1": "y_1",
    "x2": "x_2",
    "y2": "y_2",
    **{f"{a}b{i}": f"{a}_{{b{i}}}" for a in "xy" for i in range(1, 5)},
    "n1": "n_1",
    "n2": "n_2",
    "rho1": r"\rho_1",
    "rho2": r"\rho_2",
    "gamma0": r"\gamma_0",
    "gamma01": r"\gamma_{01}",
    "gamma02": r"\gamma_{02}",
    "time": "t",
    "frequency": "f",
}


def symbol(name: str) -> str:
    """Mathtext of the symbol of variable ``name`` (e.g. ``"$x_{b1}$"``), or the name itself."""
    return f"${SYMBOLS[name]}$" if name in SYMBOLS else name


def sci(value: float, digits: int = 1) -> str:
    """Mathtext of ``value`` in scientific notation, e.g. ``2.0\\times10^{-6}`` (no dollars)."""
    if value == 0:
        return "0"
    exp = int(np.floor(np.log10(abs(value))))
    if -2 <= exp <= 3:
        return f"{value:g}"
    return rf"{value / 10**exp:.{digits}f}\times10^{{{exp}}}"


def case_text(ds: Any, names: Sequence[str] = ("n1", "rho1", "rho2")) -> str:
    """A one-line header with the case, e.g. ``$n_1$ = 500 r/min, $\\rho_1$ = 2.0x10^-6 m``."""
    parts = []
    for n in names:
        if n in ds.coords and ds[n].ndim == 0:
            units = ds[n].attrs.get("units", "")
            parts.append(f"{symbol(n)} = ${sci(float(ds[n]))}$ {units}".rstrip())
    return ",  ".join(parts)


def exponent(values: Any, engineering: bool = False) -> int:
    """Power of ten to divide ``values`` by for plain tick labels (0 for 0.01 <= max < 1e4);
    a multiple of 3 if ``engineering`` (e.g. 15 x 10^-6 m, as the paper's clearance axis)."""
    top = float(np.nanmax(np.abs(np.asarray(values, dtype=float)))) if np.size(values) else 0.0
    if top == 0 or not np.isfinite(top) or 1e-2 <= top < 1e4:
        return 0
    exp = int(np.floor(np.log10(top)))
    return 3 * (exp // 3) if engineering else exp


def scaled_label(name: str, units: str, exp: int, what: str = "") -> str:
    """Axis label with the power of ten folded into the unit, e.g. ``$\\rho_1$ ($10^{-6}$ m)``."""
    unit = f"$10^{{{exp}}}$ {units}" if exp else units
    return f"{symbol(name)}{' ' + what if what else ''} ({unit})"


def plain(axis: Any) -> None:
    """Plain tick labels on ``axis`` (an Axis): no x10^3 offset for frequencies or speeds."""
    axis.get_major_formatter().set_scientific(False)
    axis.get_major_formatter().set_useOffset(False)
