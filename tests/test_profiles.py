"""The Snakemake profiles: what a `--profile profiles/slurm` run really gets.

Snakemake 9 merges the workflow profile (profiles/default/, found by itself next to the
Snakefile) over every --profile, key by key: these tests read the merged settings with
Snakemake's own parser, and the jobs of a dry run through the SLURM profile (which rules run
on the login node, the threads a job keeps, the CPUs the SLURM plugin asks for them).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEFILE = ROOT / "Snakefile"
SLURM = ROOT / "profiles" / "slurm"
TINY = ROOT / "conf" / "pipeline" / "tiny.yaml"
#: the rules that run on the login node in a SLURM run (the Snakefile's localrules: each
#: takes seconds, less than the two Snakemake start-ups and the queue wait of a SLURM job)
LOCAL_RULES = {"table1", "waterfall", "report", "gallery", "modal_modes", "modal_campbell"}
#: the rules that go to SLURM: the runs, their spectra, the kernel's compilation, the figures
REMOTE_RULES = {"warm_numba", "simulate", "spectrum", "figure"}


def _settings(snakefile: Path, *args: str) -> dict[str, str]:
    """The argument namespace Snakemake builds for ``args`` (profiles merged), comparable:
    objects without a value equality (resources, rate limits) by their attributes."""
    from snakemake.cli import parse_args

    _, ns = parse_args(["--snakefile", str(snakefile), *args, "-n", "figures"])

    def norm(v: object) -> str:
        r = repr(v)
        return repr(sorted(vars(v).items())) if " at 0x" in r and hasattr(v, "__dict__") else r

    return {k: norm(v) for k, v in vars(ns).items() if k != "workflow_profile"}


def _merge_changes(snakefile: Path, profile: Path) -> dict[str, tuple[str, str]]:
    """Settings that the workflow profile (profiles/default next to ``snakefile``) changes in
    a ``--profile profile`` run."""
    merged = _settings(snakefile, "--profile", str(profile))
    alone = _settings(snakefile, "--profile", str(profile), "--workflow-profile", "none")
    return {k: (alone[k], merged[k]) for k in merged if merged[k] != alone.get(k)}


def test_the_workflow_profile_changes_nothing_in_a_slurm_run() -> None:
    assert _merge_changes(SNAKEFILE, SLURM) == {}


def test_slurm_run_settings() -> None:
    from snakemake.cli import parse_args

    _, ns = parse_args(["--snakefile", str(SNAKEFILE), "--profile", str(SLURM), "-n", "figures"])
    assert ns.executor == "slurm"
    # no cores: a job's threads are not capped at the login node's count, and each job
    # step is given --cores all (its allocation) instead of that count
    assert ns.cores is None
    assert ns.jobs == 100 and ns.local_cores == 1
    assert "cpus_per_task" not in ns.default_resources  # CPUs follow the job's threads
    # a chunk's simulate and spectrum rules share a group (workflow/rules/*.smk): the
    # profile names none, since the chunk rules are named per chunk
    assert not ns.groups


def test_a_chunk_runs_and_its_spectra_are_one_group() -> None:
    """On a cluster a chunk's runs and their spectra go as one SLURM job (group)."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--snakefile",
                          str(SNAKEFILE), "-d", str(SNAKEFILE.parent), "--forceall",
                          "results/spectra/speed/000.nc"], capture_output=True, text=True,
                         check=True).stdout
    group = [line for line in out.splitlines() if "Group job chunk_speed_" in line]
    assert len(group) == 1, out[-2000:]
    block = out.split(group[0])[1].split("Group job")[0]
    assert "rule simulate_speed_" in block and "rule spectrum_speed_" in block, block


def test_the_merge_check_sees_a_workstation_key(tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """The check above can fail: the old profiles/default (cores: all) changes the SLURM
    run's cores to this machine's count."""
    from snakemake.utils import available_cpu_count

    (tmp_path / "Snakefile").write_text("rule figures:\n    output: 'x'\n    shell: 'touch x'\n")
    default = tmp_path / "profiles" / "default"
    default.mkdir(parents=True)
    config = yaml.safe_load((ROOT / "profiles" / "default" / "config.yaml").read_text())
    (default / "config.yaml").write_text(yaml.safe_dump({**config, "cores": "all"}))
    monkeypatch.chdir(tmp_path)  # Snakemake also looks for profiles/default in the cwd
    changes = _merge_changes(tmp_path / "Snakefile", SLURM)
    assert changes == {"cores": ("None", repr(available_cpu_count()))}, changes


def test_the_localrules_of_the_snakefile() -> None:
    """One localrules: directive, naming exactly LOCAL_RULES (gallery also by its own
    localrule flag)."""
    text = SNAKEFILE.read_text()
    found = re.findall(r"^localrules:\s*(.+)$", text, re.M)
    assert len(found) == 1, found
    assert {r.strip() for r in found[0].split(",")} == LOCAL_RULES


def _dry_run_jobs(*args: str, cwd: Path) -> list[dict[str, str]]:
    """The jobs of a dry run through the SLURM profile: rule and resources (each job's
    block of Snakemake's plan)."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(SNAKEFILE), "--directory",
           str(cwd), "--profile", str(SLURM), "-n", *args]  # fmt: skip
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    jobs = []
    for block in re.split(r"\n\s*\n", r.stdout):
        m = re.search(r"^\s*rule (\w+):", block, re.M)
        if m is None:
            continue
        res = re.search(r"^\s*resources: (.*)$", block, re.M)
        jobs.append({"rule": m.group(1), "resources": res.group(1) if res else ""})
    return jobs


@pytest.mark.workflow
def test_slurm_plan_asks_cpus_by_threads(tmp_path: Path) -> None:
    """In the plan of the tiny figures through profiles/slurm no job carries a fixed
    cpus_per_task, so the SLURM plugin asks as many CPUs as a job's threads (checked with
    the plugin's own rule on each planned run's resources and a job of n threads). Every
    rule of LOCAL_RULES and REMOTE_RULES is in the plan; none of the local ones is grouped
    (a grouped rule goes to SLURM whatever localrules says). A dry run says neither which
    jobs are local nor the threads of a real run (it sets --cores 1):
    benchmarks/slurm_onenode.sh counts both in a real cluster run."""
    from snakemake_executor_plugin_slurm_jobstep import get_cpu_setting

    jobs = _dry_run_jobs("--configfile", str(TINY), "--", "figures", cwd=tmp_path)
    # the chunk rules are named simulate_<experiment>_<chunk>, spectrum_<experiment>_<chunk>,
    # the figure jobs figure_<label>
    rules = {j["rule"].split("_")[0]
             if j["rule"].startswith(("simulate_", "spectrum_", "figure_")) else j["rule"]
             for j in jobs}
    assert (LOCAL_RULES - {"gallery"}) | REMOTE_RULES <= rules, rules
    profile = yaml.safe_load((SLURM / "config.yaml").read_text())
    assert not LOCAL_RULES & set(profile.get("groups", {}))

    class Resources(dict):
        __getattr__ = dict.__getitem__

    for j in jobs:
        res = Resources(kv.split("=", 1) for kv in j["resources"].split(", ") if "=" in kv)
        assert "cpus_per_task" not in res, j
        for n in (1, 4, 32):  # the plugin's own rule for --cpus-per-task
            job = type("Job", (), {"threads": n, "resources": res})()
            assert get_cpu_setting(job, False) == f"--cpus-per-task={n}"


def test_no_cores_means_no_cap_on_threads() -> None:
    """What cores unset buys (Snakemake's rule: a job's threads are constrained by --cores
    only when it is a number): a chunk asking for 32 threads keeps 32 on a 2-core login
    node; with the old `cores: all` it got this machine's count."""
    from snakemake.resources import Resource
    from snakemake.utils import available_cpu_count

    assert Resource("_cores", 32).constrain(None).value == 32
    assert Resource("_cores", 32).constrain(available_cpu_count()).value == min(
        32, available_cpu_count())
