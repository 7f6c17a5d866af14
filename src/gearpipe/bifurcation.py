"""Bifurcation diagrams: Poincare sections of x1, y1 and y2 against a swept parameter, each
point classified (:mod:`gearpipe.classify`).

A diagram is defined in ``conf/dynamics/bifurcation_<axis>.yaml``: an experiment of
``conf/experiment/`` as the base (its composition, e.g. both bearing sets sharing the
clearance), the swept key and its values (expanded by Hydra's own sweeper, as the
experiments' sweeps are), the discarded transient and the number of sections kept. Each
point runs ``transient + (sections + 1)`` revolutions of the driven gear, so every point gets
the same number of sections whatever its speed. The points are run in chunks
(:func:`chunk_file`, one job each), then stacked and classified (:func:`diagram_file`) into
``results/dynamics/bifurcation_<axis>.nc``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
import yaml

from . import classify as C

#: coordinates whose sections make the diagrams
NAMES = ("x1", "y1", "y2")


def spec(axis: str) -> dict[str, Any]:
    """The diagram's definition, ``conf/dynamics/bifurcation_<axis>.yaml``."""
    from .config import CONF_DIR

    path = CONF_DIR / "dynamics" / f"bifurcation_{axis}.yaml"
    if not path.is_file():
        raise ValueError(f"bifurcation axis {axis!r}: no file {path}")
    return yaml.safe_load(path.read_text())


def values(s: Mapping[str, Any]) -> np.ndarray:
    """The swept values: ``num`` evenly spaced from ``start`` to ``stop`` (both included)."""
    v = s["values"]
    if int(v["num"]) < 2:
        raise ValueError(f"values.num={v['num']!r}: need at least 2 points")
    return np.linspace(float(v["start"]), float(v["stop"]), int(v["num"]))


def configs(s: Mapping[str, Any], overrides: Sequence[str] = ()) -> list[dict[str, Any]]:
    """Resolved job configurations of every point, through Hydra's sweeper: the base
    experiment, the Snakemake overrides, then the swept key (full precision values)."""
    from . import experiments

    sweep = f"{s['key']}=" + ",".join(repr(float(x)) for x in values(s))
    pts = experiments.points(s["experiment"], [*overrides, *s.get("overrides", []), sweep])
    return [experiments.config(p) for p in pts]


def run_length(config: Mapping[str, Any], transient: float, sections: int) -> tuple[float, float]:
    """(t_keep, t_end) (s) on the run's storage grid: the transient, then sections + 1
    revolutions of the driven gear (the section times inside the kept window)."""
    from .params import derive

    h = config["solver"]["dt"] * config["solver"]["save_every"]
    T2 = 1.0 / derive(config["model"]).f2
    n_keep = math.ceil(transient / h - 1e-9)
    n_end = n_keep + math.ceil((sections + 1) * T2 / h) + 1
    return n_keep * h, n_end * h


def point_sections(config: Mapping[str, Any], transient: float, sections: int,
                   names: Sequence[str] = NAMES) -> dict[str, Any]:  # fmt: skip
    """Run one point and return its first ``sections`` Poincare points of ``names`` (once
    per revolution of the driven gear after the transient), each coordinate's peak-to-peak
    over the kept window (its scale) and the run's derived frequencies."""
    import copy

    from . import poincare, simulate

    cfg = copy.deepcopy(dict(config))
    cfg["solver"]["t_keep"], cfg["solver"]["t_end"] = run_length(cfg, transient, sections)
    cfg["solver"]["progress"] = False
    ds = simulate.run(cfg)
    sec = poincare.sample(ds, names=names)
    if sec.sizes["section"] < sections:
        raise RuntimeError(f"only {sec.sizes['section']} sections in the kept window")
    return {
        "sections": {n: sec[n].values[:sections] for n in names},
        "p2p": {n: float(np.ptp(ds[n].values)) for n in names},
        "units": {n: ds[n].attrs["units"] for n in names},
        "f2_Hz": float(ds.attrs["f2_Hz"]),
        "t_keep": float(cfg["solver"]["t_keep"]),
    }


def chunk(axis: str, index: int, overrides: Sequence[str] = ()) -> xr.Dataset:
    """Chunk ``index`` (of ``chunks`` in the definition) of the diagram's points, run."""
    s = spec(axis)
    cfgs = configs(s, overrides)
    v = values(s)
    parts = np.array_split(np.arange(v.size), int(s["chunks"]))
    if not 0 <= index < len(parts):
        raise ValueError(f"chunk {index}: the {axis} diagram has {len(parts)} chunks")
    idx = parts[index]
    got = [point_sections(cfgs[i], float(s["transient"]), int(s["sections"])) for i in idx]
    return stack(axis, v[idx], got, s)


def stack(axis: str, vals: np.ndarray, got: Sequence[Mapping[str, Any]],
          s: Mapping[str, Any]) -> xr.Dataset:  # fmt: skip
    """The sections of several points as a Dataset (dims ``axis``, ``section``)."""
    data: dict[str, Any] = {}
    for n in NAMES:
        u = got[0]["units"][n]
        data[n] = ((axis, "section"), np.stack([g["sections"][n] for g in got]), {
            "units": u, "long_name": f"{n} at the Poincare section (once per revolution of "
            "the driven gear after the transient)"})  # fmt: skip
        data[f"{n}_p2p"] = ((axis,), np.array([g["p2p"][n] for g in got]), {
            "units": u, "long_name": f"peak-to-peak of {n} over the kept window"})
    data["f2"] = ((axis,), np.array([g["f2_Hz"] for g in got]), {
        "units": "Hz", "long_name": "rotation frequency of the driven gear (section rate)"})
    coords = {axis: (axis, np.asarray(vals, float), {"units": s["units"],
                                                     "long_name": s["long_name"]}),
              "section": ("section", np.arange(int(s["sections"])), {
                  "units": "1", "long_name": "revolution of the driven gear after the "
                  "transient"})}  # fmt: skip
    return xr.Dataset(data, coords=coords, attrs={"transient_s": float(s["transient"])})


def classify_points(ds: xr.Dataset, axis: str, cfg: Mapping[str, Any] | None = None
                    ) -> xr.Dataset:  # fmt: skip
    """``ds`` with the motion class of every point (classified on x1, y1, y2 together, each
    scaled by its peak-to-peak over the kept window)."""
    motions = []
    for i in range(ds.sizes[axis]):
        pts = np.stack([ds[n].values[i] for n in NAMES], axis=1)
        scale = np.array([float(ds[f"{n}_p2p"].values[i]) for n in NAMES])
        motions.append(C.classify(pts, scale, cfg))
    out = ds.copy()
    out["motion_code"] = ((axis,), np.array([m.code for m in motions], np.int8), {
        "units": "1", "long_name": "motion class: " + ", ".join(
            f"{i} {k}" for i, k in enumerate(C.KINDS)), "flag_values": list(range(len(C.KINDS))),
        "flag_meanings": " ".join(k.replace("-", "_") for k in C.KINDS)})  # fmt: skip
    out["period"] = ((axis,), np.array([m.period for m in motions], np.int16), {
        "units": "1", "long_name": "period in revolutions of the driven gear (0: not periodic)"})
    out["return_error"] = ((axis,), np.array([m.return_error for m in motions]), {
        "units": "1", "long_name": "largest |P_(i+k) - P_i| over peak-to-peak at the period "
        "found (else the smallest over the periods tried)"})  # fmt: skip
    out["line_share"] = ((axis,), np.array([m.line_share for m in motions]), {
        "units": "1", "long_name": "share of the section's power in its strongest spectral "
        "lines (NaN: not needed)"})  # fmt: skip
    out.attrs.update({f"classify_{k}": v for k, v in C.settings(cfg).items()})
    return out


def chunk_file(axis: str, index: int, overrides: Sequence[str], output: str | Path) -> None:
    """Rule ``bifurcation_chunk``: run chunk ``index`` and write its sections."""
    from . import dataset

    dataset.write(chunk(axis, index, overrides), output)


def diagram_file(axis: str, chunks: Sequence[str | Path], overrides: Sequence[str],
                 output: str | Path) -> None:  # fmt: skip
    """Rule ``bifurcation``: stack the chunks, classify every point, write the diagram."""
    from . import __version__, dataset

    parts = [dataset.read(p) for p in chunks]
    ds = classify_points(xr.concat(parts, dim=axis), axis)
    s = spec(axis)
    ds.attrs.update({"definition": yaml.safe_dump(s, sort_keys=False),
                     "overrides": yaml.safe_dump(list(overrides)),
                     "gearpipe_version": __version__,
                     "base_configuration": yaml.safe_dump(configs(s, overrides)[0],
                                                          sort_keys=False)})  # fmt: skip
    dataset.write(ds, output)


def summary(ds: xr.Dataset, axis: str) -> dict[str, Any]:
    """Counts of each class and period, and the parameter ranges of each class (runs)."""
    v = ds[axis].values
    code = ds["motion_code"].values
    per = ds["period"].values
    counts = {k: int(np.sum(code == i)) for i, k in enumerate(C.KINDS)}
    periods = {int(k): int(np.sum(per == k)) for k in np.unique(per[code == 1])}
    label = [C.KINDS[c] if c != 1 else f"period {p}" for c, p in zip(code, per)]
    runs = []
    i = 0
    while i < v.size:
        j = i
        while j + 1 < v.size and label[j + 1] == label[i]:
            j += 1
        runs.append((label[i], float(v[i]), float(v[j]), j - i + 1))
        i = j + 1
    return {"counts": counts, "periods": periods, "runs": runs}
