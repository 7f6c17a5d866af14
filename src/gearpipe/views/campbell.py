"""Figure ``campbell_diagram``: mode bands against the excitation lines over n1, with every
crossing of the table marked.

Bands are shaded between their edges over the cage angles (flat in n1: nothing in the
linearisation depends on the speed); lines k f1, k f2, k f3, k f4, k fm, one colour per
excitation, solid for order 1, dashed for order 2, dotted above; a crossing is a dot at
(n1 at the band's mean frequency, that frequency). Log frequency axis (the modes span
30 Hz to 2 kHz); its limits are in ``conf/dynamics/modal.yaml`` (section ``figure``)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ..figures.style import WIDTH, plain, save

COLOURS = {"f1": "tab:blue", "f2": "tab:orange", "f3": "tab:green", "f4": "tab:purple",
           "fm": "tab:red"}  # fmt: skip
STYLES = {1: "-", 2: "--"}


def draw(ds: xr.Dataset, figure: Mapping[str, Any]) -> Figure:
    """The figure from a Campbell dataset (``results/modal/campbell.nc``); ``figure`` holds
    ``frequency_min_Hz`` and ``frequency_max_Hz``."""
    fig = Figure(figsize=(WIDTH, 5.4))
    ax = fig.subplots()
    n1 = ds.n1.values
    f_lo, f_hi = float(figure["frequency_min_Hz"]), float(figure["frequency_max_Hz"])
    for m in range(ds.sizes["mode"]):
        lo, hi = ds.frequency_min.values[m], ds.frequency_max.values[m]
        mean = float(ds.frequency_mean.values[m].mean())
        if not mean > 0:
            continue
        ax.fill_between(n1, lo, np.maximum(hi, lo * 1.002), color="0.55", alpha=0.35, lw=0)
        ax.plot(n1, ds.frequency_mean.values[m], color="0.35", lw=0.6)
        if f_lo <= mean <= f_hi:
            ax.text(n1[-1], mean, f" {m}", fontsize=6, va="center", ha="left", color="0.25")
    seen = set()
    for li, label in enumerate(ds.line_name.values.astype(str)):
        exc, order = str(ds.line_excitation.values[li]), int(ds.line_order[li])
        text = None if (exc, order) in seen else f"${label}$".replace("f", "f_")
        ax.plot(n1, ds.line_frequency.values[li], color=COLOURS.get(exc, "k"),
                ls=STYLES.get(order, ":"), lw=0.9, label=text)  # fmt: skip
        seen.add((exc, order))
    for exc, colour in COLOURS.items():
        sel = ds.crossing_excitation.values.astype(str) == exc
        ax.plot(ds.crossing_n1.values[sel], ds.crossing_frequency.values[sel], "o", ms=3.2,
                mfc=colour, mec="k", mew=0.4, ls="none")  # fmt: skip
    ax.set_yscale("log")
    ax.set_ylim(f_lo, f_hi)
    ax.set_xlim(n1[0], n1[-1])
    plain(ax.xaxis)
    ax.set_xlabel("driving speed $n_1$ (r/min)")
    ax.set_ylabel("frequency (Hz)")
    ax.set_title("Campbell diagram: mode bands (grey, numbered) and excitation lines; "
                 "dots: crossings", fontsize=8)  # fmt: skip
    ax.legend(fontsize=6, ncol=5, loc="lower right", framealpha=0.9)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    fig.tight_layout()
    return fig


def campbell_files(campbell_nc: str | Path, settings_path: str | Path,
                   outputs: Sequence[str | Path]) -> None:  # fmt: skip
    """Rule modal_figures: the figure as PNG and PDF."""
    from ..dataset import read
    from ..modal import read_settings
    from ..params import ConfigError

    figure = read_settings(settings_path).get("figure")
    if not isinstance(figure, Mapping) or not all(
        isinstance(figure.get(k), (int, float)) and figure[k] > 0
        for k in ("frequency_min_Hz", "frequency_max_Hz")
    ):
        raise ConfigError(f"figure={figure!r}: needs positive frequency_min_Hz and "
                          "frequency_max_Hz")  # fmt: skip
    save(draw(read(campbell_nc), figure), outputs)
