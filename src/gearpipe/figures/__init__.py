"""The paper's figures, one module each, and the registry the Snakefile reads.

Every figure module has ``draw(inputs: Inputs) -> matplotlib.figure.Figure``; it reads only
the NetCDF files (or the resolved model) it is given, never the kernel.
``FIGURES`` says, per output name ``figNN_<name>`` (also the module that draws it), which
experiments' runs and spectra and which sweeps' waterfalls it reads, and the paper's caption.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Inputs:
    """What a figure reads: paths by experiment (runs, spectra) or sweep (waterfalls)."""

    runs: dict[str, Path] = field(default_factory=dict)  # experiment -> run NetCDF
    spectra: dict[str, Path] = field(default_factory=dict)  # experiment -> spectrum NetCDF
    waterfalls: dict[str, Path] = field(default_factory=dict)  # sweep -> waterfall NetCDF
    model: dict[str, Any] = field(default_factory=dict)  # resolved base model (conf/model)


@dataclass(frozen=True)
class FigureSpec:
    name: str  # output stem, figNN_<name>; also the module of gearpipe.figures with draw()
    caption: str  # the paper's caption (with our note where it differs)
    runs: tuple[str, ...] = ()  # experiments whose run and spectrum it reads
    waterfalls: tuple[str, ...] = ()  # sweeps whose waterfall it reads
    model: bool = False  # reads the resolved base model

    @property
    def number(self) -> int:
        return int(self.name[3:5])


_BASE = "n1 = 500 r/min, rho1 = 2.0e-6 m, rho2 = 2.0e-5 m"
FIGURES: tuple[FigureSpec, ...] = (
    FigureSpec("fig01_physical_model",
               "Physical model of spur gear rotor bearing system.", model=True),
    FigureSpec("fig02_dynamic_model",
               "Dynamic model of spur gear rotor bearing system.", model=True),
    FigureSpec("fig03_rolling_bearing",
               "Rolling bearing model.", model=True),
    FigureSpec("fig04_lateral_base",
               f"Lateral waveform and frequency spectrum at {_BASE}.", runs=("fig04",)),
    FigureSpec("fig05_torsional_base",
               f"Torsional waveform and frequency spectrum at {_BASE}.", runs=("fig04",)),
    FigureSpec("fig06_lateral_700rpm",
               "Lateral waveform and frequency spectrum at n1 = 700 r/min, "
               "rho1 = 2.0e-6 m, rho2 = 2.0e-5 m.", runs=("fig06",)),
    FigureSpec("fig07_torsional_700rpm",
               "Torsional waveform and frequency spectrum at n1 = 700 r/min, "
               "rho1 = 2.0e-6 m, rho2 = 2.0e-5 m.", runs=("fig06",)),
    FigureSpec("fig08_speed_spectra",
               "3D frequency spectrum of the gears in lateral and torsional directions "
               "(versus rotational speed).", waterfalls=("speed",)),
    FigureSpec("fig08_speed_spectra_map",
               "Figure 8 as colour maps: amplitude (log scale) over frequency and speed.",
               waterfalls=("speed",)),
    FigureSpec("fig09_lateral_eccentricity",
               "Waveform and spectrum diagram at n1 = 500 r/min, rho1 = 4.0e-6 m, "
               "rho2 = 4.0e-5 m.", runs=("fig09",)),
    FigureSpec("fig10_torsional_eccentricity",
               "Torsional waveform and spectrum diagram at n1 = 500 r/min, rho1 = 4.0e-6 m, "
               "rho2 = 4.0e-5 m.", runs=("fig09",)),
    FigureSpec("fig11_eccentricity_spectra",
               "3D frequency spectrum of the gears in lateral and torsional directions "
               "(versus eccentricity).", waterfalls=("eccentricity",)),
    FigureSpec("fig11_eccentricity_spectra_map",
               "Figure 11 as colour maps: amplitude (log scale) over frequency and "
               "eccentricity.", waterfalls=("eccentricity",)),
    FigureSpec("fig12_clearance_spectra",
               "3D frequency spectrum of the gears in lateral and torsional directions "
               "(versus bearing clearance).", waterfalls=("clearance",)),
    FigureSpec("fig12_clearance_spectra_map",
               "Figure 12 as colour maps: amplitude (log scale) over frequency and "
               "clearance.", waterfalls=("clearance",)),
)

BY_NAME = {f.name: f for f in FIGURES}


def jobs(figures: tuple[FigureSpec, ...] = FIGURES) -> dict[str, tuple[str, ...]]:
    """The figures drawn by one process each, by job label: those that read the same inputs
    (the same runs, waterfalls and model: Figures 4 and 5, a 3D spectrum and its colour
    map, the three schematics) go together, so that a job pays matplotlib's start-up, the
    reading of its files and the layout of the labels they share once. The label is
    ``figNN`` or ``figNN_MM`` (the first and last number), e.g. ``fig04_05``."""
    groups: dict[tuple[Any, ...], list[FigureSpec]] = {}
    for f in figures:
        groups.setdefault((f.runs, f.waterfalls, f.model), []).append(f)
    out = {}
    for members in groups.values():
        first, last = members[0].number, members[-1].number
        label = f"fig{first:02d}" if first == last else f"fig{first:02d}_{last:02d}"
        out[label] = tuple(f.name for f in members)
    return out


def draw(name: str, inputs: Inputs) -> Any:
    """The matplotlib Figure ``name`` (a key of :data:`BY_NAME`) drawn from ``inputs``."""
    spec = BY_NAME[name]
    module = importlib.import_module(f"{__name__}.{spec.name}")
    return module.draw(inputs)


def render(name: str, inputs: Inputs, outputs: list[str | Path]) -> None:
    """Draw figure ``name`` and save it to every path of ``outputs`` (.png at 200 dpi, .pdf)."""
    from .style import save

    save(draw(name, inputs), outputs)
