"""Every experiment file composes, its sweep has the size the paper needs, and the Snakefile's
expansion (gearpipe.experiments) is the job list Hydra's multirun runs."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from gearpipe import experiments as E
from gearpipe import spectra
from gearpipe.config import CONF_DIR, job_config, load
from gearpipe.params import ConfigError, lookup

SHORT = ["solver.t_end=0.02", "solver.t_keep=0.01"]


def test_the_paper_experiments_exist() -> None:
    assert {"fig04", "fig06", "fig09", "speed", "eccentricity", "clearance"} <= set(E.names())


@pytest.mark.parametrize("name", E.names())
def test_every_experiment_composes(name: str) -> None:
    ps = E.points(name)
    axis = E.sweep_axis(name)
    configs = [E.config(p) for p in ps]
    assert all(c["model"]["n1"] > 0 for c in configs)
    if axis is None:
        assert len(ps) == 1
        return
    assert axis in spectra.AXES
    values = [[lookup(c["model"], path) for path in _paths(axis)] for c in configs]
    assert len({v[0] for v in values}) == len(ps), "every point has its own value"
    assert all(len(set(v)) == 1 for v in values), "tied parameters move together"


def _paths(axis: str) -> list[str]:
    from gearpipe.dataset import SCALAR_COORDS

    path = {name: p for name, p, *_ in SCALAR_COORDS}
    return [path[m] for m in spectra.AXES[axis]]


def test_single_runs_are_the_papers_cases() -> None:
    base = E.config(E.points("fig04")[0])["model"]
    assert base == job_config(load())["model"]  # Figures 4-5: Table 1 itself
    assert E.config(E.points("fig06")[0])["model"]["n1"] == 700.0
    m9 = E.config(E.points("fig09")[0])["model"]
    assert (m9["gear1"]["rho"], m9["gear2"]["rho"]) == (4e-6, 4e-5)


def test_speed_sweep() -> None:
    n1 = [E.config(p)["model"]["n1"] for p in E.points("speed")]
    assert len(n1) >= 33 and n1[0] == 200.0 and n1[-1] == 1000.0
    assert np.all(np.diff(n1) > 0)


def test_eccentricity_sweep_ties_rho2_to_rho1() -> None:
    models = [E.config(p)["model"] for p in E.points("eccentricity")]
    rho1 = [m["gear1"]["rho"] for m in models]
    assert len(rho1) >= 11 and rho1[0] == 1e-6 and rho1[-1] == 6e-6
    for m in models:
        assert m["gear2"]["rho"] == pytest.approx(10 * m["gear1"]["rho"], rel=1e-14)


def test_clearance_sweep_moves_both_bearing_sets() -> None:
    models = [E.config(p)["model"] for p in E.points("clearance")]
    g = [m["bearing1"]["gamma0"] for m in models]
    assert len(g) >= 31 and g[0] == 0.0 and g[-1] == pytest.approx(15e-6, rel=1e-14)
    assert all(m["bearing2"]["gamma0"] == m["bearing1"]["gamma0"] for m in models)


def test_command_line_sweep_replaces_the_files_values() -> None:
    ps = E.points("speed", ["model.n1=200,600", *SHORT])
    assert [E.config(p)["model"]["n1"] for p in ps] == [200.0, 600.0]
    assert all(E.config(p)["solver"]["t_end"] == 0.02 for p in ps)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["eccentricity", "clearance"])
def test_fast_route_equals_a_full_compose(name: str) -> None:
    """Sweeps whose values are tied by interpolations (the resolved route)."""
    for p in E.points(name, SHORT):
        assert E.config(p) == job_config(load(p.overrides)), p


def test_plain_route_equals_a_full_compose() -> None:
    """A sweep with no interpolation (the plain route): ints typed as the schema's floats,
    an enum as its name, a value the schema refuses still refused."""
    ps = E.points("speed", ["model.n1=300,700.5", "model.mesh.tvms=none,rectangular", *SHORT])
    assert E._plain(tuple(o for o in ps[0].overrides if o not in ps[0].swept)) is not None
    for p in ps:
        got = E.config(p)
        assert got == job_config(load(p.overrides)), p
        assert type(got["model"]["n1"]) is float
    with pytest.raises(ConfigError, match=r"model\.bearing1\.Nb"):
        E.validate_points(E.points("speed", ["model.bearing1.Nb=14,0", *SHORT]))
    with pytest.raises(Exception, match="Nb"):
        E.config(E.points("speed", ["model.bearing1.Nb=14,1.5", *SHORT])[1])


def test_fast_route_leaves_the_shared_composition_as_composed() -> None:
    """The fast route sets each swept value on one shared composition and puts the raw value
    back, also after a value the schema refuses: the tied rho2 = 10 rho1 follows each point,
    and the composition is afterwards what Hydra composes."""
    ps = E.points("eccentricity", ["model.gear1.rho=1e-6,3e-6", *SHORT])
    got = [E.config(p)["model"] for p in ps]
    assert [(m["gear1"]["rho"], m["gear2"]["rho"]) for m in got] == [(1e-6, 1e-5), (3e-6, 3e-5)]
    bad = E.Point("eccentricity", "9", (*ps[0].overrides[:-1], "model.gear1.rho=abc"),
                  ("model.gear1.rho=abc",))
    with pytest.raises(Exception, match="rho"):
        E._config(bad)
    fixed = tuple(o for o in ps[0].overrides if o not in ps[0].swept)
    assert job_config(E._composed(fixed)) == job_config(load(fixed))
    assert E.config(ps[1]) == job_config(load(ps[1].overrides))


@pytest.mark.parametrize("name", E.names())
def test_config_yaml_is_omegaconfs_text(name: str) -> None:
    """The Snakefile keeps each point's configuration as YAML text in its rule's params (a
    change reruns it): libyaml's text is OmegaConf's, byte for byte (first and last point)."""
    from omegaconf import OmegaConf

    ps = E.points(name, SHORT)
    for p in {ps[0], ps[-1]}:
        assert E.config_yaml(p) == OmegaConf.to_yaml(OmegaConf.create(E.config(p)))


def test_a_chunk_reads_back_the_values_of_yaml_safe_load() -> None:
    """A chunk reads each point's configuration with libyaml's loader (config.from_yaml):
    the same values, of the same types, as yaml.safe_load, for every experiment's points
    (40 or so of each, spread over the sweep), and the configuration itself."""
    import yaml

    from gearpipe.config import from_yaml

    for name in E.names():
        ps = E.points(name)
        for p in ps[:: max(1, len(ps) // 40)]:
            text = E.config_yaml(p)
            got, want = from_yaml(text), yaml.safe_load(text)
            assert got == want == E.config(p), (name, p.id)
            assert repr(got) == repr(want)  # types too (1 and 1.0, True and 1 differ here)
    odd = "a: 1e-5\nb: 1.0e-5\nc: .inf\nd: ~\ne: '007'\nf: [1, 2.5, x]\ng: yes\n"
    assert repr(from_yaml(odd)) == repr(yaml.safe_load(odd))


def test_joined_yaml_items_are_the_dump_of_the_loaded_list() -> None:
    """A waterfall's ``configs`` are joined from its runs' YAML (gearpipe.yamltext): the
    text yaml.dump gives for the list of their loaded values (spectra.waterfall's route),
    for points of every experiment; split again, the items come back; a document with
    markers is refused rather than indented into another value."""
    import yaml

    from gearpipe.yamltext import yaml_item, yaml_items

    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
    for name in E.names():
        ps = E.points(name)
        texts = [E.config_yaml(p) for p in ps[:: max(1, len(ps) // 40)]]
        items = [yaml_item(t) for t in texts]
        joined = "".join(items)
        loaded = [yaml.safe_load(t) for t in texts]
        assert joined == yaml.dump(loaded, Dumper=dumper, sort_keys=False), name
        assert yaml_items(joined) == items
    odd = "a: |\n  two\n  lines\nb:\n- 1\n- {c: 2}\nd: 'x: y'\ne: -1\n"
    assert yaml.safe_load(yaml_item(odd) * 2) == [yaml.safe_load(odd)] * 2
    for bad in ("--- a: 1\n", "a: 1\n...\n", "%YAML 1.1\n---\na: 1\n", ""):
        with pytest.raises(ValueError, match="single YAML mapping"):
            yaml_item(bad)
    with pytest.raises(ValueError, match="block list"):
        yaml_items("a: 1\n")
    assert yaml.safe_load(yaml_item("a: 1") + yaml_item("b: 2")) == [{"a": 1}, {"b": 2}]


@pytest.mark.slow
def test_hydra_multirun_runs_the_same_points(tmp_path: Path) -> None:
    """``python -m gearpipe.simulate -m experiment=eccentricity`` runs exactly the jobs that
    the Snakefile expands, in the same order, with the same configurations."""
    cmd = [sys.executable, "-m", "gearpipe.simulate", "-m", "experiment=eccentricity", *SHORT]
    r = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    (sweep_dir,) = (tmp_path / "results" / "hydra" / "multirun").iterdir()
    ps = E.points("eccentricity", SHORT)
    jobs = sorted((d for d in sweep_dir.iterdir() if d.is_dir()), key=lambda d: int(d.name))
    assert len(jobs) == len(ps)
    for job, p in zip(jobs, ps):
        overrides = yaml.safe_load((job / ".hydra" / "overrides.yaml").read_text())
        assert tuple(overrides) == p.overrides
        resolved = yaml.safe_load((job / ".hydra" / "config.yaml").read_text())
        assert resolved["model"]["gear1"]["rho"] == E.config(p)["model"]["gear1"]["rho"]
        assert (job / "run.nc").stat().st_size > 0


def test_unknown_experiment_is_named() -> None:
    with pytest.raises(ValueError, match="experiment='fig99'"):
        E.points("fig99")


def test_jobs_expand_a_command_line_as_hydra_does() -> None:
    """The full product of the command line's sweeps, the last named key varying fastest,
    and an experiment file's sweep replaced by a command-line sweep of the same key."""
    js = E.jobs(["model.n1=300,500", "model.Td=700,800", "output=run.nc", "hydra.verbose=true"])
    assert [j.overrides for j in js] == [
        ("model.n1=300", "model.Td=700", "output=run.nc"),
        ("model.n1=300", "model.Td=800", "output=run.nc"),
        ("model.n1=500", "model.Td=700", "output=run.nc"),
        ("model.n1=500", "model.Td=800", "output=run.nc"),
    ]
    assert js[1].swept == ("model.n1=300", "model.Td=800")
    assert [j.overrides for j in E.jobs(["model.n1=300"])] == [("model.n1=300",)]
    speed = E.jobs(["experiment=speed", "model.n1=200,600"])
    assert [j.overrides for j in speed] == [
        p.overrides for p in E.points("speed", ["model.n1=200,600"])
    ]
    assert len(E.jobs(["experiment=speed"])) == len(E.points("speed")) >= 33


def test_validate_points_names_experiment_point_and_parameter() -> None:
    E.validate_points(p for name in E.names() for p in E.points(name))  # the paper's pass
    ps = E.points("speed", ["model.n1=200,-100,600"])
    with pytest.raises(ConfigError) as info:
        E.validate_points(ps)
    assert str(info.value) == (
        "experiment speed, point 001 (model.n1=-100): model.n1=-100.0: must be positive (r/min): "
        "the model is a vibration about a steady rotation; n1 <= 0 has no mesh, rotational or "
        "cage frequency"
    )
    bad_balls = r"^experiment clearance, point 000 .*: model\.bearing1\.Nb=2: "
    with pytest.raises(ConfigError, match=bad_balls):
        E.validate_points(E.points("clearance", ["model.bearing1.Nb=2"]))


def test_snakemake_dry_run_stops_at_a_bad_experiment_file(tmp_path: Path) -> None:
    """A negative speed in conf/experiment/speed.yaml: ``snakemake -n figures`` plans nothing
    and ends with one line naming the experiment, the point and the parameter."""
    conf = tmp_path / "conf"
    shutil.copytree(CONF_DIR, conf)
    speed = conf / "experiment" / "speed.yaml"
    speed.write_text(speed.read_text().replace("range(200,1001,25)", "200,225,-250,275"))
    root = Path(__file__).resolve().parents[1]
    env = {**os.environ, "GEARPIPE_CONF_DIR": str(conf)}
    env.pop("NUMBA_CACHE_DIR", None)
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(root / "Snakefile"),
           "--directory", str(tmp_path), "-n", "figures"]  # fmt: skip
    r = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode != 0
    ours = [line for line in r.stderr.splitlines() if "error" in line.lower()]
    assert ours == [
        "gearpipe: error: experiment speed, point 002 (model.n1=-250): model.n1=-250.0: must be "
        "positive (r/min): the model is a vibration about a steady rotation; n1 <= 0 has no "
        "mesh, rotational or cage frequency"
    ], r.stderr
    assert "Traceback" not in r.stderr and "Job stats" not in r.stdout


def test_a_points_configuration_is_a_copy_of_its_own() -> None:
    """config() hands out a deep copy: editing one (as a caller may) changes neither the
    next call's values nor another point's; the copy equals copy.deepcopy's."""
    import copy

    p, q = E.points("speed")[:2]
    a = E.config(p)
    assert a == copy.deepcopy(E._config(p)) and a is not E._config(p)
    a["model"]["n1"] = -1.0
    a["model"]["gear1"]["rho"] = -1.0
    a["solver"].clear()
    assert E.config(p)["model"]["n1"] > 0 and E.config(p)["model"]["gear1"]["rho"] > 0
    assert E.config(p)["solver"] and E.config(q)["model"]["gear1"]["rho"] > 0
    nested = {"a": [1, {"b": [2.0, None, "c", True]}], "t": (1, [2])}
    got = E._copy(nested)
    assert got == nested and got["a"][1]["b"] is not nested["a"][1]["b"]
    assert got["t"][1] is not nested["t"][1]  # other types: copy.deepcopy
