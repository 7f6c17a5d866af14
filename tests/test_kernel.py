"""The compiled kernel against the plain-numpy reference (an independent implementation:
full mass matrix and linear solve, per-ball trigonometry): right-hand side and forces."""

from __future__ import annotations

import numpy as np
import reference as R

from gearpipe import kernel as K
from gearpipe import params


def random_states(q_eq: np.ndarray, n: int, seed: int = 7) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    t = rng.uniform(0, 1, n)
    q = q_eq + rng.normal(scale=3e-6, size=(n, K.NDOF))
    v = rng.normal(scale=1e-3, size=(n, K.NDOF))
    return t, np.hstack([q, v])


def test_rhs_matches_reference(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    # make the eccentric terms and the phase of the transmission error count
    p = params.with_values(base_p, rho1=1e-3, rho2=3e-3, phie=0.7)
    out = np.empty(K.NSTATE)
    for t, s in zip(*random_states(q_eq, 50)):
        K.rhs(t, s, p, out)
        ref = R.rhs(t, s, p)
        np.testing.assert_allclose(out, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())


def test_forces_match_reference(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    t, s = random_states(q_eq, 30)
    res = K.forces(t, s, base_p)
    P = dict(zip(K.PARAM_NAMES, base_p))
    for k in range(t.size):
        q, v = s[k, : K.NDOF], s[k, K.NDOF :]
        delta, ddelta, _ = R.mesh_deflection(t[k], q, v, base_p)
        assert np.isclose(res[k, 9], delta, rtol=1e-12, atol=1e-18)
        assert np.isclose(res[k, 0], P["km"] * delta + P["cm"] * ddelta, rtol=1e-10)
        assert res[k, 10] == P["km"] and res[k, 11] == 1.0  # no backlash: always in contact
        for ib, (xi, yi, suffix) in enumerate(R.BEARINGS):
            phi = R.ball_angles(t[k], int(P["nb" + suffix]), P["wc" + suffix])
            f = R.bearing_force(q[xi], q[yi], phi, P["kb" + suffix], P["gam" + suffix])
            np.testing.assert_allclose(res[k, 1 + 2 * ib : 3 + 2 * ib], f, rtol=1e-9, atol=1e-6)


def test_rhs_matches_reference_with_speed_control(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    """The driver torque Td - kp theta_d' - ki theta_d (gains of a 5 Hz loop) in both."""
    p = params.with_values(base_p, kp=6.6e3, ki=1.5e5)
    out = np.empty(K.NSTATE)
    for t, s in zip(*random_states(q_eq, 20, seed=11)):
        s[0] += 1e-3  # theta_d away from zero: the integral term counts
        K.rhs(t, s, p, out)
        ref = R.rhs(t, s, p)
        np.testing.assert_allclose(out, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
    K.rhs(0.3, s, base_p, out)
    assert not np.allclose(out, R.rhs(0.3, s, p), rtol=1e-6)  # the gains change the result
