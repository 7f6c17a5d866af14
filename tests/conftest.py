"""Shared fixtures: the base configuration, its packed parameters and equilibrium; with
pytest-xdist (``pytest -n 2``, ``make test``), the kernel compiled once before the workers
start, and the longest files handed out first."""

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


def pytest_configure(config: pytest.Config) -> None:
    """Under ``-n N``, in the controller only: compile the numba kernel (or load it from the
    cache) once, so the workers load it from the on-disk cache instead of compiling it
    side by side."""
    workers = getattr(config.option, "numprocesses", None)
    if hasattr(config, "workerinput") or not workers:
        return
    from gearpipe import simulate
    from gearpipe.config import job_config, load

    simulate.run(job_config(load(["solver.t_end=0.002", "solver.t_keep=0.001",
                                  "solver.progress=false"])))  # fmt: skip


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """On xdist workers: files with Snakemake tests first, then files with slow tests, so
    the longest files start first and no worker is left alone with one at the end (same
    order on every worker; a plain run keeps the file order)."""
    if not hasattr(config, "workerinput"):
        return
    weight: dict[object, int] = {}
    for item in items:
        marks = {m.name for m in item.iter_markers()}
        w = 2 if "workflow" in marks else 1 if "slow" in marks else 0
        weight[item.path] = max(weight.get(item.path, 0), w)
    items.sort(key=lambda item: -weight[item.path])
