"""The edges of every rule of gearpipe.checks: the last value accepted and the first one
refused, for the model's rules, its cross-field geometry and the solver's settings."""

from __future__ import annotations

import copy
import math
from typing import Any

import pytest

from gearpipe import checks, params
from gearpipe.params import ConfigError


def _set(model: dict[str, Any], **values: Any) -> dict[str, Any]:
    out = copy.deepcopy(model)
    for path, value in values.items():
        *head, last = path.split("__")
        node = out
        for part in head:
            node = node[part]
        node[last] = value
    return out


#: (path, accepted at the edge, refused at the edge, words of the refusal)
EDGES = [
    ("n1", 1e-3, 0.0, "must be positive"),
    ("module", 1e-4, -1e-4, "must be positive"),
    ("pressure_angle_deg", 89.0, 0.0, "(0, 90) degrees"),
    ("pressure_angle_deg", 1.0, 90.0, "(0, 90) degrees"),
    ("g", 0.0, -1e-9, "must not be negative"),
    ("Jd", 1e-6, 0.0, "must be positive"),
    ("gear1__z", 1, 0, "must be at least 1"),
    ("gear2__rho", 0.0, -1e-9, "must not be negative"),
    ("gear2__m", 1e-3, 0.0, "must be positive"),
    ("shaft1__ks", 1.0, 0.0, "must be positive"),
    ("shaft2__kt", 1.0, -1.0, "must be positive"),
    ("bearing1__Nb", 3, 2, "Nb >= 3"),
    ("bearing2__kb", 1.0, 0.0, "must be positive"),
    ("bearing1__gamma0", 0.0, -1e-9, "must not be negative"),
    ("bearing2__mb", 1e-3, 0.0, "must be positive"),
    ("bearing1__kbx", 1.0, 0.0, "must be positive"),
    ("mesh__km", 1.0, 0.0, "must be positive"),
    ("mesh__e_r", 0.0, -1e-12, "must not be negative"),
    ("mesh__tvms_ratio", 1.0, 0.999, "must be at least 1"),
    ("mesh__backlash", 0.0, -1e-9, "must not be negative"),
    ("damping__xi_m", 0.0, -1e-3, "[0, 1)"),
    ("damping__xi_b", 0.999, 1.0, "[0, 1)"),
]


@pytest.mark.parametrize("path, ok, bad, why", EDGES)
def test_each_rule_at_its_edge(base_model: dict[str, Any], path: str, ok: Any, bad: Any,
                               why: str) -> None:  # fmt: skip
    checks.check_model(_set(base_model, **{path: ok}))
    with pytest.raises(ConfigError) as e:
        checks.check_model(_set(base_model, **{path: bad}))
    assert str(e.value).startswith(f"model.{path.replace('__', '.')}={bad!r}: ")
    assert why in str(e.value)


@pytest.mark.parametrize("i", [1, 2])
def test_position_weights_at_the_ends_of_the_chord(base_model: dict[str, Any], i: int) -> None:
    """xi in [0, 1] (the gear at a bearing is allowed) and xi_first + xi_second = 1 to 1e-9."""
    s = f"shaft{i}"
    checks.check_model(_set(base_model, **{f"{s}__xi_first": 0.0, f"{s}__xi_second": 1.0}))
    checks.check_model(_set(base_model, **{f"{s}__xi_first": 1.0, f"{s}__xi_second": 0.0}))
    checks.check_model(_set(base_model, **{f"{s}__xi_first": 0.3,
                                           f"{s}__xi_second": 0.7 + 5e-10}))  # fmt: skip
    with pytest.raises(ConfigError, match=f"model.{s}.xi_second=1.01: a position weight"):
        checks.check_model(_set(base_model, **{f"{s}__xi_first": 0.0,
                                               f"{s}__xi_second": 1.01}))  # fmt: skip
    with pytest.raises(ConfigError, match=f"model.{s}.xi_first=-0.01: a position weight"):
        checks.check_model(_set(base_model, **{f"{s}__xi_first": -0.01,
                                               f"{s}__xi_second": 0.5}))  # fmt: skip
    with pytest.raises(ConfigError, match="must sum to 1"):
        checks.check_model(_set(base_model, **{f"{s}__xi_first": 0.3,
                                               f"{s}__xi_second": 0.7 + 2e-9}))  # fmt: skip


@pytest.mark.parametrize("i", [1, 2])
def test_bearing_geometry_edges(base_model: dict[str, Any], i: int) -> None:
    """r < R; gamma0 below the ball diameter R - r; Nb balls of diameter R - r fit on the
    pitch circle (R + r)/2 while the angle they subtend, 2 asin((R - r)/(R + r)), fits
    Nb times in 2 pi."""
    b = f"bearing{i}"
    R = base_model[b]["R"]
    with pytest.raises(ConfigError, match=f"model.{b}.r={R!r}: the inner race"):
        checks.check_model(_set(base_model, **{f"{b}__r": R}))
    r = base_model[b]["r"]
    gap = R - r
    checks.check_model(_set(base_model, **{f"{b}__gamma0": 0.999 * gap}))
    with pytest.raises(ConfigError, match=f"model.{b}.gamma0={gap!r}: must be below"):
        checks.check_model(_set(base_model, **{f"{b}__gamma0": gap}))
    fit = math.floor(math.pi / math.asin(gap / (R + r)))
    checks.check_model(_set(base_model, **{f"{b}__Nb": fit}))
    with pytest.raises(ConfigError, match=f"model.{b}.Nb={fit + 1}: .*at most {fit}\\)$"):
        checks.check_model(_set(base_model, **{f"{b}__Nb": fit + 1}))


@pytest.mark.parametrize("i", [1, 2])
def test_eccentricity_within_the_base_radius(base_model: dict[str, Any], i: int) -> None:
    d = params.derive(base_model, check=False)
    rb = d.rb1 if i == 1 else d.rb2
    checks.check_model(_set(base_model, **{f"gear{i}__rho": 0.999 * rb}))
    with pytest.raises(ConfigError, match=f"model.gear{i}.rho=.*within the base radius"):
        checks.check_model(_set(base_model, **{f"gear{i}__rho": rb}))


def test_the_first_bad_bearing_is_named_and_the_second_checked(base_model: dict[str, Any]
                                                               ) -> None:  # fmt: skip
    """An inner race too large on bearing 1 stops its other checks, not bearing 2's."""
    m = _set(base_model, bearing2__gamma0=1.0)
    with pytest.raises(ConfigError, match=r"^model\.bearing2\.gamma0=1\.0: must be below"):
        checks.check_model(m)
    with pytest.raises(ConfigError, match=r"^model\.bearing1\.r=0\.3: the inner race"):
        checks.check_model(_set(m, bearing1__r=0.3))


SOLVER = {"dt": 2e-5, "t_end": 1.6, "t_keep": 1.0, "save_every": 5, "rtol": 1e-9,
          "atol": 1e-12, "divergence_factor": 10.0}  # fmt: skip


def test_the_base_solver_passes() -> None:
    checks.validate_solver(SOLVER)
    checks.validate_solver(dict(SOLVER, t_keep=0.0, save_every=1))


@pytest.mark.parametrize("key", ["dt", "t_end", "rtol", "atol", "divergence_factor"])
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf])
def test_solver_values_must_be_positive_and_finite(key: str, value: float) -> None:
    with pytest.raises(ConfigError) as e:
        checks.validate_solver(dict(SOLVER, **{key: value}))
    assert str(e.value) == f"solver.{key}={value!r}: must be a positive finite number"


@pytest.mark.parametrize("t_keep", [1.6, 2.0, -1e-4, math.nan])
def test_the_kept_window_must_start_before_the_end(t_keep: float) -> None:
    with pytest.raises(ConfigError) as e:
        checks.validate_solver(dict(SOLVER, t_keep=t_keep))
    assert str(e.value) == f"solver.t_keep={t_keep!r}: must lie in [0, solver.t_end = 1.6)"


def test_save_every_and_the_sampling_grid() -> None:
    with pytest.raises(ConfigError, match=r"^solver.save_every=0: must be at least 1$"):
        checks.validate_solver(dict(SOLVER, save_every=0))
    with pytest.raises(ConfigError, match=r"^solver.t_end=1.60005: not a multiple"):
        checks.validate_solver(dict(SOLVER, t_end=1.60005))
