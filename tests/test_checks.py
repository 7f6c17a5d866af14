"""The physical checks of a model (gearpipe.checks): every schema field has a rule, every
float must be finite, and the geometry must describe a gear pair on ball bearings."""

from __future__ import annotations

import copy
import dataclasses
import math
import re
from typing import Any

import pytest

from gearpipe import checks, params
from gearpipe.config import ModelConfig
from gearpipe.equilibrium import static_equilibrium
from gearpipe.params import ConfigError


def _set(model: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    out = copy.deepcopy(model)
    *head, last = path.split(".")
    node = out
    for part in head:
        node = node[part]
    node[last] = value
    return out


def test_the_base_model_passes(base_model: dict[str, Any]) -> None:
    params.validate_model(base_model)


def test_every_schema_field_has_a_rule() -> None:
    """A new field of ModelConfig must be given a rule (or stated free) in checks.RULES."""
    leaves = {path for path, _ in checks.schema_fields(ModelConfig)}
    assert leaves == set(checks.RULES)
    assert len(leaves) == 8 + 2 * 4 + 2 * 4 + 2 * 7 + 8 + 4 + 6  # ... mesh, damping, driver


@dataclasses.dataclass
class Inner:
    a: float = 0.0
    n: int = 1


@dataclasses.dataclass
class Outer:
    x: float | None = None
    inner: Inner = dataclasses.field(default_factory=Inner)
    name: str = ""


def test_the_float_list_is_walked_from_the_schema() -> None:
    assert list(checks.schema_fields(Outer)) == [
        ("x", float | None), ("inner.a", float), ("inner.n", int), ("name", str)
    ]  # fmt: skip
    assert {"Tl", "mesh.e_m", "mesh.phi_e", "Td", "bearing1.R"} <= set(checks.FLOAT_FIELDS)
    assert "bearing1.Nb" not in checks.FLOAT_FIELDS


@pytest.mark.parametrize("path", checks.FLOAT_FIELDS)
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_every_float_must_be_finite(base_model: dict[str, Any], path: str, value: float) -> None:
    pattern = rf"^model\.{re.escape(path)}=(nan|inf|-inf): must be a finite number$"
    with pytest.raises(ConfigError, match=pattern):
        params.validate_model(_set(base_model, path, value))


def test_a_null_load_torque_is_allowed(base_model: dict[str, Any]) -> None:
    assert base_model["Tl"] is None
    params.validate_model(_set(base_model, "Tl", -190.0))


BAD = [
    ("bearing1.r", 0.3, "inner race radius must be below the outer, R = 0.25"),
    ("bearing2.r", 0.125, "inner race radius must be below the outer"),
    ("bearing1.R", 0.1, "model.bearing1.r=0.2: the inner race radius must be below"),
    ("bearing1.r", 0.0, "must be positive"),
    ("bearing1.Nb", 2, "Nb >= 3"),
    ("bearing2.Nb", 1, "Nb >= 3"),
    ("bearing1.Nb", 29, "do not fit on the pitch circle of radius (R + r)/2 = 0.225 m"),
    ("bearing1.gamma0", 0.05, "below the ball diameter R - r = 0.05 m"),
    ("bearing2.gamma0", 0.03, "below the ball diameter R - r = 0.025 m"),
    ("shaft1.xi_first", 0.4, "model.shaft1.xi_first=0.4 + model.shaft1.xi_second=0.5 = 0.9"),
    ("shaft2.xi_second", 1.0, "must sum to 1"),
    ("shaft2.xi_second", 1.5, "a position weight must lie in [0, 1]"),
    ("gear2.rho", 0.1, "within the base radius 0.0939693 m"),
    ("n1", 0.0, "must be positive (r/min)"),
    ("n1", -500.0, "must be positive (r/min)"),
    ("module", 0.0, "must be positive"),
    ("gear1.z", 0, "must be at least 1"),
    ("Jl", 0.0, "must be positive"),
    ("gear1.J", -1.0, "must be positive"),
    ("pressure_angle_deg", 90.0, "(0, 90) degrees"),
    ("mesh.e_r", -1e-6, "must not be negative"),
    ("g", -9.81, "must not be negative"),
    ("damping.xi_t", 1.0, "[0, 1)"),
]


@pytest.mark.parametrize("path, value, why", BAD)
def test_bad_values_are_named(base_model: dict[str, Any], path: str, value: Any, why: str) -> None:
    with pytest.raises(ConfigError) as info:
        params.validate_model(_set(base_model, path, value))
    message = str(info.value)
    assert message.startswith("model.") and why in message, message
    assert "\n" not in message


@pytest.mark.parametrize(
    "path, value",
    [("bearing1.Nb", 3), ("bearing1.Nb", 28), ("bearing2.gamma0", 1e-4), ("Td", -800.0),
     ("mesh.e_m", -2e-5), ("shaft1.xi_first", 0.25), ("gear1.rho", 0.0)],
)  # fmt: skip
def test_limits_that_are_allowed(base_model: dict[str, Any], path: str, value: Any) -> None:
    model = _set(base_model, path, value)
    if path == "shaft1.xi_first":
        model = _set(model, "shaft1.xi_second", 0.75)
    params.validate_model(model)


def test_three_balls_carry_the_load(base_model: dict[str, Any]) -> None:
    """Nb = 3, the smallest count the rule allows, has a static equilibrium."""
    model = _set(_set(base_model, "bearing1.Nb", 3), "bearing2.Nb", 3)
    q = static_equilibrium(params.pack(model))
    assert all(math.isfinite(v) for v in q)


def test_the_ball_count_stops_at_the_kernels_table(base_model: dict[str, Any]) -> None:
    """Nb = kernel.NB_MAX = 48 is allowed and 49 is not, on races where 153 balls would fit
    (R = 0.25 m, r = 0.24 m): the table of pitch angles, not the geometry, is the limit."""
    from gearpipe.kernel import NB_MAX

    assert NB_MAX == 48
    thin = _set(_set(base_model, "bearing1.r", 0.24), "bearing1.gamma0", 1e-6)
    checks.check_model(_set(thin, "bearing1.Nb", 48))
    with pytest.raises(ConfigError, match=r"model.bearing1.Nb=49: must be at most 48 "):
        checks.check_model(_set(thin, "bearing1.Nb", 49))


def test_optional_and_plain_schema_types() -> None:
    """``_base`` reads ``X | None`` and ``typing.Optional[X]`` as (X, optional) and leaves
    any other type, a union without None or a generic, whole and not optional."""
    import typing

    assert checks._base(float | None) == (float, True)
    assert checks._base(typing.Optional[float]) == (float, True)  # noqa: UP045
    assert checks._base(int | str) == (int | str, False)
    assert checks._base(list[str]) == (list[str], False)
    assert checks._base(float) == (float, False)


def test_type_names_for_messages() -> None:
    assert checks.type_name(checks.field_type("model.gear1.m")) == "a float"
    assert checks.type_name(checks.field_type("model.Tl")) == "a float or null"
    assert checks.type_name(checks.field_type("model.bearing1.Nb")) == "an integer"
    assert checks.type_name(checks.field_type("solver.method")) == "one of rk4, dop853"
    assert checks.field_type("model.gear1.mass") is None
