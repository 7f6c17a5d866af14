"""The driver models (group model/driver): constant torque (the paper) and PI speed
control T_d = Td - kp theta_d' - ki theta_d; the equilibrium each one fixes; what the run
stores about it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gearpipe import dataset, params
from gearpipe import kernel as K
from gearpipe.config import load, load_model
from gearpipe.equilibrium import static_equilibrium, static_parameters, static_residual
from gearpipe.inertia import rigid_body_projection
from gearpipe.linear import modes
from gearpipe.params import ConfigError
from gearpipe.simulate import run

SPEED = ["model/driver=speed_control"]


def test_constant_torque_is_the_default_and_has_no_gains(base_p: np.ndarray) -> None:
    assert load_model()["driver"]["kind"] == "constant_torque"
    assert base_p[K.P_KP] == 0.0 and base_p[K.P_KI] == 0.0


def test_gains_follow_the_bandwidth_and_damping_ratio() -> None:
    """ki = J w_c^2, kp = 2 zeta w_c J with J the rigid chain's inertia referred to the
    driver; the undamped linearised system then has its lowest mode at the bandwidth."""
    model = load_model([*SPEED, "model.driver.bandwidth_Hz=0.5", "model.driver.damping_ratio=0.6"])
    d = params.derive(model)
    rb1, rb2 = d.rb1, d.rb2
    j = model["Jd"] + model["gear1"]["J"] + (model["gear2"]["J"] + model["Jl"]) * (rb1 / rb2) ** 2
    wc = 2 * math.pi * 0.5
    assert d.J_rigid == pytest.approx(j, rel=1e-14)
    assert d.ki == pytest.approx(j * wc**2, rel=1e-14)
    assert d.kp == pytest.approx(2 * 0.6 * wc * j, rel=1e-14)
    p = params.pack(model)
    f = modes(static_equilibrium(p), p).frequencies
    assert f[0] == pytest.approx(0.5, rel=1e-3)  # the controller's mode
    assert f[1] > 20  # the elastic modes stay where they were


@pytest.mark.parametrize("over", [["model.driver.bandwidth_Hz=0"],
                                  ["model.driver.damping_ratio=null"]])  # fmt: skip
def test_speed_control_needs_positive_settings(over: list[str]) -> None:
    with pytest.raises(ConfigError, match=over[0].split("=")[0]):
        params.derive(load_model([*SPEED, *over]))


def test_speed_control_equilibrium_holds_the_driver() -> None:
    """The controller fixes theta_d: 0 when Tl balances Td, otherwise the integral term
    supplies the difference, Td - ki theta_d = Tl rb1/rb2. All 16 equations balance."""
    p = params.pack(load_model(SPEED))
    q = static_equilibrium(p)
    assert abs(q[K.I_THD]) < 1e-12
    assert np.abs(static_residual(q, p)).max() < 1e-6
    p2 = params.pack(load_model([*SPEED, "model.Tl=190"]))
    q2 = static_equilibrium(p2)
    expected = (p2[K.P_TD] - 190 * p2[K.P_RB1] / p2[K.P_RB2]) / p2[K.P_KI]
    assert q2[K.I_THD] == pytest.approx(expected, rel=1e-8)
    assert np.abs(static_residual(q2, p2)).max() < 1e-6
    assert static_parameters(p2)[K.P_TL] == 190  # the configured load, not the balancing one
    # the elastic part is the constant-torque one: only the rigid-body offset differs
    p0 = params.pack(load_model())
    q0 = static_equilibrium(p0)
    u, w = rigid_body_projection(static_parameters(p0))
    np.testing.assert_allclose(q - (w @ q) * u, q0, rtol=1e-7, atol=1e-13)


def test_run_stores_equilibrium_mode_and_rigid_component(tmp_path) -> None:
    ds = run(load([*SPEED, "solver.t_end=0.1", "solver.t_keep=0.05"]))
    p = params.pack(load_model(SPEED))
    q = static_equilibrium(p)
    _, w = rigid_body_projection(static_parameters(p))
    for i, name in enumerate(K.COORDS):
        v = ds[f"{name}_static"]
        assert float(v) == q[i]
        assert v.attrs["units"] == ("rad" if name.startswith("theta") else "m")
        assert v.attrs["long_name"]
    rb1, rb2 = p[K.P_RB1], p[K.P_RB2]
    assert float(ds.rigid_body_mode_theta_d) == pytest.approx(rb2 / rb1)
    assert float(ds.rigid_body_mode_theta_l) == 1.0
    states = np.stack([ds[c].values for c in K.COORDS], axis=1)
    np.testing.assert_allclose(ds.theta_rigid.values, states @ w * rb1, rtol=1e-12)
    assert ds.theta_rigid.attrs["units"] == "rad"
    assert ds.attrs["driver"] == "speed_control" and ds.attrs["driver_ki_N_m_per_rad"] > 0
    back = dataset.read(dataset.write(ds, tmp_path / "run.nc"))
    assert float(back.theta2_static) == q[K.I_TH2]
    for name in back.variables:
        assert back[name].attrs.get("units") and back[name].attrs.get("long_name"), name


@pytest.mark.slow
def test_speed_control_keeps_the_rigid_body_angle_bounded_over_100_s() -> None:
    """100 s of the base case (5e6 RK4 steps): under constant torque the rigid-body angle
    of theta2 would reach about -2 rad (-0.09 rad at 20 s, growing as t^2); under speed
    control it stays within 1 mrad of its static value (measured: 0.3 mrad) and does not
    drift (trend over the last 0.6 s, five periods of f1, below 1 urad)."""
    ds = run(load([*SPEED, "solver.t_end=100", "solver.t_keep=99.4", "solver.save_every=50",
                   "solver.progress=false"]))  # fmt: skip
    p = params.pack(load_model(SPEED))
    _, w = rigid_body_projection(static_parameters(p))
    q_static = np.array([float(ds[f"{c}_static"]) for c in K.COORDS])
    rigid_static = float(w @ q_static) * p[K.P_RB1]  # theta_rigid of the equilibrium
    rigid = ds.theta_rigid.values
    assert float(ds.time[-1]) == pytest.approx(100 - 1e-3)
    assert np.abs(rigid - rigid_static).max() < 1e-3
    t = ds.time.values
    slope = np.polyfit(t - t.mean(), rigid, 1)[0]  # rad/s; constant torque: ~ -0.05
    assert abs(slope) * 0.6 < 1e-6


RAMP = ["model/driver=speed_ramp", "model.n1=200"]


def test_speed_ramp_gain_start_and_duration() -> None:
    """(n1_end/n1 - 1, ramp_start, ramp_duration) of the run-up; ramp_start null is 0 s and
    any start >= 0 is allowed."""
    assert params.speed_ramp(load_model(RAMP)) == (1000.0 / 200.0 - 1.0, 0.5, 20.0)
    assert params.speed_ramp(load_model(RAMP + ["model.driver.ramp_start=null"]))[1] == 0.0
    assert params.speed_ramp(load_model(RAMP + ["model.driver.ramp_start=0.25"]))[1] == 0.25
    assert params.speed_ramp(load_model(["model.n1=200"])) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("over, name", [
    ("model.driver.n1_end=0", "model.driver.n1_end=0.0"),
    ("model.driver.ramp_start=-0.1", "model.driver.ramp_start=-0.1"),
    ("model.driver.ramp_duration=0", "model.driver.ramp_duration=0.0"),
    ("model.driver.ramp_duration=null", "model.driver.ramp_duration=None"),
])  # fmt: skip
def test_a_ramp_that_cannot_run_is_named(over: str, name: str) -> None:
    with pytest.raises(ConfigError, match=f"^{name}: "):
        params.speed_ramp(load_model([*RAMP, over]))


def test_a_slow_controller_is_still_speed_control() -> None:
    """Any integral gain grounds the rigid-body rotation: a 0.01 Hz controller, whose
    ki = J w_c^2 is below 1 N m/rad, is speed control for the static problem too."""
    from gearpipe.equilibrium import speed_controlled

    p = params.pack(load_model([*SPEED, "model.driver.bandwidth_Hz=0.01"]))
    assert 0.0 < p[K.P_KI] < 1.0
    assert speed_controlled(p)
    assert not speed_controlled(params.pack(load_model()))
