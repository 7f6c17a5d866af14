"""Typed configuration schema (Hydra structured configs) and the one `load()` helper.

The dataclasses below are the schema: they are registered in Hydra's ConfigStore, so a
misspelt key or a value of the wrong type fails when the configuration is composed.
The *values* live in ``conf/`` (YAML), never here: the fields carry no defaults that
matter (``MISSING`` where a value must come from ``conf/``). Units are SI except where the
field name says otherwise (``n1`` in r/min, ``pressure_angle_deg`` in degrees).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Any

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, OmegaConf

#: ``conf/`` of the source tree (the package is installed editable from it), or
#: ``$GEARPIPE_CONF_DIR`` for a configuration kept elsewhere.
CONF_DIR = Path(os.environ.get("GEARPIPE_CONF_DIR", Path(__file__).resolve().parents[2] / "conf"))


@dataclass
class GearConfig:
    z: int = MISSING  # number of teeth (-)
    m: float = MISSING  # mass (kg)
    J: float = MISSING  # polar moment of inertia about the mass centre (kg m^2)
    rho: float = MISSING  # eccentricity of the mass centre (m)


@dataclass
class ShaftConfig:
    ks: float = MISSING  # lateral (bending) stiffness at the gear (N/m)
    kt: float = MISSING  # torsional stiffness between gear and driver/load (N m/rad)
    xi_first: float = MISSING  # weight of the shaft's first bearing in the gear-point chord
    #   (paper xi_2 on shaft I, xi_4 on shaft II) (-)
    xi_second: float = MISSING  # weight of the second bearing (paper xi_1, xi_3) (-)


@dataclass
class BearingConfig:
    Nb: int = MISSING  # number of rolling balls (-)
    kb: float = MISSING  # Hertz contact stiffness (N/m^1.5)
    R: float = MISSING  # outer race radius (m)
    r: float = MISSING  # inner race radius (m)
    gamma0: float = MISSING  # radial clearance (m)
    mb: float = MISSING  # lumped mass of each bearing of the set (kg)
    kbx: float = MISSING  # Table 1 "bearing stiffness": enters only the damping c_b (N/m)


class Tvms(Enum):
    none = "none"  # constant mesh stiffness km (the paper)
    rectangular = "rectangular"  # two levels, single/double tooth-pair contact, mean km


@dataclass
class MeshConfig:
    km: float = MISSING  # average mesh stiffness (N/m)
    e_m: float = MISSING  # mean static transmission error (m)
    e_r: float = MISSING  # amplitude of the static transmission error (m)
    phi_e: float = MISSING  # phase of the transmission error (rad)
    # mesh options (docs/model.md, "Mesh options"); the defaults are "off", so that a
    # configuration written before they existed describes the same model
    tvms: Tvms = Tvms.none  # time-varying mesh stiffness, along the rotation of gear 1
    tvms_ratio: float = 2.0  # rectangular: double-contact / single-contact stiffness (>= 1)
    contact_ratio: float | None = None  # (-); null: from the geometry (standard full-depth
    #   teeth at the standard centre distance), gearpipe.params.contact_ratio
    backlash: float = 0.0  # total backlash along the line of action (m); 0: always in contact


@dataclass
class DampingConfig:
    xi_m: float = MISSING  # mesh damping ratio (-)
    xi_s: float = MISSING  # shaft bending damping ratio (-)
    xi_t: float = MISSING  # shaft torsional damping ratio (-)
    xi_b: float = MISSING  # bearing damping ratio (-)


class DriverKind(Enum):
    constant_torque = "constant_torque"  # T_d = Td (the paper): the rigid-body rotation drifts
    speed_control = "speed_control"  # PI on the driver speed: T_d = Td - kp theta_d' - ki theta_d


@dataclass
class DriverConfig:
    kind: DriverKind = MISSING
    bandwidth_Hz: float | None = None  # speed_control: closed-loop natural frequency of the
    #   rigid chain (Hz); gains derived in gearpipe.params.driver_gains
    damping_ratio: float | None = None  # speed_control: closed-loop damping ratio (-)
    # run-up (docs/model.md, "Run-up"): the set point ramps from n1 to n1_end over
    # [ramp_start, ramp_start + ramp_duration] (s), cycloidal law (continuous acceleration,
    # kernel.reference_time), and holds after; null: constant n1
    n1_end: float | None = None  # set point at the end of the ramp (r/min)
    ramp_start: float | None = None  # start of the ramp (s); null: 0
    ramp_duration: float | None = None  # length of the ramp (s)


@dataclass
class ModelConfig:
    n1: float = MISSING  # driving (shaft I) speed (r/min); n2 = n1 z1/z2
    module: float = MISSING  # gear module (m)
    pressure_angle_deg: float = MISSING  # pressure angle (deg)
    g: float = MISSING  # gravitational acceleration, along -y (m/s^2)
    Jd: float = MISSING  # driver inertia (kg m^2)
    Jl: float = MISSING  # load inertia (kg m^2)
    Td: float = MISSING  # input torque on the driver (N m)
    Tl: float | None = None  # load torque (N m); null: balances Td, Tl = Td rb2/rb1
    gear1: GearConfig = field(default_factory=GearConfig)
    gear2: GearConfig = field(default_factory=GearConfig)
    shaft1: ShaftConfig = field(default_factory=ShaftConfig)
    shaft2: ShaftConfig = field(default_factory=ShaftConfig)
    bearing1: BearingConfig = field(default_factory=BearingConfig)  # set I: bearings 1, 2
    bearing2: BearingConfig = field(default_factory=BearingConfig)  # set II: bearings 3, 4
    mesh: MeshConfig = field(default_factory=MeshConfig)
    damping: DampingConfig = field(default_factory=DampingConfig)
    driver: DriverConfig = field(default_factory=DriverConfig)  # group model/driver


class Method(Enum):
    rk4 = "rk4"  # fixed-step classical Runge-Kutta, numba-compiled (the paper's method)
    dop853 = "dop853"  # scipy.integrate.solve_ivp DOP853, adaptive (reference route)


@dataclass
class SolverConfig:
    method: Method = MISSING
    dt: float = MISSING  # RK4 step (s); for DOP853 the first step guess
    t_end: float = MISSING  # end of the simulation (s)
    t_keep: float = MISSING  # start of the kept (stored) window (s)
    save_every: int = MISSING  # store every k-th RK4 step (-): sample interval dt*save_every
    rtol: float = MISSING  # DOP853 relative tolerance (-)
    atol: float = MISSING  # DOP853 absolute tolerance (m, rad, m/s, rad/s)
    divergence_factor: float = MISSING  # divergence: a coordinate deviates from the static
    #   equilibrium (torsional rigid-body rotation removed) by more than this many times its
    #   scale, the largest static deflection or clearance (m; angles over the base radius)
    progress: bool | None = None  # progress bar; null: on when stderr is a terminal


class Window(Enum):
    hann = "hann"  # periodic Hann: leakage falls fast; scalloping loss up to 15 % off-bin
    boxcar = "boxcar"  # rectangular: exact for on-bin lines, strong leakage otherwise
    flattop = "flattop"  # amplitude error below 0.1 % anywhere, wide main lobe


@dataclass
class SpectrumConfig:
    window: Window = MISSING  # taper applied to the kept window before the FFT
    detrend: bool = MISSING  # remove the mean first (it is stored apart as <name>_mean)


@dataclass
class SweepConfig:
    axis: str | None = None  # dataset coordinate an experiment sweeps (n1, rho1, gamma0):
    #   the waterfall's parameter dimension; null: a single run
    store: str = "full"  # what each point keeps (gearpipe.storage): full | summary


@dataclass
class Config:
    model: ModelConfig = field(default_factory=ModelConfig)
    solver: SolverConfig = field(default_factory=SolverConfig)
    spectrum: SpectrumConfig = field(default_factory=SpectrumConfig)
    sweep: SweepConfig = field(default_factory=SweepConfig)
    output: str | None = None  # NetCDF path; null: run.nc in Hydra's job directory


def _times(factor: Any, value: Any) -> float:
    """``${times:10,${model.gear1.rho}}``: a value tied to another by a constant factor
    (rounded to 15 significant digits, so 10 x 2e-6 reads 2e-05, not 1.9999999999999998e-05)."""
    return float(f"{float(factor) * float(value):.15g}")


def register() -> None:
    """Register the schema in Hydra's ConfigStore and the ``times`` resolver (idempotent)."""
    cs = ConfigStore.instance()
    cs.store(name="config_schema", node=Config)
    cs.store(group="model", name="model_schema", node=ModelConfig)
    cs.store(group="model/driver", name="driver_schema", node=DriverConfig)
    cs.store(group="solver", name="solver_schema", node=SolverConfig)
    cs.store(group="spectrum", name="spectrum_schema", node=SpectrumConfig)
    OmegaConf.register_new_resolver("times", _times, replace=True)


register()


class UnknownKeyError(KeyError):
    """A configuration key that the schema does not have (e.g. added with ``+key=``)."""

    def __str__(self) -> str:
        return str(self.args[0])


def check_schema(cfg: DictConfig) -> None:
    """Raise :class:`UnknownKeyError` naming a key the schema lacks.

    Hydra lets ``+model.foo=1`` append a key even to a structured node; merging the
    resolved values back into a fresh schema catches it.
    """
    from omegaconf.errors import ConfigKeyError

    values = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    try:
        OmegaConf.merge(OmegaConf.structured(Config), values)
    except ConfigKeyError as e:
        reason = str(e.msg).strip().splitlines()[0]
        raise UnknownKeyError(f"unknown parameter '{e.full_key}' ({reason})") from None


def load(overrides: Sequence[str] = (), config_name: str = "config") -> DictConfig:
    """Compose ``conf/<config_name>.yaml`` with Hydra overrides (``["model.n1=700"]``).

    Raises Hydra's ``ConfigCompositionException`` / OmegaConf's ``ValidationError`` for a
    value of the wrong type or a key that is not in the schema, :class:`UnknownKeyError`
    for a key appended with ``+``.
    """
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name="gearpipe"):
        cfg = compose(config_name=config_name, overrides=list(overrides))
    check_schema(cfg)
    return cfg


def load_model(overrides: Sequence[str] = ()) -> dict[str, Any]:
    """The resolved model section of ``load(overrides)`` as plain Python types."""
    return job_config(load(overrides))["model"]


def job_config(cfg: DictConfig) -> dict[str, Any]:
    """The part of a config that determines the data (model and solver), as plain types.

    ``output`` (where the data goes) is left out so that the same physics written to two
    places is the same data.
    """
    resolved = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)
    assert isinstance(resolved, dict)
    return {"model": resolved["model"], "solver": resolved["solver"]}


def to_yaml(cfg: DictConfig | dict[str, Any]) -> str:
    """Fully resolved configuration as YAML text (enums as their names)."""
    import yaml

    if isinstance(cfg, DictConfig):
        cfg = OmegaConf.to_container(cfg, resolve=True, enum_to_str=True)  # type: ignore[assignment]
    # libyaml's emitter: the text of OmegaConf.to_yaml for these plain types
    # (tests/test_experiments.py), 13 times faster (the Snakefile writes every point's)
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
    return yaml.dump(cfg, Dumper=dumper, default_flow_style=False, allow_unicode=True,
                     sort_keys=False)


def from_yaml(text: str) -> Any:
    """The configuration :func:`to_yaml` wrote (``yaml.safe_load``'s values), read with
    libyaml's safe loader where PyYAML has it: 0.6 ms a point instead of 4.7 ms, which a
    thousand-point sweep pays per point (tests/test_experiments.py compares the two)."""
    import yaml

    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
