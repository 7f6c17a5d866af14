"""The numba kernel: bearing and mesh forces, the right-hand side and the RK4 loop.

This is the only compiled module and it does no I/O. Everything it needs arrives as
arguments: the state ``s`` (32 floats: the 16 coordinates of eq 14, then their velocities)
and the packed parameter array ``p`` whose layout is defined here (``P_*`` indices), so
that numba's on-disk cache can never hold a kernel compiled against another layout.

Equations of motion (Lagrange, see ``docs/model.md``): with phi1 = w1 tau + theta1 and
phi2 = w2 tau + theta2 the gear mass centres are at

    G1 = (x1 + rho1 cos phi1, y1 - rho1 sin phi1),  G2 = (x2 + rho2 cos phi2, y2 + rho2 sin phi2)

(gear 1 turns the other way, eq 2). Each gear contributes a coupled 3x3 mass block in
(x, y, theta); it is solved in closed form (Schur complement on J), so no term of the
coupled mass matrix is dropped. Mesh deflection along the line of action y (eq 3):

    delta = y1 - y2 + rb1 theta1 - rb2 theta2 - rho1 sin phi1 - rho2 sin phi2 - e(t),

F_m = k_m delta + c_m d(delta)/dt, and its generalised force is -F_m d(delta)/dq. Mesh
options (off by default, ``docs/model.md``, "Mesh options"): k_m may be a rectangular wave
in the mesh position z1 phi1/2 pi (:func:`mesh_stiffness`), and a backlash puts a dead zone
-backlash <= delta <= 0 where the teeth are apart (:func:`mesh_force`). Ball j of a
bearing sits at phi_j = w_cage tau + 2 pi (j-1)/Nb and pushes with kb max(delta_j, 0)^1.5,
delta_j = xb cos phi_j + yb sin phi_j - gamma0 (eq 10-13), restoring.

Reference rotation (``docs/model.md``, "Run-up"): every phase of the model is w_k tau(t)
with the reference time tau of :func:`reference_time`; tau = t (constant speed, the paper)
unless a speed ramp is configured. With a ramp the reference accelerates,
w_k tau'' = alpha_k, and each angle's acceleration loses alpha_k (the inertial torque of the
accelerating reference: the column of the mass matrix of that angle times alpha_k).

Driver torque (``docs/model.md``, "Driver"): T_d(t) = Td + Jr alpha_1 - kp theta_d'
- ki theta_d, a PI speed controller (the speed error is -theta_d', its integral -theta_d)
with the feed-forward torque Jr alpha_1 of the accelerating rigid chain (zero at constant
speed); kp = ki = 0 is the paper's constant torque and leaves T_d = Td exactly.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .coordinates import COORDS

# --- coordinates (eq 14) ---------------------------------------------------------------
NDOF = 16
NSTATE = 2 * NDOF
I_THD, I_X1, I_Y1, I_TH1, I_X2, I_Y2, I_TH2 = 0, 1, 2, 3, 4, 5, 6
I_XB1, I_YB1, I_XB2, I_YB2, I_XB3, I_YB3, I_XB4, I_YB4, I_THL = 7, 8, 9, 10, 11, 12, 13, 14, 15
# the names of the coordinates (gearpipe.coordinates, numba-free) follow these indices
_INDEX = {"theta_d": I_THD, "x1": I_X1, "y1": I_Y1, "theta1": I_TH1, "x2": I_X2, "y2": I_Y2,
          "theta2": I_TH2, "xb1": I_XB1, "yb1": I_YB1, "xb2": I_XB2, "yb2": I_YB2,
          "xb3": I_XB3, "yb3": I_YB3, "xb4": I_XB4, "yb4": I_YB4, "theta_l": I_THL}  # fmt: skip
assert len(COORDS) == NDOF and all(COORDS[i] == name for name, i in _INDEX.items())

# --- packed parameters ------------------------------------------------------------------
PARAM_NAMES = (
    "Jd", "Jl",                                  # driver, load inertia (kg m^2)
    "m1", "J1", "rho1", "m2", "J2", "rho2",      # gears (kg, kg m^2, m)
    "rb1", "rb2",                                # base radii (m)
    "w1", "w2",                                  # shaft speeds (rad/s)
    "ks1", "cs1", "kt1", "ct1", "a1", "b1",      # shaft I: N/m, N s/m, N m/rad, N m s/rad, -, -
    "ks2", "cs2", "kt2", "ct2", "a2", "b2",      # shaft II
    "mb1", "cb1", "mb2", "cb2",                  # bearing masses (kg), damping (N s/m), set I, II
    "kb1", "gam1", "nb1", "wc1",                 # set I: Hertz (N/m^1.5), clearance (m),
    "kb2", "gam2", "nb2", "wc2",                 #   balls (-), cage speed (rad/s); set II
    "km", "cm", "em", "er", "we", "phie",        # mesh (N/m, N s/m, m, m, rad/s, rad)
    "Td", "Tl", "g",                             # torques (N m), gravity (m/s^2)
    "kp", "ki",                                  # driver PI gains (N m s/rad, N m/rad)
    "tvms", "kms", "kmd", "duty", "z1", "bl",    # mesh options: TVMS flag (0 none, 1
    #   rectangular), single/double-contact stiffness (N/m), double-contact fraction of a
    #   mesh period (-), teeth of gear 1 (-), total backlash along the line of action (m)
    "rt0", "rdur", "rgain", "Jr",                # speed ramp (reference_time): start (s),
    #   duration (s), speed gain n_end/n1 - 1 (-; 0: constant speed); rigid-chain inertia at
    #   the driver (kg m^2) of the feed-forward torque
)  # fmt: skip
NPARAM = len(PARAM_NAMES)
(
    P_JD, P_JL, P_M1, P_J1, P_RHO1, P_M2, P_J2, P_RHO2, P_RB1, P_RB2, P_W1, P_W2,
    P_KS1, P_CS1, P_KT1, P_CT1, P_A1, P_B1, P_KS2, P_CS2, P_KT2, P_CT2, P_A2, P_B2,
    P_MB1, P_CB1, P_MB2, P_CB2,
    P_KB1, P_GAM1, P_NB1, P_WC1, P_KB2, P_GAM2, P_NB2, P_WC2,
    P_KM, P_CM, P_EM, P_ER, P_WE, P_PHIE, P_TD, P_TL, P_G, P_KP, P_KI,
    P_TVMS, P_KMS, P_KMD, P_DUTY, P_Z1, P_BL, P_RT0, P_RDUR, P_RGAIN, P_JR,
) = range(NPARAM)  # fmt: skip
#: set II's entries mirror set I's, so the kernel reaches them as set I + _SET2
_SET2 = P_KB2 - P_KB1
assert (P_GAM2, P_NB2, P_WC2) == tuple(i + _SET2 for i in (P_GAM1, P_NB1, P_WC1))

#: auxiliary outputs of :func:`forces`: mesh force and the ball forces on each inner ring (N)
#: then the instantaneous mesh stiffness (N/m) and the contact state (1 drive side, 0
#: separated, -1 back side), see :func:`mesh_stiffness`, :func:`mesh_force`
FORCE_NAMES = ("Fm", "Fx1", "Fy1", "Fx2", "Fy2", "Fx3", "Fy3", "Fx4", "Fy4", "delta",
               "km_t", "mesh_contact")  # fmt: skip
NFORCE = len(FORCE_NAMES)
_INV_2PI = 1.0 / (2.0 * math.pi)

#: most balls a bearing may have (``checks``): the size of the pitch table below
NB_MAX = 48
#: cos/sin of the ball pitch angles 2 pi j/Nb, row Nb (each entry rounded once, no
#: recurrence); a compile-time constant of the kernel
PITCH_COS = np.zeros((NB_MAX + 1, NB_MAX))
PITCH_SIN = np.zeros((NB_MAX + 1, NB_MAX))
for _nb in range(1, NB_MAX + 1):
    for _j in range(_nb):
        PITCH_COS[_nb, _j] = math.cos(2.0 * math.pi * _j / _nb)
        PITCH_SIN[_nb, _j] = math.sin(2.0 * math.pi * _j / _nb)


#: fastmath flags of the ball sum (:func:`bearing_force`) alone: reassociation (the sum in
#: SIMD lanes), no signed zeros, fused multiply-add; no flag that assumes finite values, so
#: a diverging state still reaches the guard of :func:`rk4_steps` as inf or NaN
BALL_SUM_FLAGS = {"reassoc", "nsz", "contract"}


@njit(cache=True, fastmath=BALL_SUM_FLAGS)
def bearing_force(
    xb: float, yb: float, c0: float, s0: float, nb: int, kb: float, gamma0: float
) -> tuple[float, float]:  # fmt: skip
    """Ball forces on the inner ring (N) at displacement (xb, yb) (m), eq 10-13.

    ``c0, s0`` are cos/sin of the cage angle of ball 1. Ball j sits at the cage angle plus
    the pitch angle 2 pi j/Nb, so in the cage frame (u, w) = R(-cage) (xb, yb) its
    deflection is u cos(2 pi j/Nb) + w sin(2 pi j/Nb) - gamma0 with tabulated pitch
    phasors (``PITCH_COS``, ``PITCH_SIN``): no per-ball trigonometry and no recurrence, so
    the balls are independent of each other. The force is summed in the cage frame and
    rotated back. Returns (Fx, Fy).

    Branch-free (a ball out of contact adds a zero force) and compiled with the fastmath
    flags of :data:`BALL_SUM_FLAGS`, so that LLVM sums the balls four at a time in SIMD
    lanes (with :func:`_bearing` on scalars, 0.69 of the previous kernel's time per
    right-hand side in RK4 on an AMD EPYC, D19). The order of the
    sum is then the compiler's, the same for every run on one machine; it agrees with the
    sequential sum to about 1e-13 of the force (``benchmarks/bench_kernel.py``).
    """
    u = xb * c0 + yb * s0
    w = yb * c0 - xb * s0
    fu = 0.0
    fw = 0.0
    for j in range(nb):
        c = PITCH_COS[nb, j]
        s = PITCH_SIN[nb, j]
        d = u * c + w * s - gamma0
        d = d if d > 0.0 else 0.0
        f = kb * d * math.sqrt(d)
        fu -= f * c
        fw -= f * s
    return fu * c0 - fw * s0, fu * s0 + fw * c0


@njit(cache=True, inline="always")
def reference_time(t: float, p: np.ndarray) -> tuple[float, float, float]:
    """Reference time tau (s) at time t (s) and its derivatives tau' (-), tau'' (1/s).

    Every phase of the model follows the reference rotation w_k tau(t) (gear k: w_k the
    configured speed): tau = t at constant speed (``rgain = 0``, the paper). A run-up from
    n1 to (1 + rgain) n1 between t0 = ``rt0`` and t0 + T (T = ``rdur``) follows the
    cycloidal motion law in x = (t - t0)/T: the acceleration starts and ends at zero and
    is continuous (no torque step; RK4 keeps its order across t0 and t0 + T):

        tau'' = (rgain/T) (1 - cos 2 pi x)
        tau'  = 1 + rgain (x - sin(2 pi x)/(2 pi))
        tau   = t + rgain T (x^2/2 + (cos(2 pi x) - 1)/(4 pi^2))      (0 <= x <= 1),

    tau = t before t0 and tau = t + rgain (t - t0 - T/2) after t0 + T.
    """
    r = p[P_RGAIN]
    if r == 0.0:
        return t, 1.0, 0.0
    t0 = p[P_RT0]
    dur = p[P_RDUR]
    if t <= t0:
        return t, 1.0, 0.0
    x = (t - t0) / dur
    if x < 1.0:
        arg = 2.0 * math.pi * x
        c = math.cos(arg)
        tau = t + r * dur * (0.5 * x * x + (c - 1.0) / (4.0 * math.pi * math.pi))
        return tau, 1.0 + r * (x - math.sin(arg) / (2.0 * math.pi)), r / dur * (1.0 - c)
    return t + r * (t - t0 - 0.5 * dur), 1.0 + r, 0.0


@njit(cache=True, inline="always")
def clock(t: float, p: np.ndarray) -> tuple[float, float, float, float, float, float, float,
                                            float, float]:  # fmt: skip
    """Everything of the right-hand side that depends on time alone, at time t (s):
    (tau, tau', tau'') of :func:`reference_time`, cos/sin of the cage angles w_cage tau of
    sets I and II, and sin/cos of the transmission-error phase w_e tau + phi_e (eq 5).
    RK4 evaluates it once per distinct time (twice per step)."""
    tau, dtau, ddtau = reference_time(t, p)
    ph1 = p[P_WC1] * tau
    ph2 = p[P_WC2] * tau
    phe = p[P_WE] * tau + p[P_PHIE]
    return (tau, dtau, ddtau, math.cos(ph1), math.sin(ph1), math.cos(ph2), math.sin(ph2),
            math.sin(phe), math.cos(phe))  # fmt: skip


@njit(cache=True, inline="always")
def mesh_stiffness(phi1: float, p: np.ndarray) -> float:
    """Mesh stiffness (N/m) at the angle phi1 = w1 t + theta1 (rad) of gear 1.

    ``tvms = 0``: the constant km. ``tvms = 1`` (rectangular): the mesh position
    xi = frac(z1 phi1 / 2 pi) (one mesh period per base pitch) selects the double-contact
    level kmd for xi < duty = eps - 1 and the single-contact level kms otherwise.
    """
    if p[P_TVMS] == 0.0:
        return p[P_KM]
    x = p[P_Z1] * phi1 * _INV_2PI
    xi = x - math.floor(x)  # in [0, 1), also for phi1 < 0
    return p[P_KMD] if xi < p[P_DUTY] else p[P_KMS]


@njit(cache=True, inline="always")
def mesh_force(
    delta: float, ddelta: float, k: float, cm: float, backlash: float
) -> tuple[float, float]:
    """Mesh force (N) and contact state of deflection delta (m), rate ddelta (m/s),
    stiffness k (N/m), damping cm (N s/m) and total backlash (m) along the line of action.

    backlash = 0: F = k delta + cm ddelta, always in contact (state 1). backlash > 0: a dead
    zone -backlash <= delta <= 0 (state 0, F = 0) between drive-side contact delta > 0
    (F = k delta + cm ddelta, state 1) and back-side contact delta < -backlash
    (F = k (delta + backlash) + cm ddelta, state -1); damping acts only in contact.
    """
    if backlash > 0.0:
        if delta > 0.0:
            return k * delta + cm * ddelta, 1.0
        if delta < -backlash:
            return k * (delta + backlash) + cm * ddelta, -1.0
        return 0.0, 0.0
    return k * delta + cm * ddelta, 1.0


# _mesh, _bearing and bearing_force are compiled functions of their own, not inlined by
# numba: inline="always" copies a callee's numba IR into each call site and types it again,
# and the four RK4 stages times these calls made the cold compile of rk4_steps 11.5 s (now
# about 6 s). _bearing takes and returns scalars: called with the state arrays, its 16 calls
# a step cost numba's reference counting of each array (the kernel took 1.27 times as long
# on an AMD EPYC; on the Intel Xeon of D18 it did not show). D18, D19.
@njit(cache=True)
def _mesh(
    q: np.ndarray, v: np.ndarray, phi1: float, c1: float, s1: float, c2: float, s2: float,
    wr1: float, wr2: float, dtau: float, se: float, ce: float, p: np.ndarray,
) -> tuple[float, float, float, float, float, float]:  # fmt: skip
    """Mesh force F_m (N, :func:`mesh_force` with the stiffness of :func:`mesh_stiffness`),
    deflection delta (m, eq 3), d(delta)/d(theta1), d(delta)/d(theta2) (m), the stiffness
    (N/m) and the contact state; phi1 = w1 tau + theta1, c1, s1, c2, s2: cos/sin of phi1,
    phi2; wr1, wr2: reference speeds w1 tau', w2 tau' (rad/s); se, ce: sin/cos of the
    transmission-error phase w_e tau + phi_e (:func:`clock`)."""
    rho1, rho2 = p[P_RHO1], p[P_RHO2]
    rb1, rb2 = p[P_RB1], p[P_RB2]
    e = p[P_EM] + p[P_ER] * se  # static transmission error (eq 5)
    de = p[P_ER] * p[P_WE] * dtau * ce
    d_th1 = rb1 - rho1 * c1
    d_th2 = -rb2 - rho2 * c2
    delta = q[I_Y1] - q[I_Y2] + rb1 * q[I_TH1] - rb2 * q[I_TH2] - rho1 * s1 - rho2 * s2 - e
    ddelta = v[I_Y1] - v[I_Y2] + d_th1 * v[I_TH1] + d_th2 * v[I_TH2]
    ddelta += -rho1 * c1 * wr1 - rho2 * c2 * wr2 - de
    k = mesh_stiffness(phi1, p)
    fm, contact = mesh_force(delta, ddelta, k, p[P_CM], p[P_BL])
    return fm, delta, d_th1, d_th2, k, contact


@njit(cache=True)
def rhs(t: float, s: np.ndarray, p: np.ndarray, out: np.ndarray) -> None:
    """ds/dt of the 32-state system at time t (s); writes into ``out``."""
    rhs_clocked(s, p, clock(t, p), out)


@njit(cache=True, inline="always")
def rhs_clocked(
    s: np.ndarray, p: np.ndarray,
    ck: tuple[float, float, float, float, float, float, float, float, float], out: np.ndarray,
) -> None:  # fmt: skip
    """ds/dt of the 32-state system at the time whose :func:`clock` is ``ck``."""
    tau, dtau, ddtau, cc1, sc1, cc2, sc2, se, ce = ck
    q = s[:NDOF]
    v = s[NDOF:]
    for i in range(NDOF):
        out[i] = v[i]
    acc = out[NDOF:]

    w1 = p[P_W1]
    w2 = p[P_W2]
    wr1 = w1 * dtau  # reference speeds (rad/s): w1, w2 at constant speed
    wr2 = w2 * dtau
    # gear angles (eq 1) and eccentric offsets (eq 2)
    phi1 = w1 * tau + q[I_TH1]
    phi2 = w2 * tau + q[I_TH2]
    c1 = math.cos(phi1)
    s1 = math.sin(phi1)
    c2 = math.cos(phi2)
    s2 = math.sin(phi2)
    om1 = wr1 + v[I_TH1]
    om2 = wr2 + v[I_TH2]
    rho1 = p[P_RHO1]
    rho2 = p[P_RHO2]
    m1 = p[P_M1]
    m2 = p[P_M2]
    g = p[P_G]

    # mesh (eq 3-5)
    fm, _, d_th1, d_th2, _, _ = _mesh(q, v, phi1, c1, s1, c2, s2, wr1, wr2, dtau, se, ce, p)

    # shafts: bending relative to the bearing chord, torsion to driver / load
    a1 = p[P_A1]
    b1 = p[P_B1]
    a2 = p[P_A2]
    b2 = p[P_B2]
    ex1 = q[I_X1] - a1 * q[I_XB1] - b1 * q[I_XB2]
    ey1 = q[I_Y1] - a1 * q[I_YB1] - b1 * q[I_YB2]
    ex2 = q[I_X2] - a2 * q[I_XB3] - b2 * q[I_XB4]
    ey2 = q[I_Y2] - a2 * q[I_YB3] - b2 * q[I_YB4]
    dex1 = v[I_X1] - a1 * v[I_XB1] - b1 * v[I_XB2]
    dey1 = v[I_Y1] - a1 * v[I_YB1] - b1 * v[I_YB2]
    dex2 = v[I_X2] - a2 * v[I_XB3] - b2 * v[I_XB4]
    dey2 = v[I_Y2] - a2 * v[I_YB3] - b2 * v[I_YB4]
    fsx1 = p[P_KS1] * ex1 + p[P_CS1] * dex1  # elastic force of shaft I on gear 1 is -fsx1
    fsy1 = p[P_KS1] * ey1 + p[P_CS1] * dey1
    fsx2 = p[P_KS2] * ex2 + p[P_CS2] * dex2
    fsy2 = p[P_KS2] * ey2 + p[P_CS2] * dey2
    tq1 = p[P_KT1] * (q[I_THD] - q[I_TH1]) + p[P_CT1] * (v[I_THD] - v[I_TH1])
    tq2 = p[P_KT2] * (q[I_TH2] - q[I_THL]) + p[P_CT2] * (v[I_TH2] - v[I_THL])

    # accelerations of the reference rotation (rad/s^2; zero at constant speed): each angle
    # loses its own, the inertial torque of the accelerating reference (docs/model.md)
    al1 = w1 * ddtau
    al2 = w2 * ddtau

    # torsion of driver (torque of the driver model, feed-forward Jr al1) and load
    td = p[P_TD] + p[P_JR] * al1 - p[P_KP] * v[I_THD] - p[P_KI] * q[I_THD]
    acc[I_THD] = (td - tq1) / p[P_JD] - al1
    acc[I_THL] = (tq2 - p[P_TL]) / p[P_JL] - al2

    # gear 1: generalised forces, then the coupled 3x3 mass block solved in closed form.
    # d(G1)/d(phi1) = (ga, gb) = (-rho1 sin, -rho1 cos); centripetal m rho om^2 along the offset
    ga = -rho1 * s1
    gb = -rho1 * c1
    fx = -fsx1 + m1 * rho1 * c1 * om1 * om1
    fy = -fsy1 - fm - m1 * g - m1 * rho1 * s1 * om1 * om1
    ft = tq1 - fm * d_th1 + m1 * g * rho1 * c1
    tdd = (ft - ga * fx - gb * fy) / p[P_J1]
    acc[I_TH1] = tdd - al1
    acc[I_X1] = fx / m1 - ga * tdd
    acc[I_Y1] = fy / m1 - gb * tdd

    # gear 2: d(G2)/d(phi2) = (-rho2 sin, rho2 cos)
    ga = -rho2 * s2
    gb = rho2 * c2
    fx = -fsx2 + m2 * rho2 * c2 * om2 * om2
    fy = -fsy2 + fm - m2 * g + m2 * rho2 * s2 * om2 * om2
    ft = -tq2 - fm * d_th2 - m2 * g * rho2 * c2
    tdd = (ft - ga * fx - gb * fy) / p[P_J2]
    acc[I_TH2] = tdd - al2
    acc[I_X2] = fx / m2 - ga * tdd
    acc[I_Y2] = fy / m2 - gb * tdd

    # bearings: shaft reaction + ball forces + damping to the fixed outer ring + gravity;
    # the two bearings of a shaft share the cage angle w_cage tau
    mb1, cb1, mb2, cb2 = p[P_MB1], p[P_CB1], p[P_MB2], p[P_CB2]
    nb1, kb1, gam1 = int(p[P_NB1]), p[P_KB1], p[P_GAM1]
    nb2, kb2, gam2 = int(p[P_NB2]), p[P_KB2], p[P_GAM2]
    acc[I_XB1], acc[I_YB1] = _bearing(q[I_XB1], q[I_YB1], v[I_XB1], v[I_YB1], a1 * fsx1,
                                      a1 * fsy1, cc1, sc1, mb1, cb1, nb1, kb1, gam1, g)
    acc[I_XB2], acc[I_YB2] = _bearing(q[I_XB2], q[I_YB2], v[I_XB2], v[I_YB2], b1 * fsx1,
                                      b1 * fsy1, cc1, sc1, mb1, cb1, nb1, kb1, gam1, g)
    acc[I_XB3], acc[I_YB3] = _bearing(q[I_XB3], q[I_YB3], v[I_XB3], v[I_YB3], a2 * fsx2,
                                      a2 * fsy2, cc2, sc2, mb2, cb2, nb2, kb2, gam2, g)
    acc[I_XB4], acc[I_YB4] = _bearing(q[I_XB4], q[I_YB4], v[I_XB4], v[I_YB4], b2 * fsx2,
                                      b2 * fsy2, cc2, sc2, mb2, cb2, nb2, kb2, gam2, g)


@njit(cache=True)  # not inlined by numba: see _mesh
def _bearing(
    xb: float, yb: float, vx: float, vy: float, shaft_x: float, shaft_y: float, c0: float,
    s0: float, mb: float, cb: float, nb: int, kb: float, gamma0: float, g: float,
) -> tuple[float, float]:  # fmt: skip
    """Acceleration (m/s^2) of a bearing at (xb, yb) (m) moving at (vx, vy) (m/s): shaft
    force (N), ball forces (:func:`bearing_force`), damping cb to ground, gravity."""
    bx, by = bearing_force(xb, yb, c0, s0, nb, kb, gamma0)
    return (shaft_x + bx - cb * vx) / mb, (shaft_y + by - cb * vy) / mb - g


@njit(cache=True, nogil=True)
def rk4_steps(
    s: np.ndarray, i0: int, n_steps: int, dt: float, p: np.ndarray, q_ref: np.ndarray,
    u: np.ndarray, w: np.ndarray, inv_limit: np.ndarray, save_every: int, out: np.ndarray,
) -> int:  # fmt: skip
    """Advance ``s`` in place by ``n_steps`` classical RK4 steps from t = i0 dt (k4 of
    step i at t = (i0 + i + 1) dt, the time of the next step's k1).

    Stores the state after every ``save_every``-th step in consecutive rows of ``out``
    (pass ``save_every = 0`` to store nothing). After each step the deviation

        d = q - q_ref - c u,   c = w . (q - q_ref)

    (q_ref the static equilibrium, u the rigid-body mode and w its projection, w . u = 1;
    w = 0 checks the whole deviation) is compared coordinate by coordinate with the limit:
    the step fails if |d_j| inv_limit_j > 1 or is not finite (m or rad; inv_limit_j in 1/m
    or 1/rad). Returns -1, or the index of the first failing step.
    """
    k1 = np.empty(NSTATE)
    k2 = np.empty(NSTATE)
    k3 = np.empty(NSTATE)
    k4 = np.empty(NSTATE)
    tmp = np.empty(NSTATE)
    h2 = 0.5 * dt
    h6 = dt / 6.0
    row = 0
    ck0 = clock(i0 * dt, p)
    for i in range(n_steps):
        t = (i0 + i) * dt
        ckh = clock(t + h2, p)  # the midpoint's time terms serve k2 and k3,
        ck1 = clock((i0 + i + 1) * dt, p)  # the end's serve k4 and the next step's k1
        rhs_clocked(s, p, ck0, k1)
        for j in range(NSTATE):
            tmp[j] = s[j] + h2 * k1[j]
        rhs_clocked(tmp, p, ckh, k2)
        for j in range(NSTATE):
            tmp[j] = s[j] + h2 * k2[j]
        rhs_clocked(tmp, p, ckh, k3)
        for j in range(NSTATE):
            tmp[j] = s[j] + dt * k3[j]
        rhs_clocked(tmp, p, ck1, k4)
        ck0 = ck1
        for j in range(NSTATE):
            s[j] += h6 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j])
        if deviation_exceeded(s, q_ref, u, w, inv_limit):
            return i0 + i + 1
        if save_every > 0 and (i + 1) % save_every == 0:
            for j in range(NSTATE):
                out[row, j] = s[j]
            row += 1
    return -1


@njit(cache=True, inline="always")
def deviation_exceeded(
    s: np.ndarray, q_ref: np.ndarray, u: np.ndarray, w: np.ndarray, inv_limit: np.ndarray
) -> bool:
    """True if a coordinate of ``s`` deviates from ``q_ref`` (rigid-body part c u removed,
    c = w . (q - q_ref)) by more than its limit 1/inv_limit_j, or is not finite."""
    c = 0.0
    for j in range(NDOF):
        c += w[j] * (s[j] - q_ref[j])
    bad = False
    for j in range(NDOF):
        if not abs((s[j] - q_ref[j] - c * u[j]) * inv_limit[j]) <= 1.0:
            bad = True
    return bad


@njit(cache=True, nogil=True)
def forces(times: np.ndarray, states: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Mesh force F_m (N), ball forces on the four inner rings (N), mesh deflection (m),
    mesh stiffness (N/m) and contact state (1 drive side, 0 separated, -1 back side).

    ``states`` has one row per time; returns an array (len(times), NFORCE) in the order of
    ``FORCE_NAMES``.
    """
    n = times.shape[0]
    res = np.empty((n, NFORCE))
    for k in range(n):
        t = times[k]
        q = states[k, :NDOF]
        v = states[k, NDOF:]
        tau, dtau, _, cc1, sc1, cc2, sc2, se, ce = clock(t, p)
        phi1 = p[P_W1] * tau + q[I_TH1]
        phi2 = p[P_W2] * tau + q[I_TH2]
        fm, delta, _, _, km_t, contact = _mesh(q, v, phi1, math.cos(phi1), math.sin(phi1),
                                               math.cos(phi2), math.sin(phi2),
                                               p[P_W1] * dtau, p[P_W2] * dtau, dtau, se, ce,
                                               p)  # fmt: skip
        res[k, 0] = fm
        res[k, 9] = delta
        res[k, 10] = km_t
        res[k, 11] = contact
        for ib in range(4):
            off = 0 if ib < 2 else _SET2
            c0, s0 = (cc1, sc1) if ib < 2 else (cc2, sc2)
            fx, fy = bearing_force(q[I_XB1 + 2 * ib], q[I_YB1 + 2 * ib], c0, s0,
                                   int(p[P_NB1 + off]), p[P_KB1 + off],
                                   p[P_GAM1 + off])  # fmt: skip
            res[k, 1 + 2 * ib] = fx
            res[k, 2 + 2 * ib] = fy
    return res
