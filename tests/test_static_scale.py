"""The static length scale of the divergence limit ignores the torsional rigid-body rotation
(it is not a deflection): adding any rotation along u to the equilibrium leaves it as it is."""

from __future__ import annotations

import numpy as np
import pytest

from gearpipe import kernel as K
from gearpipe import params
from gearpipe.config import load_model
from gearpipe.equilibrium import coordinate_scales, static_equilibrium, static_scale


@pytest.mark.parametrize("driver", ["constant_torque", "speed_control"])
def test_static_scale_ignores_a_rigid_body_rotation(driver: str) -> None:
    p = params.pack(load_model([f"model/driver={driver}"]))
    q = static_equilibrium(p)
    u = params.rigid_body_mode(p)
    base = static_scale(q, p)
    for a in (-0.3, 1e-4, 2.0):  # rad per m of base radius: up to a whole turn and more
        assert static_scale(q + a * u, p) == pytest.approx(base, rel=1e-9)
    np.testing.assert_allclose(coordinate_scales(q + 0.5 * u, p), coordinate_scales(q, p),
                               rtol=1e-9)  # fmt: skip
    # a deflection does count: moving gear 1 along the line of action by 10x the scale
    bent = q.copy()
    bent[K.I_Y1] += 10 * base
    assert static_scale(bent, p) > 5 * base


def test_static_scale_counts_the_whole_transmission_error() -> None:
    """The transmission error's reach is e_m + |e_r| (eq 5): with an amplitude e_r larger
    than every deflection and clearance, the scale is exactly e_m + |e_r| (a sign slip,
    e_m - |e_r|, would drop it from the candidates)."""
    p = params.pack(load_model(["model.mesh.e_r=2e-3"]))
    q = static_equilibrium(p)
    assert static_scale(q, p) == pytest.approx(p[K.P_EM] + 2e-3, rel=1e-12)


def test_a_finite_residual_that_does_not_vanish_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    """If the root finder stops away from the equilibrium (a finite residual of newtons), the
    static problem fails with EquilibriumError naming the residual, instead of handing the
    integrator a wrong initial state."""
    from types import SimpleNamespace

    from gearpipe import equilibrium as EQ

    def stuck(fun, z0, **kwargs):  # scipy.optimize.root's form
        return SimpleNamespace(x=np.asarray(z0) * 0.5, message="stopped early (test)")

    monkeypatch.setattr(EQ, "root", stuck)
    p = params.pack(load_model([]))
    with pytest.raises(EQ.EquilibriumError, match=r"largest residual force .* stopped early"):
        EQ.static_equilibrium(p)
