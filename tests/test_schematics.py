"""Schematic Figures 1-3: they render from the configuration, and follow it."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gearpipe.figures import Inputs, draw, render
from gearpipe.figures.fig01_physical_model import gear_fraction
from gearpipe.figures.fig03_rolling_bearing import ball_centres
from gearpipe.figures.style import plt

SCHEMATICS = ("fig01_physical_model", "fig02_dynamic_model", "fig03_rolling_bearing")


@pytest.mark.parametrize("name", SCHEMATICS)
def test_render_png_pdf(name: str, base_model: dict[str, Any], tmp_path: Path) -> None:
    outs = [tmp_path / f"{name}.png", tmp_path / f"{name}.pdf"]
    render(name, Inputs(model=base_model), outs)
    assert outs[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert outs[1].read_bytes()[:5] == b"%PDF-"
    assert not list(tmp_path.glob(".*"))  # no temporary file left behind


def _balls(fig: Any) -> list[Any]:
    return [p for ax in fig.axes for p in ax.patches if p.get_gid() == "ball"]


def test_ball_centres_follow_config(base_model: dict[str, Any]) -> None:
    b = base_model["bearing1"]
    c = ball_centres(b)
    assert c.shape == (b["Nb"], 2)
    assert np.allclose(np.hypot(c[:, 0], c[:, 1]), (b["R"] + b["r"]) / 2)
    ang = np.sort(np.arctan2(c[:, 1], c[:, 0]) % (2 * math.pi))
    assert np.allclose(np.diff(ang), 2 * math.pi / b["Nb"])
    shifted = ball_centres(b, cage_angle=0.3)
    assert math.isclose(math.atan2(shifted[0, 1], shifted[0, 0]), 0.3)


def test_fig03_ball_count_follows_nb(base_model: dict[str, Any]) -> None:
    base = base_model["bearing1"]["Nb"] + base_model["bearing2"]["Nb"]
    fig = draw("fig03_rolling_bearing", Inputs(model=base_model))
    assert len(_balls(fig)) == base
    plt.close(fig)
    changed = copy.deepcopy(base_model)
    changed["bearing1"]["Nb"] = 9
    fig = draw("fig03_rolling_bearing", Inputs(model=changed))
    assert len(_balls(fig)) == 9 + base_model["bearing2"]["Nb"]
    plt.close(fig)


def test_gear_position_from_weights(base_model: dict[str, Any]) -> None:
    assert gear_fraction(base_model["shaft1"]) == pytest.approx(0.5)
    assert gear_fraction({"xi_first": 0.25, "xi_second": 0.75}) == pytest.approx(0.75)


def test_annotations_read_config(base_model: dict[str, Any]) -> None:
    changed = copy.deepcopy(base_model)
    changed["gear1"]["z"] = 90
    fig = draw("fig01_physical_model", Inputs(model=changed))
    texts = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    plt.close(fig)
    assert "z_1=90" in texts
    assert "n_2=1800" in texts  # n1 z1/z2 = 500 * 90/25
