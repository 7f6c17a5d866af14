"""Linearisation (fast, no integration): the Jacobian of the compiled equations against the
plain-numpy oracle, the modes as a generalised eigenproblem of the oracle's stiffness and
mass, and the RK4 stability limit against its closed form on the imaginary axis."""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference as R

from gearpipe import kernel as K
from gearpipe import linear, params
from gearpipe.config import load_model
from gearpipe.equilibrium import static_equilibrium, static_parameters


def oracle_jacobian(s: np.ndarray, p: np.ndarray) -> np.ndarray:
    """d(ds/dt)/ds of the oracle's right-hand side by central differences (own steps)."""
    J = np.empty((K.NSTATE, K.NSTATE))
    for j in range(K.NSTATE):
        h = 3e-11 if j < K.NDOF else 3e-8
        e = np.zeros(K.NSTATE)
        e[j] = h
        J[:, j] = (R.rhs(0.0, s + e, p) - R.rhs(0.0, s - e, p)) / (2 * h)
    return J


def test_jacobian_matches_the_oracle(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    ps = static_parameters(base_p)
    s = np.concatenate([q_eq, np.zeros(K.NDOF)])
    J = linear.jacobian(s, ps)
    # kinematics: d(q)/dt = dq, exactly
    np.testing.assert_array_equal(J[: K.NDOF, K.NDOF :], np.eye(K.NDOF))
    np.testing.assert_array_equal(J[: K.NDOF, : K.NDOF], np.zeros((K.NDOF, K.NDOF)))
    ref = oracle_jacobian(s, ps)
    for block in (np.s_[K.NDOF :, : K.NDOF], np.s_[K.NDOF :, K.NDOF :]):  # -M^-1 K, -M^-1 C
        scale = np.abs(ref[block]).max()
        assert np.abs(J[block] - ref[block]).max() <= 1e-4 * scale


def test_modes_solve_the_oracles_eigenproblem(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    """K v = w^2 M v and v^T M v = 1 with K = -M (d qdd / d q) of the undamped oracle; the
    first mode is the free torsional rigid-body rotation (0 Hz, shape u)."""
    md = linear.modes(q_eq, base_p)
    ps = linear.undamped(static_parameters(base_p))
    s = np.concatenate([q_eq, np.zeros(K.NDOF)])
    M = R.mass_matrix(0.0, q_eq, ps)
    Kmat = -M @ oracle_jacobian(s, ps)[K.NDOF :, : K.NDOF]
    V, w2 = md.shapes, (2 * np.pi * md.frequencies) ** 2
    np.testing.assert_allclose(V.T @ M @ V, np.eye(K.NDOF), atol=1e-9)
    scale = np.abs(Kmat).max() * np.abs(V).max()
    assert np.abs(Kmat @ V - M @ V * w2).max() <= 1e-4 * scale
    assert np.all(np.diff(md.frequencies) >= 0)
    assert md.frequencies[0] < 1e-3 * md.frequencies[1]
    u = params.rigid_body_mode(ps)
    cos = abs(u @ M @ V[:, 0]) / math.sqrt(u @ M @ u)
    assert cos == pytest.approx(1.0, abs=1e-6)


def test_undamped_zeroes_every_damping_and_only_those(base_p: np.ndarray) -> None:
    p = params.pack(load_model(["model/driver=speed_control"]))
    u = linear.undamped(p)
    damping = {"cm", "cs1", "cs2", "ct1", "ct2", "cb1", "cb2", "kp"}
    for i, name in enumerate(K.PARAM_NAMES):
        if name in damping:
            assert u[i] == 0.0 and p[i] > 0.0, name
        else:
            assert u[i] == p[i], name


def test_undamped_stability_limit_is_the_imaginary_axis_bound(base_p: np.ndarray,
                                                              q_eq: np.ndarray) -> None:
    """Undamped, the eigenvalues are +-i w: RK4 is stable for w dt <= 2 sqrt(2), so the
    limit is 2 sqrt(2) / w_max with w_max the highest natural frequency. Both come from the
    same finite-difference Jacobian and the bisection ends within rounding of the bound:
    they agree to 1.4e-13 (a bracket 1e5 times too wide leaves 5e-10)."""
    p = linear.undamped(base_p)
    w_max = 2 * np.pi * linear.modes(q_eq, p).frequencies[-1]
    limit = linear.rk4_stability_limit(q_eq, p)
    assert limit * w_max == pytest.approx(2 * math.sqrt(2), rel=1e-11)
    # damping moves the eigenvalues off the axis and changes the bound (the base case)
    damped = linear.rk4_stability_limit(q_eq, base_p)
    assert damped != pytest.approx(limit, rel=1e-6)
    assert 2.0e-4 < damped < 3.0e-4  # README: "limit 2.4e-4 s"


def test_rk4_gain_is_the_fourth_order_taylor_polynomial() -> None:
    z = np.array([-1.0, 0.5j, -2.785, 2j * math.sqrt(2), 0.3 - 0.4j])
    taylor = sum(z**k / math.factorial(k) for k in range(5))
    np.testing.assert_allclose(linear._rk4_gain(z), np.abs(taylor), rtol=1e-15)
    assert linear._rk4_gain(np.array([2j * math.sqrt(2)]))[0] == pytest.approx(1.0, abs=1e-12)


def test_stability_limit_uses_the_stiffest_mesh_level() -> None:
    """Rectangular TVMS: the limit is that of the constant-stiffness model at the
    double-contact level kmd (> km), so below the paper's limit."""
    model = load_model(["model.mesh.tvms=rectangular"])
    p = params.pack(model)
    q = static_equilibrium(p)
    kmd = p[K.P_KMD]
    assert kmd > p[K.P_KM] > p[K.P_KMS]
    stiff = params.with_values(p, tvms=0.0, km=kmd)
    tvms_limit = linear.rk4_stability_limit(q, p)
    assert tvms_limit == pytest.approx(linear.rk4_stability_limit(q, stiff), rel=1e-9)
    assert tvms_limit < linear.rk4_stability_limit(q, params.with_values(p, tvms=0.0))


def test_the_linearised_matrices_are_symmetric_to_difference_error(base_p: np.ndarray,
                                                                  q_eq: np.ndarray) -> None:
    """The static problem has a potential and symmetric dampers, so K and C of the
    finite-difference Jacobian are symmetric to its error (5e-10 here; the modal file's
    ``matrix_asymmetry``), and the zero C of the undamped system adds no asymmetry."""
    ps = static_parameters(base_p)
    damped = linear.linear_system(q_eq, ps)
    assert 0.0 < damped.asymmetry < 1e-7
    undamped = linear.linear_system(q_eq, linear.undamped(ps))
    assert np.all(undamped.C == 0.0)
    assert undamped.asymmetry == damped.asymmetry  # that of K: the dampers add less than it
