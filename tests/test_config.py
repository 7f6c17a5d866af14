"""Configuration: the override paths users sweep, typed schema, derived quantities."""

from __future__ import annotations

import math

import pytest
from hydra.errors import ConfigCompositionException
from omegaconf.errors import ValidationError

from gearpipe import params
from gearpipe.config import load, load_model

SWEPT = {
    "model.n1": 700.0,
    "model.gear1.rho": 4e-6,
    "model.gear2.rho": 4e-5,
    "model.bearing1.gamma0": 1e-6,
    "model.bearing2.gamma0": 2e-6,
    "model.Td": 900.0,
    "solver.dt": 1e-5,
    "solver.t_end": 0.5,
    "solver.t_keep": 0.2,
}


@pytest.mark.parametrize("path, value", SWEPT.items())
def test_override_paths_exist(path: str, value: float) -> None:
    cfg = load([f"{path}={value}"])
    node = cfg
    for part in path.split("."):
        node = node[part]
    assert node == value


def test_output_override() -> None:
    assert load(["output=run.nc"]).output == "run.nc"
    assert load([]).output is None


def test_unknown_key_and_wrong_type_fail_at_load() -> None:
    with pytest.raises(ConfigCompositionException):
        load(["model.gear1.mass=1"])
    with pytest.raises((ConfigCompositionException, ValidationError)):
        load(["model.n1=fast"])
    with pytest.raises((ConfigCompositionException, ValidationError)):
        load(["solver.method=euler"])


def test_solver_group() -> None:
    assert load(["solver=dop853"]).solver.method.name == "dop853"


def test_derived_quantities_of_the_base_case() -> None:
    """READING decisions 1-3 and the frequencies quoted by the paper."""
    d = params.derive(load_model())
    assert d.rb1 == pytest.approx(0.3759, abs=5e-5)
    assert d.rb2 == pytest.approx(0.0940, abs=5e-5)
    assert d.n2 == pytest.approx(2000.0)
    assert d.f1 == pytest.approx(8.333, abs=1e-3)
    assert d.f2 == pytest.approx(33.333, abs=1e-3)
    assert d.fm == pytest.approx(833.333, abs=1e-3)
    assert d.f3 == pytest.approx(51.85, abs=5e-3)
    assert d.f4 == pytest.approx(148.15, abs=5e-3)
    assert d.Tl == pytest.approx(800 * d.rb2 / d.rb1)
    me = 44.4 * 0.207 / (44.4 * d.rb2**2 + 0.207 * d.rb1**2)
    assert d.cm == pytest.approx(2 * 0.1 * math.sqrt(6e8 * me))
    assert d.cb1 == pytest.approx(2 * 0.01 * math.sqrt(6e10 * 115.2))


def test_speed_override_moves_every_frequency() -> None:
    d = params.derive(load_model(["model.n1=700"]))
    assert (d.f1, d.f2, d.fm) == pytest.approx((700 / 60, 2800 / 60, 700 * 100 / 60))
    assert d.f3 == pytest.approx(14 * (2 * math.pi * 700 / 60) * 0.2 / 0.45 / (2 * math.pi))
