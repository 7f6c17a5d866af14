"""The compiled RK4 loop and its driver on a motion known exactly: a free torsional
rigid-body rotation at constant speed (no gravity, torque, transmission error or
eccentricity: every deflection stays zero, so the state moves linearly in time and RK4
reproduces it to rounding). Checks what is stored, where, how far the integration goes,
and that no array is written out of bounds (in pure Python, where numpy checks indices)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import ClassVar

import numpy as np
import pytest

from gearpipe import kernel as K
from gearpipe import params
from gearpipe.grid import Grid
from gearpipe.integrate import DivergenceError, Guard, rk4

V = 0.3  # speed of the rigid-body rotation along u (rad/s per m of base radius)


def free_rotation(base_p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Parameters of the force-free chain and the state at t = 0 (q = 0, qdot = V u)."""
    p = params.with_values(base_p, g=0.0, Td=0.0, Tl=0.0, em=0.0, er=0.0, rho1=0.0,
                           rho2=0.0)  # fmt: skip
    s0 = np.zeros(K.NSTATE)
    s0[K.NDOF :] = V * params.rigid_body_mode(p)
    return p, s0


def exact(s0: np.ndarray, t: float | np.ndarray) -> np.ndarray:
    t = np.asarray(t, dtype=float)[..., None]
    q = s0[: K.NDOF] + t * s0[K.NDOF :]
    return np.concatenate([q, np.broadcast_to(s0[K.NDOF :], q.shape)], axis=-1)


def no_limit() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    z = np.zeros(K.NDOF)
    return z, z, z, z  # inv_limit = 0: no deviation counts


def test_transient_steps_store_nothing(base_p: np.ndarray) -> None:
    p, s0 = free_rotation(base_p)
    s = s0.copy()
    out = np.full((2, K.NSTATE), np.nan)
    dt = 1e-3
    assert K.rk4_steps(s, 0, 10, dt, p, *no_limit(), 0, out) == -1
    assert np.all(np.isnan(out))
    np.testing.assert_allclose(s, exact(s0, 10 * dt), rtol=1e-12, atol=1e-18)


def test_every_kth_state_is_stored_in_consecutive_rows(base_p: np.ndarray) -> None:
    p, s0 = free_rotation(base_p)
    s = s0.copy()
    out = np.full((4, K.NSTATE), np.nan)
    dt = 1e-3
    assert K.rk4_steps(s, 7, 9, dt, p, *no_limit(), 3, out) == -1
    np.testing.assert_allclose(out[:3], exact(s0, dt * np.array([3, 6, 9])), rtol=1e-12,
                               atol=1e-18)  # fmt: skip
    assert np.all(np.isnan(out[3]))  # 9 steps, every 3rd: three rows, no more


def test_the_loop_is_classical_rk4_on_the_loaded_model(base_p: np.ndarray,
                                                      q_eq: np.ndarray) -> None:
    """On the base model (gravity, torque, transmission error, eccentricity, ball contacts),
    eight steps from t = i0 dt = 0.02 s, each state stored, equal the classical RK4 written
    out here with ``kernel.rhs``: k1 at t, k2 and k3 at t + dt/2, k4 at t + dt (rounding
    only: the loop reuses the time terms, in the same arithmetic)."""
    dt, i0, n = 2e-5, 1000, 8
    s0 = np.concatenate([q_eq, np.zeros(K.NDOF)])
    s0[K.NDOF + K.I_Y1] = 1e-4  # a velocity, so that the contacts change during the steps

    def f(t: float, s: np.ndarray) -> np.ndarray:
        out = np.empty(K.NSTATE)
        K.rhs(t, s, base_p, out)
        return out

    expected = []
    s = s0.copy()
    for i in range(n):
        t = (i0 + i) * dt
        k1 = f(t, s)
        k2 = f(t + dt / 2, s + dt / 2 * k1)
        k3 = f(t + dt / 2, s + dt / 2 * k2)
        k4 = f((i0 + i + 1) * dt, s + dt * k3)
        s = s + dt / 6 * (k1 + 2 * (k2 + k3) + k4)
        expected.append(s)
    got = s0.copy()
    out = np.full((n, K.NSTATE), np.nan)
    assert K.rk4_steps(got, i0, n, dt, base_p, *no_limit(), 1, out) == -1
    scale = np.abs(np.array(expected)).max(axis=0) + 1e-300
    np.testing.assert_allclose(out / scale, np.array(expected) / scale, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(got, out[-1])
    assert np.abs(out[-1] - s0).max() > 0  # the steps moved the state


def test_a_rigid_rotation_from_a_twisted_reference_passes(base_p: np.ndarray,
                                                         q_eq: np.ndarray) -> None:
    """The rigid-body coefficient is c = w . (q - q_ref): a rigid rotation of 3 rad from a
    reference already rotated by 0.5 rad (w . q_ref = 0.5) is no deviation, and 1 urad of
    x1 on top of it is one of 1 urad."""
    from gearpipe.inertia import rigid_body_projection

    u, w = rigid_body_projection(base_p)  # w . u = 1
    q_ref = q_eq + 0.5 * u
    inv = np.full(K.NDOF, 1e6)  # limit 1 um or 1 urad
    s = np.concatenate([q_ref + 3.0 * u, np.zeros(K.NDOF)])
    assert not K.deviation_exceeded(s, q_ref, u, w, inv)
    s[K.I_X1] += 0.99e-6
    assert not K.deviation_exceeded(s, q_ref, u, w, inv)
    s[K.I_X1] += 0.02e-6
    assert K.deviation_exceeded(s, q_ref, u, w, inv)


def test_the_first_failing_step_is_returned(base_p: np.ndarray) -> None:
    """theta2 = V rb1 t (the fastest coordinate, rb1 > rb2) crosses the limit between
    steps 6 and 7 (counted from i0 = 4)."""
    p, s0 = free_rotation(base_p)
    dt = 1e-3
    rate = V * p[K.P_RB1]
    limit = rate * 6.5 * dt
    inv = np.full(K.NDOF, 1.0 / limit)
    z = np.zeros(K.NDOF)
    s = s0.copy()
    assert K.rk4_steps(s, 4, 20, dt, p, z, z, z, inv, 0, np.empty((0, K.NSTATE))) == 4 + 7
    np.testing.assert_allclose(s[K.I_TH2], rate * 7 * dt, rtol=1e-12)  # stopped there


def test_rk4_stores_the_half_open_window(base_p: np.ndarray) -> None:
    p, s0 = free_rotation(base_p)
    grid = Grid.from_solver(1e-3, 0.05, 0.02, 5)
    times, states = rk4(s0, p, grid, guard=1.0, progress=False)
    np.testing.assert_allclose(times, np.arange(0.02, 0.05 - 1e-9, 5e-3), rtol=1e-12)
    np.testing.assert_allclose(states, exact(s0, times), rtol=1e-11, atol=1e-18)
    # the chunking of the loop (for the progress bar) changes nothing
    _, one = rk4(s0, p, grid, guard=1.0, progress=False, chunks=1)
    np.testing.assert_array_equal(one, states)


def test_an_empty_window_integrates_no_further_than_t_keep(base_p: np.ndarray) -> None:
    """t_keep = t_end: nothing stored and no step beyond t_end, so a rotation that would
    cross the guard one storage interval later does not fail."""
    p, s0 = free_rotation(base_p)
    grid = Grid.from_solver(1e-3, 0.1, 0.1, 5)
    theta2_end = V * p[K.P_RB1] * 0.1
    guard = Guard.absolute(theta2_end / 0.98)  # crossed at t = 0.102 s
    times, states = rk4(s0, p, grid, guard=guard, progress=False)
    assert times.size == 0 and states.shape == (0, K.NSTATE)
    longer = Grid.from_solver(1e-3, 0.11, 0.1, 5)  # stores 0.1 and 0.105 s
    with pytest.raises(DivergenceError) as e:
        rk4(s0, p, longer, guard=guard, progress=False)
    assert e.value.coordinate == "theta2" and e.value.t == pytest.approx(0.103)


PURE_PYTHON = textwrap.dedent("""
    import numpy as np
    from gearpipe import kernel as K, params
    from gearpipe.config import load_model
    from gearpipe.grid import Grid
    from gearpipe.integrate import rk4
    p = params.with_values(params.pack(load_model()), g=0.0, Td=0.0, Tl=0.0, em=0.0,
                           er=0.0, rho1=0.0, rho2=0.0)
    s0 = np.zeros(K.NSTATE)
    s0[K.NDOF:] = 0.3 * params.rigid_body_mode(p)
    for t_end, t_keep, every in ((0.006, 0.004, 2), (0.004, 0.004, 2), (0.003, 0.0, 1)):
        times, states = rk4(s0, p, Grid.from_solver(1e-3, t_end, t_keep, every), 1.0,
                            progress=False, chunks=2)
        assert states.shape == (times.size, K.NSTATE)
        assert np.all(np.isfinite(states))
    print("ok")
""")


def test_no_write_out_of_bounds_in_pure_python() -> None:
    """The compiled loop does not check indices; run without the JIT (numpy raises on an
    index past an array) over a transient, an empty window and a window from t = 0."""
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    src = Path(__file__).resolve().parents[1] / "src"
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [env.get("PYTHONPATH"), str(src)]))
    r = subprocess.run([sys.executable, "-c", PURE_PYTHON], env=env, capture_output=True,
                       text=True, timeout=300)  # fmt: skip
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr[-2000:]


class _Bar:
    """Stands in for tqdm: records what the integrator tells its progress bar."""

    made: ClassVar[list[_Bar]] = []

    def __init__(self, total: float, leave: bool = True, **_: object) -> None:
        self.total, self.leave, self.done, self.closed = total, leave, 0.0, False
        _Bar.made.append(self)

    def update(self, n: float) -> None:
        self.done += n

    def close(self) -> None:
        self.closed = True


class _Terminal:
    def isatty(self) -> bool:
        return True

    def write(self, text: str) -> int:
        return len(text)

    def flush(self) -> None:
        pass


def test_the_progress_bar_counts_simulated_seconds(base_p: np.ndarray,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    """On a terminal (``progress=None``) the bar runs in simulated seconds, transient
    included, up to the last stored sample (t_end - dt k: the window is half-open), and
    leaves no line behind; ``progress=False`` shows none."""
    import tqdm

    monkeypatch.setattr(tqdm, "tqdm", _Bar)
    monkeypatch.setattr(sys, "stderr", _Terminal())
    _Bar.made.clear()
    p, s0 = free_rotation(base_p)
    grid = Grid.from_solver(1e-3, 0.05, 0.02, 5)
    times, _ = rk4(s0, p, grid, guard=1.0, progress=None)
    (bar,) = _Bar.made
    assert bar.total == pytest.approx(times[-1], rel=1e-12) == 0.045
    assert bar.done == pytest.approx(bar.total, rel=1e-12) and bar.closed and not bar.leave
    rk4(s0, p, grid, guard=1.0, progress=False)
    assert len(_Bar.made) == 1
