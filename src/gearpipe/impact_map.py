"""Impact-regime map of the mesh with backlash: driving speed n1 x backlash grid.

At every grid point the base case (plus any overrides) is run with ``model.mesh.backlash``
and ``model.n1`` set, and the kept window is classified from the stored contact state
``mesh_contact`` (every step stored, so the fractions are time fractions to one step):

- 0 ``no impact``: the teeth never part (separated fraction 0);
- 1 ``single-sided``: they part and strike the drive flank again, never the back flank;
- 2 ``double-sided``: they also strike the back flank.

    python -m gearpipe.impact_map --output results/mesh/impact_map.nc [--png map.png]

The map (NetCDF) holds, along ``n1`` (r/min) and ``backlash`` (m): ``separated_fraction``,
``back_contact_fraction``, ``regime`` and ``Fm_peak_ratio`` (largest |F_m| over Td/rb1).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import xarray as xr
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from omegaconf import DictConfig

from .config import job_config, load
from .params import derive
from .simulate import run

REGIMES = ("no impact", "single-sided", "double-sided")
#: the default grid: 30 speeds x 15 backlash values
N1 = tuple(float(v) for v in np.linspace(200.0, 1000.0, 30))
BACKLASH = tuple(float(v) for v in np.linspace(0.0, 1.4e-4, 15))
WINDOW = ("solver.t_end=1.0", "solver.t_keep=0.6", "solver.save_every=1", "solver.progress=false")


def classify(separated: float, back: float) -> int:
    """Regime index of :data:`REGIMES` from the time fractions apart and on the back flank."""
    if back > 0:
        return 2
    return 1 if separated > 0 else 0


def base(overrides: Sequence[str] = ()) -> DictConfig:
    """The composed configuration every grid point starts from (the window + overrides)."""
    return load([*WINDOW, *overrides])


def point(n1: float, backlash: float, overrides: Sequence[str] = (),
          composed: DictConfig | None = None) -> tuple[float, float, float]:
    """(separated fraction, back-contact fraction, peak |F_m| / (Td/rb1)) of one run.
    ``composed`` (:func:`base` of the same overrides) saves Hydra's compose, two thirds of a
    point's cost: n1 and the backlash are set on a copy, through the typed schema."""
    cfg = (base(overrides) if composed is None else composed).copy()
    cfg.model.n1 = n1
    cfg.model.mesh.backlash = backlash
    ds = run(cfg)
    model = job_config(cfg)["model"]
    ratio = float(np.abs(ds.Fm.values).max() * derive(model).rb1 / float(model["Td"]))
    if backlash > 0:
        return (float(ds.attrs["mesh_separated_fraction"]),
                float(ds.attrs["mesh_back_contact_fraction"]), ratio)  # fmt: skip
    return 0.0, 0.0, ratio


def compute(n1: Sequence[float] = N1, backlash: Sequence[float] = BACKLASH,
            overrides: Sequence[str] = (), progress: bool = True) -> xr.Dataset:  # fmt: skip
    """The map over the grid (see the module docstring)."""
    shape = (len(n1), len(backlash))
    sep, back, peak = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    t0 = time.perf_counter()
    composed = base(overrides)
    for i, n in enumerate(n1):
        for j, b in enumerate(backlash):
            sep[i, j], back[i, j], peak[i, j] = point(n, b, overrides, composed)
        if progress:
            print(f"n1 = {n:7.2f} r/min done ({time.perf_counter() - t0:.0f} s)", flush=True)
    regime = np.vectorize(classify)(sep, back)
    backlash_attrs = {"units": "m", "long_name": "total backlash along the line of action"}
    coords = {"n1": ("n1", np.asarray(n1), {"units": "r/min", "long_name": "driving speed"}),
              "backlash": ("backlash", np.asarray(backlash), backlash_attrs)}  # fmt: skip
    dims = ("n1", "backlash")
    return xr.Dataset({
        "separated_fraction": (dims, sep, {"units": "1", "long_name": "time fraction with the "
                                           "teeth apart (in the backlash)"}),
        "back_contact_fraction": (dims, back, {"units": "1", "long_name": "time fraction in "
                                               "back-side contact"}),
        "regime": (dims, regime, {"units": "1", "long_name": "impact regime",
                                  "flag_values": [0, 1, 2], "flag_meanings": " ".join(
                                      r.replace(" ", "_") for r in REGIMES)}),
        "Fm_peak_ratio": (dims, peak, {"units": "1", "long_name": "largest |F_m| over Td/rb1"}),
    }, coords=coords,
       attrs={"window": " ".join(WINDOW), "overrides": " ".join(overrides)})  # fmt: skip


def draw(ds: xr.Dataset) -> Figure:
    """Regime map and the separated / back-contact fractions against n1 and backlash."""
    fig = Figure(figsize=(9.0, 3.0))
    axes = fig.subplots(1, 3)
    x, y = ds.n1.values, ds.backlash.values * 1e6
    panels = ((axes[0], "regime", "impact regime"),
              (axes[1], "separated_fraction", "time fraction apart"),
              (axes[2], "back_contact_fraction", "time fraction on back flank"))
    regime_colors = ListedColormap(["0.85", "tab:orange", "tab:red"])
    for ax, name, title in panels:
        if name == "regime":
            mesh = ax.pcolormesh(x, y, ds[name].values.T, shading="nearest", cmap=regime_colors,
                                 vmin=-0.5, vmax=2.5)  # fmt: skip
            bar = fig.colorbar(mesh, ax=ax, ticks=[0, 1, 2])
            bar.ax.set_yticklabels([r.replace("-", "-\n") for r in REGIMES], fontsize=6)
        else:
            mesh = ax.pcolormesh(x, y, ds[name].values.T, shading="nearest", cmap="viridis",
                                 vmin=0.0)  # fmt: skip
            fig.colorbar(mesh, ax=ax)
        ax.set_xlabel("n1 (r/min)")
        ax.set_title(title, fontsize=8)
    axes[0].set_ylabel("backlash (um)")
    return fig


def main(argv: Sequence[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--output", required=True)
    ap.add_argument("--png", default=None)
    ap.add_argument("--n1", type=int, default=len(N1), help="number of speeds, 200-1000 r/min")
    ap.add_argument("--backlash", type=int, default=len(BACKLASH),
                    help="number of backlash values, 0-140 um")  # fmt: skip
    ap.add_argument("overrides", nargs="*", help="Hydra overrides applied to every run")
    args = ap.parse_args(argv)
    n1 = tuple(float(v) for v in np.linspace(200.0, 1000.0, args.n1))
    bl = tuple(float(v) for v in np.linspace(0.0, 1.4e-4, args.backlash))
    ds = compute(n1, bl, args.overrides)
    from . import dataset

    dataset.write(ds, args.output)
    if args.png:
        from .figures import style

        style.save(draw(ds), [args.png, str(Path(args.png).with_suffix(".pdf"))])


if __name__ == "__main__":
    main()
