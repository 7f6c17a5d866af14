"""What counts as divergence: the deviation from the static equilibrium, torsional
rigid-body rotation removed, against a limit scaled to the static deflections."""

from __future__ import annotations

import numba
import numpy as np
import pytest

from gearpipe import kernel as K
from gearpipe import params
from gearpipe.config import load, load_model
from gearpipe.equilibrium import coordinate_scales, static_equilibrium, static_scale
from gearpipe.integrate import DivergenceError, Grid, Guard, rk4
from gearpipe.simulate import run


def test_limit_scales_with_the_static_problem(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    """The scale is the largest static deflection (74 um in the base case, the mesh-side
    torsional deflection) and grows with the load; angles are lengths over a base radius."""
    base = static_scale(q_eq, base_p)
    assert 5e-5 < base < 1e-4
    p = params.pack(load_model(["model.Td=2e4"]))
    heavy = static_scale(static_equilibrium(p), p)
    assert heavy > 20 * base
    s = coordinate_scales(q_eq, base_p)
    assert s[K.I_Y1] == base and s[K.I_TH2] == pytest.approx(base / base_p[K.P_RB2])
    assert s[K.I_THD] == pytest.approx(base / base_p[K.P_RB1])


def test_rigid_rotation_is_not_divergence(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    """10 rad of rigid-body rotation passes; an elastic deviation just above the limit
    fails, in the compiled check and in its Python twin alike."""
    g = Guard.around_equilibrium(q_eq, base_p, 100.0)
    u = params.rigid_body_mode(base_p)
    rng = np.random.default_rng(5)
    for _ in range(20):
        dq = rng.uniform(-1, 1, K.NDOF) * g.limit
        dq -= (g.w @ dq) * u  # elastic only
        dq *= 0.99 / np.max(np.abs(dq) / g.limit)  # just inside the limit
        q = q_eq + dq + rng.uniform(-10, 10) * u
        assert not g.exceeded(q)
        assert not K.deviation_exceeded(q, g.q_ref, g.u, g.w, g.inv_limit)
        j = int(rng.integers(K.NDOF))
        q[j] += 2.5 * g.limit[j]  # an angle moved alone is mostly elastic (twist)
        assert g.exceeded(q)
        assert K.deviation_exceeded(q, g.q_ref, g.u, g.w, g.inv_limit)
    q = q_eq.copy()
    q[K.I_X2] = np.nan
    assert K.deviation_exceeded(q, g.q_ref, g.u, g.w, g.inv_limit) and g.exceeded(q)


def test_a_deviation_exactly_at_the_limit_passes_in_both_checks() -> None:
    """The limit itself is allowed (|d| <= limit), in the compiled check and in its Python
    twin: a power of two, so that |d| / limit is exactly 1 in floating point."""
    limit = 2.0**-10
    g = Guard.absolute(limit)
    for j in range(K.NDOF):
        for sign in (1.0, -1.0):
            q = np.zeros(K.NSTATE)
            q[j] = sign * limit
            assert not g.exceeded(q)
            assert not K.deviation_exceeded(q, g.q_ref, g.u, g.w, g.inv_limit)
            q[j] = sign * np.nextafter(limit, 1.0)
            assert g.exceeded(q) and K.deviation_exceeded(q, g.q_ref, g.u, g.w, g.inv_limit)


# with NUMBA_DISABLE_JIT=1 (kernel mutation runs) math.cos(inf) raises where compiled code
# returns nan: the test is about the compiled guard
@pytest.mark.skipif(numba.config.DISABLE_JIT, reason="needs compiled math (nan, not ValueError)")
def test_non_finite_state_fails_at_the_first_step(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    s0 = np.concatenate([q_eq, np.zeros(K.NDOF)])
    s0[K.NDOF + K.I_Y2] = np.inf
    grid = Grid(dt=2e-5, n_steps=100, save_every=1, first_saved=0)
    g = Guard.around_equilibrium(q_eq, base_p, 100.0)
    with pytest.raises(DivergenceError, match=r"became non-finite") as info:
        rk4(s0, base_p, grid, g, progress=False)
    assert info.value.t == pytest.approx(2e-5)


@pytest.mark.parametrize("coordinate", ["x1", "yb3", "theta2"])
def test_the_non_finite_coordinate_is_named(base_p: np.ndarray, q_eq: np.ndarray,
                                            coordinate: str) -> None:
    """A NaN in one coordinate is named as that coordinate, not as the first of those whose
    deviation it spoils through the rigid-body projection (constant torque: w . dq is NaN)."""
    g = Guard.around_equilibrium(q_eq, base_p, 10.0)
    assert np.any(g.w)  # the rigid-body rotation is projected out
    s = np.concatenate([q_eq, np.zeros(K.NDOF)])
    s[K.COORDS.index(coordinate)] = np.nan
    e = g.error(0.1, s)
    assert e.coordinate == coordinate and str(e).endswith(f"{coordinate} became non-finite")


@pytest.mark.parametrize("solver", ["rk4", "dop853"])
def test_message_names_coordinate_amount_and_setting(solver: str) -> None:
    """Eccentricity 1 mm on gear 2 with a limit of 1 x the static scale: y2 swings out."""
    over = ["model.gear2.rho=1e-3", "solver.t_end=0.05", "solver.t_keep=0.04",
            "solver.divergence_factor=1", f"solver={solver}"]  # fmt: skip
    with pytest.raises(DivergenceError) as info:
        run(load(over))
    e = info.value
    msg = str(e)
    assert "solver.divergence_factor = 1" in msg and "y2 deviates" in msg
    assert e.coordinate == "y2" and 0 < e.t < 0.05
    assert abs(e.deviation) >= e.limit * (1 - 1e-9) > 0  # DOP853: the event root, at it
    # where it crossed: RK4 at the first step beyond (y2 moves ~1e-3 of the limit a step),
    # DOP853 at the root of its terminal event
    assert abs(e.deviation) < e.limit * (1.01 if solver == "rk4" else 1 + 1e-6)
    assert e.limit == pytest.approx(1e-3)  # static scale = rho2 = 1 mm here
    run(load([*over[:3], "solver.divergence_factor=100", f"solver={solver}"]))  # passes


def test_base_case_runs_20_s_through_the_drift() -> None:
    """20 s with the defaults (1e6 RK4 steps, constant torque): the rigid-body drift of
    theta2 grows past the old 10 mrad limit, the vibration about equilibrium does not."""
    ds = run(load(["solver.t_end=20", "solver.t_keep=19.9", "solver.progress=false"]))
    assert float(ds.time[-1]) == pytest.approx(20 - 1e-4)
    assert ds.attrs["driver"] == "constant_torque"
    rigid = ds.theta_rigid.values
    assert rigid.min() < -0.05  # the drift (about -0.09 rad)
    elastic = ds.theta2.values - rigid
    assert abs(elastic.mean() - float(ds.theta2_static)) < 2e-5
    assert np.ptp(elastic) < 1e-3


def test_heavy_load_runs_to_the_end() -> None:
    """Td = 2e4 N m: theta_l = -0.0165 rad statically, far above the old 10 mrad."""
    ds = run(load(["model.Td=2e4", "solver.progress=false"]))
    assert float(ds.theta_l_static) < -0.015
    assert float(ds.time[-1]) == pytest.approx(1.6 - 1e-4)
    assert np.all(np.isfinite(ds.y2.values))


def test_under_speed_control_the_rigid_rotation_counts() -> None:
    """The controller grounds the mode: a rigid rotation away from the held angle is a
    deviation like any other, and the message does not claim it was removed."""
    p = params.pack(load_model(["model/driver=speed_control"]))
    q = static_equilibrium(p)
    g = Guard.around_equilibrium(q, p, 100.0)
    u = params.rigid_body_mode(p)
    assert not np.any(g.w)
    assert not g.exceeded(q + 1e-3 * u)
    bad = q + 10.0 * u
    assert g.exceeded(bad) and K.deviation_exceeded(bad, g.q_ref, g.u, g.w, g.inv_limit)
    msg = str(g.error(1.0, bad))
    assert "deviates from the static equilibrium" in msg and "not counted" not in msg
