"""Physical checks of a model configuration: every rule that makes a value meaningless.

``check_model`` (called by ``params.validate_model``) raises :class:`~gearpipe.params.ConfigError`
with one line, ``model.<path>=<value>: <why>``, for the first value that cannot describe
the gear-rotor-bearing system of ``docs/model.md``. Every float field of the schema
(:class:`~gearpipe.config.ModelConfig`, walked recursively) must be finite; every field has
an entry in :data:`RULES`, so a new field of the schema fails ``tests/test_checks.py`` until
it gets one.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Callable, Iterator, Mapping
from enum import Enum
from types import UnionType
from typing import Any

from .config import Config, ModelConfig
from .grid import Grid
from .params import ConfigError, derive, lookup

#: a rule: None when the value is acceptable, else why not
Rule = Callable[[Any], str | None]


def _positive(v: Any) -> str | None:
    return None if v > 0 else "must be positive"


def _nonnegative(v: Any) -> str | None:
    return None if v >= 0 else "must not be negative"


def _ratio(v: Any) -> str | None:
    return None if 0 <= v < 1 else "a damping ratio must lie in [0, 1)"


def _at_least_one(v: Any) -> str | None:
    return None if v >= 1 else "must be at least 1"


def _weight(v: Any) -> str | None:
    return None if 0 <= v <= 1 else "a position weight must lie in [0, 1]"


def _count(v: Any) -> str | None:
    return None if v >= 1 else "must be at least 1"


def _balls(v: Any) -> str | None:
    # one ball, or two opposite ones, leave the directions normal to them unsupported
    why = "equally spaced balls carry a radial load in every direction only for Nb >= 3"
    if v > 48:  # kernel.NB_MAX: the size of the kernel's table of ball pitch angles
        return "must be at most 48 (the kernel's table of ball pitch angles, kernel.NB_MAX)"
    return None if v >= 3 else why


def _angle(v: Any) -> str | None:
    return None if 0 < v < 90 else "must lie in (0, 90) degrees"


def _speed(v: Any) -> str | None:
    return None if v > 0 else (
        "must be positive (r/min): the model is a vibration about a steady rotation; "
        "n1 <= 0 has no mesh, rotational or cage frequency"
    )


def _finite(v: Any) -> str | None:
    return None  # finiteness is checked for every float first


_GEAR = {"z": _count, "m": _positive, "J": _positive, "rho": _nonnegative}
_SHAFT = {"ks": _positive, "kt": _positive, "xi_first": _weight, "xi_second": _weight}
_BEARING = {"Nb": _balls, "kb": _positive, "R": _positive, "r": _positive,
            "gamma0": _nonnegative, "mb": _positive, "kbx": _positive}  # fmt: skip

#: the rule of every leaf of ModelConfig (path under ``model``); cross-field rules below
RULES: dict[str, Rule] = {
    "n1": _speed,
    "module": _positive,
    "pressure_angle_deg": _angle,
    "g": _nonnegative,
    "Jd": _positive,
    "Jl": _positive,
    "Td": _finite,  # either sign: a reversed torque loads the other flank (linear mesh)
    "Tl": _finite,  # None: balances Td
    **{f"gear{i}.{k}": rule for i in (1, 2) for k, rule in _GEAR.items()},
    **{f"shaft{i}.{k}": rule for i in (1, 2) for k, rule in _SHAFT.items()},
    **{f"bearing{i}.{k}": rule for i in (1, 2) for k, rule in _BEARING.items()},
    "mesh.km": _positive,
    "mesh.e_m": _finite,  # mean transmission error: either sign
    "mesh.e_r": _nonnegative,
    "mesh.phi_e": _finite,
    "mesh.tvms": _finite,  # an Enum of the schema: none or rectangular
    "mesh.tvms_ratio": _at_least_one,
    "mesh.contact_ratio": _positive,  # null: from the geometry; (1, 2] checked by
    "mesh.backlash": _nonnegative,  #   params.validate_mesh when tvms = rectangular
    **{f"damping.{k}": _ratio for k in ("xi_m", "xi_s", "xi_t", "xi_b")},
    "driver.kind": _finite,  # an Enum of the schema: constant_torque or speed_control
    "driver.bandwidth_Hz": _positive,  # null for constant_torque; params.driver_gains
    "driver.damping_ratio": _positive,  #   requires both for speed_control
    "driver.n1_end": _speed,  # run-up (null: constant speed); params.speed_ramp requires
    "driver.ramp_start": _nonnegative,  #   speed_control and a ramp_duration with it
    "driver.ramp_duration": _positive,
}


def schema_fields(cls: type = ModelConfig, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """(dotted path, type) of every leaf field of a schema dataclass, walked recursively;
    ``float | None`` is given as is."""
    for f in dataclasses.fields(cls):
        tp = typing.get_type_hints(cls)[f.name]
        if dataclasses.is_dataclass(tp):
            yield from schema_fields(tp, f"{prefix}{f.name}.")  # type: ignore[arg-type]
        else:
            yield f"{prefix}{f.name}", tp


def _base(tp: Any) -> tuple[Any, bool]:
    """(type, optional) of ``X`` or ``X | None``."""
    if isinstance(tp, UnionType) or typing.get_origin(tp) is typing.Union:
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        return (args[0] if len(args) == 1 else tp), len(args) < len(typing.get_args(tp))
    return tp, False


def field_type(path: str, cls: type = Config) -> Any:
    """Schema type of a dotted path of the whole config (``model.gear1.m`` -> float), or
    None for a path the schema does not have."""
    node: Any = cls
    for part in path.split("."):
        if not dataclasses.is_dataclass(node):
            return None
        hints = typing.get_type_hints(node)
        if part not in hints:
            return None
        node = hints[part]
    return node


def type_name(tp: Any) -> str:
    """What a value of schema type ``tp`` must be, for a message (``a float``)."""
    base, optional = _base(tp)
    if isinstance(base, type) and issubclass(base, Enum):
        name = "one of " + ", ".join(m.name for m in base)
    elif dataclasses.is_dataclass(base):
        name = f"a section ({', '.join(f.name for f in dataclasses.fields(base))})"
    else:
        name = {float: "a float", int: "an integer", bool: "true or false", str: "a string"}.get(
            base, str(base)
        )
    return f"{name} or null" if optional else name


FLOAT_FIELDS = [path for path, tp in schema_fields() if _base(tp)[0] is float]


def _bad(model: Mapping[str, Any], path: str, why: str) -> ConfigError:
    return ConfigError(f"model.{path}={lookup(model, path)!r}: {why}")


def _get(model: Mapping[str, Any], path: str) -> Any:
    """Value at ``path``, or None where a configuration written before an optional section
    (``driver``, the mesh options) lacks it; required keys are enforced by the schema."""
    try:
        return lookup(model, path)
    except KeyError:
        return None


def check_model(model: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` naming the first parameter that is not physical."""
    for path in FLOAT_FIELDS:
        value = _get(model, path)
        if value is not None and not math.isfinite(float(value)):
            raise _bad(model, path, "must be a finite number")
    for path, rule in RULES.items():
        value = _get(model, path)
        why = None if value is None else rule(value)
        if why:
            raise _bad(model, path, why)
    for error in _cross_field(model):
        raise error


def _cross_field(model: Mapping[str, Any]) -> Iterator[ConfigError]:
    """Errors of values that contradict another: bearing geometry, shaft chord, eccentricity
    against the gear's size."""
    for i in (1, 2):
        b = model[f"bearing{i}"]
        R, r, nb = b["R"], b["r"], b["Nb"]
        if not r < R:
            why = f"the inner race radius must be below the outer, R = {R!r} m"
            yield _bad(model, f"bearing{i}.r", why)
            continue
        gap, pitch = R - r, (R + r) / 2  # ball diameter, radius of the ball centres
        if not b["gamma0"] < gap:
            why = f"must be below the ball diameter R - r = {gap:.6g} m"
            yield _bad(model, f"bearing{i}.gamma0", why)
        fit = math.floor(math.pi / math.asin(gap / (R + r)))
        if nb > fit:
            why = (f"balls of diameter R - r = {gap:.6g} m do not fit on the pitch circle of "
                   f"radius (R + r)/2 = {pitch:.6g} m (at most {fit})")  # fmt: skip
            yield _bad(model, f"bearing{i}.Nb", why)
    for i in (1, 2):
        a, b_ = lookup(model, f"shaft{i}.xi_first"), lookup(model, f"shaft{i}.xi_second")
        if not math.isclose(a + b_, 1.0, rel_tol=0, abs_tol=1e-9):
            yield ConfigError(
                f"model.shaft{i}.xi_first={a!r} + model.shaft{i}.xi_second={b_!r} = {a + b_:.6g}: "
                "the gear point lies on the chord of its bearings (docs/model.md), so the two "
                "weights must sum to 1"
            )
    d = derive(model, check=False)
    for i, rb in ((1, d.rb1), (2, d.rb2)):
        if not lookup(model, f"gear{i}.rho") < rb:
            why = f"the mass centre must lie within the base radius {rb:.6g} m"
            yield _bad(model, f"gear{i}.rho", why)


def validate_solver(solver: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` naming the first solver value that cannot work."""

    def bad(key: str, why: str) -> ConfigError:
        return ConfigError(f"solver.{key}={solver[key]!r}: {why}")

    for key in ("dt", "t_end", "rtol", "atol", "divergence_factor"):
        if not (math.isfinite(solver[key]) and solver[key] > 0):
            raise bad(key, "must be a positive finite number")
    if not (math.isfinite(solver["t_keep"]) and 0 <= solver["t_keep"] < solver["t_end"]):
        raise bad("t_keep", f"must lie in [0, solver.t_end = {solver['t_end']!r})")
    if solver["save_every"] < 1:
        raise bad("save_every", "must be at least 1")
    try:
        Grid.from_solver(solver["dt"], solver["t_end"], solver["t_keep"], solver["save_every"])
    except ValueError as e:
        raise ConfigError(str(e)) from None


def validate(config: Mapping[str, Any]) -> None:
    """The checks of the values themselves (model and solver), well under a millisecond
    (no equilibrium, no integration, none of the heavy imports of ``gearpipe.simulate``)."""
    derive(config["model"])
    validate_solver(config["solver"])
