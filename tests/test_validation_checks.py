"""Every check kind of gearpipe.validation on tiny synthetic results, both verdicts.

The claims of the paper are evaluated on the pipeline's spectra, runs and waterfalls; here
each check kind reads small hand-built Datasets (in the shape the checks read: a spectrum on
dim ``frequency`` with attributes ``f1_Hz .. fm_Hz``; a run on dim ``time``; a waterfall on
the swept dimension with ``f1 .. fm`` along it) whose answer is known by construction, and
the verdict is asserted for both outcomes and on each side of every tolerance (just inside,
just outside). The numbers are chosen so that the boundary cases are exact in binary
floating point (5/4 - 1 = 0.25, 0.5/0.1 = 5.0, ...), so ``<=`` and ``<`` are told apart.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr

from gearpipe import validation as V

#: derived frequencies of the synthetic runs (Hz); round numbers on the 1 Hz grid
FR = {"f1": 10.0, "f2": 40.0, "f3": 100.0, "f4": 400.0, "fm": 1000.0}
ST = dict(V.DEFAULTS)


def _attrs(fr: Mapping[str, float] = FR) -> dict[str, float]:
    return {f"{k}_Hz": float(v) for k, v in fr.items()}


def spectrum_ds(lines: Mapping[float, float], background: float = 0.01, df: float = 1.0,
                top: float = 1200.0, signal: str = "x1", fr: Mapping[str, float] = FR
                ) -> xr.Dataset:  # fmt: skip
    """A spectrum on 0, df, ... top Hz: a flat ``background`` with single-bin ``lines``."""
    f = np.arange(0.0, top + df / 2, df)
    a = np.full(f.size, background)
    for fl, al in lines.items():
        k = int(np.argmin(np.abs(f - fl)))
        assert abs(f[k] - fl) < 1e-9, "a line must sit on a bin"
        a[k] = al
    return xr.Dataset({signal: ("frequency", a)}, coords={"frequency": f}, attrs=_attrs(fr))


def run_ds(signals: Mapping[str, np.ndarray], td: float = 800.0,
           natural: tuple[float, ...] = (0.0, 29.0, 95.0, 700.0)) -> xr.Dataset:  # fmt: skip
    n = len(next(iter(signals.values())))
    return xr.Dataset({k: ("time", np.asarray(v, dtype=float)) for k, v in signals.items()},
                      coords={"time": np.arange(n) * 1e-4, "Td": ((), td)},
                      attrs={**_attrs(), "natural_frequencies_Hz": np.array(natural)})  # fmt: skip


def waterfall_ds(axis: str, x: np.ndarray, line_amps: np.ndarray, expr_hz: np.ndarray,
                 signal: str = "x1", background: float = 1e-3) -> xr.Dataset:  # fmt: skip
    """A sweep along ``axis``: at point i, one line of ``line_amps[i]`` at ``expr_hz[i]`` Hz
    (the point's own f3; the other derived frequencies scale with it)."""
    f = np.arange(0.0, 1201.0)
    amp = np.full((x.size, f.size), background)
    for i, (a, fi) in enumerate(zip(line_amps, expr_hz)):
        amp[i, round(fi)] = a
    scale = np.asarray(expr_hz, dtype=float) / FR["f3"]
    data: dict[str, Any] = {signal: ((axis, "frequency"), amp)}
    data |= {k: (axis, v * scale) for k, v in FR.items()}
    return xr.Dataset(data, coords={axis: x, "frequency": f}, attrs={"sweep_axis": axis})


class Mem(V.Data):
    """V.Data over in-memory Datasets, written to and read back from NetCDF once, so the
    checks read exactly what a file gives them."""

    def __init__(self, tmp: Path, runs: Mapping[str, xr.Dataset] | None = None,
                 spectra: Mapping[str, xr.Dataset] | None = None,
                 waterfalls: Mapping[str, xr.Dataset] | None = None) -> None:  # fmt: skip
        paths: dict[str, dict[str, Path]] = {}
        for kind, items in (("run", runs), ("spectrum", spectra), ("waterfall", waterfalls)):
            paths[kind] = {}
            for name, ds in (items or {}).items():
                p = tmp / f"{kind}_{name}.nc"
                ds.to_netcdf(p, engine="netcdf4")
                paths[kind][name] = p
        super().__init__(paths["run"], paths["spectrum"], paths["waterfall"])


def verdict(data: V.Data, chk: Mapping[str, Any], paper: float | None = None,
            claims: list[V.Claim] | None = None, st: Mapping[str, Any] = ST) -> str:  # fmt: skip
    return V.run_check(data, dict(chk), st, paper, claims)[1]


def ev(data: V.Data, chk: Mapping[str, Any], paper: float | None = None) -> dict[str, Any]:
    return V.run_check(data, dict(chk), ST, paper)[2]


# --------------------------------------------------------------------------- derived_frequency


def test_derived_frequency_tolerance_both_sides(tmp_path: Path) -> None:
    fr = dict(FR, f3=5.0)
    d = Mem(tmp_path, runs={"e": run_ds({"x1": np.zeros(4)}).assign_attrs(_attrs(fr))})
    chk = {"kind": "derived_frequency", "experiment": "e", "expr": "f3", "rel_tol": 0.25}
    assert verdict(d, chk, paper=5.0) == V.AGREE
    assert verdict(d, chk, paper=4.0) == V.AGREE  # 5/4 - 1 = 0.25 exactly: just inside
    assert verdict(d, chk, paper=3.9) == V.DISAGREE  # 5/3.9 - 1 = 0.282: just outside
    assert verdict(d, dict(chk, expr="0.75*f3"), paper=5.0) == V.AGREE  # -0.25: inside
    assert verdict(d, dict(chk, expr="0.7*f3"), paper=5.0) == V.DISAGREE  # -0.30 below
    assert verdict(d, dict(chk, expr="2*f3"), paper=5.0) == V.DISAGREE  # +100 %
    e = ev(d, dict(chk, expr="f3 + f1"), paper=10.0)  # 5 + 10 = 15 Hz, 50 % above
    assert e["value"] == 15.0 and e["deviation"] == pytest.approx(0.5)
    # the default tolerance (1 %) from the settings
    base = {"kind": "derived_frequency", "experiment": "e", "expr": "f3"}
    assert verdict(d, base, paper=5.0 / 1.009) == V.AGREE
    assert verdict(d, base, paper=5.0 / 1.011) == V.DISAGREE
    with pytest.raises(ValueError, match=r"paper\.value"):
        verdict(d, base, paper=None)


# --------------------------------------------------------------------------- peak present/absent


def _peak(**kw: Any) -> dict[str, Any]:
    return {"kind": "peak_present", "experiment": "e", "signal": "x1", "freq": "f3", **kw}


def test_peak_visibility_thresholds_just_inside_and_outside(tmp_path: Path) -> None:
    # the largest line shown: 1.0 at fm; the f3 line 0.5; background 0.1 everywhere else
    d = Mem(tmp_path, spectra={"e": spectrum_ds({100.0: 0.5, 1000.0: 1.0}, background=0.1)})
    e = ev(d, _peak())
    assert e["amp"] == 0.5 and e["f_line"] == 100.0 and e["ref"] == 1.0
    assert e["rel"] == 0.5 and e["snr"] == pytest.approx(5.0, rel=1e-12)
    assert verdict(d, _peak(min_rel=0.5, min_snr=1.0)) == V.AGREE  # rel = 0.5 exactly
    assert verdict(d, _peak(min_rel=0.5001, min_snr=1.0)) == V.DISAGREE
    assert verdict(d, _peak(min_rel=0.01, min_snr=4.99)) == V.AGREE
    assert verdict(d, _peak(min_rel=0.01, min_snr=5.01)) == V.DISAGREE  # snr alone fails
    assert verdict(d, _peak(min_rel=0.6, min_snr=1.0)) == V.DISAGREE  # rel alone fails
    # peak_absent is the exact negation
    absent = {"kind": "peak_absent"}
    assert verdict(d, _peak(min_rel=0.5, min_snr=1.0, **absent)) == V.DISAGREE
    assert verdict(d, _peak(min_rel=0.01, min_snr=5.01, **absent)) == V.AGREE
    assert verdict(d, _peak(min_rel=0.6, min_snr=1.0, **absent)) == V.AGREE


def test_peak_exact_boundaries_and_an_empty_background(tmp_path: Path) -> None:
    # snr = 0.5 / 0.1 = 5.0 exactly: min_snr = 5 is met (inclusive)
    d = Mem(tmp_path, spectra={"e": spectrum_ds({100.0: 0.5, 1000.0: 1.0}, background=0.1)})
    assert verdict(d, _peak(min_rel=0.01, min_snr=5.0)) == V.AGREE
    # a zero background: the line stands infinitely above it (no division by zero)
    d = Mem(tmp_path, spectra={"e": spectrum_ds({100.0: 0.5, 1000.0: 1.0}, background=0.0)})
    assert ev(d, _peak())["snr"] == math.inf
    # a 10 Hz grid leaves no background bin within 25 Hz outside the 15 Hz tolerance + 2 bins
    f = np.arange(0.0, 1210.0, 10.0)
    a = np.full(f.size, 0.1)
    a[f == 100.0], a[f == 1000.0] = 0.5, 1.0
    s = xr.Dataset({"x1": ("frequency", a)}, coords={"frequency": f}, attrs=_attrs())
    assert ev(Mem(tmp_path, spectra={"e": s}), _peak())["snr"] == math.inf
    # a line exactly at fmin (5 Hz = f1/2) or fmax (1080 Hz = 1.08 fm) is inside the band
    for edge in (5.0, 1080.0):
        d = Mem(tmp_path, spectra={"e": spectrum_ds({edge: 2.0, 400.0: 1.0})})
        assert ev(d, _peak(freq="f4"))["ref"] == 2.0, edge
        assert V.run_check(d, _dom(), ST)[2]["f_top"] == edge


def test_peak_defaults_and_a_line_missing_from_the_spectrum(tmp_path: Path) -> None:
    # defaults: min_rel 0.5 % and min_snr 3 x the local median
    d = Mem(tmp_path, spectra={"e": spectrum_ds({100.0: 0.0031, 1000.0: 0.5}, background=1e-3)})
    assert verdict(d, _peak()) == V.AGREE  # 0.62 % of the largest, 3.1 x background
    assert verdict(d, _peak(kind="peak_absent")) == V.DISAGREE
    d = Mem(tmp_path, spectra={"e": spectrum_ds({100.0: 0.0029, 1000.0: 0.5}, background=1e-3)})
    assert verdict(d, _peak()) == V.DISAGREE  # 2.9 x background
    d = Mem(tmp_path, spectra={"e": spectrum_ds({100.0: 0.0024, 1000.0: 0.5}, background=1e-4)})
    assert verdict(d, _peak()) == V.DISAGREE  # 0.48 % of the largest
    # no line at f3 at all: just the background
    d = Mem(tmp_path, spectra={"e": spectrum_ds({1000.0: 1.0}, background=1e-3)})
    assert verdict(d, _peak()) == V.DISAGREE
    assert verdict(d, _peak(kind="peak_absent")) == V.AGREE
    # a frequency beyond the spectrum is not evaluated
    assert verdict(d, _peak(freq="2*fm")) == V.NA


def test_peak_reference_is_the_largest_line_inside_the_band(tmp_path: Path) -> None:
    # a huge line at 2 Hz (below fmin = 0.5 f1 = 5 Hz) and at 1150 Hz (above 1.08 fm = 1080)
    lines = {2.0: 100.0, 1150.0: 100.0, 100.0: 0.2, 1000.0: 1.0}
    d = Mem(tmp_path, spectra={"e": spectrum_ds(lines, background=1e-3)})
    e = ev(d, _peak())
    assert e["ref"] == 1.0 and e["rel"] == pytest.approx(0.2)
    assert verdict(d, _peak(min_rel=0.1)) == V.AGREE
    # widen the band: the 2 Hz line becomes the reference, the f3 line 0.2 % of it
    assert verdict(d, _peak(min_rel=0.1, fmin="0.1*f1")) == V.DISAGREE
    assert verdict(d, _peak(min_rel=0.1, fmax="1.2*fm")) == V.DISAGREE


def test_line_tolerance_is_one_and_a_half_bins_or_half_a_percent() -> None:
    f = np.arange(0.0, 1201.0)
    for f0, inside, outside in ((100.0, 101.0, 102.0), (1000.0, 1005.0, 1006.0)):
        # 100 Hz: tol = 1.5 bins; 1000 Hz: tol = 0.5 % = 5 Hz
        for fl, found in ((inside, True), (outside, False), (2 * f0 - inside, True),
                          (2 * f0 - outside, False)):  # fmt: skip
            a = np.full(f.size, 1e-3)
            a[int(fl)] = 1.0
            amp, at = V.line_amplitude(f, a, f0)
            assert (amp == 1.0) is found, (f0, fl)
            if found:
                assert at == fl


def test_background_leaves_out_only_the_dc_bin(tmp_path: Path) -> None:
    """A line at 5 Hz on a 0.5 Hz grid: its background bins are 0 < f <= 3.25 Hz and
    6.75 <= f <= 30 Hz (distance 1.75 ... 25 Hz: tolerance 0.75 Hz plus two bins), 53 bins,
    not the DC bin. 27 of them read 1.0 (0.5 Hz, 1 Hz and 7 ... 19 Hz) and 26 read 0.01, so
    the median is 1.0: it would drop to 0.01 without the 0.5 and 1 Hz bins, and to 0.505 with
    the DC bin (0.0) counted."""
    f = np.arange(0.0, 60.5, 0.5)
    a = np.full(f.size, 0.01)
    a[0] = 0.0
    a[(f == 0.5) | (f == 1.0) | ((f >= 7.0) & (f <= 19.0))] = 1.0
    a[f == 5.0] = 5.0
    a[f == 50.0] = 10.0
    s = xr.Dataset({"x1": ("frequency", a)}, coords={"frequency": f}, attrs=_attrs())
    d = Mem(tmp_path, spectra={"e": s})
    e = ev(d, _peak(freq="0.5*f1"))
    assert (e["amp"], e["ref"]) == (5.0, 10.0)
    assert e["snr"] == 5.0


def test_line_tolerance_uses_the_bin_spacing_on_a_grid_not_starting_at_zero() -> None:
    """A spectrum cut to a band (here 100 ... 200 Hz, 1 Hz bins): the resolution is the bin
    spacing, 1 Hz (tolerance 1.5 Hz at 150 Hz), not a value of the first bin."""
    f = np.arange(100.0, 201.0)
    a = np.full(f.size, 1e-3)
    a[f == 160.0] = 1.0  # 10 Hz from 150 Hz: outside the line at 150 Hz
    assert V.line_amplitude(f, a, 150.0) == (1e-3, 149.0)  # the first bin of the tolerance
    a[f == 151.0] = 0.5
    assert V.line_amplitude(f, a, 150.0) == (0.5, 151.0)


def test_background_excludes_the_line_and_reaches_25_hz(tmp_path: Path) -> None:
    # around the f3 line (100 Hz, tolerance 1.5 Hz) the spectrum is 0.001 |f - 100| out to
    # 30 Hz; the background is the median over 3.5 < |f - 100| <= 25 Hz (line tolerance plus
    # two bins, up to 25 Hz): distances 4 .. 25 on both sides, median (14 + 15)/2 = 14.5
    f = np.arange(0.0, 1201.0)
    a = np.where(np.abs(f - 100.0) <= 30.0, 1e-3 * np.abs(f - 100.0), 1.0)
    a[100] = 0.9
    a[1000] = 1.0
    s = xr.Dataset({"x1": ("frequency", a)}, coords={"frequency": f}, attrs=_attrs())
    d = Mem(tmp_path, spectra={"e": s})
    assert ev(d, _peak())["snr"] == pytest.approx(0.9 / 0.0145, rel=1e-9)


# --------------------------------------------------------------------------- dominant_peak


def _dom(**kw: Any) -> dict[str, Any]:
    return {"kind": "dominant_peak", "experiment": "e", "signal": "x1", "freq": "f4", **kw}


@pytest.mark.parametrize(("top_at", "expected"), [
    (400.0, V.AGREE), (402.0, V.AGREE), (398.0, V.AGREE),  # tol = 0.5 % of 400 Hz = 2 Hz
    (403.0, V.DISAGREE), (397.0, V.DISAGREE), (100.0, V.DISAGREE),
])  # fmt: skip
def test_dominant_peak_position_tolerance(tmp_path: Path, top_at: float, expected: str) -> None:
    d = Mem(tmp_path, spectra={"e": spectrum_ds({top_at: 1.0, 700.0: 0.9})})
    assert verdict(d, _dom()) == expected


def test_dominant_peak_only_counts_the_band_and_reports_the_ratio(tmp_path: Path) -> None:
    d = Mem(tmp_path, spectra={"e": spectrum_ds({2.0: 50.0, 400.0: 1.0, 100.0: 0.25})})
    assert verdict(d, _dom()) == V.AGREE  # the 2 Hz line lies below fmin = 5 Hz
    assert verdict(d, _dom(fmin="0.1*f1")) == V.DISAGREE
    e = ev(d, _dom(freq="f3"))
    assert e["f_top"] == 400.0 and e["amp_top"] == 1.0 and e["ratio"] == 0.25
    assert "= f4" in V.run_check(d, _dom(freq="f3"), ST)[0]  # the largest line is named
    assert verdict(d, _dom(freq="f3")) == V.DISAGREE
    assert verdict(d, _dom(fmax="300")) == V.DISAGREE  # f4 outside: 100 Hz is the largest


# --------------------------------------------------------------------------- ratios


def _runs(tmp: Path) -> Mem:
    t = np.arange(8)
    # x1: p2p 2, std 1, mean 0; y1: p2p 1, std 0.5, mean 0.25; z: constant 0
    x1 = np.where(t % 2 == 0, 1.0, -1.0)
    y1 = 0.25 + 0.5 * x1
    return Mem(tmp, runs={"e": run_ds({"x1": x1, "y1": y1, "z": np.zeros(8)}),
                          "g": run_ds({"x1": 3 * x1, "y1": y1, "z": np.zeros(8)})},
               spectra={"e": spectrum_ds({100.0: 0.75, 400.0: 0.25})})  # fmt: skip


@pytest.mark.parametrize(("stat", "lo", "hi", "expected"), [
    ("p2p", 1.999, None, V.AGREE), ("p2p", 2.0, None, V.DISAGREE),  # strict: 2 > 2 fails
    ("p2p", 1.0, 2.001, V.AGREE), ("p2p", 1.0, 2.0, V.DISAGREE),
    ("std", 1.999, 2.001, V.AGREE), ("std", 2.0, None, V.DISAGREE),
    ("p2p", None, None, V.AGREE),  # default min 1: 2 > 1
])  # fmt: skip
def test_amplitude_ratio_bounds_are_strict(tmp_path: Path, stat: str, lo: float | None,
                                           hi: float | None, expected: str) -> None:  # fmt: skip
    chk: dict[str, Any] = {"kind": "amplitude_ratio", "experiment": "e",
                           "a": {"signal": "x1", "stat": stat},
                           "b": {"signal": "y1", "stat": stat}}  # fmt: skip
    if lo is not None:
        chk["min"] = lo
    if hi is not None:
        chk["max"] = hi
    d = _runs(tmp_path)
    assert verdict(d, chk) == expected
    assert ev(d, chk)["ratio"] == pytest.approx(2.0)


def test_amplitude_ratio_measures_and_experiments(tmp_path: Path) -> None:
    d = _runs(tmp_path)
    chk = {"kind": "amplitude_ratio", "experiment": "e"}
    # the same ratio upside down is 1/2: below the default minimum 1
    assert verdict(d, {**chk, "a": {"signal": "y1"}, "b": {"signal": "x1"}}) == V.DISAGREE
    # equal signals: ratio 1 is not > 1
    assert verdict(d, {**chk, "a": {"signal": "x1"}, "b": {"signal": "x1"}}) == V.DISAGREE
    # line amplitudes from the spectrum: 0.75 / 0.25 = 3
    lines = {**chk, "a": {"signal": "x1", "stat": "line:f3"},
             "b": {"signal": "x1", "stat": "line:f4"}, "min": 2.9, "max": 3.1}  # fmt: skip
    assert verdict(d, lines) == V.AGREE and ev(d, lines)["ratio"] == pytest.approx(3.0)
    # a measure on another experiment: p2p of x1 in g is 6, in e 2
    other = {**chk, "a": {"signal": "x1", "experiment": "g"}, "b": {"signal": "x1"},
             "min": 2.9, "max": 3.1}  # fmt: skip
    assert verdict(d, other) == V.AGREE
    # the mean: 0.25 / 0.5 (y1 mean over half of y1's p2p)
    mean = {**chk, "a": {"signal": "y1", "stat": "mean"}, "b": {"signal": "y1", "stat": "std"},
            "min": 0.49, "max": 0.51}  # fmt: skip
    assert verdict(d, mean) == V.AGREE
    assert ev(d, {**chk, "a": {"signal": "x1"}, "b": {"signal": "z"}})["ratio"] == math.inf
    with pytest.raises(ValueError, match="unknown statistic"):
        verdict(d, {**chk, "a": {"signal": "x1", "stat": "rms"}, "b": {"signal": "x1"}})


@pytest.mark.parametrize(("lo", "hi", "expected"), [
    (3.0, None, V.AGREE), (3.0001, None, V.DISAGREE),  # inclusive at the minimum
    (1.0, 3.0, V.AGREE), (1.0, 2.9999, V.DISAGREE),  # inclusive at the maximum
    (None, None, V.AGREE), (None, 2.5, V.DISAGREE),
])  # fmt: skip
def test_growth_ratio_bounds_are_inclusive(tmp_path: Path, lo: float | None, hi: float | None,
                                           expected: str) -> None:  # fmt: skip
    chk: dict[str, Any] = {"kind": "growth_ratio", "experiment": "g", "reference": "e",
                           "signal": "x1"}  # p2p 6 over p2p 2  # fmt: skip
    if lo is not None:
        chk["min"] = lo
    if hi is not None:
        chk["max"] = hi
    d = _runs(tmp_path)
    assert verdict(d, chk) == expected
    e = ev(d, chk)
    assert (e["a"], e["b"], e["ratio"]) == (6.0, 2.0, 3.0)


def test_growth_ratio_the_other_way_and_by_stat(tmp_path: Path) -> None:
    d = _runs(tmp_path)
    # a reference of exactly 1 (p2p of y1 in e) is an ordinary divisor: 6 / 1 = 6
    one = {"kind": "growth_ratio", "experiment": "g", "reference": "e", "signal": "y1"}
    assert ev(d, {**one, "signal": "x1", "stat": "p2p"})["ratio"] == 3.0
    assert ev(d, {**one, "stat": "p2p"})["ratio"] == 1.0
    chk = {"kind": "growth_ratio", "experiment": "e", "reference": "g", "signal": "x1"}
    assert verdict(d, chk) == V.DISAGREE  # 1/3 < default min 1
    assert verdict(d, {**chk, "min": 0.3, "max": 0.34}) == V.AGREE
    # std of y1 is the same in both: ratio 1 is inside the default [1, inf]
    assert verdict(d, {**chk, "signal": "y1", "stat": "std"}) == V.AGREE
    assert ev(d, {**chk, "signal": "y1", "stat": "std"})["ratio"] == 1.0


# --------------------------------------------------------------------------- sign, magnitude


@pytest.mark.parametrize(("offset", "sign", "expected"), [
    (2e-6, 1, V.AGREE), (2e-6, -1, V.DISAGREE), (-2e-6, -1, V.AGREE), (-2e-6, 1, V.DISAGREE),
    (0.0, 1, V.DISAGREE), (0.0, -1, V.DISAGREE),
])  # fmt: skip
def test_sign_of_the_mean(tmp_path: Path, offset: float, sign: int, expected: str) -> None:
    x = offset + 1e-3 * np.array([1.0, -1.0, 1.0, -1.0])  # large oscillation, small mean
    d = Mem(tmp_path, runs={"e": run_ds({"y1": x})})
    assert verdict(d, {"kind": "sign", "experiment": "e", "signal": "y1", "sign": sign}) == expected


@pytest.mark.parametrize(("paper", "expected"), [
    (6.0, V.AGREE), (2.0, V.AGREE),  # p2p is 6: ratio 1, ratio 3 exactly
    (1.999, V.DISAGREE),  # ratio 3.0015 > 3
    (18.0, V.AGREE), (18.01, V.DISAGREE),  # ratio 1/3 exactly, then below
    (-6.0, V.DISAGREE),  # the right size, the wrong sign
])  # fmt: skip
def test_order_of_magnitude_factor_both_sides(tmp_path: Path, paper: float,
                                              expected: str) -> None:  # fmt: skip
    d = _runs(tmp_path)
    chk = {"kind": "order_of_magnitude", "experiment": "g", "signal": "x1", "stat": "p2p"}
    assert verdict(d, chk, paper=paper) == expected


def test_order_of_magnitude_of_a_mean_and_the_factor_setting(tmp_path: Path) -> None:
    d = _runs(tmp_path)  # mean of y1 is 0.25
    chk = {"kind": "order_of_magnitude", "experiment": "e", "signal": "y1", "stat": "mean"}
    assert verdict(d, chk, paper=0.5) == V.AGREE
    assert verdict(d, chk, paper=-0.25) == V.DISAGREE
    assert verdict(d, {**chk, "factor": 1.5}, paper=0.5) == V.DISAGREE  # 2x off, factor 1.5
    assert verdict(d, {**chk, "factor": 2.0}, paper=0.5) == V.AGREE  # 2x off, factor 2
    assert verdict(d, chk, paper=0.5, st={**ST, "factor": 1.9}) == V.DISAGREE
    assert verdict(d, {**chk, "signal": "z"}, paper=0.5) == V.DISAGREE  # zero is no magnitude
    assert ev(d, chk, paper=1.0)["ratio"] == 0.25  # a paper value of exactly 1 divides
    with pytest.raises(ValueError, match=r"paper\.value"):
        verdict(d, chk, paper=None)


# --------------------------------------------------------------------------- trend


X = np.array([200.0, 300.0, 400.0, 500.0, 600.0])
F3 = np.array([40.0, 60.0, 80.0, 100.0, 120.0])  # the line moves with the swept speed


def _trend(tmp: Path, y: np.ndarray, **kw: Any) -> tuple[Mem, dict[str, Any]]:
    d = Mem(tmp, waterfalls={"s": waterfall_ds("n1", X, np.asarray(y, dtype=float), F3)})
    return d, {"kind": "trend", "sweep": "s", "signal": "x1", "freq": "f3", **kw}


def test_trend_reads_each_points_own_line(tmp_path: Path) -> None:
    y = np.array([1.0, 2.0, 5.0, 3.0, 4.0])
    w = waterfall_ds("n1", X, y, F3)
    x, got = V.sweep_line(w, "x1", "f3")
    np.testing.assert_array_equal(x, X)
    np.testing.assert_array_equal(got, y)  # not the background at the first point's 40 Hz
    _, got2 = V.sweep_line(w, "x1", "2*f3")  # no line at twice f3: background
    np.testing.assert_array_equal(got2, np.full(5, 1e-3))
    # the same waterfall stored frequency-first: the same line at each point
    np.testing.assert_array_equal(V.sweep_line(w.transpose("frequency", ...), "x1", "f3")[1], y)


@pytest.mark.parametrize(("at", "tol", "expected"), [
    (400.0, 1.0, V.AGREE), (450.0, 50.0, V.AGREE), (350.0, 50.0, V.AGREE),
    (450.0, 49.9, V.DISAGREE), (500.0, 99.0, V.DISAGREE), (200.0, 10.0, V.DISAGREE),
])  # fmt: skip
def test_trend_argmax_tolerance(tmp_path: Path, at: float, tol: float, expected: str) -> None:
    d, chk = _trend(tmp_path, [1.0, 2.0, 5.0, 3.0, 4.0], shape="argmax", at=at, tol=tol)
    assert verdict(d, chk) == expected


def test_trend_argmin_and_outside_the_sweep(tmp_path: Path) -> None:
    y = [3.0, 0.5, 2.0, 4.0, 5.0]  # minimum at 300, maximum at 600
    d, chk = _trend(tmp_path, y, shape="argmin", at=300.0, tol=10.0)
    assert verdict(d, chk) == V.AGREE
    assert verdict(d, {**chk, "at": 600.0}) == V.DISAGREE
    assert verdict(d, {**chk, "shape": "argmax", "at": 600.0}) == V.AGREE
    e = ev(d, chk)
    assert (e["x_argmin"], e["x_argmax"], e["min"], e["max"]) == (300.0, 600.0, 0.5, 5.0)
    assert e["f_at_argmax"] == 120.0 and e["f_at_paper"] == 60.0  # f3 at 600 and at 300
    # beyond the sweep by more than tol: not evaluated; within tol of its end: evaluated
    assert verdict(d, {**chk, "at": 700.0, "tol": 50.0}) == V.NA
    assert verdict(d, {**chk, "at": 100.0, "tol": 50.0}) == V.NA
    assert verdict(d, {**chk, "shape": "argmax", "at": 640.0, "tol": 50.0}) == V.AGREE


@pytest.mark.parametrize(("shape", "at", "expected"), [
    ("argmin", 150.0, V.AGREE), ("argmin", 149.5, V.NA),  # tol 50 below the first point
    ("argmax", 650.0, V.AGREE), ("argmax", 650.5, V.NA),  # tol 50 above the last
])  # fmt: skip
def test_trend_at_just_inside_and_outside_the_sweep(tmp_path: Path, shape: str, at: float,
                                                    expected: str) -> None:  # fmt: skip
    # minimum at the first point (200), maximum at the last (600)
    d, chk = _trend(tmp_path, [0.5, 3.0, 2.0, 4.0, 5.0], shape=shape, at=at, tol=50.0)
    assert verdict(d, chk) == expected


@pytest.mark.parametrize(("y", "shape", "min_rho", "expected"), [
    ([1, 2, 3, 4, 5], "rising", 0.99, V.AGREE),
    ([1, 2, 3, 5, 4], "rising", 0.85, V.AGREE),  # one swap: rho = 1 - 6*2/120 = 0.9
    ([1, 2, 3, 5, 4], "rising", 0.95, V.DISAGREE),
    ([5, 4, 3, 2, 1], "rising", 0.6, V.DISAGREE),
    ([5, 4, 3, 1, 2], "falling", 0.85, V.AGREE),  # rho = -0.9
    ([5, 4, 3, 1, 2], "falling", 0.95, V.DISAGREE),
    ([1, 2, 3, 4, 5], "falling", 0.6, V.DISAGREE),
    ([3, 1, 5, 2, 4], "rising", 0.6, V.DISAGREE),  # rho = 0.3: no trend
    ([3, 1, 5, 2, 4], "falling", 0.6, V.DISAGREE),
])  # fmt: skip
def test_trend_rising_falling_by_rank_correlation(
    tmp_path: Path, y: list[float], shape: str, min_rho: float, expected: str
) -> None:
    d, chk = _trend(tmp_path, np.asarray(y, dtype=float), shape=shape, min_rho=min_rho)
    assert verdict(d, chk) == expected


def test_trend_rho_exactly_at_the_threshold_agrees(tmp_path: Path) -> None:
    """The bound is inclusive: rho = min_rho (the threshold set to the computed rho) agrees,
    for rising and falling; the text names both ends of the sweep."""
    y = np.array([1.0, 3.0, 2.0, 4.0, 5.0])  # rho = 0.9
    rho = V.spearman(X, y)
    d, chk = _trend(tmp_path, y, shape="rising", min_rho=rho)
    assert verdict(d, chk) == V.AGREE
    assert verdict(d, {**chk, "min_rho": rho + 1e-12}) == V.DISAGREE
    ours = V.run_check(d, chk, ST)[0]
    assert "at n1 = 200" in ours and "at 600;" in ours and "+0.90" in ours
    d, chk = _trend(tmp_path, y[::-1].copy(), shape="falling", min_rho=-V.spearman(X, y[::-1]))
    assert verdict(d, chk) == V.AGREE


def test_trend_default_rho_and_spearman_by_hand(tmp_path: Path) -> None:
    # ranks (0 2 1 3 4): sum d^2 = 2, rho = 1 - 6*2/(5*24) = 0.9; (2 0 4 1 3): sum d^2 = 14,
    # rho = 1 - 84/120 = 0.3; (1 0 3 2 4) with another swap: sum d^2 = 4, rho = 0.8
    assert V.spearman(X, np.array([1.0, 3.0, 2.0, 4.0, 5.0])) == pytest.approx(0.9)
    assert V.spearman(X, np.array([3.0, 1.0, 5.0, 2.0, 4.0])) == pytest.approx(0.3)
    assert V.spearman(X[::-1], np.array([2.0, 1.0, 4.0, 3.0, 5.0])) == pytest.approx(-0.8)
    # ranks (1 2 0 3 4): sum d^2 = 1+1+4 = 6, rho = 1 - 36/120 = 0.7 > 0.6 (default)
    d, chk = _trend(tmp_path, np.array([2.0, 3.0, 1.0, 4.0, 5.0]), shape="rising")
    assert verdict(d, chk) == V.AGREE
    # ranks (2 0 1 3 4): sum d^2 = 4+1+1 = 6: 0.7 again; and (3 0 1 2 4): 9+1+1+1 = 12, 0.4
    d, chk = _trend(tmp_path, np.array([4.0, 1.0, 2.0, 3.0, 5.0]), shape="rising")
    assert verdict(d, chk) == V.DISAGREE
    d, chk = _trend(tmp_path, np.array([2.0, 1.0, 3.0, 4.0, 5.0]), shape="falling")
    assert verdict(d, chk) == V.DISAGREE


@pytest.mark.parametrize(("y", "expected"), [
    ([1, 2, 5, 3, 4], V.AGREE), ([1, 5, 2, 3, 4], V.AGREE), ([1, 2, 3, 5, 4], V.AGREE),
    ([5, 2, 3, 1, 4], V.DISAGREE), ([1, 2, 3, 4, 5], V.DISAGREE),
])  # fmt: skip
def test_trend_interior_max(tmp_path: Path, y: list[float], expected: str) -> None:
    d, chk = _trend(tmp_path, np.asarray(y, dtype=float), shape="interior_max")
    assert verdict(d, chk) == expected


def test_trend_needs_points_and_a_known_shape(tmp_path: Path) -> None:
    x, f = np.array([200.0, 300.0]), np.array([40.0, 60.0])
    d = Mem(tmp_path, waterfalls={"s": waterfall_ds("n1", x, np.array([1.0, 2.0]), f)})
    chk = {"kind": "trend", "sweep": "s", "signal": "x1", "freq": "f3"}
    assert verdict(d, {**chk, "shape": "rising"}) == V.NA  # two points: no rank correlation
    assert verdict(d, {**chk, "shape": "argmax", "at": 300.0, "tol": 1.0}) == V.AGREE
    d1 = Mem(tmp_path, waterfalls={"s": waterfall_ds("n1", x[:1], np.array([1.0]), f[:1])})
    assert verdict(d1, {**chk, "shape": "interior_max"}) == V.NA
    with pytest.raises(ValueError, match="unknown"):
        verdict(d, {**chk, "shape": "wiggly"})


# --------------------------------------------------------------------------- jump


def _jump(tmp: Path, y: list[float], **kw: Any) -> tuple[Mem, dict[str, Any]]:
    return _trend(tmp, np.asarray(y, dtype=float), **{"kind": "jump", **kw})


def test_jump_thresholds_just_inside_and_outside(tmp_path: Path) -> None:
    # steps 1, 1, 4, 1: the largest is 4 x the median step and 4/7 of the largest value
    y = [0.0, 1.0, 2.0, 6.0, 7.0]
    d, chk = _jump(tmp_path, y, min_rel=0.1)
    e = ev(d, chk)
    assert (e["step"], e["factor"], e["x_from"], e["x_to"]) == (4.0, 4.0, 400.0, 500.0)
    assert e["rel"] == 4.0 / 7.0
    assert verdict(d, {**chk, "min_factor": 4.0}) == V.AGREE
    assert verdict(d, {**chk, "min_factor": 4.001}) == V.DISAGREE
    assert verdict(d, {**chk, "min_factor": 1.0, "min_rel": 4.0 / 7.0}) == V.AGREE
    assert verdict(d, {**chk, "min_factor": 1.0, "min_rel": 0.5715}) == V.DISAGREE
    # the defaults: 3 x the median step and 25 % of the maximum
    assert verdict(d, {"kind": "jump", "sweep": "s", "signal": "x1", "freq": "f3"}) == V.AGREE
    assert verdict(d, chk, st={**ST, "min_factor": 5.0}) == V.DISAGREE
    assert verdict(d, {**chk, "min_rel": 0.58}) == V.DISAGREE


def test_jump_factor_is_relative_to_the_median_step_and_three_points_suffice(
    tmp_path: Path,
) -> None:
    # steps 2, 2, 8, 2 (median 2): the largest is 4 x the median, 8/14 of the maximum
    d, chk = _jump(tmp_path, [0.0, 2.0, 4.0, 12.0, 14.0], min_rel=0.1)
    assert ev(d, chk)["factor"] == 4.0
    assert verdict(d, {**chk, "min_factor": 4.001}) == V.DISAGREE
    ours = V.run_check(d, chk, ST)[0]
    assert "largest step 4 -> 12 between n1 = 400 and 500" in ours
    # three points are enough: steps 1 and 9, median 5, factor 1.8
    w = waterfall_ds("n1", X[:3], np.array([1.0, 2.0, 11.0]), F3[:3])
    d3 = Mem(tmp_path, waterfalls={"s": w})
    e = ev(d3, chk)
    assert e["factor"] == 1.8 and e["n_points"] == 3
    assert verdict(d3, {**chk, "min_factor": 1.5}) == V.AGREE


def test_jump_a_steady_rise_or_a_small_step_is_no_jump(tmp_path: Path) -> None:
    d, chk = _jump(tmp_path, [1.0, 2.0, 3.0, 4.0, 5.0])  # every step the median
    assert verdict(d, chk) == V.DISAGREE
    d, chk = _jump(tmp_path, [10.0, 10.0, 10.0, 12.0, 12.0])  # steps 0 0 2 0: factor inf,
    assert ev(d, chk)["factor"] == math.inf  # but 2/12 = 17 % of the largest value < 25 %
    assert verdict(d, chk) == V.DISAGREE
    d, chk = _jump(tmp_path, [10.0, 10.0, 10.0, 14.0, 14.0])  # 4/14 = 29 %
    assert verdict(d, chk) == V.AGREE
    d, chk = _jump(tmp_path, [7.0, 6.0, 2.0, 1.0, 0.0])  # a drop is a jump too
    assert verdict(d, {**chk, "min_rel": 0.1}) == V.AGREE
    d2 = Mem(tmp_path, waterfalls={"s": waterfall_ds("n1", X[:2], np.array([1.0, 9.0]), F3[:2])})
    assert verdict(d2, chk) == V.NA


# --------------------------------------------------------------------------- torque_fit


def _claim(cid: str, signal: str, value: float) -> V.Claim:
    return V.Claim(id=cid, source="s", text="t", paper=str(value), paper_value=value,
                   check={"kind": "order_of_magnitude", "signal": signal})  # fmt: skip


def torque_case(tmp_path: Path) -> tuple[Mem, dict, list[V.Claim]]:
    """A torque sweep whose levels are linear in Td, two claims read at Td = 730 N m, and
    a base run at the default Td = 800 N m: (data, check, claims) of a torque_fit."""
    td = np.array([400.0, 600.0, 800.0, 1000.0, 1200.0])
    w = xr.Dataset({"y1_mean": ("Td", -1e-7 * td), "theta1_mean": ("Td", 2.5e-10 * td)},
                   coords={"Td": td}, attrs={"sweep_axis": "Td"})  # fmt: skip
    claims = [_claim("a", "y1", -1e-7 * 730), _claim("b", "theta1", 2.5e-10 * 730)]
    d = Mem(tmp_path, runs={"base": run_ds({"y1": np.zeros(3)}, td=800.0)},
            waterfalls={"torque": w})  # fmt: skip
    chk = {"kind": "torque_fit", "sweep": "torque", "experiment": "base", "claims": ["a", "b"]}
    return d, chk, claims


def test_torque_fit_against_the_default_torque(tmp_path: Path) -> None:
    d, chk, claims = torque_case(tmp_path)
    e = V.run_check(d, chk, ST, None, claims)[2]
    assert e["best_td"] == pytest.approx(730.0, abs=0.5) and e["default_td"] == 800.0
    assert e["rms_log"] == pytest.approx(0.0, abs=1e-3)
    assert verdict(d, chk, claims=claims) == V.AGREE  # 730/800 - 1 = -8.75 %, within 10 %
    assert verdict(d, {**chk, "rel_tol": 0.09}, claims=claims) == V.AGREE
    assert verdict(d, {**chk, "rel_tol": 0.085}, claims=claims) == V.DISAGREE
    far = [_claim("a", "y1", -1e-7 * 1100), _claim("b", "theta1", 2.5e-10 * 1100)]
    assert verdict(d, chk, claims=far) == V.DISAGREE  # +37.5 %
    # a paper level of the wrong sign costs as much as a factor of 100
    wrong = [_claim("a", "y1", 1e-7 * 800), _claim("b", "theta1", 2.5e-10 * 800)]
    ours, _, e = V.run_check(d, chk, ST, None, wrong)
    assert e["rms_log"] > math.log(100.0) / math.sqrt(2)
    assert f"rms log ratio {e['rms_log']:.2f}" in ours  # sqrt(cost / number of levels)
    with pytest.raises(ValueError, match=r"no paper\.value"):
        no = [V.Claim(id="a", source="s", text="t", paper="?", paper_value=None,
                      check={"signal": "y1"}), claims[1]]  # fmt: skip
        verdict(d, chk, claims=no)


# --------------------------------------------------------------------------- evidence kinds


def test_natural_frequency_is_the_nearest_nonzero_mode(tmp_path: Path) -> None:
    d = Mem(tmp_path, runs={"e": run_ds({"x1": np.zeros(3)})})
    chk = {"kind": "natural_frequency", "experiment": "e", "near": "f2"}  # 40 Hz
    ours, v, e = V.run_check(d, chk, ST)
    assert v == V.NA and e["f_nat"] == 29.0 and e["lowest"] == 29.0  # the 0 Hz mode dropped
    assert "-27.5 %" in ours  # 29/40 - 1
    assert V.run_check(d, {**chk, "near": "0.1*f1"}, ST)[2]["f_nat"] == 29.0  # not the 0 Hz
    assert V.run_check(d, {**chk, "near": "2*f2"}, ST)[2]["f_nat"] == 95.0  # 80 Hz: 95 nearer


def test_measure_and_missing_results(tmp_path: Path) -> None:
    d = _runs(tmp_path)
    ours, v, e = V.run_check(d, {"kind": "measure", "experiment": "g", "signal": "x1"}, ST)
    assert v == V.NA and e["value"] == 6.0 and "p2p(x1, g)" in ours
    assert V.run_check(d, {"kind": "measure", "experiment": "e", "signal": "x1",
                           "stat": "std"}, ST)[2]["value"] == 1.0  # fmt: skip
    assert verdict(d, {"kind": "sign", "experiment": "nope", "signal": "x1", "sign": 1}) == V.NA
    assert verdict(d, _peak(experiment="g")) == V.NA  # a run without its spectrum
    with pytest.raises(ValueError, match="needs an experiment"):
        verdict(d, {"kind": "measure", "signal": "x1"})


def test_evaluate_runs_evidence_on_other_experiments(tmp_path: Path) -> None:
    d = _runs(tmp_path)
    c = V.Claim(id="c", source="s", text="t", paper="p", paper_value=None,
                check={"kind": "growth_ratio", "experiment": "g", "reference": "e",
                       "signal": "x1", "min": 2.0},
                evidence=({"repeat_on": "e", "label": "again"},
                          {"check": {"kind": "measure", "experiment": "g", "signal": "x1"}}))
    (r,) = V.evaluate([c], d, ST)
    assert r.verdict == V.AGREE and r.evidence["ratio"] == 3.0
    assert [x.verdict for x in r.extra] == [V.DISAGREE, V.NA]  # e over e is 1 < 2
    assert r.extra[0].label == "again" and r.extra[1].evidence["value"] == 6.0
    ns = r.namespace()
    assert ns["ev0_ratio"] == 1.0 and ns["ev1_value"] == 6.0 and ns["verdict"] == V.AGREE
