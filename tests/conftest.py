"""Shared fixtures: the base configuration, its packed parameters and equilibrium."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from gearpipe import params
from gearpipe.config import load_model
from gearpipe.equilibrium import static_equilibrium


@pytest.fixture(scope="session")
def base_model() -> dict[str, Any]:
    return load_model()


@pytest.fixture(scope="session")
def base_p(base_model: dict[str, Any]) -> np.ndarray:
    return params.pack(base_model)


@pytest.fixture(scope="session")
def q_eq(base_p: np.ndarray) -> np.ndarray:
    return static_equilibrium(base_p)
