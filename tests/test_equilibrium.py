"""Static equilibrium: residual ~ 0, support reaction = weight, pinned rigid-body mode,
and the closed-form static deflections of the shafts and mesh."""

from __future__ import annotations

import numpy as np
import pytest
import reference as R
from reference import mass_matrix

from gearpipe import kernel as K
from gearpipe import params
from gearpipe.config import load_model
from gearpipe.equilibrium import (
    static_equilibrium,
    static_parameters,
    static_residual,
    support_reaction,
)


def test_residual_vanishes(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    res = static_residual(q_eq, base_p)
    weight = (base_p[K.P_M1] + base_p[K.P_M2]) * base_p[K.P_G]
    assert np.abs(res).max() < 1e-8 * weight


def test_support_reaction_equals_weight(
    base_model: dict, base_p: np.ndarray, q_eq: np.ndarray
) -> None:
    m = base_model
    weight = m["g"] * (
        m["gear1"]["m"] + m["gear2"]["m"] + 2 * m["bearing1"]["mb"] + 2 * m["bearing2"]["mb"]
    )
    assert support_reaction(q_eq, base_p) == pytest.approx(weight, rel=1e-10)


def test_closed_form_static_deflections(
    base_model: dict, base_p: np.ndarray, q_eq: np.ndarray
) -> None:
    """Shaft bending carries gear weight and mesh force; torsion carries Td; the mesh
    deflection is Td/(rb1 km) (static sag and twist in closed form)."""
    m, d = base_model, params.derive(base_model)
    fm = m["Td"] / d.rb1
    q = dict(zip(K.COORDS, q_eq))
    chord1 = 0.5 * (q["yb1"] + q["yb2"])
    chord2 = 0.5 * (q["yb3"] + q["yb4"])
    ks1, ks2 = m["shaft1"]["ks"], m["shaft2"]["ks"]
    assert q["y1"] - chord1 == pytest.approx(-(m["gear1"]["m"] * m["g"] + fm) / ks1, rel=1e-9)
    assert q["y2"] - chord2 == pytest.approx(-(m["gear2"]["m"] * m["g"] - fm) / ks2, rel=1e-9)
    assert q["theta_d"] - q["theta1"] == pytest.approx(m["Td"] / m["shaft1"]["kt"], rel=1e-9)
    assert q["theta2"] - q["theta_l"] == pytest.approx(200.0 / 2.5e7, rel=1e-9)  # Tl = Td z2/z1
    delta = q["y1"] - q["y2"] + d.rb1 * q["theta1"] - d.rb2 * q["theta2"] - m["mesh"]["e_m"]
    assert delta == pytest.approx(fm / m["mesh"]["km"], rel=1e-9)
    assert abs(q["x1"]) < 1e-15 and abs(q["x2"]) < 1e-15  # symmetric ball sets at t = 0


def test_rigid_body_mode_is_pinned(base_p: np.ndarray, q_eq: np.ndarray) -> None:
    u = params.rigid_body_mode(base_p)
    M = mass_matrix(0.0, q_eq, static_parameters(base_p))
    assert abs(u @ M @ q_eq) < 1e-12 * np.abs(M @ q_eq).sum() * np.abs(u).max()


def test_clearance_and_zero_clearance() -> None:
    """A clearance of 5 um sags the bearings by at least 5 um more (every ball must close
    its gap) and by less than 1.3 times that (the loaded zone narrows a little)."""
    q0 = None
    for gamma in (0.0, 5e-6):
        p = params.pack(load_model([f"model.bearing1.gamma0={gamma}"]))
        q = static_equilibrium(p)
        if q0 is None:
            q0 = q
        else:
            dy = q[K.I_YB1] - q0[K.I_YB1]
            assert -1.3 * 5e-6 < dy < -5e-6


@pytest.mark.parametrize("driver", ["constant_torque", "speed_control"])
def test_oracle_sees_no_static_force(driver: str) -> None:
    """The equilibrium found with production's helpers is one for the independent numpy
    model too (tests/reference.py), for both drivers."""
    p = params.pack(load_model([f"model/driver={driver}"]))
    q = static_equilibrium(p)
    res = R.generalized_forces(0.0, q, np.zeros(K.NDOF), static_parameters(p))
    weight = (p[K.P_M1] + p[K.P_M2]) * p[K.P_G]
    assert np.abs(res).max() < 1e-8 * weight


@pytest.mark.parametrize("overrides", [[], ["model/driver=speed_control"], ["model.Td=2e4"]])
def test_the_force_balance_guess_is_the_equilibrium(overrides: list[str]) -> None:
    """At t = 0 the static problem decouples gear by gear: each bearing carries its chord
    share of its gear's weight and mesh load (its own balls at t = 0), the shafts bend by
    force/ks and twist by torque/kt, and the mesh deflects by F/km. So the closed-form guess
    is already the solution that Powell's method refines (to ~1e-12 relative)."""
    from gearpipe.config import load_model
    from gearpipe.equilibrium import initial_guess, static_parameters

    p = params.pack(load_model(overrides))
    q = static_equilibrium(p)
    guess = initial_guess(static_parameters(p))
    loaded = np.abs(q) > 1e-12
    assert loaded.sum() >= 9
    np.testing.assert_allclose(guess[loaded], q[loaded], rtol=1e-9)
    np.testing.assert_allclose(guess[~loaded], q[~loaded], atol=1e-12)


def test_support_reaction_is_the_kernels_vertical_ball_force(base_p: np.ndarray,
                                                            q_eq: np.ndarray) -> None:
    """At any configuration (here each ring displaced sideways as well as down) the support
    reaction is the sum of the kernel's vertical ball forces with the cages at t = 0."""
    q = q_eq.copy()
    q[[K.I_XB1, K.I_XB2, K.I_XB3, K.I_XB4]] = [2e-5, -1.5e-5, 1e-5, -3e-5]
    from gearpipe.equilibrium import BEARINGS

    total = 0.0
    for ix, iy, ikb in BEARINGS:
        off = ikb - K.P_KB1
        total += K.bearing_force(q[ix], q[iy], 1.0, 0.0, int(base_p[K.P_NB1 + off]),
                                 base_p[K.P_KB1 + off], base_p[K.P_GAM1 + off])[1]  # fmt: skip
    assert support_reaction(q, base_p) == pytest.approx(total, rel=1e-12)
    assert abs(support_reaction(q, base_p) - support_reaction(q_eq, base_p)) > 1.0  # N


@pytest.mark.parametrize("over", [[], ["model/driver=speed_control", "model.Tl=600"]])
def test_static_mesh_load_is_the_mesh_force_at_equilibrium(over: list[str]) -> None:
    """``static_mesh_load`` (N) is the mesh force of the static equilibrium: Td/rb1 with the
    constant-torque driver, Tl/rb2 under speed control (the controller balances Tl)."""
    from gearpipe.equilibrium import static_mesh_load

    p = params.pack(load_model(over))
    s = np.concatenate([static_equilibrium(p), np.zeros(K.NDOF)])
    fm = K.forces(np.zeros(1), s[None, :], static_parameters(p))[0, 0]
    assert static_mesh_load(p) == pytest.approx(fm, rel=1e-6)


@pytest.mark.parametrize("load", [1500.0, -700.0, 0.5, -0.5, 0.0])
def test_a_bearing_sag_carries_its_load(base_p: np.ndarray, load: float) -> None:
    """The vertical ring displacement of the initial guess makes the balls push with the
    load (N, + up), small loads and a zero load (no sag) included."""
    from gearpipe.equilibrium import _ball_force, _bearing_sag

    y = _bearing_sag(load, base_p, K.P_KB1)
    assert _ball_force(0.0, y, base_p, K.P_KB1)[1] == pytest.approx(load, rel=1e-9, abs=1e-9)
    if load == 0.0:
        assert y == 0.0
