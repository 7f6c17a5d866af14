"""'Beyond the paper': the registry, the mesh section's findings from known data, the page.

The mesh findings read a hand-built impact map (a regime grid whose shares are known by
construction) and two runs whose y1 and theta2 hold sinusoids of known amplitude at fm and
2fm; the numbers in the Markdown must be those amplitudes and shares.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from gearpipe import beyond, dataset, mesh_findings
from gearpipe.impact_map import REGIMES

FR = {"f1": 8.0, "f2": 32.0, "f3": 50.0, "f4": 150.0, "fm": 800.0}
PNG = bytes.fromhex(
    "89504e470d0a1a0a0000000d4948445200000001000000010806000000"
    "1f15c4890000000d49444154789c6360000002000154a24f5d0000000049454e44ae426082"
)


def _map(tmp: Path) -> Path:
    n1 = np.linspace(200.0, 1000.0, 5)
    bl = np.linspace(0.0, 4e-5, 4)
    regime = np.zeros((5, 4), dtype=int)
    regime[1:, 2:] = 1  # 8 single-sided
    regime[3:, 3] = 2  # 2 double-sided (of those) -> 6 single, 2 double, 12 none
    sep = np.where(regime > 0, 0.1 * regime, 0.0)
    peak = np.ones((5, 4))
    peak[4, 3] = 3.5
    dims = ("n1", "backlash")
    ds = xr.Dataset({"regime": (dims, regime), "separated_fraction": (dims, sep),
                     "back_contact_fraction": (dims, np.where(regime == 2, 0.05, 0.0)),
                     "Fm_peak_ratio": (dims, peak)},
                    coords={"n1": n1, "backlash": bl})  # fmt: skip
    return dataset.write(ds, tmp / "impact_map.nc")


def _run(tmp: Path, name: str, a_fm: float, a_2fm: float) -> Path:
    t = np.arange(0.0, 0.5, 1e-4)  # 2 Hz resolution: fm and 2fm on bins
    y1 = a_fm * np.sin(2 * np.pi * FR["fm"] * t) + a_2fm * np.sin(2 * np.pi * 2 * FR["fm"] * t)
    ds = xr.Dataset({"y1": ("time", y1), "theta2": ("time", 1e-3 * y1)}, coords={"time": t},
                    attrs={**{f"{k}_Hz": v for k, v in FR.items()},
                           "derived": yaml.safe_dump({"contact_ratio": 1.6712})})  # fmt: skip
    return dataset.write(ds, tmp / f"{name}.nc")


def test_mesh_findings_are_the_data(tmp_path: Path) -> None:
    m = _map(tmp_path)
    off, on = _run(tmp_path, "off", 1e-6, 1e-10), _run(tmp_path, "on", 2e-6, 4e-7)
    text = "\n".join(mesh_findings.findings(m, off, on))
    shares = mesh_findings.regime_shares(dataset.read(m))
    assert shares == {REGIMES[0]: 0.6, REGIMES[1]: 0.3, REGIMES[2]: 0.1}
    assert "no impact 60.0 %, single-sided 30.0 %, double-sided 10.0 %" in text
    assert "| double-sided | 2 | 800-1000 | 40.0-40.0 | 0.200 |" in text
    assert "| single-sided | 6 | 400-1000 | 26.7-40.0 | 0.100 |" in text
    assert "At zero backlash 100 % of the speeds have no impact" in text
    assert "Impacts start at 26.7 um at every speed that has them; 4 of 5 speeds" in text
    assert "3.5 x the static Td/rb1, at n1 = 1000 r/min and backlash 40.0 um" in text
    assert "contact ratio 1.6712" in text
    # fm and 2fm (Hann window, line on a bin: the amplitude itself), off | on | on/off for
    # y1, then theta2 (1e-3 y1); 2fm off is 1e-4 of fm: not visible (< 0.5 %)
    assert ("| fm | 1.00e-06 | 2.00e-06 | 2 | 1.00e-09 | 2.00e-09 | 2 |") in text
    assert "| 2fm | 1.00e-10 *n.v.* | 4.00e-07 | new | 1.00e-13 *n.v.* | 4.00e-10 | new |" in text
    assert "| fm-f1 | " in text and text.count("| - |") >= 6  # no sidebands in either run
    assert ("- y1: with the TVMS on, 2fm becomes visible; its fm line is 2 x the "
            "constant-stiffness one.") in text


def _registry(tmp: Path, m: Path, off: Path, on: Path, fig: Path) -> Path:
    doc = {"sections": [{"name": "mesh", "title": "Mesh things", "target": "`mesh`",
                         "findings": "gearpipe.mesh_findings.findings",
                         "data": [str(m), str(off), str(on)],
                         "figures": [{"path": str(fig), "caption": "A  wave\n of stiffness."}]}]}
    p = tmp / "beyond.yaml"
    p.write_text(yaml.safe_dump(doc))
    return p


def test_beyond_page_has_sections_findings_and_figures(tmp_path: Path) -> None:
    fig = tmp_path / "figs" / "tvms_wave.png"
    fig.parent.mkdir()
    fig.write_bytes(PNG)
    reg = _registry(tmp_path, _map(tmp_path), _run(tmp_path, "off", 1e-6, 1e-10),
                    _run(tmp_path, "on", 2e-6, 4e-7), fig)  # fmt: skip
    out = tmp_path / "results"
    beyond.build(reg, out / "beyond.md", out / "beyond.html")
    md = (out / "beyond.md").read_text()
    assert md.startswith("# Beyond the paper")
    assert '<a id="mesh"></a>' in md and "## Mesh things" in md and "[Mesh things](#mesh)" in md
    assert "no impact 60.0 %" in md
    assert "**tvms_wave.** A wave of stiffness." in md
    assert "![tvms_wave](../figs/tvms_wave.png)" in md
    page = (out / "beyond.html").read_text()
    assert "<title>Beyond the paper</title>" in page and "data:image/png;base64," in page
    assert page.count("<table>") == 2


def test_the_paper_report_points_to_beyond() -> None:
    sections = beyond.load()
    assert [s.name for s in sections][:1] == ["mesh"]
    lines = beyond.pointer(sections)
    assert lines[0] == "## Beyond the paper" and "[beyond.html](beyond.html)" in lines[2]
    assert f"- {sections[0].title}" in lines
    assert all(Path(p).suffix in (".nc", ".png") for s in sections for p in s.inputs)
    assert callable(sections[0].function())


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.pop("findings"), "missing key 'findings'"),
    (lambda s: s.update(colour="red"), "unknown key 'colour'"),
    (lambda s: s.update(data="x.nc"), "data must be a list"),
    (lambda s: s.update(findings="os.path.join"), "gearpipe.<module>.<function>"),
    (lambda s: s.update(figures=[{"path": "a.png"}]), "exactly path and caption"),
])  # fmt: skip
def test_registry_off_format_is_one_line(tmp_path: Path, edit, message: str) -> None:
    doc = yaml.safe_load(beyond.REGISTRY.read_text())
    edit(doc["sections"][0])
    p = tmp_path / "b.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(beyond.RegistryError, match=message) as e:
        beyond.load(p)
    assert "\n" not in str(e.value) and "section mesh" in str(e.value)


def test_registry_names_are_unique(tmp_path: Path) -> None:
    doc = yaml.safe_load(beyond.REGISTRY.read_text())
    doc["sections"] *= 2
    p = tmp_path / "b.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(beyond.RegistryError, match="twice"):
        beyond.load(p)


def test_gallery_previews_the_figures_beyond_the_paper(tmp_path: Path) -> None:
    from PIL import Image

    from gearpipe import pipeline

    src = []
    for name in ("fig01_physical_model", "tvms_wave"):
        p = tmp_path / f"{name}_src.png"
        Image.new("RGB", (1200, 600), "white").save(p)
        src.append(p)
    out = [tmp_path / "g" / "fig01_physical_model.png", tmp_path / "g" / "tvms_wave.png",
           tmp_path / "g" / "README.md"]  # fmt: skip
    pipeline.gallery_files(["fig01_physical_model", "tvms_wave"], src, out,
                           captions={"tvms_wave": "The mesh stiffness wave."})  # fmt: skip
    index = out[2].read_text()
    assert index.index("## Figure 1: `fig01_physical_model`") < index.index(
        "## Beyond the paper") < index.index("### `tvms_wave`")
    assert "![tvms_wave](tvms_wave.png)" in index and "*The mesh stiffness wave.*" in index
    with Image.open(out[1]) as im:
        assert im.width == 1000


def test_committed_gallery_has_the_figures_beyond_the_paper() -> None:
    gallery = Path(beyond.REGISTRY).parents[2] / "docs" / "gallery"
    index = (gallery / "README.md").read_text()
    for f in beyond.figures():
        assert (gallery / f"{f.stem}.png").stat().st_size < 200_000, f.stem
        assert f"({f.stem}.png)" in index and f.caption in index, f.stem
