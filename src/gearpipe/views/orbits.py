"""Orbits, phase portraits and Poincare sections of the paper's runs.

For one case (a run file of ``results/runs/<experiment>/``): the orbits (x, y) of the two gear
centres and the four bearings about their mean over the kept window, and the phase portraits
(x1, x1'), (y1, y1'), (y2, y2'), with the Poincare points (once per revolution of the driven
gear) on every panel. The paper's runs keep 0.6 s (20 revolutions at 500 r/min): too few to
classify, so the same configuration is also run for 80 revolutions after the same transient
(:func:`gearpipe.bifurcation.point_sections`) and those points are drawn and classified.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import yaml

if TYPE_CHECKING:  # imported where used: the Snakefile reads CASES at every start
    import xarray as xr
    from matplotlib.figure import Figure

#: the cases: name -> (experiment, what it is)
CASES = {
    "base_500rpm": ("fig04", "base case, n1 = 500 r/min (Figures 4, 5)"),
    "speed_700rpm": ("fig06", "n1 = 700 r/min (Figures 6, 7)"),
    "eccentricity_doubled": ("fig09", "doubled eccentricity, rho1 = 4e-6 m, rho2 = 4e-5 m "
                             "(Figures 9, 10)"),
}
BODIES = (("x1", "y1", "gear 1 centre"), ("x2", "y2", "gear 2 centre"))
BEARINGS = tuple((f"xb{i}", f"yb{i}", f"bearing {i}") for i in range(1, 5))
PHASE = ("x1", "y1", "y2")
UM, MMS = 1e6, 1e3


def sections(run: xr.Dataset, transient: float, n: int) -> xr.Dataset:
    """``n`` Poincare sections of every coordinate and rate of the configuration of ``run``
    (its ``config`` attribute) after ``transient`` s, classified on x1, y1, y2."""
    import xarray as xr

    from .. import bifurcation, classify

    cfg = yaml.safe_load(run.attrs["config"])
    names = [*[c for b in BODIES + BEARINGS for c in b[:2]],
             *[f"{c}_dot" for c in PHASE]]  # fmt: skip
    got = bifurcation.point_sections(cfg, transient, n, names=names)
    data = {k: (("section",), v, {"units": got["units"][k],
                                  "long_name": f"{k} at the Poincare section"})
            for k, v in got["sections"].items()}  # fmt: skip
    for k, v in got["p2p"].items():
        data[f"{k}_p2p"] = ((), v, {"units": got["units"][k],
                                    "long_name": f"peak-to-peak of {k} over the kept window"})
    pts = np.stack([got["sections"][c] for c in bifurcation.NAMES], axis=1)
    m = classify.classify(pts, np.array([got["p2p"][c] for c in bifurcation.NAMES]))
    out = xr.Dataset(data, coords={"section": ("section", np.arange(n), {
        "units": "1", "long_name": "revolution of the driven gear after the transient"})})
    out.attrs.update({"motion": m.label(), "motion_code": m.code, "period": m.period,
                      "return_error": m.return_error, "transient_s": transient,
                      "section_t_keep_s": got["t_keep"], "f2_Hz": got["f2_Hz"],
                      "config": run.attrs["config"]})  # fmt: skip
    return out


def _centre(x: np.ndarray) -> np.ndarray:
    return x - x.mean()


def draw(run: xr.Dataset, sec: xr.Dataset, title: str) -> Figure:
    """Orbits (um) and phase portraits (um, mm/s) of ``run`` with the points of ``sec``."""
    from matplotlib.figure import Figure

    from ..figures import style

    fig = Figure(figsize=(style.WIDTH, 4.9))
    axes = fig.subplots(2, 3)
    mean = {c: float(run[c].mean()) for b in BODIES + BEARINGS for c in b[:2]}
    for ax, (cx, cy, what) in zip(axes[0, :2], BODIES):
        ax.plot(UM * _centre(run[cx].values), UM * _centre(run[cy].values), color="C0",
                lw=0.4, label="orbit (kept window)")  # fmt: skip
        ax.plot(UM * (sec[cx].values - mean[cx]), UM * (sec[cy].values - mean[cy]), "o",
                ms=2.2, color="C3", label="Poincare points")  # fmt: skip
        ax.set(xlabel=rf"${style.SYMBOLS[cx]} - \bar{{{style.SYMBOLS[cx]}}}$ (um)",
               ylabel=rf"${style.SYMBOLS[cy]} - \bar{{{style.SYMBOLS[cy]}}}$ (um)",
               title=f"orbit of the {what}")  # fmt: skip
    ax = axes[0, 2]
    for i, (cx, cy, what) in enumerate(BEARINGS):
        ax.plot(UM * _centre(run[cx].values), UM * _centre(run[cy].values), color=f"C{i}",
                lw=0.4, label=what)  # fmt: skip
        ax.plot(UM * (sec[cx].values - mean[cx]), UM * (sec[cy].values - mean[cy]), "o",
                ms=1.6, color=f"C{i}")  # fmt: skip
    ax.set(xlabel=r"$x_b - \bar{x}_b$ (um)", ylabel=r"$y_b - \bar{y}_b$ (um)",
           title="orbits of the bearings")
    ax.legend(loc="best", fontsize=6)
    axes[0, 0].legend(loc="lower right", fontsize=6, framealpha=0.9)
    for ax, c in zip(axes[1], PHASE):
        m = float(run[c].mean())
        ax.plot(UM * (run[c].values - m), MMS * run[f"{c}_dot"].values, color="C0", lw=0.4)
        ax.plot(UM * (sec[c].values - m), MMS * sec[f"{c}_dot"].values, "o", ms=2.2,
                color="C3")  # fmt: skip
        s = style.SYMBOLS[c]
        ax.set(xlabel=rf"${s} - \bar{{{s}}}$ (um)", ylabel=rf"$\dot{{{s}}}$ (mm/s)",
               title=f"phase portrait of {c}")
    fig.suptitle(f"{title}: {sec.attrs['motion']} ({sec.sizes['section']} revolutions of the "
                 "driven gear after the transient)")  # fmt: skip
    fig.tight_layout()
    return fig


def orbit_files(run_path: str | Path, case: str, output_nc: str | Path,
                outputs: Sequence[str | Path]) -> None:  # fmt: skip
    """Rule ``orbits``: the case's sections (NetCDF) and its figure (PNG, PDF), with the
    transient and the number of sections of ``conf/dynamics/orbits.yaml``."""
    from .. import __version__, dataset
    from ..config import CONF_DIR
    from ..figures import style

    conf = yaml.safe_load((CONF_DIR / "dynamics" / "orbits.yaml").read_text())
    transient, n = float(conf["transient"]), int(conf["sections"])
    run = dataset.read(run_path)
    sec = sections(run, transient, n)
    sec.attrs.update({"case": case, "gearpipe_version": __version__})
    dataset.write(sec, output_nc)
    style.save(draw(run, sec, CASES[case][1]), outputs)


def extent(run: xr.Dataset) -> dict[str, float]:
    """Peak-to-peak (m) of every orbit coordinate over the kept window."""
    return {c: float(np.ptp(run[c].values)) for b in BODIES + BEARINGS for c in b[:2]}


def findings(runs: Mapping[str, str | Path], secs: Mapping[str, str | Path]) -> list[str]:
    """Markdown lines of the report's "Orbits and Poincare sections" part, from the runs and
    section files of each case (keys of :data:`CASES`)."""
    from .. import dataset

    lines = ["### Orbits and Poincare sections", ""]
    for case in CASES:
        if case not in runs or case not in secs:
            continue
        run, sec = dataset.read(runs[case]), dataset.read(secs[case])
        e = extent(run)
        bx = max(e[f"xb{i}"] for i in range(1, 5))
        by = max(e[f"yb{i}"] for i in range(1, 5))
        lines.append(f"![orbits, {case}](figures/orbits_{case}.png)")
        lines.append("")
        lines.append(
            f"- **{CASES[case][1]}**: gear 1 centre orbit {UM * e['x1']:.3g} x "
            f"{UM * e['y1']:.3g} um (x by y, peak to peak), gear 2 {UM * e['x2']:.3g} x "
            f"{UM * e['y2']:.3g} um; bearings up to {UM * bx:.3g} x {UM * by:.3g} um. "
            "Poincare section over "
            f"{sec.sizes['section']} revolutions of the driven gear: **{sec.attrs['motion']}** "
            f"(points return within {float(sec.attrs['return_error']):.2g} of the "
            "peak-to-peak vibration).")
    lines.append("")
    return lines

