"""gearpipe.params on its own: the option checks that run before any equilibrium (each
value just past its bound, both sides), and what the packed parameters say of the mesh.

The schema checks of gearpipe.checks often stop a bad value first; these call params'
functions directly, so that its own checks (used by ``derive`` for any mapping, not only a
composed configuration) are tested too."""

from __future__ import annotations

import copy
import dataclasses
import math
from typing import Any

import pytest

from gearpipe import kernel as K
from gearpipe import params
from gearpipe.config import MeshConfig, load_model
from gearpipe.params import ConfigError


@pytest.fixture(scope="module")
def base() -> dict[str, Any]:
    return load_model()


def with_mesh(model: dict[str, Any], **mesh: Any) -> dict[str, Any]:
    out = copy.deepcopy(model)
    out["mesh"].update(mesh)
    return out


def with_driver(model: dict[str, Any], **driver: Any) -> dict[str, Any]:
    out = copy.deepcopy(model)
    out["driver"].update(driver)
    return out


@pytest.mark.parametrize("ratio", [0.5, 0.999, math.inf, math.nan])
def test_a_tvms_ratio_below_one_or_not_finite_is_refused(base: dict, ratio: float) -> None:
    with pytest.raises(ConfigError, match=r"^model\.mesh\.tvms_ratio="):
        params.validate_mesh(with_mesh(base, tvms_ratio=ratio))


def test_a_tvms_ratio_of_one_is_a_constant_stiffness(base: dict) -> None:
    model = with_mesh(base, tvms="rectangular", tvms_ratio=1.0)
    params.validate_mesh(model)
    ks, kd = params.mesh_levels(model)
    assert ks == kd == pytest.approx(model["mesh"]["km"], rel=1e-15)


@pytest.mark.parametrize("eps", [0.0, -1.5, math.inf, math.nan])
def test_a_given_contact_ratio_must_be_positive_and_finite(base: dict, eps: float) -> None:
    with pytest.raises(ConfigError, match=r"^model\.mesh\.contact_ratio=.*positive finite"):
        params.validate_mesh(with_mesh(base, contact_ratio=eps))


def test_the_contact_ratio_message_says_where_it_came_from(base: dict) -> None:
    """Outside (1, 2] for the rectangular model: a given value is named as given; one from
    the geometry (14.5 deg pressure angle, 60 and 60 teeth: eps = 2.19) says so."""
    params.validate_mesh(with_mesh(base, contact_ratio=0.5))  # tvms none: any positive one
    with pytest.raises(ConfigError, match=r"contact_ratio=2\.5: must lie in \(1, 2\]"):
        params.validate_mesh(with_mesh(base, tvms="rectangular", contact_ratio=2.5))
    model = with_mesh(base, tvms="rectangular", contact_ratio=None)
    model.update(pressure_angle_deg=14.5)
    model["gear1"]["z"] = model["gear2"]["z"] = 60
    with pytest.raises(ConfigError, match=r"contact_ratio=2\.18\d* \(from the geometry\)"):
        params.validate_mesh(model)


@pytest.mark.parametrize("bl", [-1e-9, -math.inf, math.nan])
def test_a_negative_or_non_finite_backlash_is_refused(base: dict, bl: float) -> None:
    with pytest.raises(ConfigError, match=r"^model\.mesh\.backlash="):
        params.validate_mesh(with_mesh(base, backlash=bl))
    params.validate_mesh(with_mesh(base, backlash=0.0))


@pytest.mark.parametrize("key", ["bandwidth_Hz", "damping_ratio"])
@pytest.mark.parametrize("value", [0.0, -0.1, math.nan])
def test_speed_control_needs_a_positive_bandwidth_and_damping(base: dict, key: str,
                                                              value: float) -> None:
    drv = with_driver(base, kind="speed_control", bandwidth_Hz=0.5, damping_ratio=0.7)
    drv["driver"][key] = value
    with pytest.raises(ConfigError, match=rf"^model\.driver\.{key}="):
        params.driver_gains(drv, 1.0)


def test_a_ramp_below_one_rpm_and_shorter_than_a_second_is_valid(base: dict) -> None:
    """n1_end = 0.5 r/min over 0.5 s: slow and short, but a speed and a duration."""
    drv = with_driver(base, kind="speed_control", bandwidth_Hz=0.5, damping_ratio=0.7,
                      n1_end=0.5, ramp_start=0.0, ramp_duration=0.5)
    gain, start, duration = params.speed_ramp(drv)
    assert gain == pytest.approx(0.5 / base["n1"] - 1.0, rel=1e-15)
    assert (start, duration) == (0.0, 0.5)


def test_the_kernels_tvms_flag_is_zero_or_one(base: dict) -> None:
    """The packed flag kernel.PARAM_NAMES documents: 0 the constant km, 1 rectangular."""
    i = K.PARAM_NAMES.index("tvms")
    assert params.pack(base)[i] == 0.0
    assert params.pack(with_mesh(base, tvms="rectangular"))[i] == 1.0


def test_the_mesh_off_values_keep_the_schemas_ratio(base: dict) -> None:
    """A mapping without the mesh options (written before them) gets them off; one that
    names the rectangular model without its ratio gets the schema's default ratio."""
    default = {f.name: f.default for f in dataclasses.fields(MeshConfig)}["tvms_ratio"]
    old = copy.deepcopy(base)
    for k in ("tvms", "tvms_ratio", "contact_ratio", "backlash"):
        del old["mesh"][k]
    assert params.mesh_options(old) == {"tvms": "none", "tvms_ratio": default,
                                        "contact_ratio": None, "backlash": 0.0}
    old["mesh"]["tvms"] = "rectangular"
    assert params.mesh_options(old)["tvms_ratio"] == default == 2.0
