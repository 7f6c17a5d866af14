"""The data figures (paper Figures 4-12): peak labelling, and every figure renders."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from gearpipe import experiments as E
from gearpipe import simulate, spectra
from gearpipe.figures import BY_NAME, FIGURES, FigureSpec, Inputs, jobs, render
from gearpipe.figures import peaks as P

SHORT = ["solver.t_end=0.3", "solver.t_keep=0.2"]  # a 0.1 s kept window: 10 Hz resolution


def _write(ds: xr.Dataset, path: Path) -> Path:
    ds.to_netcdf(path, engine="netcdf4")
    return path


def _spectra(experiment: str, sweep: str) -> list[xr.Dataset]:
    settings = E.spectrum_settings()
    points = E.points(experiment, [sweep, *SHORT])
    return [spectra.spectrum(simulate.run(E.config(q)), settings) for q in points]


@pytest.fixture(scope="session")
def inputs(tmp_path_factory: pytest.TempPathFactory) -> Inputs:
    """Short runs of two speeds (as the runs of Figures 4, 6, 9) and 2-3 point sweeps."""
    d = tmp_path_factory.mktemp("figure_inputs")
    pts = E.points("speed", ["model.n1=500,700", *SHORT])
    runs = [simulate.run(E.config(q)) for q in pts]
    sps = [spectra.spectrum(r, E.spectrum_settings()) for r in runs]
    which = {"fig04": 0, "fig06": 1, "fig09": 0}
    sweeps = {
        "speed": spectra.waterfall(sps, E.sweep_axis("speed")),
        "eccentricity": spectra.waterfall(
            _spectra("eccentricity", "model.gear1.rho=1e-6,6e-6"), E.sweep_axis("eccentricity")
        ),
        "clearance": spectra.waterfall(
            _spectra("clearance", "model.bearing1.gamma0=0,7.5e-6,15e-6"),
            E.sweep_axis("clearance"),
        ),
    }
    return Inputs(
        runs={k: _write(runs[i], d / f"{k}.nc") for k, i in which.items()},
        spectra={k: _write(sps[i], d / f"{k}_spectrum.nc") for k, i in which.items()},
        waterfalls={k: _write(w, d / f"waterfall_{k}.nc") for k, w in sweeps.items()},
    )


DATA_FIGURES = [f.name for f in FIGURES if not f.model]


def test_registry_lists_figures_4_to_12() -> None:
    assert {int(n[3:5]) for n in DATA_FIGURES} == set(range(4, 13))


def test_the_figures_that_read_the_same_files_are_one_job() -> None:
    """Figures 4 and 5 (one run), each 3D spectrum and its map (one waterfall), the three
    schematics (the model): 15 figures, 7 jobs, every figure in exactly one, in order."""
    got = jobs()
    assert got == {
        "fig01_03": ("fig01_physical_model", "fig02_dynamic_model", "fig03_rolling_bearing"),
        "fig04_05": ("fig04_lateral_base", "fig05_torsional_base"),
        "fig06_07": ("fig06_lateral_700rpm", "fig07_torsional_700rpm"),
        "fig08": ("fig08_speed_spectra", "fig08_speed_spectra_map"),
        "fig09_10": ("fig09_lateral_eccentricity", "fig10_torsional_eccentricity"),
        "fig11": ("fig11_eccentricity_spectra", "fig11_eccentricity_spectra_map"),
        "fig12": ("fig12_clearance_spectra", "fig12_clearance_spectra_map"),
    }
    assert [n for names in got.values() for n in names] == [f.name for f in FIGURES]
    inputs = {label: {(BY_NAME[n].runs, BY_NAME[n].waterfalls, BY_NAME[n].model) for n in names}
              for label, names in got.items()}  # fmt: skip
    assert all(len(v) == 1 for v in inputs.values())  # one set of files per job
    assert len({next(iter(v)) for v in inputs.values()}) == len(got)  # a set per job


def test_a_figure_reading_other_files_gets_a_job_of_its_own() -> None:
    extra = FigureSpec("fig13_other", "A figure of one more run.", runs=("fig13",))
    late = FigureSpec("fig14_late", "A figure of Figure 4's run.", runs=("fig04",))
    got = jobs((*FIGURES, extra, late))
    assert got["fig13"] == ("fig13_other",)
    assert got["fig04_14"] == ("fig04_lateral_base", "fig05_torsional_base", "fig14_late")


@pytest.mark.slow
@pytest.mark.parametrize("name", DATA_FIGURES)
def test_figure_renders(name: str, inputs: Inputs, tmp_path: Path) -> None:
    outputs = [tmp_path / f"{name}.png", tmp_path / f"{name}.pdf"]
    render(name, inputs, outputs)
    for out in outputs:
        assert out.stat().st_size > 10_000, out
    assert outputs[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert outputs[1].read_bytes()[:5] == b"%PDF-"


# --- peak labelling -------------------------------------------------------------------------


def _spectrum(
    tones: dict[float, float], df: float = 1.0, n: int = 1000
) -> tuple[np.ndarray, np.ndarray]:
    """A Hann-windowed amplitude spectrum of sines {frequency (Hz): amplitude}."""
    fs = n * df * 2
    t = np.arange(2 * n) / fs
    x = sum(a * np.sin(2 * np.pi * f * t) for f, a in tones.items())
    w = np.hanning(t.size)
    amps = 2 * np.abs(np.fft.rfft(w * x)) / w.sum()
    return np.fft.rfftfreq(t.size, 1 / fs), amps


def test_candidates_come_from_the_derived_frequencies() -> None:
    base = {"f1": 8.0, "f2": 32.0, "f3": 50.0, "f4": 150.0, "fm": 800.0}
    c = P.candidates(base)
    assert c["f4+2f2"] == 214.0 and c["3f3"] == 150.0 and c["fm-f3"] == 750.0
    assert list(c)[:5] == list(P.BASE)
    attrs = {f"{k}_Hz": v for k, v in base.items()}
    assert P.base_frequencies(attrs) == base
    assert P.tex("f4+2f2") == "$f_4+2f_2$" and P.tex("fm") == "$f_m$"


def test_a_real_peak_gets_its_label_and_a_missing_one_does_not() -> None:
    f, a = _spectrum({50.0: 1.0, 120.0: 0.2})
    found = P.match(f, a, {"f3": 50.6, "fx": 120.0, "absent": 300.0, "far": 57.0})
    assert [p.label for p in found] == ["f3", "fx"]
    assert found[0].frequency == 50.0 and found[0].amplitude == pytest.approx(1.0, rel=1e-6)


def test_small_and_unresolved_peaks_are_not_labelled() -> None:
    f, a = _spectrum({50.0: 1.0, 200.0: 0.01})
    assert [p.label for p in P.match(f, a, {"big": 50.0, "tiny": 200.0})] == ["big"]
    assert [p.label for p in P.match(f, a, {"tiny": 200.0}, min_height=0.001)] == ["tiny"]
    # a shoulder on the skirt of a larger peak is no peak: its prominence is too small
    f = np.arange(0.0, 200.0)
    a = np.exp(-np.abs(f - 50.0) / 10.0) + np.where(f == 56.0, 0.1, 0.0)
    assert [p.label for p in P.match(f, a, {"shoulder": 56.0}, min_height=0.001)] == []
    assert [p.label for p in P.match(f, a, {"shoulder": 56.0}, min_prominence=0.01)] == ["shoulder"]


def test_one_label_per_peak_the_nearest_candidate() -> None:
    f, a = _spectrum({100.0: 1.0})
    found = P.match(f, a, {"3f2": 99.0, "2f3": 100.2})
    assert [p.label for p in found] == ["2f3"]


def test_place_stacks_overlapping_labels_and_drops_what_does_not_fit() -> None:
    boxes = [P.Box(10, 0, 4, 1), P.Box(11, 0, 4, 1), P.Box(30, 0, 4, 1), P.Box(12, 0, 4, 1)]
    assert P.place(boxes, ytop=2.5) == [0, 1, 0, None]
    assert P.place(boxes, ytop=2.5, order=[3, 2, 1, 0]) == [None, 1, 0, 0]
