"""One vocabulary of excitation lines (gearpipe.lines) for the figures and the report.

The figures label a spectral peak with a candidate's label (gearpipe.figures.peaks.match);
the report names a line by the same label (claim_checks: the dominant line's name, every
``freq`` of a check). Here both routes read the same synthetic spectrum and must give the
same name to the same line; the labels and the claims file's expressions evaluate alike.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from gearpipe import lines as L
from gearpipe import validation as V
from gearpipe.config import CONF_DIR
from gearpipe.figures import peaks as P

#: the paper's derived frequencies at n1 = 500 r/min (Hz): no two low lines coincide
BASE = {"f1": 25 / 3, "f2": 100 / 3, "f3": 52.0, "f4": 147.4, "fm": 2500 / 3}


def _spectrum(tops: dict[str, float], df: float = 0.25) -> xr.Dataset:
    """A spectrum (0 .. 1000 Hz) with one narrow line of amplitude ``tops[label]`` at the
    bin nearest each labelled line."""
    f = np.arange(0.0, 1000.0, df)
    a = np.full(f.size, 1e-4)
    cand = L.candidates(BASE)
    for lab, amp in tops.items():
        a[int(np.argmin(np.abs(f - cand[lab])))] = amp
    return xr.Dataset({"x1": ("frequency", a)}, coords={"frequency": f},
                      attrs={f"{k}_Hz": v for k, v in BASE.items()})  # fmt: skip


def test_labels_and_expressions_evaluate_alike() -> None:
    cand = L.candidates(BASE)
    for lab, hz in L.named_lines(BASE).items():
        assert L.frequency(lab, BASE) == pytest.approx(hz, rel=1e-12), lab
    assert L.frequency("2*f3", BASE) == L.frequency("2f3", BASE) == cand["2f3"]
    assert L.frequency("f4 + 2*f2", BASE) == pytest.approx(cand["f4+2f2"])
    assert L.frequency("0.5f1", BASE) == pytest.approx(BASE["f1"] / 2)
    assert L.label("2*f3") == "2f3" and L.label("f4 + 2*f2") == "f4+2f2"
    assert L.label("f3*2") == "2f3" and L.label("fm - f1") == "fm-f1" and L.label("fm") == "fm"
    with pytest.raises(ValueError, match="unknown name"):
        L.frequency("2f5", BASE)
    with pytest.raises(ValueError, match="not allowed"):
        L.frequency("f1 ** 2", BASE)


def test_figure_labels_are_the_report_names() -> None:
    """Every peak the figures label is named the same by the report's naming route."""
    tops = {"f3": 1.0, "2f3": 0.5, "f4+f2": 0.3, "fm": 0.8, "fm-f1": 0.2, "f1": 0.1}
    s = _spectrum(tops)
    freq, amp = s.frequency.values, s["x1"].values
    found = P.match(freq, amp, P.candidates(P.base_frequencies(s.attrs)))
    assert {p.label for p in found} == set(tops)
    for p in found:
        assert L.name_of(p.frequency, L.frequencies(s), freq) == p.label
        assert P.tex(p.label) == L.tex(p.label)


@pytest.mark.parametrize("top", ["2f3", "f4+f2", "fm-f1", "3f2"])
def test_dominant_line_named_as_in_the_figure(tmp_path: Path, top: str) -> None:
    """The report's text for the largest line carries the figure's label of that peak."""
    s = _spectrum({top: 1.0, "f3": 0.3})
    path = tmp_path / "s.nc"
    s.to_netcdf(path, engine="netcdf4")
    data = V.Data(spectra={"e": path})
    chk = {"kind": "dominant_peak", "experiment": "e", "signal": "x1", "freq": "2*f3"}
    ours = V.run_check(data, chk, dict(V.DEFAULTS, fmax="1.2*fm"))[0]
    (figure_peak,) = [p for p in P.match(s.frequency.values, s["x1"].values,
                                         P.candidates(BASE)) if p.amplitude == 1.0]  # fmt: skip
    assert figure_peak.label == top
    assert f"Hz = {top} (" in ours
    assert "2f3 line" in ours and "2*f3" not in ours  # the check's own line, by its label


def test_claims_file_lines_are_named_lines() -> None:
    """Every line a claim checks is a line of the vocabulary, so it reads as in a figure."""
    doc = yaml.safe_load((CONF_DIR / "validation" / "claims.yaml").read_text())
    named = L.named_lines(BASE)
    seen = 0
    for section in doc["sections"]:
        for c in section["claims"]:
            for chk in [c["check"], *(e.get("check", {}) for e in c.get("evidence") or ())]:
                for key in ("freq", "expr", "near"):
                    if key in chk:
                        lab = L.label(chk[key])
                        assert lab in named, (c["id"], chk[key])
                        assert L.frequency(chk[key], BASE) == pytest.approx(named[lab])
                        seen += 1
    assert seen > 40


def test_mesh_figure_labels_are_named_lines() -> None:
    """The TVMS comparison's labels (k fm, k fm +- f1, f2) are lines of the vocabulary."""
    from gearpipe import mesh_figures, mesh_findings

    attrs = {f"{k}_Hz": v for k, v in BASE.items()}
    drawn = mesh_figures.sideband_lines(attrs)
    named = L.named_lines(BASE)
    assert list(drawn) == ["fm", "fm-f1", "fm+f1", "fm-f2", "fm+f2",
                           "2fm", "2fm-f1", "2fm+f1", "2fm-f2", "2fm+f2"]  # fmt: skip
    freq = np.arange(0.0, 2000.0, 0.25)
    for lab, hz in drawn.items():
        assert named[lab] == pytest.approx(hz) and L.frequency(lab, BASE) == pytest.approx(hz)
        assert L.name_of(hz, BASE, freq) == lab
    assert set(mesh_findings.MESH_LINES) <= set(drawn)


def test_named_harmonics_stop_at_the_sixth() -> None:
    """The report names the harmonics k * base for k = 2..6 (:data:`gearpipe.lines.HARMONICS`)
    and no higher: 6 f3 is "6f3", 7 f3 (364 Hz, no other named line within 5 %) is unnamed.
    Kills ``range(2, 7)`` -> ``range(2, 8)`` (mutation testing, module lines)."""
    named = L.named_lines(BASE)
    freq = np.arange(0.0, 2000.0, 0.25)
    for k in L.BASE:
        for n in range(2, 7):
            assert named[f"{n}{k}"] == pytest.approx(n * BASE[k]), (n, k)
        assert f"7{k}" not in named
    assert L.name_of(6 * BASE["f3"], BASE, freq) == "6f3"
    assert min(abs(v - 7 * BASE["f3"]) for v in named.values()) > 0.05 * 7 * BASE["f3"]
    assert L.name_of(7 * BASE["f3"], BASE, freq) is None


def test_mesh_sidebands_are_named_up_to_the_second_mesh_harmonic() -> None:
    """The report names k fm and k fm -+ f1, f2 for k = 1, 2 and no higher sideband:
    "2fm-f1" is named, "3fm-f1" is not (3 fm itself is, as a harmonic)."""
    named = L.named_lines(BASE)
    for k in ("", "2"):
        for s in ("-f1", "+f1", "-f2", "+f2"):
            assert f"{k}fm{s}" in named
    assert "3fm" in named and not any(n.startswith("3fm") and n != "3fm" for n in named)


def test_unary_signs_in_frequency_expressions() -> None:
    """A leading sign is an allowed operator: "-f1 + fm" is fm - f1, "+f2" is f2."""
    assert L.frequency("-f1 + fm", BASE) == pytest.approx(BASE["fm"] - BASE["f1"], rel=1e-15)
    assert L.frequency("+f2", BASE) == BASE["f2"]
    with pytest.raises(ValueError, match="not allowed"):
        L.frequency("~f2", BASE)


def test_a_peak_exactly_at_the_line_tolerance_is_named() -> None:
    """The tolerance itself belongs to the line (<=): on a 1 Hz grid f1's half-width is
    1.5 Hz (1.5 bins), so a peak exactly 1.5 Hz above f1 is "f1" and one just beyond is
    not (no other named line is near)."""
    freq = np.arange(0.0, 4000.0, 1.0)
    named = L.named_lines(BASE)
    tol = L.line_tolerance(freq, BASE["f1"])
    assert tol == 1.5
    at = BASE["f1"] + tol
    assert abs(at - BASE["f1"]) == tol  # exact in floating point for these values
    others = [v for k, v in named.items() if k != "f1"]
    assert min(abs(v - at) for v in others) > 2 * L.line_tolerance(freq, at)
    assert L.name_of(at, BASE, freq) == "f1"
    assert L.name_of(np.nextafter(at, np.inf), BASE, freq) is None



def test_frequencies_of_one_point_of_a_sweep() -> None:
    """f1..fm of point i of a waterfall: its variables at i along the sweep axis (and at
    the given index of any other dim); an axis they lack is an error, as in xarray's isel."""
    n1 = np.array([300.0, 500.0, 700.0])
    w = xr.Dataset({f: (("n1",), n1 * (k + 1)) for k, f in enumerate(L.BASE)},
                   coords={"n1": n1})
    for i in range(3):
        assert L.frequencies(w, {"n1": i}) == {f: n1[i] * (k + 1) for k, f in enumerate(L.BASE)}
    w2 = w.assign({f: (("copy", "n1"), np.stack([w[f].values, -w[f].values])) for f in L.BASE})
    assert L.frequencies(w2, {"n1": 2, "copy": 1})["f2"] == -1400.0
    with pytest.raises(TypeError):  # two values, not one frequency
        L.frequencies(w2, {"n1": 2})
    with pytest.raises(ValueError, match="no dims"):
        L.frequencies(w, {"rho1": 0})
