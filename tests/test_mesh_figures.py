"""Figures of the mesh options and their Snakemake target ``mesh``."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gearpipe import mesh_figures, params
from gearpipe.config import load
from gearpipe.simulate import run

ROOT = Path(__file__).resolve().parents[1]


def test_tvms_wave_levels_duty_and_mean(base_model: dict[str, Any]) -> None:
    fig = mesh_figures.tvms_wave(base_model, periods=3)
    ax = fig.axes[0]
    wave, mean = ax.lines[0], ax.lines[1]
    rect = {**base_model, "mesh": {**base_model["mesh"], "tvms": "rectangular"}}
    d = params.derive(rect)
    xi, k = np.asarray(wave.get_xdata()), np.asarray(wave.get_ydata())
    assert set(np.unique(k)) == {d.km_single, d.km_double}
    assert np.mean(k[:-1] == d.km_double) == pytest.approx(d.contact_ratio - 1, abs=1 / 200)
    assert xi[-1] == 3 and set(mean.get_ydata()) == {base_model["mesh"]["km"]}
    assert f"{d.contact_ratio:.4f}" in ax.get_title()


def test_sideband_lines() -> None:
    lines = mesh_figures.sideband_lines({"fm_Hz": 800.0, "f1_Hz": 8.0, "f2_Hz": 32.0})
    assert lines == {"fm": 800, "fm-f1": 792, "fm+f1": 808, "fm-f2": 768, "fm+f2": 832,
                     "2fm": 1600, "2fm-f1": 1592, "2fm+f1": 1608, "2fm-f2": 1568,
                     "2fm+f2": 1632}  # fmt: skip


def test_tvms_comparison_draws_both_runs() -> None:
    short = ["solver.progress=false", "solver.t_end=0.2", "solver.t_keep=0.1"]
    off = run(load(short))
    on = run(load([*short, "model.mesh.tvms=rectangular"]))
    fig = mesh_figures.tvms_comparison(off, on)
    assert len(fig.axes) == 4
    wave, spec = fig.axes[0], fig.axes[1]
    assert [ln.get_label() for ln in wave.lines] == ["TVMS off", "TVMS on"]
    labels = {t.get_text() for t in spec.texts}
    assert {"fm", "fm-f2", "fm+f2", "2fm"} <= labels
    # the TVMS changes the response: the two y1 waveforms differ
    assert not np.allclose(wave.lines[0].get_ydata(), wave.lines[1].get_ydata())


def test_mesh_target_dry_run(tmp_path: Path) -> None:
    env = dict(os.environ)
    env.pop("NUMBA_CACHE_DIR", None)
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(ROOT / "Snakefile"),
           "--directory", str(tmp_path), "-n", "mesh", "mesh_map"]  # fmt: skip
    r = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    for rule, count in (("mesh_run", 2), ("mesh_figures", 1), ("mesh_map", 1)):
        assert any(line.split() == [rule, str(count)] for line in r.stdout.splitlines()), rule


def test_impact_map_classifies_the_regimes() -> None:
    """A 1 x 2 map at 500 r/min (0.1-0.2 s): no backlash never parts; 50 um parts and the
    fractions equal those of the same run's contact state."""
    from gearpipe import impact_map

    assert [impact_map.classify(s, b) for s, b in ((0, 0), (0.2, 0), (0.2, 0.1))] == [0, 1, 2]
    short = ["solver.t_end=0.2", "solver.t_keep=0.1"]
    ds = impact_map.compute([500.0], [0.0, 5e-5], short, progress=False)
    assert ds.regime.values[0, 0] == 0 and ds.regime.values[0, 1] >= 1
    cfg = load([*impact_map.WINDOW, *short, "model.mesh.backlash=5e-5"])
    contact = run(cfg).mesh_contact.values
    assert ds.separated_fraction.values[0, 1] == np.mean(contact == 0) > 0
    assert ds.back_contact_fraction.values[0, 1] == np.mean(contact == -1)
    assert ds.Fm_peak_ratio.values[0, 1] > 1
    fig = impact_map.draw(ds)
    assert len(fig.axes) == 6  # three panels and their colour bars


def test_a_map_point_set_on_the_composed_config_equals_composing_it() -> None:
    """The map composes once and sets n1 and the backlash on a copy: the point equals the
    one composed by Hydra from the overrides, exactly."""
    from gearpipe import impact_map

    short = ["solver.t_end=0.15", "solver.t_keep=0.1"]
    composed = impact_map.base(short)
    fast = impact_map.point(700.0, 3e-5, short, composed)
    cfg = load([*impact_map.WINDOW, *short, "model.n1=700.0", "model.mesh.backlash=3e-5"])
    ds = run(cfg)
    assert fast[0] == ds.attrs["mesh_separated_fraction"]
    assert fast[1] == ds.attrs["mesh_back_contact_fraction"]
    assert composed.model.n1 != 700.0  # the composed base is not changed by a point
