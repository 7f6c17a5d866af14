"""Run-up spectrogram: short-time amplitude spectra of each run-up signal against the
set-point speed (log colour, log frequency), the order lines of f1, f2, f3, f4 and fm, the
natural frequencies (dotted), their predicted crossings with the orders (open circles) and
the resonance passages found in the data (filled markers), from ``results/dynamics/runup.nc``
(:mod:`gearpipe.runup`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ..figures.style import WIDTH, plt, save

ORDER_COLOURS = {
    "f1": "tab:cyan",
    "f2": "tab:orange",
    "f3": "tab:green",
    "f4": "tab:pink",
    "fm": "white",
}
ORDER_LABELS = {"f1": "$f_1$", "f2": "$f_2$", "f3": "$f_3$", "f4": "$f_4$", "fm": "$f_m$"}


def draw(path: str | Path) -> Figure:
    """The spectrogram figure of the run-up dataset at ``path``."""
    from ..dataset import read

    ds = read(path)
    sig = ds.attrs["runup_signals"]
    sig = [sig] if isinstance(sig, str) else list(sig)
    fig = plt.figure(figsize=(WIDTH, 3.4), layout="constrained")
    axes = fig.subplots(1, len(sig), squeeze=False)[0]
    n = ds.frame_n1.values
    f = ds.frequency.values
    band = f > 0
    fmin = max(2.0, float(f[band][0]))
    for ax, name in zip(axes, sig):
        amp = ds[f"spectrogram_{name}"].values[:, band]
        floor = amp.max() * 1e-4  # 80 dB of range
        db = 20 * np.log10(np.maximum(amp, floor) / amp.max())
        mesh = ax.pcolormesh(
            n, f[band], db.T, shading="nearest", cmap="viridis", vmin=-80, vmax=0, rasterized=True
        )
        for mode_f in ds.natural_frequency.values:
            if fmin < mode_f < f[-1]:
                ax.axhline(mode_f, color="0.85", lw=0.4, ls=":")
        for i, order in enumerate(ds.order.values):
            ax.plot(
                n,
                ds.order_frequency.values[i],
                color=ORDER_COLOURS[str(order)],
                lw=0.7,
                label=ORDER_LABELS[str(order)],
            )
        ax.plot(
            ds.crossing_n1.values,
            ds.crossing_frequency.values,
            "o",
            mfc="none",
            mec="red",
            ms=4,
            mew=0.7,
            label="order x mode (linear)",
        )
        mine = ds.passage_signal.values == name if ds.sizes.get("passage", 0) else []
        if np.any(mine):
            ax.plot(
                ds.passage_n1.values[mine],
                ds.passage_frequency.values[mine],
                "v",
                color="red",
                ms=4,
                label="resonance passage (data)",
            )
        ax.set_yscale("log")
        ax.set_ylim(fmin, float(f[-1]))
        ax.set_xlim(float(n[0]), float(n[-1]))
        ax.set_xlabel("set-point speed $n_1$ (r/min)")
        ax.set_ylabel("frequency (Hz)")
        ax.set_title(
            f"{name} ({ds[name].attrs.get('units', '')}), Hann "
            f"{ds.attrs['stft_window_s']:g} s, {100 * ds.attrs['stft_overlap']:.0f} % "
            "overlap",
            fontsize=7,
        )
        ax.grid(False)
    fig.colorbar(mesh, ax=axes, label="amplitude (dB re the largest)", shrink=0.9)
    axes[0].legend(loc="lower right", fontsize=5.5, ncols=2, framealpha=0.6)
    return fig


def render(path: str | Path, outputs: Sequence[str | Path]) -> None:
    """Draw the run-up spectrogram from ``path`` into ``outputs`` (PNG, PDF)."""
    save(draw(path), outputs)
