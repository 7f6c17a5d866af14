"""One simulation run (config -> equilibrium -> integration -> Dataset), and its command.

    python -m gearpipe.simulate [overrides] output=run.nc
    python -m gearpipe.simulate -m model.n1=300,500,700      # one file per run

Bad input (an unknown key, a value of the wrong type, a non-physical parameter, a
configuration without static equilibrium, a step above the RK4 stability limit, an output
path that cannot be written or that the jobs of a multirun would share) and a diverging run
end with exit status 2, one line on stderr naming the parameter or the time of blow-up, and
no output file. Every job of a multirun is checked before the first one runs.
"""

from __future__ import annotations

import logging
import os
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
from omegaconf import DictConfig, OmegaConf

from . import dataset
from . import kernel as K
from .checks import validate
from .config import CONF_DIR, UnknownKeyError, check_schema, job_config, to_yaml
from .equilibrium import EquilibriumError, static_equilibrium
from .integrate import DivergenceError, Grid, dop853, rk4
from .linear import modes, rk4_stability_limit
from .params import ConfigError, derive, pack

log = logging.getLogger("gearpipe.simulate")

#: errors that are the user's input or the physics, reported in one line
USER_ERRORS = (ConfigError, DivergenceError, EquilibriumError)

# ``${pid:}`` in hydra.sweep.dir (conf/config.yaml): with the microseconds of ``${now:}`` it
# gives every multirun its own directory, even two started at the same instant
OmegaConf.register_new_resolver("pid", os.getpid, replace=True)


def _static_start(config: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, float, str]:
    """:func:`validate`, the packed parameters, the static equilibrium q0 (else
    :class:`EquilibriumError`), the RK4 stability limit there (s) and the method; raises
    :class:`ConfigError` if RK4's step is above that limit."""
    validate(config)
    model, solver = config["model"], config["solver"]
    p = pack(model)
    q0 = static_equilibrium(p)
    dt_max = rk4_stability_limit(q0, p)
    method = str(getattr(solver["method"], "value", solver["method"]))  # Enum or its name
    if method == "rk4" and solver["dt"] > dt_max:
        raise ConfigError(
            f"solver.dt={solver['dt']!r}: above the RK4 stability limit {dt_max:.4g} s of "
            "the system linearised at equilibrium"
        )
    return p, q0, dt_max, method


def validate_static(config: Mapping[str, Any]) -> None:
    """:func:`validate`, then what needs the static equilibrium: that it exists (else
    :class:`EquilibriumError`) and, for RK4, that the step is below the stability limit of
    the system linearised there. About 3 ms once the kernel is loaded; no integration."""
    _static_start(config)


def check_output(output: str) -> None:
    """Raise :class:`ConfigError` unless a file can be written at ``output``: not a
    directory, and its folder exists (and takes a new file) or can be created."""
    path = Path(output)

    def bad(why: str) -> ConfigError:
        return ConfigError(f"output={output!r}: {why}")

    if output.endswith(("/", os.sep)) or path.is_dir():
        raise bad("is a directory, not a file")
    folder = path.parent
    if folder.is_dir():
        try:
            with tempfile.TemporaryFile(dir=folder):
                pass
        except OSError as e:
            raise bad(f"cannot create a file in {str(folder)!r} ({e.strerror})") from None
        return
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise bad(f"{str(existing)!r} is not a directory")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise bad(f"cannot create {str(folder)!r}: {str(existing)!r} is not writable")


def run(cfg: DictConfig | Mapping[str, Any],
        initial_state: np.ndarray | None = None) -> xr.Dataset:
    """Simulate one configuration and return its Dataset (nothing is written).

    ``initial_state`` (32 values: q in m and rad, then q' in m/s and rad/s) replaces the
    default start, the static equilibrium at rest (a continuation sweep starts each point
    from the previous one's final state, ``gearpipe.continuation``).

    Besides the time series, the Dataset holds the static equilibrium ``<name>_static``
    (m, rad), the rigid-body mode ``rigid_body_mode_<theta>`` and the rigid-body component
    of every stored state, ``theta_rigid`` (rad, as an angle of gear 2).
    """
    from .equilibrium import coordinate_scales, static_parameters, static_scale
    from .inertia import rigid_body_projection
    from .integrate import Guard

    config: dict[str, Any] = job_config(cfg) if isinstance(cfg, DictConfig) else dict(cfg)
    p, q0, dt_max, method = _static_start(config)
    model, solver = config["model"], config["solver"]
    d = derive(model)
    grid = Grid.from_solver(solver["dt"], solver["t_end"], solver["t_keep"], solver["save_every"])
    s0 = np.concatenate([q0, np.zeros(K.NDOF)])
    if initial_state is not None:
        s0 = np.array(initial_state, dtype=float).reshape(K.NSTATE)
    factor = float(solver["divergence_factor"])
    guard = Guard.around_equilibrium(q0, p, factor)
    t0 = time.perf_counter()
    if method == "rk4":
        times, states = rk4(s0, p, grid, guard, progress=solver.get("progress"))
    elif method == "dop853":
        times, states = dop853(s0, p, grid, guard, solver["rtol"], solver["atol"])
    else:  # pragma: no cover - the schema's Enum rejects it first
        raise ConfigError(f"solver.method={method!r}: unknown")
    elapsed = time.perf_counter() - t0
    forces = K.forces(times, states, p)
    freqs = modes(q0, p).frequencies
    driver = str(model.get("driver", {}).get("kind", "constant_torque"))
    controlled = d.ki > 0
    extra = {
        "integrator": method,
        "natural_frequencies_Hz": freqs,
        "natural_frequencies_note": "undamped, linearised at the static equilibrium at t = 0 "
        "(first: torsional rigid-body mode; with speed control the controller's mode)",
        "rk4_stability_limit_s": dt_max,
        "initial_state": "static equilibrium (gravity, torques, mean transmission error, "
        "clearance; balls at t = 0); torsional rigid-body mode "
        + ("fixed by the speed controller (Td - ki theta_d = Tl rb1/rb2)" if controlled
           else "pinned by u^T M q = 0"),
        "driver": driver,
        "driver_kp_N_m_s_per_rad": d.kp,
        "driver_ki_N_m_per_rad": d.ki,
        "divergence_factor": factor,
        "static_scale_m": static_scale(q0, p),
        "divergence_note": "diverged: a coordinate deviates from the static equilibrium "
        + ("" if controlled else "(torsional rigid-body rotation removed) ")
        + "by more than divergence_factor x static_scale_m (angles: over their base radius)",
    }
    if initial_state is not None:
        extra["initial_state"] = "given by the caller (initial_state of simulate.run)"
    # static equilibrium, rigid-body mode and component: what consumers would recompute
    scales = coordinate_scales(q0, p)
    more: dict[str, Any] = {}
    for i, name in enumerate(K.COORDS):
        unit = "rad" if name.startswith("theta") else "m"
        more[f"{name}_static"] = ((), float(q0[i]), {
            "units": unit, "long_name": f"static equilibrium of {name} (initial state)",
            "divergence_limit": factor * float(scales[i]),
            "divergence_limit_note": f"largest allowed deviation from it ({unit})"})  # fmt: skip
    u, w = rigid_body_projection(static_parameters(p))
    for i in (K.I_THD, K.I_TH1, K.I_TH2, K.I_THL):
        more[f"rigid_body_mode_{K.COORDS[i]}"] = ((), float(u[i] / u[K.I_TH2]), {
            "units": "1", "long_name": f"{K.COORDS[i]} component of the torsional rigid-body "
            "mode (rad per rad of theta2)"})  # fmt: skip
    more["theta_rigid"] = ("time", states[:, : K.NDOF] @ w * u[K.I_TH2], {
        "units": "rad", "long_name": "torsional rigid-body component of the configuration "
        "(u^T M q / u^T M u, as an angle of the driven gear)"})  # fmt: skip
    ds = dataset.build(times, states, forces, config, to_yaml(config), d, extra, more)
    log.debug("integrated %d steps in %.3f s", grid.n_steps, elapsed)
    return ds


def simulate_to_file(cfg: DictConfig | Mapping[str, Any], output: str | Path) -> Path:
    """Simulate and write the NetCDF file atomically; returns the path."""
    return dataset.write(run(cfg), output)


def _output_path(cfg: DictConfig) -> Path:
    """The file to write: ``output`` as given for a single run; in a multirun a relative
    (or missing) ``output`` is taken inside each job's directory, so runs never collide."""
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    hc = HydraConfig.get()
    job_dir = Path(hc.runtime.output_dir)
    out = cfg.get("output")
    if out is None:
        return job_dir / "run.nc"
    path = Path(out)
    if hc.mode == RunMode.MULTIRUN and not path.is_absolute():
        return job_dir / path
    return path


def _fail(message: str) -> None:
    print(f"gearpipe.simulate: error: {message}", file=sys.stderr)
    sys.exit(2)


def _app(cfg: DictConfig) -> None:
    out = _output_path(cfg)
    t0 = time.perf_counter()
    try:
        check_schema(cfg)
        simulate_to_file(cfg, out)
    except (*USER_ERRORS, UnknownKeyError) as e:
        _fail(str(e))
    log.info("wrote %s in %.2f s", out, time.perf_counter() - t0)


def _composition_message(e: BaseException) -> str:
    """One line from a Hydra/OmegaConf composition error."""
    from omegaconf.errors import ConfigAttributeError, ConfigKeyError, ValidationError

    from .checks import field_type, type_name

    cause = e.__cause__ or (None if e.__suppress_context__ else e.__context__)
    if isinstance(cause, (ConfigKeyError, ConfigAttributeError)) and cause.full_key:
        reason = str(cause.msg).strip().splitlines()[0]
        return f"unknown parameter '{cause.full_key}' ({reason})"
    if isinstance(cause, ValidationError) and cause.full_key:
        expected = field_type(cause.full_key)
        if expected is not None:
            return f"{cause.full_key}={cause.value!r}: not {type_name(expected)}"
    lines = [str(e).strip().splitlines()[0]] if str(e).strip() else []
    if cause is not None and str(cause).strip():
        lines.append(str(cause).strip().splitlines()[0])
    return " ".join(lines) or type(e).__name__


def prevalidate(argv: Sequence[str]) -> None:
    """Compose and check every job of a command line before Hydra runs any.

    A multirun is expanded as Hydra's sweeper expands it (``experiments.jobs``: the
    experiment file's sweeps, then the command line's, full product), so an unknown key, a
    mistyped or non-physical value, a missing static equilibrium, an RK4 step above the
    stability limit or an unwritable ``output`` ends the command with one line (exit status
    2) before job 0 starts. In a multirun an absolute ``output`` that two jobs would share
    is refused: a relative one is taken inside each job's directory.
    """
    from . import experiments

    if any(a in ("-h", "--help", "--hydra-help", "--info", "-i") for a in argv):
        return
    multirun = any(a in ("-m", "--multirun") for a in argv)
    overrides = [a for a in argv if not a.startswith("-") and "=" in a]
    try:
        if multirun:
            jobs = experiments.jobs(overrides)
        else:
            jobs = [experiments.Point("", "0", tuple(experiments.without_hydra(overrides)))]
    except Exception as e:  # Hydra's parser and composition raise several types
        _fail(_composition_message(e))
    configs: list[dict[str, Any]] = []
    outputs: dict[str, int] = {}
    for job in jobs:
        try:
            cfg = experiments.compose_point(job)
            config = job_config(cfg)
            out = cfg.output
        except Exception as e:
            _fail(_composition_message(e))
        try:
            validate(config)
            if out is not None:
                _check_job_output(str(out), multirun)
        except ConfigError as e:
            _fail(str(e))
        configs.append(config)
        if multirun and out is not None and Path(str(out)).is_absolute():
            outputs[str(out)] = outputs.get(str(out), 0) + 1
    for out, count in outputs.items():
        if count > 1:
            _fail(f"output={out!r}: {count} jobs of this multirun would write this one file; "
                  "give a relative path (each job writes it in its own directory)")  # fmt: skip
    for i, (job, config) in enumerate(zip(jobs, configs)):
        try:
            validate_static(config)
        except ConfigError as e:
            _fail(str(e))
        except EquilibriumError as e:
            which = f"job {i} of the multirun" if multirun else "the run"
            given = " ".join(job.overrides) or "no overrides"
            _fail(f"no static equilibrium for {which} ({given}): {e}")


def _check_job_output(out: str, multirun: bool) -> None:
    if multirun and not Path(out).is_absolute():
        if os.path.normpath(out).startswith(".."):
            raise ConfigError(f"output={out!r}: in a multirun a relative path must stay inside "
                              "each job's directory (no leading '..')")  # fmt: skip
        return
    check_output(out)


def main() -> None:
    """Entry point of ``python -m gearpipe.simulate``."""
    import hydra

    prevalidate(sys.argv[1:])
    app = hydra.main(config_path=str(CONF_DIR), config_name="config", version_base="1.3")(_app)
    app()


if __name__ == "__main__":
    main()
