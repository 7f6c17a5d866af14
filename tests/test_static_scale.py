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
