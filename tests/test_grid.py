"""The storage grid: stored instants, the half-open kept window and its spectral resolution,
and the refusal of windows that are not whole numbers of sampling intervals."""

from __future__ import annotations

import numpy as np
import pytest

from gearpipe.grid import Grid


def test_base_grid_stores_the_kept_window_half_open() -> None:
    # the paper's solver: dt = 2e-5 s, every 5th step (10 kHz), window [1.0, 1.6) s
    g = Grid.from_solver(2.0e-5, 1.6, 1.0, 5)
    assert (g.dt, g.n_steps, g.save_every, g.first_saved) == (2.0e-5, 80_000, 5, 50_000)
    t = g.times
    assert t.size == 6000  # (t_end - t_keep) / (dt save_every)
    assert t[0] == 1.0  # t_keep is stored
    assert t[-1] == pytest.approx(1.6 - 1e-4, abs=1e-15)  # t_end is not (half-open)
    assert np.all(np.diff(t) == pytest.approx(1e-4, rel=1e-9))
    # an FFT of the window has resolution 1/(t_end - t_keep)
    assert 1.0 / (t.size * (t[1] - t[0])) == pytest.approx(1.0 / 0.6, rel=1e-9)


def test_stored_times_are_rounded_decimals() -> None:
    # 13 * 0.1 = 1.3000000000000003 in floating point; the stored grid reads 1.3
    g = Grid(dt=0.1, n_steps=20, save_every=1, first_saved=13)
    assert g.times[0] == 1.3
    assert g.times.tolist() == [round(0.1 * k, 1) for k in range(13, 20)]


def test_whole_run_from_zero_and_every_step() -> None:
    g = Grid.from_solver(1e-3, 0.01, 0.0, 1)
    assert g.first_saved == 0 and g.n_steps == 10
    np.testing.assert_array_equal(g.times, np.round(np.arange(10) * 1e-3, 12))


def test_an_empty_window_stores_nothing() -> None:
    g = Grid.from_solver(1e-3, 0.01, 0.01, 2)
    assert g.times.size == 0


@pytest.mark.parametrize(("t_end", "t_keep", "key"), [
    (1.60005, 1.0, "solver.t_end=1.60005"),    # half a sampling interval (1e-4 s) too long
    (1.6, 1.00003, "solver.t_keep=1.00003"),
    (1.6 + 2e-8, 1.0, "solver.t_end="),       # off by more than the 1e-9 tolerance
])  # fmt: skip
def test_a_window_off_the_sampling_grid_is_named(t_end: float, t_keep: float, key: str) -> None:
    with pytest.raises(ValueError, match=r"not a multiple of dt\*save_every = 0.0001 s") as e:
        Grid.from_solver(2.0e-5, t_end, t_keep, 5)
    assert str(e.value).startswith(key)
    assert "\n" not in str(e.value)


def test_rounding_noise_of_a_multiple_is_accepted() -> None:
    # 0.1 + 0.2 = 0.30000000000000004: a multiple of 0.1 up to rounding
    g = Grid.from_solver(0.05, 0.1 + 0.2, 0.1, 2)
    assert (g.n_steps, g.first_saved) == (6, 2)
    # a tiny absolute offset on a zero t_keep is rounding too
    assert Grid.from_solver(0.05, 0.3, 1e-13, 2).first_saved == 0
