"""Modes of the system linearised at the static equilibrium, over the bearings' cage angles.

The bearings' linearised stiffness changes as the balls roll: set I repeats itself after a
ball pass of its cage (2 pi/Nb1 of cage angle), set II after 2 pi/Nb2. Each natural
frequency is therefore a band. For every pair of cage angles (psi1, psi2) on a grid over one
ball pass of each set, the static problem (:mod:`gearpipe.equilibrium`: gravity, torques,
mean transmission error, balls at those angles) is solved again, the compiled equations are
linearised there (:func:`gearpipe.linear.linear_system`) and solved for the undamped modes
(natural frequency, shape of unit modal mass) and the damped ones (damped frequency and
damping ratio, state space). Modes are followed from one grid point to its neighbour by
their mass-weighted MAC (the grid is walked in a snake, each point next to the last), so a
mode keeps its number when two bands cross. The torsional rigid-body mode (free under
constant torque) is mode 0 with the frequency 0 exactly.

Each mode is named by what moves: the coordinate groups (a gear's lateral x or y, a shaft's
two bearings in x or y, one torsional inertia) that hold the largest shares of its energy,
half kinetic (M_ii phi_i^2 / phi^T M phi) and half strain (phi_i (K phi)_i / phi^T K phi),
taken until they hold ``name_energy_fraction`` of it.

    python -m gearpipe.modal --output results/modal/modes.nc      # base model, conf/dynamics

Settings: ``conf/dynamics/modal.yaml`` (section ``modes``). Equations: docs/model.md, "Modes
and Campbell diagram".
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
import yaml

from . import __version__
from . import kernel as K
from .config import CONF_DIR
from .equilibrium import speed_controlled, static_equilibrium
from .inertia import mass_matrix
from .linear import (
    CAGE_TIME,
    LinearSystem,
    at_cage_angles,
    damped_modes,
    elastic_modes,
    linear_system,
    rigid_residual,
)
from .params import ConfigError, pack, rigid_body_mode

SETTINGS = CONF_DIR / "dynamics" / "modal.yaml"

#: coordinate groups that name a mode: (label, coordinates, torsional)
GROUPS: tuple[tuple[str, tuple[str, ...], bool], ...] = (
    ("driving-gear lateral x", ("x1",), False),
    ("driving-gear lateral y", ("y1",), False),
    ("driven-gear lateral x", ("x2",), False),
    ("driven-gear lateral y", ("y2",), False),
    ("shaft-I bearings x", ("xb1", "xb2"), False),
    ("shaft-I bearings y", ("yb1", "yb2"), False),
    ("shaft-II bearings x", ("xb3", "xb4"), False),
    ("shaft-II bearings y", ("yb3", "yb4"), False),
    ("driver", ("theta_d",), True),
    ("driving gear", ("theta1",), True),
    ("driven gear", ("theta2",), True),
    ("load", ("theta_l",), True),
)
RIGID_NAME = "torsional rigid-body rotation"
COORDINATE_UNITS = tuple("rad" if n.startswith("theta") else "m" for n in K.COORDS)


@dataclass(frozen=True)
class ModeSettings:
    """``conf/dynamics/modal.yaml``, section ``modes``."""

    cage_angles: int  # grid points per bearing set over one ball pass of its cage
    name_energy_fraction: float  # energy share the naming groups must hold (0-1]
    name_max_parts: int  # at most this many groups in a name


def _positive_int(section: Mapping[str, Any], key: str, where: str, low: int = 1) -> int:
    value = section.get(key)
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise ConfigError(f"{where}.{key}={value!r}: must be an integer >= {low}")
    return value


def _number(section: Mapping[str, Any], key: str, where: str, low: float = 0.0,
            high: float = math.inf, open_low: bool = True) -> float:  # fmt: skip
    value = section.get(key)
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if ok:
        ok = (value > low if open_low else value >= low) and value <= high
    if not ok:
        bound = f"{'>' if open_low else '>='} {low:g}" + (f" and <= {high:g}" if high < math.inf
                                                          else "")  # fmt: skip
        raise ConfigError(f"{where}.{key}={value!r}: must be a finite number {bound}")
    return float(value)


def read_settings(path: str | Path = SETTINGS) -> dict[str, Any]:
    """The analysis settings file (YAML mapping with sections ``modes`` and ``campbell``)."""
    data = yaml.safe_load(Path(path).read_text())
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: must hold a mapping with sections modes and campbell")
    return data


def mode_settings(settings: Mapping[str, Any]) -> ModeSettings:
    """The ``modes`` section, checked: bad input stops with one line naming the key."""
    sec = settings.get("modes")
    if not isinstance(sec, Mapping):
        raise ConfigError("modes: missing section of the modal settings")
    return ModeSettings(
        cage_angles=_positive_int(sec, "cage_angles", "modes", low=2),
        name_energy_fraction=_number(sec, "name_energy_fraction", "modes", 0.0, 1.0),
        name_max_parts=_positive_int(sec, "name_max_parts", "modes"),
    )


# --- equilibrium and modes at one pair of cage angles --------------------------------------


def _accelerations(q: np.ndarray, p: np.ndarray, t: float) -> np.ndarray:
    s = np.concatenate([q, np.zeros(K.NDOF)])
    out = np.empty(K.NSTATE)
    K.rhs(t, s, p, out)
    return out[K.NDOF :]


def equilibrium_at(q0: np.ndarray, ps: np.ndarray, t: float = CAGE_TIME,
                   tol: float = 1e-9, max_iter: int = 50) -> np.ndarray:  # fmt: skip
    """Static equilibrium (m, rad) of the static parameters ``ps`` at time t (the cage
    angles of :func:`gearpipe.linear.at_cage_angles`), from the nearby configuration q0.

    Newton's chord method on the generalised forces M q'' = 0 with the stiffness of q0;
    under constant torque the rigid-body mode is pinned as in
    :func:`gearpipe.equilibrium.static_equilibrium` (u^T M q = 0). Converged when the
    largest residual force is below tol (gravity on the heaviest body + Td/rb1)."""
    M = mass_matrix(t, q0, ps)
    Kmat = linear_system(q0, ps, t).K
    grounded = speed_controlled(ps)
    w = M @ rigid_body_mode(ps)
    A = Kmat if grounded else np.vstack([Kmat, w[None, :]])
    typical = np.diag(M)[: K.I_THL].max() * ps[K.P_G] + abs(ps[K.P_TD]) / ps[K.P_RB1]
    q = q0.copy()
    for _ in range(max_iter):
        r = M @ _accelerations(q, ps, t)
        if np.abs(r).max() <= tol * typical:
            return q
        b = r if grounded else np.concatenate([r, [-(w @ q)]])
        q = q + np.linalg.lstsq(A, b, rcond=None)[0]
    raise RuntimeError(f"static equilibrium at t = {t} s not found (residual "
                       f"{np.abs(r).max():.3g} N after {max_iter} iterations)")  # fmt: skip


@dataclass(frozen=True)
class PointModes:
    """Modes at one pair of cage angles (shapes as columns, unit modal mass)."""

    q_eq: np.ndarray
    system: LinearSystem
    frequency: np.ndarray  # undamped natural frequency (Hz)
    shapes: np.ndarray
    damped_frequency: np.ndarray  # Hz
    damping_ratio: np.ndarray  # -


def point_modes(p: np.ndarray, cage1: float, cage2: float, q0: np.ndarray) -> PointModes:
    """Equilibrium and modes with the balls at the cage angles (cage1, cage2) (rad)."""
    ps = at_cage_angles(p, cage1, cage2)
    q = equilibrium_at(q0, ps)
    system = linear_system(q, ps, CAGE_TIME)
    rigid = None if speed_controlled(ps) else rigid_body_mode(ps)
    freq, shapes = elastic_modes(system, rigid)
    fd, zeta = damped_modes(system, shapes)
    return PointModes(q, system, freq, shapes, fd, zeta)


def mac_matrix(A: np.ndarray, B: np.ndarray, M: np.ndarray) -> np.ndarray:
    """Mass-weighted modal assurance criterion between the columns of A and of B."""
    num = (A.T @ M @ B) ** 2
    return num / np.outer(np.einsum("ij,ik,kj->j", A, M, A), np.einsum("ij,ik,kj->j", B, M, B))


def track(previous: np.ndarray, current: np.ndarray,
          M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Order of the columns of ``current`` that continues the modes of ``previous`` (the
    optimal one-to-one MAC assignment) and the MAC of each continued mode."""
    from scipy.optimize import linear_sum_assignment

    mac = mac_matrix(previous, current, M)
    rows, cols = linear_sum_assignment(-mac)
    order = cols[np.argsort(rows)]
    return order, mac[np.arange(len(order)), order]


# --- naming -------------------------------------------------------------------------------


def energy_fractions(shape: np.ndarray, system: LinearSystem) -> tuple[np.ndarray, np.ndarray]:
    """Per coordinate: kinetic share M_ii phi_i^2 / phi^T M phi (M is diagonal without
    eccentricity) and strain share phi_i (K phi)_i / phi^T K phi (each sums to 1; a strain
    share can be negative where a coordinate works against a coupling spring). A mode with
    no strain energy (rigid body) gets strain shares of zero."""
    M, Kmat = system.M, system.K
    kin = shape * (M @ shape)
    kin = kin / kin.sum()
    strain = shape * (Kmat @ shape)
    total = strain.sum()
    scale = np.abs(shape) @ np.abs(Kmat) @ np.abs(shape)
    strain = strain / total if total > 1e-9 * scale else np.zeros_like(strain)
    return kin, strain


def group_energy(kin: np.ndarray, strain: np.ndarray) -> np.ndarray:
    """Energy share of each of :data:`GROUPS`: half kinetic, half strain (a mode without
    strain energy: kinetic alone)."""
    both = 0.5 * (kin + strain) if np.any(strain) else kin
    return np.array([sum(both[K.COORDS.index(c)] for c in coords) for _, coords, _ in GROUPS])


def _phase(label: str, coords: tuple[str, ...], shape: np.ndarray) -> str:
    """A bearing pair's label with ", in phase" or ", opposed" (the sign of the product of
    the two bearings' components; nothing when one of them barely moves)."""
    if len(coords) != 2:
        return label
    a, b = (shape[K.COORDS.index(c)] for c in coords)
    if min(abs(a), abs(b)) < 0.1 * max(abs(a), abs(b)):
        return label
    return f"{label}, {'in phase' if a * b > 0 else 'opposed'}"


def name_of(shape: np.ndarray, kin: np.ndarray, strain: np.ndarray,
            settings: ModeSettings) -> str:  # fmt: skip
    """Name of a mode from the energy shares of :data:`GROUPS`, the torsional inertias
    counted together as one candidate: the largest candidates until they hold
    ``name_energy_fraction`` (at most ``name_max_parts``). The torsional part names the
    inertias that hold 80 % of the torsional energy ("torsional driven gear-load"; driving
    and driven gear: "torsional gear pair"); a bearing pair says whether its two bearings
    move in phase or opposed."""
    energy = group_energy(kin, strain)
    tors = [g for g, (_, _, t) in enumerate(GROUPS) if t]
    lateral = [g for g, (_, _, t) in enumerate(GROUPS) if not t]
    cands = [(float(energy[g]), [g]) for g in lateral] + [(float(energy[tors].sum()), tors)]
    cands.sort(key=lambda c: -c[0])
    parts, held = [], 0.0
    for share, groups in cands[: settings.name_max_parts]:
        if groups is tors:
            inner = sorted(tors, key=lambda g: -energy[g])
            members: list[int] = []
            for g in inner:
                members.append(g)
                if energy[members].sum() >= 0.8 * share:
                    break
            labels = [GROUPS[g][0] for g in sorted(members)]
            text = ("torsional gear pair" if set(labels) == {"driving gear", "driven gear"}
                    else "torsional " + "-".join(labels))  # fmt: skip
        else:
            label, coords, _ = GROUPS[groups[0]]
            text = _phase(label, coords, shape)
        parts.append(text)
        held += share
        if held >= settings.name_energy_fraction:
            break
    return " + ".join(parts)


def unique(names: Sequence[str]) -> list[str]:
    """The names, a repeated one numbered by its rank ("shaft-II bearings y (2)")."""
    seen: dict[str, int] = {}
    out = []
    for n in names:
        seen[n] = seen.get(n, 0) + 1
        out.append(n if seen[n] == 1 else f"{n} ({seen[n]})")
    return out


# --- the analysis over the cage-angle grid ------------------------------------------------


def global_attrs(title: str) -> dict[str, str]:
    """CF global attributes of an analysis file (as those of a run, gearpipe.dataset)."""
    import datetime as dt

    from . import REFERENCE
    from .dataset import CONVENTIONS

    return {"Conventions": CONVENTIONS, "title": title, "institution": "gearpipe",
            "source": f"gearpipe {__version__}", "gearpipe_version": __version__,
            "references": REFERENCE,
            "history": f"{dt.datetime.now(dt.UTC).isoformat(timespec='seconds')}: created by "
            f"gearpipe {__version__}"}  # fmt: skip


def coordinate_scale(p: np.ndarray) -> np.ndarray:
    """m per unit of each coordinate along the line of action: 1 for lengths, the base
    radius of its gear for angles (rb1 for theta_d and theta1, rb2 for theta2 and theta_l)."""
    c = np.ones(K.NDOF)
    c[[K.I_THD, K.I_TH1]] = p[K.P_RB1]
    c[[K.I_TH2, K.I_THL]] = p[K.P_RB2]
    return c


def normalised(shape: np.ndarray, scale: np.ndarray, M: np.ndarray) -> tuple[np.ndarray, float]:
    """A shape as displacements (angles times ``scale``) over the largest of them (-), and
    its modal mass (kg) for a unit largest displacement: v^T M v with v = shape/scale."""
    s = shape * scale
    s = s / np.abs(s).max()
    v = s / scale
    return s, float(v @ M @ v)



def cage_grid(p: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """n cage angles (rad) over one ball pass of each set: 2 pi k/(Nb n), k = 0..n-1."""
    return (2 * np.pi * np.arange(n) / (int(p[K.P_NB1]) * n),
            2 * np.pi * np.arange(n) / (int(p[K.P_NB2]) * n))  # fmt: skip


def snake(n1: int, n2: int) -> list[tuple[int, int]]:
    """Grid indices in an order where each point neighbours the previous one."""
    return [(i, j if i % 2 == 0 else n2 - 1 - j) for i in range(n1) for j in range(n2)]


def compute(model: Mapping[str, Any], settings: ModeSettings) -> xr.Dataset:
    """Modes over the cage-angle grid (see the module docstring) as a Dataset."""
    p = pack(model)
    q_static = static_equilibrium(p)
    grounded = speed_controlled(p)
    c1, c2 = cage_grid(p, settings.cage_angles)
    n1, n2, n = len(c1), len(c2), K.NDOF
    freq = np.empty((n, n1, n2))
    fd, zeta = np.empty_like(freq), np.empty_like(freq)
    shapes = np.empty((n, n, n1, n2))
    q_eq = np.empty((n, n1, n2))
    modal_mass = np.empty((n, n1, n2))
    scale = coordinate_scale(p)
    mac_min = np.ones(n)
    asym, rigid_res = 0.0, 0.0
    prev: PointModes | None = None
    ref: PointModes | None = None
    for i, j in snake(n1, n2):
        pm = point_modes(p, c1[i], c2[j], q_static if prev is None else prev.q_eq)
        order = np.arange(n)
        if prev is not None:
            order, mac = track(prev.shapes, pm.shapes, pm.system.M)
            mac_min = np.minimum(mac_min, mac)
        sh = pm.shapes[:, order]
        if prev is not None:  # keep each shape's sign from point to point
            sh = sh * np.sign(np.einsum("ij,ik,kj->j", prev.shapes, pm.system.M, sh))
        pm = PointModes(pm.q_eq, pm.system, pm.frequency[order], sh,
                        pm.damped_frequency[order], pm.damping_ratio[order])  # fmt: skip
        if ref is None:  # the reference signs: largest displacement positive; of two
            # equal by symmetry (a bearing pair), the first, not the one rounding favours
            mag = np.abs(pm.shapes * scale[:, None])
            big = np.argmax(mag >= (1.0 - 1e-6) * mag.max(axis=0), axis=0)
            sign = np.sign(pm.shapes[big, np.arange(n)])
            pm = PointModes(pm.q_eq, pm.system, pm.frequency, pm.shapes * sign,
                            pm.damped_frequency, pm.damping_ratio)  # fmt: skip
            ref = pm
        freq[:, i, j], fd[:, i, j] = pm.frequency, pm.damped_frequency
        zeta[:, i, j] = pm.damping_ratio
        for m in range(n):
            shapes[m, :, i, j], modal_mass[m, i, j] = normalised(pm.shapes[:, m], scale,
                                                                  pm.system.M)  # fmt: skip
        q_eq[:, i, j] = pm.q_eq
        asym = max(asym, pm.system.asymmetry)
        if not grounded:
            rigid_res = max(rigid_res, rigid_residual(pm.system, rigid_body_mode(p)))
        prev = pm
    assert ref is not None
    kin = np.empty((n, n))
    strain = np.empty((n, n))
    names = []
    for m in range(n):
        kin[m], strain[m] = energy_fractions(ref.shapes[:, m], ref.system)
        if m == 0 and not grounded:
            names.append(RIGID_NAME)
        else:
            names.append(name_of(ref.shapes[:, m], kin[m], strain[m], settings))
    names = unique(names)
    # how finely the grid resolves a band: the largest change between neighbouring angles
    resolution = float(max(np.abs(np.diff(freq, axis=1)).max(initial=0.0),
                           np.abs(np.diff(freq, axis=2)).max(initial=0.0)))  # fmt: skip
    change = (q_eq - q_eq[:, :1, :1]) * scale[:, None, None]
    return _dataset(model, settings, c1, c2, freq, fd, zeta, shapes, modal_mass, change, scale,
                    kin, strain, names, mac_min, asym, rigid_res, resolution, grounded)  # fmt: skip


def _dataset(model, settings, c1, c2, freq, fd, zeta, shapes, modal_mass, change, scale, kin,
             strain, names, mac_min, asym, rigid_res, resolution, grounded) -> xr.Dataset:
    grid = ("mode", "cage_angle_1", "cage_angle_2")
    hz = "Hz"
    ok = np.isfinite(zeta).all(axis=(1, 2))  # the free rigid-body mode has none
    zeta_mean = np.where(ok, np.where(ok[:, None, None], zeta, 0.0).mean(axis=(1, 2)), np.nan)
    coords = {
        "mode": ("mode", np.arange(K.NDOF), {"units": "1", "long_name": "mode number (ascending "
                                             "natural frequency at cage angles 0; 0: rigid body)"}),
        "coordinate": ("coordinate", np.arange(K.NDOF), {"units": "1", "long_name":
                                                         "index of the generalised coordinate "
                                                         "(eq 14)"}),
        "cage_angle_1": ("cage_angle_1", c1, {"units": "rad", "long_name": "cage angle of bearing "
                                              "set I within one ball pass (2 pi/Nb1)"}),
        "cage_angle_2": ("cage_angle_2", c2, {"units": "rad", "long_name": "cage angle of bearing "
                                              "set II within one ball pass (2 pi/Nb2)"}),
    }  # fmt: skip
    data = {
        "natural_frequency": (grid, freq, {"units": hz, "long_name": "undamped natural frequency"}),
        "damped_frequency": (grid, fd, {"units": hz, "long_name": "damped natural frequency "
                                        "(NaN: no oscillatory eigenvalue, e.g. free rigid body)"}),
        "damping_ratio": (grid, zeta, {"units": "1", "long_name": "modal damping ratio, "
                                       "-Re(lambda)/|lambda|"}),
        "shape": (("mode", "coordinate", "cage_angle_1", "cage_angle_2"), shapes,
                  {"units": "1", "long_name": "undamped mode shape: displacement of each "
                   "coordinate (angles times coordinate_scale) over the largest"}),
        "shape_reference": (("mode", "coordinate"), shapes[:, :, 0, 0],
                            {"units": "1", "long_name": "undamped mode shape at cage angles 0 "
                             "(as shape)"}),
        "modal_mass": (grid, modal_mass, {"units": "kg", "long_name": "modal mass of the shape "
                                          "with its largest displacement 1 m"}),
        "coordinate_scale": ("coordinate", scale, {"units": "m", "long_name": "displacement "
                             "along the line of action per unit coordinate: 1 m per m, the "
                             "base radius per rad"}),
        "static_change": (("coordinate", "cage_angle_1", "cage_angle_2"), change,
                          {"units": "m", "long_name": "static equilibrium with the balls at the "
                           "cage angles minus that at angles 0 (angles times coordinate_scale)"}),
        "coordinate_name": ("coordinate", np.array(K.COORDS, dtype=object),
                            {"units": "1", "long_name": "generalised coordinate (eq 14)"}),
        "coordinate_units": ("coordinate", np.array(COORDINATE_UNITS, dtype=object),
                             {"units": "1", "long_name": "units of each coordinate"}),
        "frequency_min": ("mode", freq.min(axis=(1, 2)), {"units": hz, "long_name":
                                                          "lowest natural frequency over the "
                                                          "cage angles (band edge)"}),
        "frequency_max": ("mode", freq.max(axis=(1, 2)), {"units": hz, "long_name":
                                                          "highest natural frequency over the "
                                                          "cage angles (band edge)"}),
        "frequency_mean": ("mode", freq.mean(axis=(1, 2)), {"units": hz, "long_name":
                                                            "natural frequency averaged over "
                                                            "the cage angles"}),
        "damping_ratio_mean": ("mode", zeta_mean, {"units": "1", "long_name": "damping ratio "
                                                   "averaged over the cage angles"}),
        "mode_name": ("mode", np.array(names, dtype=object), {"units": "1", "long_name":
                                                               "what moves: the coordinate "
                                                               "groups holding most energy"}),
        "kinetic_energy_fraction": (("mode", "coordinate"), kin,
                                    {"units": "1", "long_name": "share of the kinetic energy "
                                     "in each coordinate (cage angles 0)"}),
        "strain_energy_fraction": (("mode", "coordinate"), strain,
                                   {"units": "1", "long_name": "share of the strain energy, "
                                    "phi_i (K phi)_i / phi^T K phi (cage angles 0)"}),
        "tracking_mac_min": ("mode", mac_min, {"units": "1", "long_name": "smallest MAC between "
                                               "the shapes at neighbouring grid points"}),
    }  # fmt: skip
    attrs = {
        **global_attrs("modes of the gear-rotor-bearing system linearised at the static "
                       "equilibrium"),
        "config": yaml.safe_dump({"model": dict(model), "modes": vars(settings)}, sort_keys=False),
        "rigid_body_mode": "grounded by the speed controller" if grounded
        else "free (constant-torque driver): mode 0, frequency 0",
        "rigid_body_residual": rigid_res,
        "matrix_asymmetry": asym,
        "band_resolution_Hz": resolution,
        "band_resolution_note": "largest change of a natural frequency between neighbouring "
        "cage angles of the grid",
        "speed_dependence": "none: the static problem has no eccentricity and the model no "
        "gyroscopic terms, so the speed enters only through the cage angles",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def modes_file(model: Mapping[str, Any], settings_path: str | Path, output: str | Path) -> None:
    """Rule modal_modes: the modes of ``model`` written to ``output`` (NetCDF + sidecar)."""
    from .dataset import write

    write(compute(model, mode_settings(read_settings(settings_path))), output)


def main(argv: Sequence[str] | None = None) -> None:
    from .config import load_model

    ap = argparse.ArgumentParser(prog="python -m gearpipe.modal",
                                 description=__doc__.split("\n")[0])  # fmt: skip
    ap.add_argument("--output", required=True)
    ap.add_argument("--settings", default=str(SETTINGS))
    ap.add_argument("overrides", nargs="*", help="Hydra overrides of the model (model.n1=700)")
    a = ap.parse_args(argv)
    modes_file(load_model(a.overrides), a.settings, a.output)


if __name__ == "__main__":
    main()
