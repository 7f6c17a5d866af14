"""``dataset.build`` on synthetic columns (no integration): every variable comes from its own
column of the states and forces, the optional mesh variables and the contact fractions follow
the mesh options, and the scalar coordinates hold the swept parameters."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import yaml

from gearpipe import dataset, params
from gearpipe import kernel as K
from gearpipe.config import job_config, load


def synthetic(overrides: list[str], contact: np.ndarray | None = None
              ) -> tuple[Any, np.ndarray, np.ndarray]:  # fmt: skip
    """A dataset of 8 samples whose column j of the states holds j + 0.5 (+ 100 k for sample
    k) and column j of the forces 1000 + j (+ 100 k), the contact column ``contact``."""
    config = job_config(load(overrides))
    n = 8 if contact is None else contact.size
    rows = 100.0 * np.arange(n)[:, None]
    states = np.arange(K.NSTATE)[None, :] + 0.5 + rows
    forces = 1000.0 + np.arange(K.NFORCE)[None, :] + rows
    if contact is not None:
        forces[:, K.FORCE_NAMES.index("mesh_contact")] = contact
    times = 1.0 + 1e-4 * np.arange(n)
    d = params.derive(config["model"])
    ds = dataset.build(times, states, forces, config, yaml.safe_dump(config), d)
    return ds, states, forces


def test_every_variable_is_its_own_column() -> None:
    ds, states, forces = synthetic([])
    for i, name in enumerate(K.COORDS):
        np.testing.assert_array_equal(ds[name].values, states[:, i], err_msg=name)
        np.testing.assert_array_equal(ds[f"{name}_dot"].values, states[:, K.NDOF + i],
                                      err_msg=name)  # fmt: skip
    for i, name in enumerate(K.FORCE_NAMES[:10]):
        np.testing.assert_array_equal(ds[name].values, forces[:, i], err_msg=name)
    np.testing.assert_array_equal(ds.time.values, 1.0 + 1e-4 * np.arange(8))


def test_units_of_coordinates_velocities_and_forces() -> None:
    ds, _, _ = synthetic([])
    for name in K.COORDS:
        angle = name.startswith("theta")
        assert ds[name].attrs["units"] == ("rad" if angle else "m"), name
        assert ds[f"{name}_dot"].attrs["units"] == ("rad/s" if angle else "m/s"), name
        assert ds[f"{name}_dot"].attrs["long_name"] == "rate of " + ds[name].attrs["long_name"]
    assert ds.delta.attrs["units"] == "m"
    for name in ("Fm", *(f"F{a}{i}" for i in range(1, 5) for a in "xy")):
        assert ds[name].attrs["units"] == "N", name


def test_mesh_variables_only_with_their_options() -> None:
    ds, _, _ = synthetic([])  # paper's mesh: constant km, no backlash
    assert "km_t" not in ds and "mesh_contact" not in ds
    assert not any(k.startswith("mesh_") for k in ds.attrs)
    ds, _, forces = synthetic(["model.mesh.tvms=rectangular"])
    np.testing.assert_array_equal(ds.km_t.values, forces[:, K.FORCE_NAMES.index("km_t")])
    assert ds.km_t.attrs["units"] == "N/m"
    assert "mesh_contact" not in ds and "mesh_separated_fraction" not in ds.attrs


def test_contact_fractions_count_the_samples_of_each_state() -> None:
    # 10 samples: 5 drive side, 3 separated, 2 back side
    contact = np.array([1, 0, 0, -1, 1, 1, 0, -1, 1, 1], dtype=float)
    ds, _, _ = synthetic(["model.mesh.backlash=1e-5"], contact)
    np.testing.assert_array_equal(ds.mesh_contact.values, contact)
    assert ds.mesh_contact.attrs["units"] == "1"
    assert ds.attrs["mesh_separated_fraction"] == pytest.approx(0.3, abs=1e-15)
    assert ds.attrs["mesh_back_contact_fraction"] == pytest.approx(0.2, abs=1e-15)
    assert "km_t" not in ds


def test_scalar_coordinates_hold_the_swept_parameters() -> None:
    over = ["model.n1=730", "model.gear1.rho=2e-4", "model.gear2.rho=3e-4",
            "model.bearing1.gamma0=4e-6", "model.bearing2.gamma0=5e-6", "model.Td=900"]
    ds, _, _ = synthetic(over)
    expected = {"n1": (730.0, "rpm"), "rho1": (2e-4, "m"), "rho2": (3e-4, "m"),
                "gamma01": (4e-6, "m"), "gamma02": (5e-6, "m"), "Td": (900.0, "N m")}
    for name, (value, units) in expected.items():
        assert ds[name].dims == () and float(ds[name]) == value, name
        assert ds[name].attrs["units"] == units, name
    a = ds.attrs
    assert a["fm_Hz"] == pytest.approx(730 * 100 / 60) and a["f1_Hz"] == pytest.approx(730 / 60)
    assert a["f2_Hz"] == pytest.approx(730 / 60 * 100 / 25)
    assert a["Conventions"] == "CF-1.11"


@pytest.mark.parametrize("state, separated, back", [(0.0, 1.0, 0.0), (-1.0, 0.0, 1.0),
                                                    (1.0, 0.0, 0.0)])  # fmt: skip
def test_contact_fractions_of_a_single_sample(state: float, separated: float, back: float
                                              ) -> None:  # fmt: skip
    """One stored sample: each fraction is 0 or 1."""
    ds, _, _ = synthetic(["model.mesh.backlash=1e-5"], np.array([state]))
    assert ds.attrs["mesh_separated_fraction"] == separated
    assert ds.attrs["mesh_back_contact_fraction"] == back
