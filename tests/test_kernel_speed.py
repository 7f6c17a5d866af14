"""The kernel's speed-ups change no equation: the pitch table, the cage-frame ball sum and
the time terms shared between RK4 stages against the plain per-call route."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gearpipe import kernel as K
from gearpipe.config import load_model
from gearpipe.params import ConfigError, validate_model


def test_pitch_table_holds_the_ball_angles() -> None:
    for nb in (3, 10, 14, K.NB_MAX):
        j = np.arange(nb)
        np.testing.assert_array_equal(K.PITCH_COS[nb, :nb], np.cos(2 * np.pi * j / nb))
        np.testing.assert_array_equal(K.PITCH_SIN[nb, :nb], np.sin(2 * np.pi * j / nb))


@pytest.mark.parametrize("cage", [0.0, 0.3, 2.0, -1.1])
def test_cage_frame_sum_is_the_ball_by_ball_sum(cage: float) -> None:
    """Ball forces in the cage frame against each ball at its own angle, per-ball trig."""
    kb, gamma0, nb = 13e9, 2e-7, 14
    rng = np.random.default_rng(1)
    for xb, yb in rng.normal(scale=1e-6, size=(20, 2)):
        phi = cage + 2 * np.pi * np.arange(nb) / nb
        d = xb * np.cos(phi) + yb * np.sin(phi) - gamma0
        f = kb * np.where(d > 0, d, 0.0) ** 1.5
        ref = (-(f * np.cos(phi)).sum(), -(f * np.sin(phi)).sum())
        got = K.bearing_force(xb, yb, math.cos(cage), math.sin(cage), nb, kb, gamma0)
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-9 * (abs(ref[0]) + abs(ref[1])))


def test_rk4_steps_equals_rk4_of_rhs(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    """rk4_steps (time terms once per distinct time) against classical RK4 written with
    the public rhs(t, s, p, out), 300 steps of the base case."""
    dt, n = 2e-5, 300
    s0 = np.concatenate([q_eq, np.zeros(K.NDOF)])
    s = s0.copy()
    z = np.zeros(K.NDOF)
    K.rk4_steps(s, 0, n, dt, base_p, q_eq, z, z, np.full(K.NDOF, 1e-9), 0,
                np.empty((1, K.NSTATE)))  # fmt: skip
    r = s0.copy()
    k = [np.empty(K.NSTATE) for _ in range(4)]
    for i in range(n):
        t = i * dt
        K.rhs(t, r, base_p, k[0])
        K.rhs(t + dt / 2, r + dt / 2 * k[0], base_p, k[1])
        K.rhs(t + dt / 2, r + dt / 2 * k[1], base_p, k[2])
        K.rhs((i + 1) * dt, r + dt * k[2], base_p, k[3])
        r = r + dt / 6 * (k[0] + 2 * (k[1] + k[2]) + k[3])
    scale = np.abs(r - s0).max()
    assert np.abs(s - r).max() <= 1e-12 * scale


def test_more_balls_than_the_table_is_refused() -> None:
    model = load_model()
    model["bearing1"]["Nb"] = K.NB_MAX + 1
    with pytest.raises(ConfigError, match=r"bearing1\.Nb=49: .*kernel\.NB_MAX"):
        validate_model(model)
