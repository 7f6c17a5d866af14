"""Up and down speed sweeps: peak-to-peak amplitudes of x1, y1 and y2 against n1 in both
directions, one row per sweep (``results/dynamics/hysteresis_<sweep>.nc``), the multi-valued
intervals shaded and the jumps marked."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.figure import Figure

from ..figures import style

SHOWN = ("x1", "y1", "y2")


def _title(ds: xr.Dataset, math: bool = True) -> str:
    """The sweep's clearance and backlash (mathtext for a figure, plain for Markdown), and
    the load and transmission error where they differ from the paper's."""
    import yaml

    g, b = float(ds.attrs["gamma0_m"]), float(ds.attrs["backlash_m"])
    gamma = r"$\gamma_0$" if math else "gamma0"
    out = f"{gamma} = {1e6 * g:g} um" + (f", backlash {1e6 * b:g} um" if b > 0 else "")
    model = yaml.safe_load(ds.attrs["base_configuration"])["model"] if (
        "base_configuration" in ds.attrs) else {}
    if model and float(model["Td"]) != 800.0:
        out += f", Td = {float(model['Td']):g} N m"
    if model and float(model["mesh"]["e_r"]) != 3.0e-5:
        out += f", e_r = {1e6 * float(model['mesh']['e_r']):g} um"
    return out


def draw(sweeps: Mapping[str, xr.Dataset]) -> Figure:
    """One row per sweep, one column per amplitude of :data:`SHOWN`."""
    fig = Figure(figsize=(style.WIDTH, 1.9 * len(sweeps) + 0.6))
    axes = np.atleast_2d(fig.subplots(len(sweeps), len(SHOWN), squeeze=False))
    for row, ds in zip(axes, sweeps.values()):
        v = ds["n1"].values
        for ax, n in zip(row, SHOWN):
            a = 1e6 * ds[f"amplitude_{n}"].values
            ax.plot(v, a[0], "-o", ms=2, color="C0", label="up")
            ax.plot(v, a[1], "--s", ms=2, mfc="none", color="C3", label="down")
            multi = ds[f"multivalued_{n}"].values
            for i in np.flatnonzero(multi):
                ax.axvspan(v[i] - 0.5 * (v[1] - v[0]), v[i] + 0.5 * (v[1] - v[0]),
                           color="C1", alpha=0.2, lw=0)  # fmt: skip
            for side in ("up", "down"):
                for j in ds[f"jump_{side}_{n}"].values:
                    ax.axvline(j, color="C1", lw=0.8, ls=":")
            s = style.SYMBOLS[n]
            ax.set_ylabel(rf"peak-to-peak ${s}$ (um)")
            d = float(ds[f"amplitude_{n}"].attrs["max_relative_difference"])
            head = f"{_title(ds)}\n" if n == SHOWN[len(SHOWN) // 2] else "\n"
            ax.set_title(f"{head}max |up - down| = {d:.1e} of the range", fontsize=7)
            ax.ticklabel_format(axis="x", style="plain", useOffset=False)
        row[0].legend(loc="best", fontsize=6)
    for ax in axes[-1]:
        ax.set_xlabel(r"$n_1$ (r/min)")
    fig.tight_layout()
    return fig


def figure_files(paths: Mapping[str, str | Path], outputs: list[str | Path]) -> None:
    """Rule ``hysteresis_figure``: ``results/figures/hysteresis_speed.{png,pdf}``."""
    from .. import dataset

    style.save(draw({k: dataset.read(p) for k, p in paths.items()}), outputs)


def findings(paths: Mapping[str, str | Path]) -> list[str]:
    """Markdown lines of the report's "Up and down sweeps" part, from each sweep's file."""
    from .. import dataset

    lines = ["### Up and down sweeps", "",
             "![up and down speed sweeps](figures/hysteresis_speed.png)", ""]
    any_jump = False
    largest = (0.0, "", "")
    for path in paths.values():
        ds = dataset.read(path)
        v = ds["n1"].values
        parts = []
        for n in SHOWN:
            up, dn = ds[f"jump_up_{n}"].values, ds[f"jump_down_{n}"].values
            d = float(ds[f"amplitude_{n}"].attrs["max_relative_difference"])
            if d > largest[0]:
                largest = (d, _title(ds, math=False), n)
            iso = ds[f"isolated_{n}"].values if f"isolated_{n}" in ds else np.array([])
            if up.size or dn.size:
                any_jump = True
                parts.append(f"{n} jumps at n1 = "
                             + ", ".join(f"{x:g}" for x in up) + " r/min going up and "
                             + ", ".join(f"{x:g}" for x in dn) + " r/min going down")
            else:
                parts.append(f"{n} single-valued (up and down differ by at most {d:.1e} of "
                             "its range)")
            if iso.size:
                parts[-1] += (", isolated differences above the threshold at n1 = "
                              + ", ".join(f"{x:g}" for x in iso) + " r/min")
            a = ds[f"amplitude_{n}"].values
            diff = (a[0] - a[1]) / (a.max() - a.min())
            tol = float(ds.attrs["multivalued_tol"])
            above, below = int(np.sum(diff > tol)), int(np.sum(diff < -tol))
            if above and below:
                parts[-1] += (f"; the differences beyond {tol:g} have both signs (up above "
                              f"down at {above} speeds, below at {below}, over "
                              f"{v[np.abs(diff) > tol].min():g}-{v[np.abs(diff) > tol].max():g}"
                              " r/min): an irregular response, so a flagged interval there is "
                              "not clearly a second branch")
        lines.append(f"- **{_title(ds, math=False)}**, n1 = {v[0]:g}-{v[-1]:g} r/min in steps "
                     f"of {v[1] - v[0]:g}: " + "; ".join(parts) + ".")
    if not any_jump:
        lines.append(
            f"- No sweep shows a jump or hysteresis: the two directions differ by at most "
            f"{largest[0]:.2g} of the amplitude's range ({largest[2]}, {largest[1]}); "
            f"multi-valued needs more than {float(ds.attrs['multivalued_tol']):g} at "
            f"{int(ds.attrs.get('multivalued_min_points', 1))} or more consecutive speeds.")
    lines.append("")
    return lines
