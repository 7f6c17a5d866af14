"""Up and down parameter sweeps by natural continuation: each point starts from the previous
point's final state, so a sweep stays on the branch it is on until that branch ends, and the
response jumps there. Run up and then down, a multi-valued response shows as hysteresis.

The sweep (:func:`up_down`), the amplitude measure and the jump detection (:func:`jumps`) do
not know the model: a *stepper* maps (parameter value, start state or None) to a
:class:`Step`. :class:`GearStepper` wraps :func:`gearpipe.simulate.run`; :class:`DuffingStepper`
integrates x'' + 2 zeta x' + x + alpha x^3 = F cos(Omega t), whose jump frequencies
:func:`duffing_jumps` gives from the harmonic balance in closed form (the test of this route).

Phase continuity: a point runs a whole number of periods of its forcing (the gear model: of
the common period of every excitation, 36 revolutions of the driven gear in the paper's
model, since f3 = 56/9 f1 there), so the forcing's phase at the handover is the one at
t = 0 that the next point starts with.
"""

from __future__ import annotations

import copy
import itertools
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from numba import njit


@dataclass(frozen=True)
class Step:
    """One point of a sweep: its final state (to start the next point from) and its response
    amplitudes, peak-to-peak over the measuring window (units of each coordinate)."""

    value: float
    final_state: np.ndarray
    amplitude: dict[str, float]
    info: dict[str, float] = field(default_factory=dict)


Stepper = Callable[[float, "np.ndarray | None"], Step]


def sweep(stepper: Stepper, values: Sequence[float], state: np.ndarray | None = None
          ) -> list[Step]:  # fmt: skip
    """Natural continuation along ``values``: point i starts from point i-1's final state
    (the first from ``state``; None: the stepper's own start)."""
    out: list[Step] = []
    for v in values:
        step = stepper(float(v), state)
        out.append(step)
        state = step.final_state
    return out


def up_down(stepper: Stepper, values: Sequence[float]) -> tuple[list[Step], list[Step]]:
    """The sweep up ``values`` (sorted increasing) from the stepper's own start, then back
    down from the last state of the way up. Returns (up, down), down in decreasing order."""
    v = np.sort(np.asarray(values, dtype=float))
    if v.size < 3 or np.any(np.diff(v) <= 0):
        raise ValueError("continuation values: need at least 3 distinct values")
    up = sweep(stepper, v)
    down = sweep(stepper, v[::-1], up[-1].final_state)
    return up, down


@dataclass(frozen=True)
class Jumps:
    """Multi-valued intervals and jumps of an up/down sweep of one amplitude.

    ``intervals``: (low, high) parameter values where the two directions differ by more than
    ``tol`` times the response range; ``up``/``down``: parameter values of the jumps (the
    midpoint of the step where the branch ends, so within half a step of the true one) with
    the amplitudes before and after."""

    intervals: list[tuple[float, float]]
    up: list[tuple[float, float, float]]
    down: list[tuple[float, float, float]]
    isolated: list[float] = field(default_factory=list)


def jumps(values: np.ndarray, a_up: np.ndarray, a_down: np.ndarray, tol: float,
          min_points: int = 1) -> Jumps:  # fmt: skip
    """The hysteresis of amplitudes ``a_up`` and ``a_down``, both on increasing ``values``.

    A point is multi-valued when |a_up - a_down| > tol (max - min of both); each contiguous
    run of at least ``min_points`` of them is an interval [v_i0, v_i1] (shorter runs are
    isolated differences, e.g. of a motion that is not periodic, listed in ``isolated``, not
    hysteresis). The upward sweep leaves an interval by a jump between
    v_i1 and v_i1+1, the downward one between v_i0 and v_i0-1 (where the interval touches an
    end of the sweep, there is no jump on that side: the branch was not seen to end).
    """
    v, up, dn = (np.asarray(a, dtype=float) for a in (values, a_up, a_down))
    span = max(np.nanmax(up), np.nanmax(dn)) - min(np.nanmin(up), np.nanmin(dn))
    multi = np.abs(up - dn) > tol * span
    intervals, j_up, j_dn, isolated = [], [], [], []
    i = 0
    while i < v.size:
        if not multi[i]:
            i += 1
            continue
        i0 = i
        while i + 1 < v.size and multi[i + 1]:
            i += 1
        i1 = i
        if i1 - i0 + 1 < min_points:
            isolated.extend(float(x) for x in v[i0 : i1 + 1])
            i += 1
            continue
        intervals.append((float(v[i0]), float(v[i1])))
        if i1 + 1 < v.size:
            j_up.append((0.5 * (v[i1] + v[i1 + 1]), float(up[i1]), float(up[i1 + 1])))
        if i0 > 0:
            j_dn.append((0.5 * (v[i0] + v[i0 - 1]), float(dn[i0]), float(dn[i0 - 1])))
        i += 1
    return Jumps(intervals, [tuple(map(float, j)) for j in j_up],
                 [tuple(map(float, j)) for j in j_dn], isolated)  # fmt: skip


# --- the Duffing oscillator: the test case with a closed form -------------------------------


def duffing_jumps(zeta: float, alpha: float, force: float) -> tuple[float, float] | None:
    """Jump frequencies (Omega_down, Omega_up) of x'' + 2 zeta x' + x + alpha x^3 = F cos(Omega t)
    by first-order harmonic balance, x = A cos(Omega t - phi):

        A^2 [(1 - Omega^2 + 3/4 alpha A^2)^2 + (2 zeta Omega)^2] = F^2,

    a cubic in z = A^2 whose three real roots (two stable branches) exist between the
    frequencies where its discriminant, a polynomial in s = Omega^2, vanishes. Upward sweeps
    jump at the larger one (hardening, alpha > 0), downward sweeps at the smaller one.
    None when the response is single-valued at every frequency."""
    P = np.polynomial.Polynomial
    k = 0.75 * alpha
    a = P([k * k])
    b = P([2 * k, -2 * k])  # 2 k (1 - s)
    c = P([1.0, -2.0, 1.0]) + P([0.0, 4 * zeta**2])  # (1 - s)^2 + 4 zeta^2 s
    d = P([-(force**2)])
    disc = 18 * a * b * c * d - 4 * b**3 * d + b**2 * c**2 - 4 * a * c**3 - 27 * a**2 * d**2
    roots = disc.roots()
    s = np.sort(roots[(np.abs(roots.imag) < 1e-12) & (roots.real > 0)].real)
    if s.size < 2:
        return None
    w = np.sqrt(s)
    # the interval where the discriminant is positive (three real roots)
    inside = [(lo, hi) for lo, hi in itertools.pairwise(w) if disc(((lo + hi) / 2) ** 2) > 0]
    if not inside:
        return None
    lo, hi = max(inside, key=lambda p: p[1] - p[0])
    return float(lo), float(hi)


@njit(cache=True)
def _duffing_rk4(s: np.ndarray, omega: float, zeta: float, alpha: float, force: float,
                 n_steps: int, dt: float, out: np.ndarray, first: int) -> None:  # fmt: skip
    """Classical RK4 of the Duffing oscillator from t = 0, in place on ``s`` (x, x');
    x stored in ``out`` from step ``first`` on."""
    x, v = s[0], s[1]
    for i in range(n_steps):
        t = i * dt
        k1x, k1v = v, force * math.cos(omega * t) - 2 * zeta * v - x - alpha * x**3
        x2, v2 = x + 0.5 * dt * k1x, v + 0.5 * dt * k1v
        k2x = v2
        k2v = force * math.cos(omega * (t + 0.5 * dt)) - 2 * zeta * v2 - x2 - alpha * x2**3
        x3, v3 = x + 0.5 * dt * k2x, v + 0.5 * dt * k2v
        k3x = v3
        k3v = force * math.cos(omega * (t + 0.5 * dt)) - 2 * zeta * v3 - x3 - alpha * x3**3
        x4, v4 = x + dt * k3x, v + dt * k3v
        k4x, k4v = v4, force * math.cos(omega * (t + dt)) - 2 * zeta * v4 - x4 - alpha * x4**3
        x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if i + 1 >= first:
            out[i + 1 - first] = x
    s[0], s[1] = x, v


@dataclass(frozen=True)
class DuffingStepper:
    """x'' + 2 zeta x' + x + alpha x^3 = F cos(Omega t) (nondimensional: time in 1/omega_0),
    integrated by RK4 (``steps`` per forcing period) over ``periods`` forcing periods from
    the given state (None: rest); the amplitude is the peak-to-peak of x over the last
    ``measure`` periods."""

    zeta: float
    alpha: float
    force: float
    periods: int = 80
    measure: int = 5
    steps: int = 128

    def __call__(self, omega: float, state: np.ndarray | None) -> Step:
        s = np.zeros(2) if state is None else np.array(state, dtype=float)
        n = self.periods * self.steps
        first = (self.periods - self.measure) * self.steps
        x = np.empty(n - first + 1)
        _duffing_rk4(s, omega, self.zeta, self.alpha, self.force, n,
                     2 * math.pi / omega / self.steps, x, first)  # fmt: skip
        return Step(omega, s, {"x": float(x.max() - x.min())})


# --- the gear model -------------------------------------------------------------------------


def forcing_period(f1: float, others: Sequence[float], max_denominator: int = 1000) -> float:
    """The common period (s) of excitations at frequencies ``others`` (Hz) that are rational
    multiples of f1 (each ratio to f1 as a fraction with denominator <= max_denominator):
    q / f1, q the least common denominator. ValueError if a ratio is not close to one."""
    q = 1
    for f in others:
        r = Fraction(float(f) / float(f1)).limit_denominator(max_denominator)
        if not math.isclose(float(r), f / f1, rel_tol=1e-9):
            raise ValueError(f"excitation at {f} Hz: not a rational multiple of f1 = {f1} Hz")
        q = q * r.denominator // math.gcd(q, r.denominator)
    return q / float(f1)


def _set(config: dict[str, Any], key: str, value: Any) -> None:
    node = config
    *path, last = key.split(".")
    for k in path:
        node = node[k]
    if last not in node:
        raise ValueError(f"{key}: not a parameter of the configuration")
    node[last] = value


@dataclass
class GearStepper:
    """One point of the gear model: ``config`` (a resolved job configuration) with ``key``
    (e.g. ``model.n1``) set to the value, run for ``periods`` common forcing periods
    (:func:`forcing_period`) from the given state (None: the static equilibrium), the
    amplitudes (peak-to-peak) of ``names`` over the last ``measure`` of them.

    The handed-over state has its torsional rigid-body component (position and rate)
    removed: under constant torque the rigid chain decelerates slowly (docs/model.md), and a
    long sweep would otherwise carry that drift from point to point."""

    config: Mapping[str, Any]
    key: str = "model.n1"
    periods: int = 2
    measure: int = 1
    names: Sequence[str] = ("x1", "y1", "y2", "xb1", "yb1", "xb3", "yb3")
    overrides: Mapping[str, Any] = field(default_factory=dict)

    def __call__(self, value: float, state: np.ndarray | None) -> Step:
        from . import kernel as K
        from . import simulate
        from .equilibrium import static_parameters
        from .inertia import rigid_body_projection
        from .params import derive, pack

        cfg = copy.deepcopy(dict(self.config))
        _set(cfg, self.key, value)
        for k, v in self.overrides.items():
            _set(cfg, k, v)
        d = derive(cfg["model"])
        T = forcing_period(d.f1, [d.f2, d.f3, d.f4, d.fm])
        h = cfg["solver"]["dt"] * cfg["solver"]["save_every"]
        n_end = round(self.periods * T / h)  # the last stored sample, at n_end h ~ periods T
        n_keep = round((self.periods - self.measure) * T / h)
        cfg["solver"]["t_end"] = (n_end + 1) * h
        cfg["solver"]["t_keep"] = n_keep * h
        cfg["solver"]["progress"] = False
        ds = simulate.run(cfg, initial_state=state)
        s = np.stack([ds[n].values[-1] for n in K.COORDS]
                     + [ds[f"{n}_dot"].values[-1] for n in K.COORDS])  # fmt: skip
        q0 = np.array([float(ds[f"{n}_static"]) for n in K.COORDS])
        u, w = rigid_body_projection(static_parameters(pack(cfg["model"])))
        if float(d.ki) == 0.0:  # constant torque: the rigid-body mode is free
            s[: K.NDOF] -= (w @ (s[: K.NDOF] - q0)) * u
            s[K.NDOF :] -= (w @ s[K.NDOF :]) * u
        amp = {n: float(np.ptp(ds[n].values)) for n in self.names}
        info = {"forcing_period_s": T, "t_end_s": float(cfg["solver"]["t_end"])}
        return Step(value, s, amp, info)


def dataset(values: np.ndarray, up: Sequence[Step], down: Sequence[Step], axis: str,
            units: Mapping[str, str], tol: float, attrs: Mapping[str, Any],
            min_points: int = 1) -> xr.Dataset:  # fmt: skip
    """An up/down sweep as a Dataset: ``amplitude_<name>`` (dims direction, ``axis``), the
    multi-valued mask and, per amplitude, the jump values (attributes and variables)."""
    v = np.sort(np.asarray(values, dtype=float))
    dn = list(down)[::-1]
    names = list(up[0].amplitude)
    data: dict[str, Any] = {}
    for n in names:
        a = np.array([[s.amplitude[n] for s in up], [s.amplitude[n] for s in dn]])
        data[f"amplitude_{n}"] = (("direction", axis), a, {
            "units": units[n], "long_name": f"peak-to-peak of {n} over the measuring window"})
        j = jumps(v, a[0], a[1], tol, min_points)
        inside = np.zeros(v.size, bool)
        for lo, hi in j.intervals:
            inside |= (v >= lo) & (v <= hi)
        data[f"multivalued_{n}"] = ((axis,), inside, {
            "units": "1", "long_name": f"up and down sweeps differ in {n} by more than "
            f"{tol:g} of its range, over at least {min_points} consecutive points"})
        data[f"isolated_{n}"] = ((f"isolated_{n}",), np.array(j.isolated), {
            "units": attrs.get("axis_units", ""), "long_name": f"{axis} where up and down "
            f"differ in {n} at fewer than {min_points} consecutive points (not hysteresis)"})
        for side, js in (("up", j.up), ("down", j.down)):
            data[f"jump_{side}_{n}"] = ((f"jump_{side}_{n}",), np.array([x[0] for x in js]), {
                "units": attrs.get("axis_units", ""), "long_name": f"{axis} of the jumps of "
                f"{n} in the sweep {side} (midpoint of the step, +- half a step)"})  # fmt: skip
    coords = {axis: (axis, v, {"units": attrs.get("axis_units", ""), "long_name": axis}),
              "direction": ("direction", ["up", "down"], {"units": "1",
                            "long_name": "sweep direction (each point starts from the "
                            "previous point's final state)"})}  # fmt: skip
    out = xr.Dataset(data, coords=coords, attrs=dict(attrs))
    out.attrs["multivalued_tol"] = tol
    out.attrs["multivalued_min_points"] = min_points
    return out


# --- the pipeline's sweeps (conf/dynamics/continuation.yaml) --------------------------------


def spec() -> dict[str, Any]:
    """``conf/dynamics/continuation.yaml``."""
    import yaml

    from .config import CONF_DIR

    return yaml.safe_load((CONF_DIR / "dynamics" / "continuation.yaml").read_text())


def sweep_values(v: Mapping[str, Any]) -> np.ndarray:
    """``start``, ``start + step``, ... up to ``stop`` (included)."""
    start, stop, step = float(v["start"]), float(v["stop"]), float(v["step"])
    if not (step > 0 and stop > start):
        raise ValueError(f"continuation values {dict(v)!r}: need stop > start and step > 0")
    return start + step * np.arange(round((stop - start) / step) + 1)


def gear_sweep(name: str, overrides: Sequence[str] = ()) -> xr.Dataset:
    """Run the up/down sweep ``name`` of ``conf/dynamics/continuation.yaml``."""
    import yaml

    from . import __version__, experiments

    s = spec()
    if name not in s["sweeps"]:
        raise ValueError(f"continuation sweep {name!r}: not in conf/dynamics/continuation.yaml")
    sw = s["sweeps"][name]
    point = experiments.points(sw["experiment"], [*overrides, *sw.get("overrides", [])])[0]
    cfg = experiments.config(point)
    stepper = GearStepper(cfg, key=s["key"], periods=int(s["periods"]),
                          measure=int(s["measure"]), names=tuple(s["names"]))  # fmt: skip
    v = sweep_values(sw["values"])
    up, down = up_down(stepper, v)
    units = {n: "m" for n in s["names"]}
    axis = s["key"].split(".")[-1]
    attrs = {"axis_units": s["units"], "sweep": name,
             "definition": yaml.safe_dump({k: s[k] for k in s if k != "sweeps"} | {name: sw}),
             "overrides": yaml.safe_dump(list(overrides)), "gearpipe_version": __version__,
             "base_configuration": yaml.safe_dump(cfg, sort_keys=False),
             "gamma0_m": float(cfg["model"]["bearing1"]["gamma0"]),
             "backlash_m": float(cfg["model"]["mesh"].get("backlash", 0.0))}  # fmt: skip
    ds = dataset(v, up, down, axis, units, float(s["tol"]), attrs, int(s["min_points"]))
    ds["forcing_period"] = ((axis,), np.array([st.info["forcing_period_s"] for st in up]), {
        "units": "s", "long_name": "common period of the excitations (each point runs "
        f"{s['periods']} of them)"})  # fmt: skip
    for n in s["names"]:
        a = ds[f"amplitude_{n}"].values
        ds[f"amplitude_{n}"].attrs["max_relative_difference"] = float(
            np.max(np.abs(a[0] - a[1])) / (a.max() - a.min()))
    return ds


def sweep_file(name: str, overrides: Sequence[str], output: str | Path) -> None:
    """Rule ``continuation``: run sweep ``name`` and write its Dataset."""
    from . import dataset as D

    D.write(gear_sweep(name, overrides), output)
