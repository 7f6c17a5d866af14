"""Derived quantities and the packed parameter array of the kernel; input validation.

Every quantity that follows from the configuration (base radii, speeds, damping
coefficients, mesh and cage frequencies, the balancing load torque) is computed here and
nowhere else (docs/decisions.md D1-D5).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np


class ConfigError(ValueError):
    """A configuration value that cannot describe a physical system; names the parameter."""


@dataclass(frozen=True)
class Derived:
    """Quantities derived from the model configuration (SI units; frequencies in Hz)."""

    rb1: float  # base radius of gear 1, module z1 cos(alpha)/2 (m)
    rb2: float  # base radius of gear 2 (m)
    n2: float  # driven speed n1 z1/z2 (r/min)
    w1: float  # shaft I angular speed (rad/s)
    w2: float  # shaft II angular speed (rad/s)
    we: float  # mesh (transmission-error) angular frequency 2 pi n1 z1/60 (rad/s)
    wc1: float  # cage angular speed of bearing set I, w1 r/(R + r) (rad/s)
    wc2: float  # cage angular speed of bearing set II (rad/s)
    f1: float  # rotational frequency of gear 1, n1/60 (Hz)
    f2: float  # rotational frequency of gear 2, n2/60 (Hz)
    f3: float  # variable-compliance frequency of set I, Nb1 wc1/(2 pi) (Hz)
    f4: float  # variable-compliance frequency of set II (Hz)
    fm: float  # mesh frequency (Hz)
    me: float  # equivalent mesh mass J1 J2/(J1 rb2^2 + J2 rb1^2) (kg)
    cm: float  # mesh damping 2 xi_m sqrt(km me) (N s/m)
    cs1: float  # shaft I bending damping 2 xi_s sqrt(ks1 m1) (N s/m)
    cs2: float  # shaft II bending damping (N s/m)
    ct1: float  # shaft I torsional damping 2 xi_t sqrt(kt1 Jd J1/(Jd + J1)) (N m s/rad)
    ct2: float  # shaft II torsional damping 2 xi_t sqrt(kt2 J2 Jl/(J2 + Jl)) (N m s/rad)
    cb1: float  # bearing damping, set I, 2 xi_b sqrt(kbx m_b) (N s/m)
    cb2: float  # bearing damping, set II (N s/m)
    Tl: float  # load torque (N m)
    J_rigid: float  # rigid-body inertia referred to the driver, Jd + J1 + (J2 + Jl)(rb1/rb2)^2
    #   (kg m^2)
    kp: float  # driver PI proportional gain 2 zeta w_c J_rigid (N m s/rad); 0: constant torque
    ki: float  # driver PI integral gain w_c^2 J_rigid (N m/rad); 0: constant torque
    contact_ratio: float  # transverse contact ratio eps (-): model.mesh.contact_ratio, or
    #   from the geometry (:func:`contact_ratio`)
    km_single: float  # rectangular TVMS: single-contact stiffness km/(1 + (r - 1)(eps - 1))
    #   (N/m); km when model.mesh.tvms = none
    km_double: float  # rectangular TVMS: double-contact stiffness r km_single (N/m); km when
    #   model.mesh.tvms = none
    ramp_gain: float  # run-up: n1_end/n1 - 1 (-); 0: constant speed
    ramp_start: float  # run-up: start of the speed ramp (s)
    ramp_duration: float  # run-up: length of the speed ramp (s); 0: constant speed

    def as_dict(self) -> dict[str, float]:
        return asdict(self)


def lookup(m: Mapping[str, Any], path: str) -> Any:
    """Value at a dotted path of a nested mapping (``lookup(model, "gear1.rho")``)."""
    node: Any = m
    for part in path.split("."):
        node = node[part]
    return node


def validate_model(model: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` naming the first parameter that is not physical (the rules
    are in :mod:`gearpipe.checks`)."""
    from .checks import check_model

    check_model(model)
    validate_mesh(model)


#: the mesh options of a model that names none (configurations written before them): off
MESH_OFF = {"tvms": "none", "tvms_ratio": 2.0, "contact_ratio": None, "backlash": 0.0}


def mesh_options(model: Mapping[str, Any]) -> dict[str, Any]:
    """``model.mesh``'s options (tvms as its name), the off values where they are absent."""
    mesh = model["mesh"]
    out = {k: mesh.get(k, v) for k, v in MESH_OFF.items()}
    out["tvms"] = str(getattr(out["tvms"], "value", out["tvms"]))
    return out


def contact_ratio(z1: int, z2: int, module: float, alpha: float) -> float:
    """Transverse contact ratio (-) of a standard spur pair: full-depth teeth (addendum =
    module), centre distance a = r1 + r2 (pitch radii r = module z/2), pressure angle alpha
    (rad), base radii rb = r cos(alpha), tip radii ra = r + module:

        eps = [sqrt(ra1^2 - rb1^2) + sqrt(ra2^2 - rb2^2) - a sin(alpha)] / (pi module cos(alpha))

    (length of the path of contact over the base pitch).
    """
    r1, r2 = module * z1 / 2, module * z2 / 2
    ra1, ra2 = r1 + module, r2 + module
    rb1, rb2 = r1 * math.cos(alpha), r2 * math.cos(alpha)
    path = math.sqrt(ra1**2 - rb1**2) + math.sqrt(ra2**2 - rb2**2) - (r1 + r2) * math.sin(alpha)
    return path / (math.pi * module * math.cos(alpha))


def _contact_ratio(model: Mapping[str, Any]) -> float:
    value = mesh_options(model)["contact_ratio"]
    if value is not None:
        return float(value)
    return contact_ratio(model["gear1"]["z"], model["gear2"]["z"], model["module"],
                         math.radians(model["pressure_angle_deg"]))  # fmt: skip


def validate_mesh(model: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` naming the first mesh option that is not physical."""
    opt = mesh_options(model)
    if opt["tvms"] not in ("none", "rectangular"):
        raise ConfigError(f"model.mesh.tvms={opt['tvms']!r}: must be none or rectangular")
    ratio = opt["tvms_ratio"]
    if not (math.isfinite(float(ratio)) and ratio >= 1):
        raise ConfigError(f"model.mesh.tvms_ratio={ratio!r}: must be a finite number >= 1")
    eps = opt["contact_ratio"]
    if eps is not None and not (math.isfinite(float(eps)) and eps > 0):
        raise ConfigError(f"model.mesh.contact_ratio={eps!r}: must be a positive finite number")
    if opt["tvms"] == "rectangular":
        eps = _contact_ratio(model)
        if not 1 < eps <= 2:
            given = "" if opt["contact_ratio"] is not None else " (from the geometry)"
            raise ConfigError(f"model.mesh.contact_ratio={eps!r}{given}: must lie in (1, 2] "
                              "for the rectangular two-level model")  # fmt: skip
    bl = opt["backlash"]
    if not (math.isfinite(float(bl)) and bl >= 0):
        raise ConfigError(f"model.mesh.backlash={bl!r}: must be a finite number >= 0 (m)")


def mesh_levels(model: Mapping[str, Any]) -> tuple[float, float]:
    """(single, double)-contact stiffness (N/m) of the rectangular TVMS: their time average
    over a mesh period, with the double-contact fraction D = eps - 1, is km:
    ks (1 - D) + r ks D = km, kd = r ks. (km, km) when tvms = none."""
    opt = mesh_options(model)
    km = float(model["mesh"]["km"])
    if opt["tvms"] == "none":
        return km, km
    duty = _contact_ratio(model) - 1
    ks = km / (1 + (float(opt["tvms_ratio"]) - 1) * duty)
    return ks, float(opt["tvms_ratio"]) * ks


#: the driver of a model that names none (configurations written before model.driver)
CONSTANT_TORQUE = {"kind": "constant_torque", "bandwidth_Hz": None, "damping_ratio": None}


def driver_gains(model: Mapping[str, Any], j_rigid: float) -> tuple[float, float]:
    """PI gains (kp in N m s/rad, ki in N m/rad) of ``model.driver`` for a rigid-body
    inertia ``j_rigid`` (kg m^2) referred to the driver.

    ``speed_control``: the closed loop of the rigid chain, J theta'' + kp theta' + ki theta
    = 0, has the natural frequency ``bandwidth_Hz`` (w_c = 2 pi f_c) and the damping ratio
    ``damping_ratio``: ki = J w_c^2, kp = 2 zeta w_c J. ``constant_torque``: (0, 0).
    """
    drv = model.get("driver") or CONSTANT_TORQUE
    kind = str(getattr(drv["kind"], "value", drv["kind"]))
    if kind == "constant_torque":
        return 0.0, 0.0
    if kind != "speed_control":
        raise ConfigError(f"model.driver.kind={kind!r}: must be constant_torque or speed_control")
    for key in ("bandwidth_Hz", "damping_ratio"):
        value = drv.get(key)
        if value is None or not math.isfinite(float(value)) or float(value) <= 0:
            raise ConfigError(
                f"model.driver.{key}={value!r}: must be a positive finite number for speed_control"
            )
    wc = 2 * math.pi * float(drv["bandwidth_Hz"])
    return 2 * float(drv["damping_ratio"]) * wc * j_rigid, wc * wc * j_rigid


def speed_ramp(model: Mapping[str, Any]) -> tuple[float, float, float]:
    """(gain n1_end/n1 - 1, start (s), duration (s)) of the driver's set-point ramp
    (``model.driver.n1_end``, ``ramp_start``, ``ramp_duration``); (0, 0, 0) at constant
    speed. A ramp needs the speed-controlled driver (docs/model.md, "Run-up")."""
    drv = model.get("driver") or CONSTANT_TORQUE
    n_end = drv.get("n1_end")
    if n_end is None:
        return 0.0, 0.0, 0.0
    kind = str(getattr(drv["kind"], "value", drv["kind"]))
    if kind != "speed_control":
        raise ConfigError(f"model.driver.n1_end={n_end!r}: a speed ramp needs "
                          "model/driver=speed_control (the set point it ramps)")  # fmt: skip
    if not (math.isfinite(float(n_end)) and n_end > 0):
        raise ConfigError(f"model.driver.n1_end={n_end!r}: must be a positive finite number "
                          "(r/min)")  # fmt: skip
    t0, dur = drv.get("ramp_start"), drv.get("ramp_duration")
    t0 = 0.0 if t0 is None else t0
    if not (math.isfinite(float(t0)) and t0 >= 0):
        raise ConfigError(f"model.driver.ramp_start={t0!r}: must be a finite number >= 0 (s)")
    if dur is None or not (math.isfinite(float(dur)) and dur > 0):
        raise ConfigError(f"model.driver.ramp_duration={dur!r}: must be a positive finite "
                          "number (s) when n1_end is set")  # fmt: skip
    return float(n_end) / float(model["n1"]) - 1.0, float(t0), float(dur)


def derive(model: Mapping[str, Any], check: bool = True) -> Derived:
    """Derived quantities of a model configuration (see :class:`Derived`)."""
    if check:
        validate_model(model)
    g1, g2 = model["gear1"], model["gear2"]
    s1, s2 = model["shaft1"], model["shaft2"]
    b1, b2 = model["bearing1"], model["bearing2"]
    dmp = model["damping"]
    alpha = math.radians(model["pressure_angle_deg"])
    rb1 = model["module"] * g1["z"] * math.cos(alpha) / 2
    rb2 = model["module"] * g2["z"] * math.cos(alpha) / 2
    n1 = float(model["n1"])
    n2 = n1 * g1["z"] / g2["z"]
    w1 = 2 * math.pi * n1 / 60
    w2 = 2 * math.pi * n2 / 60
    we = 2 * math.pi * n1 * g1["z"] / 60
    wc1 = w1 * b1["r"] / (b1["R"] + b1["r"])
    wc2 = w2 * b2["r"] / (b2["R"] + b2["r"])
    me = g1["J"] * g2["J"] / (g1["J"] * rb2**2 + g2["J"] * rb1**2)
    jd, jl = model["Jd"], model["Jl"]
    tl = model.get("Tl")
    j_rigid = jd + g1["J"] + (g2["J"] + jl) * (rb1 / rb2) ** 2
    kp, ki = driver_gains(model, j_rigid)
    km_single, km_double = mesh_levels(model)
    ramp_gain, ramp_start, ramp_duration = speed_ramp(model)
    return Derived(
        rb1=rb1,
        rb2=rb2,
        n2=n2,
        w1=w1,
        w2=w2,
        we=we,
        wc1=wc1,
        wc2=wc2,
        f1=n1 / 60,
        f2=n2 / 60,
        f3=b1["Nb"] * wc1 / (2 * math.pi),
        f4=b2["Nb"] * wc2 / (2 * math.pi),
        fm=we / (2 * math.pi),
        me=me,
        cm=2 * dmp["xi_m"] * math.sqrt(model["mesh"]["km"] * me),
        cs1=2 * dmp["xi_s"] * math.sqrt(s1["ks"] * g1["m"]),
        cs2=2 * dmp["xi_s"] * math.sqrt(s2["ks"] * g2["m"]),
        ct1=2 * dmp["xi_t"] * math.sqrt(s1["kt"] * jd * g1["J"] / (jd + g1["J"])),
        ct2=2 * dmp["xi_t"] * math.sqrt(s2["kt"] * g2["J"] * jl / (g2["J"] + jl)),
        cb1=2 * dmp["xi_b"] * math.sqrt(b1["kbx"] * b1["mb"]),
        cb2=2 * dmp["xi_b"] * math.sqrt(b2["kbx"] * b2["mb"]),
        Tl=float(model["Td"] * rb2 / rb1 if tl is None else tl),
        J_rigid=j_rigid,
        kp=kp,
        ki=ki,
        contact_ratio=_contact_ratio(model),
        km_single=km_single,
        km_double=km_double,
        ramp_gain=ramp_gain,
        ramp_start=ramp_start,
        ramp_duration=ramp_duration,
    )


def pack(model: Mapping[str, Any]) -> np.ndarray:
    """The kernel's packed parameter array (layout ``kernel.PARAM_NAMES``) of a model."""
    from . import kernel as K  # here, not at the top: derive() and the checks need no numba

    d = derive(model)
    g1, g2 = model["gear1"], model["gear2"]
    s1, s2 = model["shaft1"], model["shaft2"]
    b1, b2 = model["bearing1"], model["bearing2"]
    mesh = model["mesh"]
    values = {
        "Jd": model["Jd"], "Jl": model["Jl"],
        "m1": g1["m"], "J1": g1["J"], "rho1": g1["rho"],
        "m2": g2["m"], "J2": g2["J"], "rho2": g2["rho"],
        "rb1": d.rb1, "rb2": d.rb2, "w1": d.w1, "w2": d.w2,
        "ks1": s1["ks"], "cs1": d.cs1, "kt1": s1["kt"], "ct1": d.ct1,
        "a1": s1["xi_first"], "b1": s1["xi_second"],
        "ks2": s2["ks"], "cs2": d.cs2, "kt2": s2["kt"], "ct2": d.ct2,
        "a2": s2["xi_first"], "b2": s2["xi_second"],
        "mb1": b1["mb"], "cb1": d.cb1, "mb2": b2["mb"], "cb2": d.cb2,
        "kb1": b1["kb"], "gam1": b1["gamma0"], "nb1": b1["Nb"], "wc1": d.wc1,
        "kb2": b2["kb"], "gam2": b2["gamma0"], "nb2": b2["Nb"], "wc2": d.wc2,
        "km": mesh["km"], "cm": d.cm, "em": mesh["e_m"], "er": mesh["e_r"],
        "we": d.we, "phie": mesh["phi_e"],
        "Td": model["Td"], "Tl": d.Tl, "g": model["g"], "kp": d.kp, "ki": d.ki,
        "tvms": 0.0 if mesh_options(model)["tvms"] == "none" else 1.0,
        "kms": d.km_single, "kmd": d.km_double, "duty": d.contact_ratio - 1, "z1": g1["z"],
        "bl": mesh_options(model)["backlash"],
        "rt0": d.ramp_start, "rdur": d.ramp_duration, "rgain": d.ramp_gain, "Jr": d.J_rigid,
    }  # fmt: skip
    missing = set(K.PARAM_NAMES) ^ set(values)
    assert not missing, f"packed layout and values disagree on {sorted(missing)}"
    return np.array([float(values[name]) for name in K.PARAM_NAMES])


def with_values(p: np.ndarray, **changes: float) -> np.ndarray:
    """A copy of a packed array with some entries replaced by name (``with_values(p, g=0)``)."""
    from . import kernel as K

    out = p.copy()
    for name, value in changes.items():
        out[K.PARAM_NAMES.index(name)] = value
    return out


def rigid_body_mode(p: np.ndarray) -> np.ndarray:
    """Torsional rigid-body mode u (16,): theta_d = theta1 = rb2, theta2 = theta_l = rb1.

    It leaves every deflection unchanged (delta, shaft twists), so K u = 0. With the
    speed-control driver (ki > 0) it is no longer free: the controller grounds it.
    """
    from . import kernel as K

    u = np.zeros(K.NDOF)
    rb1, rb2 = p[K.P_RB1], p[K.P_RB2]
    u[[K.I_THD, K.I_TH1]] = rb2
    u[[K.I_TH2, K.I_THL]] = rb1
    return u
