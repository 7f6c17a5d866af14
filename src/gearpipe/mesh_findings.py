"""Findings of the mesh options (TVMS, backlash) for "Beyond the paper", from their data.

:func:`findings` reads the impact-regime map (``results/mesh/impact_map.nc``, from
:mod:`gearpipe.impact_map`) and the two runs of the TVMS comparison (base case with the TVMS
off and on, ``results/mesh/runs/tvms_{off,on}.nc``) and returns Markdown lines: the share of
the n1 x backlash grid in each impact regime and where each occurs, the peak mesh force, and
the mesh lines (fm, 2fm and their sidebands, named as in the figures: :mod:`gearpipe.lines`)
of y1 and theta2 with the TVMS off and on. Every number is computed here from the files.
"""

from __future__ import annotations

from os import PathLike

import numpy as np
import xarray as xr
import yaml

from . import dataset
from .claims import DEFAULTS
from .impact_map import REGIMES
from .lines import frequencies, frequency
from .measures import fmt
from .spectra import amplitude_spectrum

#: the lines of the TVMS comparison's table: the mesh harmonics and their sidebands, the
#: labels of the comparison figure (:func:`gearpipe.lines.sidebands`), fm and 2fm first
MESH_LINES = ("fm", "2fm", "fm-f1", "fm+f1", "fm-f2", "fm+f2", "2fm-f1", "2fm+f1")
SIGNALS = ("y1", "theta2")


def regime_shares(ds: xr.Dataset) -> dict[str, float]:
    """Regime name -> fraction (0..1) of the grid's points in that regime."""
    regime = np.asarray(ds["regime"].values)
    return {name: float(np.mean(regime == k)) for k, name in enumerate(REGIMES)}


def regime_lines(ds: xr.Dataset) -> list[str]:
    """Markdown: the regimes' shares, their n1 and backlash ranges, the peak mesh force."""
    n1, bl = ds["n1"].values, ds["backlash"].values
    regime = np.asarray(ds["regime"].values)
    shares = regime_shares(ds)
    out = [f"**Impact regimes** over a grid of {n1.size} speeds (n1 = {n1.min():.0f}-"
           f"{n1.max():.0f} r/min) x {bl.size} backlash values (0-{bl.max() * 1e6:.0f} um), "
           f"each run classified from its stored contact state: "
           + ", ".join(f"{name} {100 * shares[name]:.1f} %" for name in REGIMES)
           + " of the grid points.", ""]  # fmt: skip
    rows = ["| regime | points | n1 range (r/min) | backlash range (um) | "
            "largest time fraction apart |", "|---|---|---|---|---|"]  # fmt: skip
    for k, name in enumerate(REGIMES):
        i, j = np.nonzero(regime == k)
        if i.size == 0:
            rows.append(f"| {name} | 0 | - | - | - |")
            continue
        sep = float(ds["separated_fraction"].values[i, j].max())
        rows.append(f"| {name} | {i.size} | {n1[i].min():.0f}-{n1[i].max():.0f} | "
                    f"{bl[j].min() * 1e6:.1f}-{bl[j].max() * 1e6:.1f} | {sep:.3f} |")  # fmt: skip
    out += [*rows, ""]
    zero = bl == 0
    if zero.any():
        out.append(f"At zero backlash {100 * float(np.mean(regime[:, zero] == 0)):.0f} % of the "
                   "speeds have no impact (the teeth cannot part without a gap).")  # fmt: skip
    impact = regime > 0
    if impact.any():
        first = [float(bl[np.argmax(impact[i])]) for i in range(n1.size) if impact[i].any()]
        where = (f"at {min(first) * 1e6:.1f} um at every speed that has them" if
                 min(first) == max(first) else f"between {min(first) * 1e6:.1f} um and "
                 f"{max(first) * 1e6:.1f} um depending on the speed")  # fmt: skip
        out.append(f"Impacts start {where}; {int(impact.any(axis=1).sum())} of {n1.size} "
                   "speeds have impacts somewhere on the grid.")  # fmt: skip
    if "Fm_peak_ratio" in ds:
        r = ds["Fm_peak_ratio"].values
        i, j = np.unravel_index(int(np.argmax(r)), r.shape)
        out.append(f"The largest mesh force is {r[i, j]:.3g} x the static Td/rb1, at n1 = "
                   f"{n1[i]:.0f} r/min and backlash {bl[j] * 1e6:.1f} um.")  # fmt: skip
    return [*out, ""]


def _spectrum(run: xr.Dataset, signal: str) -> tuple[np.ndarray, np.ndarray]:
    t = run["time"].values
    return amplitude_spectrum(run[signal].values, 1.0 / float(np.median(np.diff(t))), "hann")


def _resolution(run: xr.Dataset) -> float:
    t = run["time"].values
    return 1.0 / (t.size * float(np.median(np.diff(t))))


def line_amp(freq: np.ndarray, amp: np.ndarray, f0: float) -> float:
    """Largest amplitude within 1.5 bins of ``f0``: narrower than the claims' tolerance
    (0.5 % of the frequency), so that the sidebands k fm +- f1 stay apart from k fm."""
    sel = np.abs(freq - f0) <= 1.5 * float(freq[1] - freq[0])
    return float(amp[sel].max()) if sel.any() else float("nan")


def tvms_lines(off: xr.Dataset, on: xr.Dataset) -> list[str]:
    """Markdown: the contact ratio in use and the mesh lines with the TVMS off and on; a
    line is visible at :data:`gearpipe.claims.DEFAULTS` ``min_rel`` of the spectrum's
    largest line (the claims' threshold)."""
    derived = yaml.safe_load(str(on.attrs.get("derived", "{}"))) or {}
    eps = derived.get("contact_ratio")
    min_rel = float(DEFAULTS["min_rel"])
    out = ["**Time-varying mesh stiffness.** The base case with the rectangular TVMS"
           + (f" (contact ratio {float(eps):.4f}, from the run's derived attributes)"
              if eps is not None else "")
           + " beside the constant mesh stiffness: amplitudes of the mesh lines in the Hann "
           f"spectrum of each run's kept window (m, rad); *n.v.*: not visible (below "
           f"{100 * min_rel:.2g} % of the spectrum's largest line); *n.r.*: not resolved "
           f"(within two bins of another line; resolution {_resolution(on):.3g} Hz).",
           ""]  # fmt: skip
    head = "| line | " + " | ".join(f"{s} off | {s} on | on/off" for s in SIGNALS) + " |"
    out += [head, "|---|" + "---|---|---|" * len(SIGNALS)]
    new: dict[str, list[str]] = {s: [] for s in SIGNALS}
    fm_ratio: dict[str, float] = {}
    spectra = {(k, s): _spectrum(ds, s) for k, ds in (("off", off), ("on", on)) for s in SIGNALS}
    at = {line: frequency(line, frequencies(on)) for line in MESH_LINES}
    df = float(np.diff(spectra[("on", SIGNALS[0])][0][:2])[0])
    for line in MESH_LINES:
        gap = min(abs(at[line] - f) for k, f in at.items() if k != line)
        if gap < 2 * df:  # inside the Hann main lobe of a neighbour: not resolved
            out.append(f"| {line} | " + " | ".join("n.r. | n.r. | -" for _ in SIGNALS) + " |")
            continue
        cells = []
        for s in SIGNALS:
            vals, seen = [], []
            for k, ds in (("off", off), ("on", on)):
                f, a = spectra[(k, s)]
                v = line_amp(f, a, frequency(line, frequencies(ds)))
                vals.append(v)
                seen.append(v >= min_rel * float(a[f > 0].max()))
            r = vals[1] / vals[0] if seen[0] and vals[0] > 0 else None
            if line == "fm" and r is not None:
                fm_ratio[s] = r
            if seen[1] and not seen[0]:
                new[s].append(line)
            ratio = fmt(r) if r else "new" if seen[1] else "-"
            cells.append(" | ".join(fmt(v) + ("" if ok else " *n.v.*")
                                    for v, ok in zip(vals, seen)) + f" | {ratio}")
        out.append(f"| {line} | " + " | ".join(cells) + " |")
    out.append("")
    for s in SIGNALS:
        shown = ", ".join(new[s]) if new[s] else "no mesh line"
        fm = f"; its fm line is {fm_ratio[s]:.3g} x the constant-stiffness one" if s in fm_ratio \
            else ""  # fmt: skip
        verb = "become" if len(new[s]) > 1 else "becomes"
        out.append(f"- {s}: with the TVMS on, {shown} {verb} visible{fm}.")
    return [*out, ""]


def findings(impact_map: str | PathLike, tvms_off: str | PathLike,
             tvms_on: str | PathLike) -> list[str]:  # fmt: skip
    """Markdown lines of the mesh section (see the module docstring)."""
    return [*tvms_lines(dataset.read(tvms_off), dataset.read(tvms_on)),
            *regime_lines(dataset.read(impact_map))]  # fmt: skip
