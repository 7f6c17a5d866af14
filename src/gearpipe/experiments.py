"""The paper's runs as Hydra experiments (``conf/experiment/*.yaml``), expanded into points.

A sweep is written once, under ``hydra.sweeper.params`` of its experiment file. ``python -m
gearpipe.simulate -m experiment=NAME`` runs it through Hydra's basic sweeper; :func:`points`
expands the very same jobs (same parser, same Cartesian product, same order) for the
Snakefile. A point is named by its index in that order (``"000"``, ``"001"``, ...); its
parameter values travel in the data as coordinates, never in the file name.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import Enum
from functools import cache
from typing import Any

from omegaconf import Container, DictConfig, OmegaConf

from .config import CONF_DIR, job_config, load, to_yaml
from .params import ConfigError


@dataclass(frozen=True)
class Point:
    """One job of an experiment: its id and the Hydra overrides that compose its config.

    ``swept`` are the overrides that differ between the points of the experiment (the
    product of its sweeps); ``overrides`` is the whole job line, as Hydra's sweeper has it.
    """

    experiment: str
    id: str
    overrides: tuple[str, ...]
    swept: tuple[str, ...] = ()


def names() -> list[str]:
    """Experiment names: the files of ``conf/experiment/``, sorted."""
    return sorted(p.stem for p in (CONF_DIR / "experiment").glob("*.yaml"))


@cache
def _hydra_compose(overrides: tuple[str, ...]) -> DictConfig:
    """``conf/config.yaml`` composed with ``overrides``, its ``hydra`` node included (read
    only: shared by :func:`_hydra_section` and :func:`_composed`, one compose for both)."""
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3", job_name="gearpipe"):
        return compose("config", overrides=list(overrides), return_hydra_config=True)


def _section(cfg: DictConfig) -> tuple[dict[str, str], str | None, str]:
    node = cfg.hydra.sweeper.params
    params = {} if node is None else OmegaConf.to_container(node)
    assert isinstance(params, dict)
    return {str(k): str(v) for k, v in params.items()}, cfg.sweep.axis, str(cfg.sweep.store)


@cache
def _hydra_section(experiment: str | None) -> tuple[dict[str, str], str | None, str]:
    """(``hydra.sweeper.params``, ``sweep.axis``, ``sweep.store``) of one experiment file
    (None: no file)."""
    return _section(_hydra_compose(() if experiment is None else (f"experiment={experiment}",)))


def store(experiment: str) -> str:
    """What each point of an experiment keeps (``sweep.store``: ``full`` or ``summary``,
    :mod:`gearpipe.storage`); ValueError naming the file for another value."""
    from .storage import KINDS

    kind = _hydra_section(experiment)[2]
    if kind not in KINDS:
        raise ValueError(f"conf/experiment/{experiment}.yaml: sweep.store={kind!r}: not one "
                         f"of {list(KINDS)}")
    return kind


def sweep_axis(experiment: str) -> str | None:
    """The coordinate an experiment sweeps (``sweep.axis``), ``None`` for a single run."""
    return _hydra_section(experiment)[1]


def points(experiment: str, overrides: Sequence[str] = ()) -> list[Point]:
    """The jobs of ``python -m gearpipe.simulate -m experiment=NAME *overrides``.

    ``overrides`` are command-line overrides; one that sweeps a key of the file replaces the
    file's values for it (``model.n1=200,600`` runs two speeds), as it does in Hydra.
    """
    if experiment not in names():
        raise ValueError(f"experiment={experiment!r}: no file conf/experiment/{experiment}.yaml")
    return jobs([f"experiment={experiment}", *overrides])


def jobs(overrides: Sequence[str]) -> list[Point]:
    """The jobs of ``python -m gearpipe.simulate -m *overrides``, as Hydra's basic sweeper
    makes them: the sweeps of the experiment file an ``experiment=NAME`` override names
    (``hydra.sweeper.params``), then the command line's, a later value of a key replacing an
    earlier one; the Cartesian product in that order. ``hydra.*`` overrides are left out."""
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper

    parser = _parser()
    given = parser.parse_overrides(without_hydra(overrides))
    named = [o for o in given if o.key_or_group == "experiment" and not o.is_sweep_override()]
    experiment = str(named[-1].value()) if named else None
    # the sweeps of the file, from the composition of the command line's fixed overrides
    # (which _composed then reuses for the points: one compose per experiment)
    fixed = tuple(str(o.input_line) for o in given if not o.is_sweep_override())
    params = _section(_hydra_compose(fixed))[0] if experiment else {}
    lines = [f"{k}={v}" for k, v in params.items()] + [str(o.input_line) for o in given]
    parsed = parser.parse_overrides(lines)
    swept_keys = {o.get_key_element() for o in parsed if o.is_sweep_override()}
    (batch,) = BasicSweeper.split_arguments(parsed, max_batch_size=None)
    width = max(3, len(str(len(batch) - 1)))
    return [
        Point(
            experiment or "",
            f"{i:0{width}d}",
            tuple(job),
            tuple(o for o in job if o.split("=", 1)[0] in swept_keys),
        )
        for i, job in enumerate(batch)
    ]


def without_hydra(overrides: Sequence[str]) -> list[str]:
    """The overrides that are not Hydra's own (``hydra.verbose=true``, ``hydra/launcher=x``)."""
    parsed = _parser().parse_overrides(list(overrides))
    return [str(o.input_line) for o in parsed
            if o.key_or_group.split(".")[0].split("/")[0] != "hydra"]  # fmt: skip


@cache
def _composed(fixed: tuple[str, ...]) -> DictConfig:
    """``load(fixed)``: the composition of :func:`jobs` without its ``hydra`` node, checked
    against the schema."""
    from omegaconf import open_dict

    from .config import check_schema

    cfg = copy.deepcopy(_hydra_compose(fixed))
    with open_dict(cfg):
        del cfg["hydra"]
    check_schema(cfg)
    return cfg


@cache
def _plain(fixed: tuple[str, ...]) -> dict[str, Any] | None:
    """``job_config`` of :func:`_composed`, or None when one of its values is an
    interpolation (``${times:10,${model.gear1.rho}}``), which a swept value can change."""
    raw = OmegaConf.to_container(_composed(fixed), resolve=False)
    assert isinstance(raw, dict)
    text = repr({k: raw[k] for k in ("model", "solver")})
    return None if "${" in text else job_config(_composed(fixed))


@cache
def _parser() -> Any:
    """Hydra's override parser (built once: building it costs more than parsing a line)."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    return OverridesParser.create()


def compose_point(p: Point) -> DictConfig:
    """The composed configuration of a point, as ``load(p.overrides)`` gives it.

    The experiment's fixed part is composed once and each swept ``key=value`` is applied to
    a copy, as Hydra applies a value override (typed by its parser, checked by the schema):
    about 100 times faster than a compose per point, so a Snakefile with a hundred points
    parses in a second. Group overrides (``solver=dop853``) are never swept this way: they
    go through a full compose. ``tests/test_experiments.py`` checks both routes agree.
    """
    swept = _value_overrides(p)
    if swept is None:
        return load(p.overrides)
    cfg = copy.deepcopy(_composed(_fixed(p)))
    for o in swept:
        OmegaConf.update(cfg, o.key_or_group, o.value(), merge=True)
    return cfg


_GROUPS = ("model", "solver", "spectrum", "experiment")


def _value_overrides(p: Point) -> list[Any] | None:
    """The point's swept overrides, parsed, or None when one of them is not a plain value
    override (a group such as ``solver=dop853``, a package): those need a full compose."""
    swept = _parser().parse_overrides(list(p.swept))
    if any(o.package is not None or "/" in o.key_or_group or o.key_or_group in _GROUPS
           for o in swept):
        return None
    return swept


def _fixed(p: Point) -> tuple[str, ...]:
    """The overrides the points of an experiment share (composed once, :func:`_composed`)."""
    return tuple(o for o in p.overrides if o not in p.swept)


def config(p: Point) -> dict[str, Any]:
    """The resolved job configuration (model and solver) of a point, as plain types."""
    return _copy(_config(p))


def _copy(value: Any) -> Any:
    """A deep copy of plain configuration data (dicts, lists, scalars), as
    ``copy.deepcopy`` makes it, five times faster (a thousand points are copied at every
    start of the Snakefile); anything else goes through ``copy.deepcopy``."""
    if isinstance(value, dict):
        return {k: _copy(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_copy(v) for v in value]
    if value is None or isinstance(value, (str, int, float)):
        return value  # immutable (bool is an int)
    return copy.deepcopy(value)


@cache
def _config(p: Point) -> dict[str, Any]:
    """:func:`compose_point` then ``job_config``, without copying the composed experiment:
    each swept value is set on the shared composition (typed and checked by the schema as
    Hydra sets it), read back resolved and the raw value put back. Where no value of the
    experiment is an interpolation, the values read back are put in a copy of its resolved
    configuration (0.3 ms a point); otherwise the whole is resolved again, so that the values
    tied to a swept one follow (1 ms), against 5 ms for a copy of the composition."""
    swept = _value_overrides(p)
    if swept is None:
        return job_config(load(p.overrides))
    cfg, plain = _composed(_fixed(p)), _plain(_fixed(p))
    saved: list[tuple[DictConfig, str, Any]] = []
    try:
        values = {}
        for o in swept:
            key = o.key_or_group
            parent, _, leaf = key.rpartition(".")
            node = OmegaConf.select(cfg, parent) if parent else cfg
            if isinstance(node, DictConfig) and leaf in node:
                saved.append((node, leaf, node._get_node(leaf)._value()))  # raw: "${..}" kept
            OmegaConf.update(cfg, key, o.value(), merge=True)
            value = OmegaConf.select(cfg, key)
            if isinstance(value, Container):
                value = OmegaConf.to_container(value, resolve=True, enum_to_str=True)
            values[key] = value
        if plain is None or not all(k.split(".")[0] in plain for k in values):
            return job_config(cfg)
        out = _copy(plain)
        for key, value in values.items():
            *path, leaf = key.split(".")
            node = out
            for k in path:
                node = node[k]
            node[leaf] = value.name if isinstance(value, Enum) else value
        return out
    finally:
        for node, leaf, raw in reversed(saved):
            node[leaf] = raw


def clear_caches() -> None:
    """Forget every composition (after ``CONF_DIR`` changed, in the tests)."""
    for f in (_hydra_compose, _hydra_section, _composed, _plain, _config):
        f.cache_clear()


def validate_points(points: Iterable[Point]) -> None:
    """Raise :class:`~gearpipe.params.ConfigError` in one line naming the experiment, the
    point and the parameter of the first point whose configuration cannot run.

    The checks are those of ``checks.validate`` (model and solver values, 0.1 ms a point;
    composing the points, which the Snakefile's ``point_config`` needs anyway, costs far
    more), not the static equilibrium: the Snakefile calls this at every start, also in
    each cluster job, where loading the numba kernel would cost more than every check.
    """
    from .checks import validate

    for p in points:
        try:
            validate(_config(p))  # read only: no copy
        except ConfigError as e:
            swept = f" ({' '.join(p.swept)})" if p.swept else ""
            name = p.experiment or "(none)"
            raise ConfigError(f"experiment {name}, point {p.id}{swept}: {e}") from None


def config_yaml(p: Point) -> str:
    """:func:`config` as YAML text (what a Snakemake rule keeps in its ``params``)."""
    return to_yaml(config(p))


def spectrum_settings(overrides: Sequence[str] = ()) -> dict[str, Any]:
    """The resolved ``spectrum`` section (window, detrend)."""
    cfg = OmegaConf.to_container(load(overrides).spectrum, resolve=True, enum_to_str=True)
    assert isinstance(cfg, dict)
    return cfg
