"""Figures of the mesh options (Snakemake target ``mesh``; not figures of the paper).

- :func:`tvms_wave`: the rectangular mesh stiffness against the mesh position
  xi = z1 phi1 / 2 pi (base pitches turned by gear 1), with the contact ratio marked;
- :func:`tvms_comparison`: the base case with the TVMS off and on: waveforms and amplitude
  spectra of y1 (m) and theta2 (rad), the mesh harmonics k fm and their sidebands
  k fm +- f1, k fm +- f2 labelled.

They read only the resolved model or the run NetCDF files they are given.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from . import lines as lines_
from .figures import style
from .params import derive, mesh_options
from .spectra import amplitude_spectrum


def tvms_wave(model: Mapping[str, Any], periods: int = 3) -> Figure:
    """k (N/m) against the mesh position over ``periods`` mesh periods (rectangular TVMS
    of ``model``, whatever its ``tvms`` setting), mean km and contact ratio marked."""
    rect = {**model, "mesh": {**model["mesh"], "tvms": "rectangular"}}
    d = derive(rect)
    duty = d.contact_ratio - 1
    xi = np.linspace(0.0, periods, 200 * periods + 1)
    k = np.where(xi - np.floor(xi) < duty, d.km_double, d.km_single)
    fig = Figure(figsize=(6.0, 2.6))
    ax = fig.add_subplot()
    ax.step(xi, k, where="post", color="C0", label="rectangular TVMS")
    ax.axhline(model["mesh"]["km"], color="0.4", ls="--", lw=0.8, label="mean $k_m$")
    for i in range(periods):
        ax.axvspan(i, i + duty, color="C1", alpha=0.12, lw=0)
    ax.annotate("", xy=(0, 0.5 * d.km_single), xytext=(duty, 0.5 * d.km_single),
                arrowprops={"arrowstyle": "<->", "lw": 0.8})  # fmt: skip
    ax.text(duty / 2, 0.55 * d.km_single, rf"double contact $\varepsilon - 1$ = {duty:.3f}",
            ha="center", va="bottom", fontsize=7)  # fmt: skip
    ax.set_ylim(0, 1.15 * d.km_double)
    ax.set_xlim(0, periods)
    ax.set_xlabel(r"mesh position $z_1 \varphi_1 / 2\pi$ (base pitches)")
    ax.set_ylabel("mesh stiffness (N/m)")
    ratio = float(mesh_options(rect)["tvms_ratio"])
    ax.set_title(rf"contact ratio $\varepsilon$ = {d.contact_ratio:.4f}, "
                 rf"$k_d/k_s$ = {ratio:g}: $k_s$ = {d.km_single:.3e}, "
                 rf"$k_d$ = {d.km_double:.3e} N/m", pad=14)  # fmt: skip
    ax.legend(loc="upper right")
    return fig


def sideband_lines(attrs: Mapping[str, Any], harmonics: int = 2) -> dict[str, float]:
    """Label -> frequency (Hz): k fm and k fm +- f1, k fm +- f2 for k = 1..harmonics
    (the line vocabulary of :mod:`gearpipe.lines`, shared with the report)."""
    base = {k: float(attrs[f"{k}_Hz"]) for k in ("fm", "f1", "f2")}
    return lines_.sidebands(base, harmonics)


def tvms_comparison(off: xr.Dataset, on: xr.Dataset, signals: tuple[str, ...] = ("y1", "theta2"),
                    span_s: float = 0.02) -> Figure:  # fmt: skip
    """Waveforms (last ``span_s`` of the kept window) and Hann spectra of ``signals`` for
    the runs with the TVMS off and on; mesh harmonics and sidebands labelled."""
    fig = Figure(figsize=(7.0, 2.4 * len(signals)))
    axes = fig.subplots(len(signals), 2, squeeze=False)
    lines = sideband_lines(on.attrs)
    for row, name in enumerate(signals):
        units = on[name].attrs.get("units", "")
        wave, spec = axes[row]
        for ds, label, color in ((off, "TVMS off", "0.5"), (on, "TVMS on", "C0")):
            t = ds.time.values
            keep = t >= t[-1] - span_s
            wave.plot(t[keep], ds[name].values[keep], color=color, label=label)
            fs = 1.0 / float(np.median(np.diff(t)))
            f, a = amplitude_spectrum(ds[name].values, fs, "hann", detrend=True)
            spec.semilogy(f, a, color=color, label=label)
        f, a = amplitude_spectrum(on[name].values, 1.0 / float(np.median(np.diff(on.time))))
        top = a.max()
        for label, freq in lines.items():
            if freq <= 0 or freq >= f[-1]:
                continue
            i = int(np.argmin(np.abs(f - freq)))
            spec.axvline(freq, color="C3", lw=0.4, alpha=0.5)
            main = "+" not in label and "-" not in label
            spec.text(freq, a[max(i - 1, 0):i + 2].max() * (3.0 if main else 1.6), label,
                      rotation=90, ha="center", va="bottom", fontsize=5.5,
                      color="C3" if main else "C4")  # fmt: skip
        spec.set_xlim(0, 2.2 * float(on.attrs["fm_Hz"]))
        spec.set_ylim(top * 1e-5, top * 30)
        wave.set_xlabel("time (s)")
        wave.set_ylabel(f"{style.symbol(name)} ({units})")
        spec.set_xlabel("frequency (Hz)")
        spec.set_ylabel(f"amplitude ({units})")
        wave.legend(loc="upper right")
    axes[0][1].set_title("Hann spectrum of the kept window; labels: k fm, k fm ± f1, f2")
    axes[0][0].set_title(style.case_text(on))
    return fig
