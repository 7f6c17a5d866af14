"""Campbell diagram (gearpipe.campbell): crossings against n1 = 60 f / (k c) for flat bands,
the flatness of the bands in n1, crossing_for and the report lines."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from gearpipe import campbell, modal
from gearpipe.params import ConfigError

SETTINGS = campbell.CampbellSettings(
    n1_min=200.0, n1_max=1000.0, n1_points=33,
    excitations={"f1": (1, 2), "f2": (1, 2), "f3": (1, 2), "f4": (1, 2), "fm": (1, 2)},
    speed_check_points=3, crossing_tolerance=0.1,
)  # fmt: skip


def orders_per_rpm(model) -> dict[str, float]:
    """Each line's frequency per (n1/60), from the geometry alone: f1 = n1/60, f2 = f1 z1/z2,
    f3 = f1 Nb1 r1/(R1 + r1) (ball pass of a cage at w r/(R + r)), f4 = f2 Nb2 r2/(R2 + r2),
    fm = f1 z1."""
    z1, z2 = model["gear1"]["z"], model["gear2"]["z"]
    b1, b2 = model["bearing1"], model["bearing2"]
    return {"f1": 1.0, "f2": z1 / z2, "f3": b1["Nb"] * b1["r"] / (b1["R"] + b1["r"]),
            "f4": z1 / z2 * b2["Nb"] * b2["r"] / (b2["R"] + b2["r"]), "fm": float(z1)}  # fmt: skip


@pytest.fixture(scope="module")
def modes(base_model):
    return modal.compute(base_model, modal.ModeSettings(4, 0.6, 2))


@pytest.fixture(scope="module")
def diagram(base_model, modes):
    return campbell.compute(base_model, modes, SETTINGS)


def test_crossings_of_a_flat_band_against_the_closed_form(base_model):
    """A flat band at f (Hz) is crossed by k x_c n1/60 at n1 = 60 f/(k x_c): every such n1
    inside the range is found, at that n1, and no other."""
    n1 = np.linspace(200.0, 1000.0, 17)
    labels, names, orders, lines = campbell.line_frequencies(base_model, n1, SETTINGS)
    per = orders_per_rpm(base_model)
    f = np.array([29.7, 77.8, 142.0, 933.0])
    found = campbell.crossings(n1, lines, f, f, f)
    expected = {(m, li): 60 * f[m] / (orders[li] * per[names[li]])
                for m in range(len(f)) for li in range(len(labels))}  # fmt: skip
    expected = {k: v for k, v in expected.items() if 200.0 <= v <= 1000.0}
    assert {(m, li) for m, li, *_ in found} == set(expected)
    for m, li, mid, lo, hi in found:
        assert mid == pytest.approx(expected[(m, li)], rel=1e-12)
        assert lo == pytest.approx(mid, rel=1e-12) and hi == pytest.approx(mid, rel=1e-12)


def test_a_band_is_crossed_over_an_interval_of_speeds(base_model):
    n1 = np.linspace(200.0, 1000.0, 9)
    _, names, orders, lines = campbell.line_frequencies(base_model, n1, SETTINGS)
    per = orders_per_rpm(base_model)["f3"]
    ((_, _, mid, lo, hi),) = [c for c in campbell.crossings(n1, lines, np.array([72.88]),
                                                             np.array([75.83]), np.array([75.16]))
                               if names[c[1]] == "f3" and orders[c[1]] == 1]  # fmt: skip
    assert (lo, mid, hi) == pytest.approx((60 * 72.88 / per, 60 * 75.16 / per, 60 * 75.83 / per))


def test_bands_are_flat_in_speed_and_the_eccentric_terms_are_small(diagram):
    """Recomputed from the model at three speeds, the modes are the same (bitwise: the speed
    enters the static linearisation nowhere); the eccentric terms would move them < 0.1 %."""
    assert diagram.attrs["speed_dependence_max_relative"] == 0.0
    assert 0.0 < diagram.attrs["eccentric_shift_max_relative"] < 1e-3
    assert np.all(np.ptp(diagram.frequency_min.values, axis=1) == 0.0)


def test_every_crossing_in_the_table_lies_on_its_line(diagram, base_model):
    per = orders_per_rpm(base_model)
    assert diagram.sizes["crossing"] > 10
    for c in range(diagram.sizes["crossing"]):
        exc, k = str(diagram.crossing_excitation.values[c]), int(diagram.crossing_order[c])
        n1 = float(diagram.crossing_n1[c])
        assert 200.0 <= n1 <= 1000.0
        assert k * per[exc] * n1 / 60 == pytest.approx(float(diagram.crossing_frequency[c]),
                                                       rel=1e-12)  # fmt: skip
    for name in [*diagram.data_vars, *diagram.coords]:
        assert "units" in diagram[name].attrs and "long_name" in diagram[name].attrs, name


def test_crossing_for_names_the_mode_behind_a_sweep_resonance(diagram, modes, base_model):
    """The f3 resonance of the speed sweep near 725 r/min: f3 runs through the driving
    gear's lateral x band (72.9-75.8 Hz) there."""
    name, n1 = campbell.crossing_for(diagram, "f3", 725.0)
    m = list(modes.mode_name.values.astype(str)).index(name)
    assert name == "driving-gear lateral x"
    assert n1 == pytest.approx(60 * float(modes.frequency_mean[m])
                               / orders_per_rpm(base_model)["f3"], rel=1e-12)  # fmt: skip
    assert campbell.crossing_for(diagram, "f1", 600.0) is None  # f1 < 17 Hz: below every mode
    assert campbell.crossing_for(diagram, "f3", 725.0, tolerance=0.0) is not None  # in the band
    assert campbell.crossing_for(diagram, "2 f3", 362.0)[0] == "driving-gear lateral x"


def test_parse_line():
    assert campbell.parse_line("f3") == ("f3", 1)
    assert campbell.parse_line("2f4") == ("f4", 2)
    assert campbell.parse_line(" 3 x fm ") == ("fm", 3)
    with pytest.raises(ValueError, match="f5"):
        campbell.parse_line("f5")


def test_findings_lines(modes, diagram):
    lines = campbell.findings(modes, diagram)
    assert lines[0] == "### Modes and Campbell diagram"
    assert "![Mode shapes](figures/mode_shapes.png)" in lines
    assert "![Campbell diagram](figures/campbell_diagram.png)" in lines
    rows = [x for x in lines if x.startswith("| ") and " r/min" not in x]
    assert len(rows) == modes.sizes["mode"] + diagram.sizes["crossing"] + 2  # + the headers
    assert any("driving-gear lateral x" in x and "| f3 | 72" in x for x in lines)


def test_bad_settings_stop_with_one_line(tmp_path, base_model):
    good = modal.read_settings()
    cases = [("n1_min", -1.0, "n1_min"), ("n1_points", 1, "n1_points"),
             ("excitations", {"f9": [1]}, "excitations.f9"),
             ("excitations", {"f1": [0]}, "excitations.f1"),
             ("crossing_tolerance", "x", "crossing_tolerance")]  # fmt: skip
    for key, value, named in cases:
        bad = copy.deepcopy(good)
        bad["campbell"][key] = value
        with pytest.raises(ConfigError, match=rf"^campbell\.{named}"):
            campbell.campbell_settings(bad)


def test_written_files_are_cf_compliant_with_parseable_units(tmp_path, base_model, modes,
                                                              diagram):  # fmt: skip
    """modes.nc and campbell.nc through gearpipe.dataset.write: no finding of the IOOS
    compliance-checker (cf:1.11) and every units attribute parsed by UDUNITS."""
    import cf_units
    from test_compliance import cf_findings

    from gearpipe.dataset import read, write

    for name, ds in (("modes.nc", modes), ("campbell.nc", diagram)):
        path = write(ds, tmp_path / name)
        assert cf_findings(path) == set(), name
        back = read(path)
        for v in [*back.data_vars, *back.coords]:
            cf_units.Unit(back[v].attrs["units"])
