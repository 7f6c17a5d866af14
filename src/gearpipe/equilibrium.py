"""Static equilibrium: the initial state of every run.

The static problem holds the time-invariant loads: gravity, the torques Td and Tl, the mean
transmission error e_m (mesh preload) and the bearing contacts (clearance included) with the
balls where they are at t = 0. The eccentric and transmission-error fluctuations (rho, e_r)
are the dynamic excitation and are left out of it.

The torsional chain has a rigid-body mode u (``params.rigid_body_mode``) that no static
load fixes. Convention: the equilibrium has no rigid-body component in the inertia metric,
u^T M q = 0 (the inertia-weighted mean angle is zero).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq, root

from . import kernel as K
from .params import rigid_body_mode, with_values
from .reference import BEARINGS, ball_angles, bearing_force, generalized_forces, mass_matrix


class EquilibriumError(RuntimeError):
    """The static equilibrium could not be found."""


def static_parameters(p: np.ndarray) -> np.ndarray:
    """The packed parameters of the static problem: no eccentricity, no TE fluctuation,
    and the load torque that balances Td (Td rb2/rb1), whatever Tl the run uses."""
    balanced = p[K.P_TD] * p[K.P_RB2] / p[K.P_RB1]
    return with_values(p, rho1=0.0, rho2=0.0, er=0.0, Tl=balanced)


def static_residual(q: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Generalised forces (N, N m) on the system at rest at t = 0 in configuration q."""
    return generalized_forces(0.0, q, np.zeros(K.NDOF), static_parameters(p))


def _accelerations(q: np.ndarray, p: np.ndarray) -> np.ndarray:
    s = np.concatenate([q, np.zeros(K.NDOF)])
    out = np.empty(K.NSTATE)
    K.rhs(0.0, s, p, out)
    return out[K.NDOF :]


def _bearing_sag(load: float, nb: int, kb: float, gamma0: float) -> float:
    """yb (m) at which the balls of one bearing (at t = 0) carry a vertical load (N, +up)."""
    if load == 0.0:
        return 0.0
    phi = ball_angles(0.0, nb, 0.0)
    sign = -1.0 if load > 0 else 1.0  # an upward push needs a downward displacement

    def f(y: float) -> float:
        return bearing_force(0.0, y, phi, kb, gamma0)[1] - load

    hi = gamma0 + 1e-9
    while f(sign * hi) * f(0.0) > 0:
        hi *= 2
        if hi > 1.0:
            raise EquilibriumError(f"no bearing displacement carries a load of {load:.4g} N")
    return (
        brentq(f, 0.0, sign * hi, xtol=1e-16) if sign > 0 else brentq(f, sign * hi, 0.0, xtol=1e-16)
    )


def initial_guess(p: np.ndarray) -> np.ndarray:
    """Equilibrium estimate from force balances gear by gear (bearings loaded one by one)."""
    P = dict(zip(K.PARAM_NAMES, p.tolist()))
    q = np.zeros(K.NDOF)
    fm = P["Td"] / P["rb1"]  # static mesh force (N)
    for (iy, ib1, ib2), m, load_gear, a, b, ks, mb, s in [
        ((K.I_Y1, K.I_YB1, K.I_YB2), P["m1"], -fm, P["a1"], P["b1"], P["ks1"], P["mb1"], "1"),
        ((K.I_Y2, K.I_YB3, K.I_YB4), P["m2"], +fm, P["a2"], P["b2"], P["ks2"], P["mb2"], "2"),
    ]:
        f_gear = load_gear - m * P["g"]  # external vertical force on the gear (N)
        for ib, w in ((ib1, a), (ib2, b)):
            upward = -(w * f_gear - mb * P["g"])  # balls must push this much upward
            q[ib] = _bearing_sag(upward, int(P["nb" + s]), P["kb" + s], P["gam" + s])
        q[iy] = a * q[ib1] + b * q[ib2] + f_gear / ks
    # torsion: shaft twists from the torques, mesh deflection, then the pin u^T M q = 0
    twist1 = P["Td"] / P["kt1"]  # theta_d - theta1
    twist2 = P["Tl"] / P["kt2"]  # theta2 - theta_l
    D = fm / P["km"] + P["em"] - q[K.I_Y1] + q[K.I_Y2]  # rb1 theta1 - rb2 theta2
    A = np.array(
        [[P["rb1"], -P["rb2"]], [P["rb2"] * (P["Jd"] + P["J1"]), P["rb1"] * (P["J2"] + P["Jl"])]]
    )
    rhs = np.array([D, -P["rb2"] * P["Jd"] * twist1 + P["rb1"] * P["Jl"] * twist2])
    th1, th2 = np.linalg.solve(A, rhs)
    q[K.I_TH1], q[K.I_TH2] = th1, th2
    q[K.I_THD], q[K.I_THL] = th1 + twist1, th2 - twist2
    return q


def static_equilibrium(p: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Configuration q (16,) at static equilibrium (m, rad), pinned by u^T M q = 0.

    Solves the 15 independent static equations (the theta_l one follows from the others
    when the torques balance) plus the pin with Powell's hybrid method, in micrometre
    units; raises :class:`EquilibriumError` if the residual does not vanish.
    """
    ps = static_parameters(p)
    masses = np.diag(mass_matrix(0.0, np.zeros(K.NDOF), ps)).copy()
    u = rigid_body_mode(ps)
    w = u * masses
    scale = 1e-6  # unknowns in micrometres / microradians
    keep = [i for i in range(K.NDOF) if i != K.I_THL]
    force_scale = 1e3

    def fun(z: np.ndarray) -> np.ndarray:
        q = z * scale
        acc = _accelerations(q, ps)
        res = np.empty(K.NDOF)
        res[:-1] = (acc * masses)[keep] / force_scale
        res[-1] = (w @ q) / (np.abs(w).sum() * scale)
        return res

    z0 = initial_guess(ps) / scale
    sol = root(fun, z0, method="hybr", options={"xtol": 1e-13})
    q = sol.x * scale
    residual = np.abs(static_residual(q, p)).max()
    typical = masses[: K.I_THL].max() * ps[K.P_G] + ps[K.P_TD] / ps[K.P_RB1]
    if not math.isfinite(residual) or residual > tol * max(typical, 1.0):
        raise EquilibriumError(
            f"static equilibrium not found (largest residual force {residual:.3g} N; {sol.message})"
        )
    return q


def support_reaction(q: np.ndarray, p: np.ndarray) -> float:
    """Total vertical force (N) of the balls on the four inner rings at t = 0."""
    P = dict(zip(K.PARAM_NAMES, p.tolist()))
    total = 0.0
    for xi, yi, s in BEARINGS:
        phi = ball_angles(0.0, int(P["nb" + s]), P["wc" + s])
        total += bearing_force(q[xi], q[yi], phi, P["kb" + s], P["gam" + s])[1]
    return float(total)
