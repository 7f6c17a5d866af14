"""Time integration: fixed-step RK4 (compiled) and adaptive DOP853 (scipy), same grid.

Both return the states on the storage grid t_k = k dt save_every restricted to the kept
window [t_keep, t_end) (half-open, so an FFT of N samples has resolution 1/(t_end - t_keep)).
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import kernel as K
from .grid import Grid


class DivergenceError(RuntimeError):
    """The solution left the physical range: a coordinate became non-finite or deviated
    from the static equilibrium by more than its divergence limit (see :class:`Guard`)."""

    def __init__(self, t: float, coordinate: str, deviation: float, limit: float,
                 unit: str, setting: str, rigid_removed: bool = True,
                 reference: str = "the static equilibrium") -> None:  # fmt: skip
        if math.isfinite(deviation):
            note = " (rigid-body rotation of the free torsional chain not counted)"
            what = (f"{coordinate} deviates from {reference} by {deviation:.4g} "
                    f"{unit}, beyond its limit {limit:.4g} {unit}"
                    f"{note if rigid_removed else ''}; {setting} sets the limit")  # fmt: skip
        else:
            what = f"{coordinate} became non-finite"
        super().__init__(f"the run diverged at t = {t:.6g} s: {what}")
        self.t = t
        self.coordinate = coordinate
        self.deviation = deviation
        self.limit = limit


@dataclass(frozen=True)
class Guard:
    """What counts as divergence: coordinate j of the deviation

        d = q - q_ref - c u,   c = w . (q - q_ref)

    exceeding ``limit[j]`` (m or rad), or any coordinate non-finite. q_ref is the static
    equilibrium, u the torsional rigid-body mode and w its inertia projector (w . u = 1),
    so a free rigid-body rotation (not a vibration) never counts; u = w = 0 checks the
    whole deviation. ``setting`` names what changes the limit (for the message).
    """

    q_ref: np.ndarray
    u: np.ndarray
    w: np.ndarray
    limit: np.ndarray
    setting: str
    reference: str = "the static equilibrium"  # what q_ref is (for the message)

    @classmethod
    def absolute(cls, limit: float) -> Guard:
        """|q_j| > limit (m or rad) for every coordinate: no reference, no projection."""
        z = np.zeros(K.NDOF)
        return cls(q_ref=z, u=z, w=z, limit=np.full(K.NDOF, float(limit)),
                   setting=f"the absolute limit {limit:g} passed to the integrator",
                   reference="zero")  # fmt: skip

    @classmethod
    def around_equilibrium(cls, q_eq: np.ndarray, p: np.ndarray, factor: float,
                           setting: str = "solver.divergence_factor") -> Guard:  # fmt: skip
        """Deviation from the static equilibrium q_eq beyond ``factor`` times the static
        scale of each coordinate (``equilibrium.coordinate_scales``). The rigid-body
        rotation is taken out with the constant-torque driver (it is free there); with
        speed control the controller grounds it, so it is part of what is checked."""
        from .equilibrium import coordinate_scales, speed_controlled, static_parameters
        from .inertia import rigid_body_projection

        if speed_controlled(p):
            u = w = np.zeros(K.NDOF)
        else:
            u, w = rigid_body_projection(static_parameters(p))
        return cls(q_ref=np.array(q_eq, dtype=float), u=u, w=w,
                   limit=factor * coordinate_scales(q_eq, p),
                   setting=f"{setting} = {factor:g} (times the static scale)")  # fmt: skip

    @property
    def inv_limit(self) -> np.ndarray:
        return 1.0 / self.limit

    def deviation(self, s: np.ndarray) -> np.ndarray:
        """d (16,) of a state (or configuration) s (m, rad)."""
        dq = np.asarray(s[: K.NDOF], dtype=float) - self.q_ref
        return dq - (self.w @ dq) * self.u

    def exceeded(self, s: np.ndarray) -> bool:
        d = self.deviation(s)
        return not bool(np.all(np.abs(d) <= self.limit))

    def error(self, t: float, s: np.ndarray) -> DivergenceError:
        """The error for a state that failed: the non-finite or the worst coordinate."""
        d = self.deviation(s)
        ratio = np.where(np.isfinite(d), np.abs(d) / self.limit, np.inf)
        if not np.all(np.isfinite(s[: K.NDOF])):
            # a coordinate that is itself non-finite (the rigid-body projection spreads a
            # NaN of one to the deviation of every other)
            ratio = np.where(np.isfinite(s[: K.NDOF]), 0.0, np.inf)
        j = int(np.argmax(ratio))
        name = K.COORDS[j]
        unit = "rad" if name.startswith("theta") else "m"
        dev = float(d[j]) if np.isfinite(ratio[j]) else math.inf
        return DivergenceError(t, name, dev, float(self.limit[j]), unit, self.setting,
                               rigid_removed=bool(np.any(self.w)),
                               reference=self.reference)  # fmt: skip


def as_guard(guard: Guard | float) -> Guard:
    """A :class:`Guard`; a number is an absolute limit (m or rad), :meth:`Guard.absolute`."""
    return guard if isinstance(guard, Guard) else Guard.absolute(guard)


def rk4(
    s0: np.ndarray,
    p: np.ndarray,
    grid: Grid,
    guard: Guard | float,
    progress: bool | None = None,
    chunks: int = 50,
) -> tuple[np.ndarray, np.ndarray]:
    """Classical RK4 from t = 0 with the compiled kernel; returns (times, states).

    The integration runs in ``chunks`` calls of the compiled loop so that a progress bar
    can advance between them (``progress=None``: on when stderr is a terminal). Every step
    is checked against ``guard`` (a number: an absolute limit in m or rad) inside the
    compiled loop; raises :class:`DivergenceError` with the time of blow-up.
    """
    guard = as_guard(guard)
    s = np.array(s0, dtype=np.float64)
    times = grid.times
    out = np.empty((times.size, K.NSTATE))
    k = grid.save_every
    # steps to take: the transient up to the first stored sample (nothing stored), then
    # whole storage intervals; the last stored sample is at t_end - dt k (half-open window)
    n_stored_steps = max(times.size - 1, 0) * k
    total = grid.first_saved + n_stored_steps
    piece = max(k, (total // chunks) // k * k)
    show = sys.stderr.isatty() if progress is None else progress
    bar = None
    if show:
        from tqdm import tqdm

        bar = tqdm(total=total * grid.dt, desc="RK4", leave=False,
                   bar_format="{desc}: {percentage:3.0f}%|{bar}| t = {n:.3f}/{total:.3f} s "
                   "[{elapsed}<{remaining}]")  # fmt: skip
    try:
        i = 0
        while i < grid.first_saved:
            n = min(piece, grid.first_saved - i)
            _advance(s, i, n, grid.dt, p, guard, 0, _NO_STORE)
            i += n
            if bar is not None:
                bar.update(n * grid.dt)
        if times.size:
            out[0] = s
        row = 1
        while i < total:
            n = min(piece, total - i)
            _advance(s, i, n, grid.dt, p, guard, k, out[row : row + n // k])
            row += n // k
            i += n
            if bar is not None:
                bar.update(n * grid.dt)
    finally:
        if bar is not None:
            bar.close()
    return times, out


_NO_STORE = np.empty((0, K.NSTATE))


def _advance(s: np.ndarray, i0: int, n: int, dt: float, p: np.ndarray, guard: Guard,
             save_every: int, out: np.ndarray) -> None:  # fmt: skip
    bad = K.rk4_steps(s, i0, n, dt, p, guard.q_ref, guard.u, guard.w, guard.inv_limit,
                      save_every, out)  # fmt: skip
    if bad >= 0:
        raise guard.error(bad * dt, s)


def dop853(
    s0: np.ndarray,
    p: np.ndarray,
    grid: Grid,
    guard: Guard | float,
    rtol: float,
    atol: float,
    fun: Callable[[float, np.ndarray], np.ndarray] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """scipy ``solve_ivp`` DOP853 from t = 0, sampled on the same grid as RK4.

    ``fun`` defaults to the compiled right-hand side; pass e.g.
    ``lambda t, s: reference.rhs(t, s, p)`` for the plain numpy one (``tests/reference``).
    ``guard`` as for :func:`rk4`, checked by a terminal event.
    """
    guard = as_guard(guard)
    from scipy.integrate import solve_ivp

    if fun is None:
        buf = np.empty(K.NSTATE)

        def fun(t: float, s: np.ndarray) -> np.ndarray:
            K.rhs(t, s, p, buf)
            return buf.copy()

    inv = guard.inv_limit

    def blow_up(t: float, s: np.ndarray) -> float:
        r = np.abs(guard.deviation(s)) * inv
        return 1.0 - (r.max() if np.all(np.isfinite(r)) else np.inf)

    blow_up.terminal = True  # type: ignore[attr-defined]
    times = grid.times
    t_end = grid.n_steps * grid.dt
    sol = solve_ivp(fun, (0.0, t_end), np.asarray(s0, float), method="DOP853", t_eval=times,
                    rtol=rtol, atol=atol, first_step=grid.dt, events=blow_up)  # fmt: skip
    if sol.status == 1 or (sol.y.size and not np.all(np.isfinite(sol.y))):
        hit = sol.t_events is not None and sol.t_events[0].size > 0
        t_bad = float(sol.t_events[0][0]) if hit else float(sol.t[-1])
        state = sol.y_events[0][0] if hit else sol.y[:, -1]
        raise guard.error(t_bad, state)
    if sol.status != 0:
        raise RuntimeError(f"DOP853 failed: {sol.message}")
    return times, sol.y.T.copy()
