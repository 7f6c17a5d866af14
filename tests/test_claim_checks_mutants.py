"""Check logic that mutation testing found unguarded (benchmarks/mutation.py, modules
``claim_checks``, ``measures``, ``lines``, ``torque_fit``): each test names the mutant it
kills, and fails with that mutant applied by hand.

The results are the small synthetic Datasets of tests/test_validation_checks.py, with
numbers chosen so that the original and the mutated code give different answers (a
reference line of amplitude 2, not 1, where a ratio could be a product; amplitudes of
order 1e-6, as real displacements are, where a threshold could be 1 instead of 0).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from test_validation_checks import (
    ST,
    Mem,
    _dom,
    ev,
    run_ds,
    spectrum_ds,
    torque_case,
    verdict,
    waterfall_ds,
)

from gearpipe import validation as V

X = np.array([200.0, 300.0, 400.0, 500.0, 600.0])
F3 = np.array([40.0, 60.0, 80.0, 100.0, 120.0])


def test_dominant_peak_ratio_is_the_line_over_the_largest(tmp_path: Path) -> None:
    """Mutant ``a / atop`` -> ``a * atop`` (claim_checks, dominant_peak evidence): with the
    largest line 2.0 and the f3 line 0.5 the ratio is 0.25, the product 1.0."""
    d = Mem(tmp_path, spectra={"e": spectrum_ds({400.0: 2.0, 100.0: 0.5})})
    e = ev(d, _dom(freq="f3"))
    assert (e["amp_top"], e["amp"]) == (2.0, 0.5)
    assert e["ratio"] == 0.25
    assert "(0.25 of it)" in V.run_check(d, _dom(freq="f3"), ST)[0]


def test_trend_cites_the_natural_frequency_nearest_the_line(tmp_path: Path) -> None:
    """``modes_from``: the nonzero natural frequency nearest the line's frequency at the
    peak (``nat_near_argmax``) and at the paper's position (``nat_near_paper``).

    Kills (claim_checks, check_trend) ``if key in ev`` -> ``not in`` (then no key is set,
    or the missing one is read), ``key[5:]`` -> ``key[6:]`` (the keys ``nat_near_rgmax``,
    ``nat_near_aper``) and ``nat - ev[key]`` -> ``nat + ev[key]`` (the smallest mode, 29 Hz,
    instead of the nearest)."""
    natural = (0.0, 29.0, 95.0, 118.0, 700.0)
    w = waterfall_ds("n1", X, np.array([1.0, 2.0, 3.0, 4.0, 5.0]), F3)
    d = Mem(tmp_path, runs={"m": run_ds({"x1": np.zeros(3)}, natural=natural)},
            waterfalls={"s": w})  # fmt: skip
    chk = {"kind": "trend", "sweep": "s", "signal": "x1", "freq": "f3", "shape": "argmax",
           "at": 300.0, "tol": 500.0, "modes_from": "m"}  # fmt: skip
    e = ev(d, chk)
    # the peak at n1 = 600 where f3 = 120 Hz: 118 Hz nearest; at n1 = 300, f3 = 60 Hz: 29 Hz
    assert (e["f_at_argmax"], e["f_at_paper"]) == (120.0, 60.0)
    assert e["nat_near_argmax"] == 118.0
    assert e["nat_near_paper"] == 29.0
    # without ``at`` (a rising trend) only the peak's neighbour is cited
    e = ev(d, {"kind": "trend", "sweep": "s", "signal": "x1", "freq": "f3", "shape": "rising",
               "modes_from": "m"})  # fmt: skip
    assert e["nat_near_argmax"] == 118.0 and "nat_near_paper" not in e


def test_jump_of_small_amplitudes(tmp_path: Path) -> None:
    """Real line amplitudes are micrometres: a jump of 1e-6 m lines is found.

    Kills (claim_checks, check_jump) ``y.max() > 0`` -> ``y.max() > 1`` (every sweep whose
    lines stay below 1 would read ``rel = 0``: no jump)."""
    y = 1e-6 * np.array([0.0, 1.0, 2.0, 6.0, 7.0])  # steps 1 1 4 1 (x 1e-6)
    w = waterfall_ds("n1", X, y, F3, background=1e-9)
    d = Mem(tmp_path, waterfalls={"s": w})
    chk = {"kind": "jump", "sweep": "s", "signal": "x1", "freq": "f3", "min_rel": 0.1}
    assert ev(d, chk)["rel"] == pytest.approx(4.0 / 7.0)
    assert verdict(d, chk) == V.AGREE
    assert verdict(d, {**chk, "min_factor": 4.001}) == V.DISAGREE


def test_jump_of_a_line_that_is_zero_everywhere(tmp_path: Path) -> None:
    """A line that is exactly zero along the sweep has no jump (rel 0, no 0/0).

    Kills (claim_checks, check_jump) ``y.max() > 0`` -> ``>= 0``: 0/0 (a RuntimeWarning,
    an error in the tests; nan in use)."""
    w = waterfall_ds("n1", X, np.zeros(5), F3, background=0.0)
    d = Mem(tmp_path, waterfalls={"s": w})
    chk = {"kind": "jump", "sweep": "s", "signal": "x1", "freq": "f3"}
    e = ev(d, chk)
    assert e["rel"] == 0.0 and e["step"] == 0.0
    assert verdict(d, chk) == V.DISAGREE


def test_natural_frequency_keeps_a_soft_mode_below_one_hertz(tmp_path: Path) -> None:
    """Only the rigid-body modes (0 Hz, below 1e-3 Hz) are dropped: a soft elastic mode at
    0.8 Hz is the lowest and the nearest to a 1 Hz line.

    Kills (claim_checks, check_natural_frequency) ``nat > 1e-3`` -> ``nat > 1.001``."""
    d = Mem(tmp_path, runs={"e": run_ds({"x1": np.zeros(3)}, natural=(0.0, 0.8, 29.0, 95.0))})
    ours, v, e = V.run_check(d, {"kind": "natural_frequency", "experiment": "e",
                                 "near": "0.1*f1"}, ST)  # 1 Hz  # fmt: skip
    assert v == V.NA
    assert (e["f_nat"], e["lowest"], e["f_exc"]) == (0.8, 0.8, 1.0)
    assert "natural frequency 0.8 Hz" in ours and "-20.0 %" in ours


def test_background_boundary_on_a_bin_is_left_out() -> None:
    """At 400 Hz on a 1 Hz grid the line tolerance is 0.5 % = 2 Hz, so the background starts
    beyond 2 Hz + 2 bins = 4 Hz, a bin: the bins at exactly 4 Hz from the line are not
    background. Around the line the spectrum is 0.001 |f - 400|: over 4 < |f - 400| <= 25
    (distances 5 .. 25, both sides) the median is 0.015; with the 4 Hz bins, 0.0145.
    Kills (measures, line_visibility) ``> tol + 2 df`` -> ``>= tol + 2 df``."""
    f = np.arange(0.0, 1201.0)
    a = np.where(np.abs(f - 400.0) <= 30.0, 1e-3 * np.abs(f - 400.0), 1.0)
    a[400], a[1000] = 0.9, 1.0
    v = V.line_visibility(f, a, 400.0, 5.0, 1080.0)
    assert v["amp"] == 0.9 and v["ref"] == 1.0
    assert v["snr"] == pytest.approx(0.9 / 0.015, rel=1e-12)


def test_background_on_a_grid_that_does_not_start_at_zero() -> None:
    """A spectrum cut to 50 ... 250 Hz (1 Hz bins): the background of the 150 Hz line is
    the median over 3.5 < |f - 150| <= 25 Hz, as on a full grid (the two bins are two
    bin spacings, not a value of the first bins). Kills (measures, line_visibility)
    ``2 * (freq[1] - freq[0])`` -> ``2 * (freq[1] + freq[0])`` (which leaves no background:
    snr infinite)."""
    f = np.arange(50.0, 251.0)
    a = np.where(np.abs(f - 150.0) <= 30.0, 1e-3 * np.abs(f - 150.0), 1.0)
    a[f == 150.0] = 0.9
    v = V.line_visibility(f, a, 150.0, 50.0, 250.0)
    # distances 4 .. 25 on both sides: median (14 + 15) / 2 = 14.5 (x 1e-3)
    assert v["snr"] == pytest.approx(0.9 / 0.0145, rel=1e-12)


def test_a_spectrum_of_zeros_shows_no_line(tmp_path: Path) -> None:
    """A signal that does not move (a spectrum of zeros: no largest line, no background)
    shows no line: ``rel`` is 0 (no 0/0), so ``peak_present`` disagrees even though the
    zero background makes the ratio to it infinite. Kills (measures, line_visibility)
    ``ref > 0`` -> ``ref >= 0`` (0/0) and ``else 0.0`` -> ``else 1.0`` (visible)."""
    d = Mem(tmp_path, spectra={"e": spectrum_ds({}, background=0.0)})
    chk = {"kind": "peak_present", "experiment": "e", "signal": "x1", "freq": "f3"}
    e = ev(d, chk)
    assert (e["amp"], e["ref"], e["rel"], e["snr"]) == (0.0, 0.0, 0.0, float("inf"))
    assert verdict(d, chk) == V.DISAGREE
    assert verdict(d, {**chk, "kind": "peak_absent"}) == V.AGREE


def test_three_points_make_a_trend() -> None:
    """Three points are the fewest with a rank correlation (two give nan: a trend needs
    three), so a three-point rising sweep agrees. Kills (measures, spearman)
    ``len(x) < 3`` -> ``<= 3`` and ``< 4``."""
    x = np.array([200.0, 300.0, 400.0])
    assert V.spearman(x, np.array([1.0, 2.0, 3.0])) == pytest.approx(1.0)
    assert V.spearman(x, np.array([1.0, 3.0, 2.0])) == pytest.approx(0.5)  # 1 - 6*2/24
    assert np.isnan(V.spearman(x[:2], np.array([1.0, 2.0])))


def test_three_point_rising_trend_agrees(tmp_path: Path) -> None:
    w = waterfall_ds("n1", X[:3], np.array([1.0, 2.0, 3.0]), F3[:3])
    d = Mem(tmp_path, waterfalls={"s": w})
    chk = {"kind": "trend", "sweep": "s", "signal": "x1", "freq": "f3", "shape": "rising"}
    assert verdict(d, chk) == V.AGREE
    assert verdict(d, {**chk, "shape": "falling"}) == V.DISAGREE


def test_log_misfit_below_one_at_zero_and_of_the_wrong_sign() -> None:
    """ln(ours/paper)^2 for a ratio below 1 too (half the paper's level costs as much as
    twice it); a level of exactly zero is infinitely far off; a wrong sign adds ln(100)^2
    to the squared log of the magnitude ratio. Kills (torque_fit, log_misfit)
    ``ratio > 0`` -> ``> 1`` (both places: nan, or the wrong-sign branch, below 1),
    ``ratio > 0`` -> ``>= 0`` in the branch choice (nan at zero instead of inf) and
    ``** 2`` -> ``** 3`` in the wrong-sign branch."""
    with np.errstate(divide="ignore"):
        m = V.log_misfit(np.array([0.5, 2.0, 0.0, -2.0, -0.5]), np.ones(5))
    ln2, ln100 = math.log(2.0), math.log(100.0)
    np.testing.assert_allclose(m[[0, 1]], [ln2**2, ln2**2], rtol=1e-12)
    assert m[2] == math.inf
    np.testing.assert_allclose(m[[3, 4]], [ln2**2 + ln100**2] * 2, rtol=1e-12)


def test_derived_frequency_text_gives_the_deviation_in_percent(tmp_path: Path) -> None:
    """The report's number is the deviation from the paper in percent: 5 Hz against 4 Hz is
    +25.00 %. Kills (claim_checks, check_derived_frequency) ``100 * dev`` -> ``101 * dev``
    (on a line that also holds the verdict, so it is mutated)."""
    fr = {"f1": 10.0, "f2": 40.0, "f3": 5.0, "f4": 400.0, "fm": 1000.0}
    run = run_ds({"x1": np.zeros(4)}).assign_attrs({f"{k}_Hz": v for k, v in fr.items()})
    d = Mem(tmp_path, runs={"e": run})
    chk = {"kind": "derived_frequency", "experiment": "e", "expr": "f3", "rel_tol": 0.3}
    ours, v, e = V.run_check(d, chk, ST, 4.0)
    assert v == V.AGREE and e["deviation"] == 0.25
    assert ours == "5 Hz (+25.00 %)"


def test_trend_natural_frequency_keeps_a_soft_mode(tmp_path: Path) -> None:
    """``modes_from`` drops only the rigid-body modes: with modes 0, 0.9 and 300 Hz the
    nearest to the 120 Hz line is the soft 0.9 Hz mode. Kills (claim_checks, check_trend)
    ``nat > 1e-3`` -> ``nat > 1.001``."""
    w = waterfall_ds("n1", X, np.array([1.0, 2.0, 3.0, 4.0, 5.0]), F3)
    d = Mem(tmp_path, runs={"m": run_ds({"x1": np.zeros(3)}, natural=(0.0, 0.9, 300.0))},
            waterfalls={"s": w})  # fmt: skip
    chk = {"kind": "trend", "sweep": "s", "signal": "x1", "freq": "f3", "shape": "rising",
           "modes_from": "m"}  # fmt: skip
    assert ev(d, chk)["nat_near_argmax"] == 0.9


def test_torque_fit_tolerance_is_inclusive(tmp_path: Path) -> None:
    """The fitted Td agrees when its deviation from the default equals ``rel_tol`` exactly
    (the tolerance set to the computed deviation), and not a hair below it. Kills
    (claim_checks, check_torque_fit) ``<= tol`` -> ``< tol``."""
    d, chk, claims = torque_case(tmp_path)
    best = V.run_check(d, chk, ST, None, claims)[2]["best_td"]
    dev = abs(best / 800.0 - 1)
    assert dev == pytest.approx(0.0875, abs=1e-3)
    assert verdict(d, {**chk, "rel_tol": dev}, claims=claims) == V.AGREE
    assert verdict(d, {**chk, "rel_tol": np.nextafter(dev, 0.0)}, claims=claims) == V.DISAGREE


def test_zero_has_no_order_of_magnitude_even_for_any_factor(tmp_path: Path) -> None:
    """A measure of exactly zero is of no magnitude, even with an unbounded ``factor``
    (1/factor = 0 would admit it). Kills (claim_checks, check_order_of_magnitude)
    ``r > 0`` -> ``r >= 0``."""
    d = Mem(tmp_path, runs={"e": run_ds({"z": np.zeros(4), "y": np.full(4, 2.0)})})
    chk = {"kind": "order_of_magnitude", "experiment": "e", "signal": "z", "stat": "mean",
           "factor": math.inf}  # fmt: skip
    assert verdict(d, chk, paper=0.5) == V.DISAGREE
    assert verdict(d, {**chk, "signal": "y"}, paper=1e-9) == V.AGREE
