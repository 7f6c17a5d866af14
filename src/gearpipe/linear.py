"""Linearisation at the static equilibrium: Jacobian, natural frequencies and modes,
and the RK4 stability limit of the step.

The system is linearised with time frozen at t = 0 (balls where they are then) and the
static loads of :mod:`gearpipe.equilibrium`; the Jacobian is taken by central differences
of the compiled right-hand side. Mesh options: the modes use the mean stiffness km with the
teeth in contact (``static_parameters``); the RK4 stability limit uses the largest
stiffness the mesh reaches (the double-contact level of the rectangular TVMS), so the step
is stable on every stiffness level.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import kernel as K
from .equilibrium import static_parameters
from .inertia import mass_matrix
from .params import with_values

#: central-difference steps: 1e-11 m or rad for positions, 1e-8 m/s or rad/s for velocities
_STEP = np.concatenate([np.full(K.NDOF, 1e-11), np.full(K.NDOF, 1e-8)])


def jacobian(s: np.ndarray, p: np.ndarray, t: float = 0.0) -> np.ndarray:
    """d(ds/dt)/ds (32 x 32) of the compiled right-hand side at state s and time t."""
    J = np.empty((K.NSTATE, K.NSTATE))
    fp = np.empty(K.NSTATE)
    fm = np.empty(K.NSTATE)
    for j in range(K.NSTATE):
        sp = s.copy()
        sm = s.copy()
        sp[j] += _STEP[j]
        sm[j] -= _STEP[j]
        K.rhs(t, sp, p, fp)
        K.rhs(t, sm, p, fm)
        J[:, j] = (fp - fm) / (2 * _STEP[j])
    return J


def undamped(p: np.ndarray) -> np.ndarray:
    """The packed parameters with every damping coefficient set to zero (the driver's
    proportional gain kp included; its integral gain ki is a stiffness and stays)."""
    return with_values(p, cm=0.0, cs1=0.0, cs2=0.0, ct1=0.0, ct2=0.0, cb1=0.0, cb2=0.0, kp=0.0)


@dataclass(frozen=True)
class Modes:
    """Undamped natural frequencies (Hz, ascending; the rigid-body mode first: ~0 with the
    constant-torque driver, the controller's bandwidth with speed control) and
    mode shapes (columns, unit modal mass, in the coordinates of eq 14)."""

    frequencies: np.ndarray
    shapes: np.ndarray


def modes(q_eq: np.ndarray, p: np.ndarray) -> Modes:
    """Undamped modes of the system linearised at the equilibrium q_eq."""
    ps = undamped(static_parameters(p))
    s = np.concatenate([q_eq, np.zeros(K.NDOF)])
    A = -jacobian(s, ps)[K.NDOF :, : K.NDOF]  # M^-1 K
    M = mass_matrix(0.0, q_eq, ps)
    Kmat = M @ A
    Kmat = 0.5 * (Kmat + Kmat.T)  # symmetric up to difference error
    # generalised symmetric problem K v = w^2 M v via Cholesky of M
    L = np.linalg.cholesky(M)
    Li = np.linalg.inv(L)
    w2, y = np.linalg.eigh(Li @ Kmat @ Li.T)
    shapes = Li.T @ y
    freq = np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)
    return Modes(frequencies=freq, shapes=shapes)


def _rk4_gain(z: np.ndarray) -> np.ndarray:
    return np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def rk4_stability_limit(q_eq: np.ndarray, p: np.ndarray) -> float:
    """Largest step (s) for which RK4 is stable on the linearised (damped) system (mesh at
    its largest stiffness level)."""
    s = np.concatenate([q_eq, np.zeros(K.NDOF)])
    ps = static_parameters(p)
    if p[K.P_TVMS] != 0.0:
        ps = with_values(ps, km=max(p[K.P_KMS], p[K.P_KMD]))
    lam = np.linalg.eigvals(jacobian(s, ps))
    lam = lam[np.abs(lam) > 1e-6 * np.abs(lam).max()]
    lo, hi = 0.0, 10.0 / np.abs(lam).max()
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if np.all(_rk4_gain(lam * mid) <= 1.0 + 1e-12):
            lo = mid
        else:
            hi = mid
    return lo


# --- the linearised system at a frozen cage angle: matrices, modes with the rigid-body
# --- mode handled explicitly, and the damped (state-space) modes


def at_cage_angles(p: np.ndarray, cage1: float, cage2: float) -> np.ndarray:
    """The packed static parameters (``static_parameters``) with the balls of set I at the
    cage angle ``cage1`` and those of set II at ``cage2`` (rad) when evaluated at t = 1 s.

    In the static problem (no eccentricity, no TE fluctuation, constant mesh stiffness)
    time enters the right-hand side only through the ball angles w_cage t + 2 pi (j-1)/Nb,
    so the cage speeds set to the angles (rad/s) and t = 1 s place the two sets anywhere,
    independently of each other and of the driving speed."""
    return with_values(static_parameters(p), wc1=float(cage1), wc2=float(cage2))


#: the time at which :func:`at_cage_angles` parameters put the cages at their angles (s)
CAGE_TIME = 1.0


@dataclass(frozen=True)
class LinearSystem:
    """M q'' + C q' + K q = 0 about an equilibrium (kg, N s/m, N/m and their rotational
    counterparts; coordinates of eq 14). K and C are symmetrised (their asymmetric parts
    are finite-difference error; ``asymmetry`` is the larger relative size of the two)."""

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    asymmetry: float


def linear_system(q_eq: np.ndarray, p: np.ndarray, t: float = 0.0) -> LinearSystem:
    """Mass, damping and stiffness matrices of the compiled equations linearised at the
    configuration q_eq at rest, time t: from d(acc)/dq = -M^-1 K and d(acc)/dq' = -M^-1 C
    of :func:`jacobian` (M of :func:`gearpipe.inertia.mass_matrix`)."""
    s = np.concatenate([q_eq, np.zeros(K.NDOF)])
    J = jacobian(s, p, t)
    M = mass_matrix(t, q_eq, p)
    Kmat = -M @ J[K.NDOF :, : K.NDOF]
    Cmat = -M @ J[K.NDOF :, K.NDOF :]

    def asym(A: np.ndarray) -> float:
        scale = np.abs(A).max()
        return float(np.abs(A - A.T).max() / scale) if scale > 0 else 0.0

    return LinearSystem(M=M, C=0.5 * (Cmat + Cmat.T), K=0.5 * (Kmat + Kmat.T),
                        asymmetry=max(asym(Kmat), asym(Cmat)))  # fmt: skip


def _unit_modal_mass(V: np.ndarray, M: np.ndarray) -> np.ndarray:
    return V / np.sqrt(np.einsum("ij,ik,kj->j", V, M, V))


def elastic_modes(
    system: LinearSystem, rigid: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray]:
    """Undamped modes of K v = w^2 M v: (frequencies in Hz ascending, shapes as columns of
    unit modal mass).

    ``rigid`` is the torsional rigid-body mode u when nothing grounds it (constant-torque
    driver; K u = 0): it is returned first with the frequency 0 exactly, and the elastic
    modes are solved in the M-orthogonal complement of u, so the zero eigenvalue's
    finite-difference noise never reaches them. ``None``: all modes from the full problem
    (speed control: the controller's ki makes the lowest one a grounded mode)."""
    from scipy.linalg import eigh, null_space

    M, Kmat = system.M, system.K
    if rigid is None:
        w2, V = eigh(Kmat, M)
        return np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi), _unit_modal_mass(V, M)
    Q = null_space((M @ rigid)[None, :])  # basis of {v : u^T M v = 0}
    w2, Y = eigh(Q.T @ Kmat @ Q, Q.T @ M @ Q)
    V = np.column_stack([rigid, Q @ Y])
    freq = np.concatenate([[0.0], np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)])
    return freq, _unit_modal_mass(V, M)


def rigid_residual(system: LinearSystem, u: np.ndarray) -> float:
    """|K u| / (|K| |u|): 0 for a mode that changes no deflection."""
    return float(np.linalg.norm(system.K @ u) / (np.linalg.norm(system.K, 2) * np.linalg.norm(u)))


def damped_modes(system: LinearSystem, shapes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Damped natural frequency (Hz) and damping ratio (-) of each undamped mode (columns
    of ``shapes``, unit modal mass) from the state-space eigenvalues of
    M q'' + C q' + K q = 0: lambda = -zeta w_n +- i w_n sqrt(1 - zeta^2), so
    f_d = Im(lambda)/(2 pi), zeta = -Re(lambda)/|lambda|.

    Each oscillatory eigenvector (Im lambda > 0) is given to the undamped mode it resembles
    most in the mass metric, MAC = |phi^T M psi|^2 / ((phi^T M phi)(psi^H M psi)), by an
    optimal one-to-one assignment. A mode left without one (overdamped, or the free
    rigid-body mode, whose eigenvalues are 0) gets NaN."""
    from scipy.optimize import linear_sum_assignment

    M = system.M
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ system.K, -Minv @ system.C]])
    lam, Z = np.linalg.eig(A)
    scale = np.abs(lam).max()
    # oscillatory eigenvalues; the free rigid-body mode's defective double 0 (which eig
    # returns as a pair of size ~sqrt(rounding) x scale) is not one
    osc = np.flatnonzero((lam.imag > 1e-9 * scale) & (np.abs(lam) > 1e-6 * scale))
    fd = np.full(shapes.shape[1], np.nan)
    zeta = np.full(shapes.shape[1], np.nan)
    if osc.size == 0:
        return fd, zeta
    psi = Z[:n, osc]
    num = np.abs(shapes.T @ M @ psi) ** 2
    den = np.einsum("ij,ik,kj->j", shapes, M, shapes)[:, None] * np.real(
        np.einsum("ij,ik,kj->j", psi.conj(), M, psi))[None, :]  # fmt: skip
    mac = num / den
    rows, cols = linear_sum_assignment(-mac)
    for r, c in zip(rows, cols):
        if mac[r, c] > 0.5:
            li = lam[osc[c]]
            fd[r] = li.imag / (2 * np.pi)
            zeta[r] = -li.real / abs(li)
    return fd, zeta
