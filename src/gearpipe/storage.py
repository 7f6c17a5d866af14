"""What a run keeps on disk: the full kept window, or a summary for fine sweeps.

``store: full`` (the default, the paper's runs) writes the Dataset of
:func:`gearpipe.simulate.run` as it is: every coordinate, rate and force along ``time``.

``store: summary`` (``sweep.store`` of an experiment file, e.g. ``conf/experiment/speed_fine.yaml``)
keeps, per point, what the analyses of a fine sweep read, in about 1 % of the bytes:

* the Poincare section (:func:`gearpipe.poincare.sample`: every coordinate once per
  revolution of the driven gear, by cubic Hermite interpolation of the stored (q, q')), as
  variables ``section_<name>`` along dim ``section`` with coordinate ``section_time`` (s);
* summary statistics of every coordinate over the kept window: ``<name>_mean``,
  ``<name>_rms`` (root mean square about the mean, sqrt(mean((x - mean)^2))) and
  ``<name>_p2p`` (peak to peak, max - min), in the coordinate's units;
* the run's fields without time (``<name>_static``, the rigid-body mode), its scalar
  coordinates and every attribute (the resolved configuration among them);

its spectra are written by the same job, since the time series they come from is not kept.

A summary sweep keeps one file per chunk of points (:func:`stack`, ``results/runs/<experiment>/
<first>_<last>.nc``): every variable of a point's summary along a leading dim ``point``
(coordinate: the point ids), the Poincare sections padded with NaN to the longest
(``n_sections`` says how many a point has), each point's resolved configuration in the
variable ``config`` and every attribute that differs between points as a variable along
``point``; a file of some hundred variables per chunk instead of per point, since creating a
NetCDF variable costs about 1 ms. :func:`sections` reads the Poincare section of a point of
either kind.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

import numpy as np

from .coordinates import COORDS

if TYPE_CHECKING:  # imported where used: the Snakefile reads KINDS at every start
    import xarray as xr

#: the storage kinds (``sweep.store``)
KINDS = ("full", "summary")
#: summary statistics kept per coordinate: suffix -> (long-name prefix, function of the samples)
STATS = {
    "mean": "mean over the kept window of the",
    "rms": "root mean square about the mean, over the kept window, of the",
    "p2p": "peak-to-peak (max - min) over the kept window of the",
}
_SECTION = "section_"


def check_kind(store: str) -> str:
    """``store`` if it is one of :data:`KINDS`, else ValueError naming the setting."""
    if store not in KINDS:
        raise ValueError(f"sweep.store={store!r}: not one of {list(KINDS)}")
    return store


def statistics(run: xr.Dataset) -> dict[str, tuple[tuple[()], float, dict[str, str]]]:
    """Mean, rms about the mean and peak-to-peak of every coordinate of ``run`` (units of
    the coordinate), as scalar variables ``<name>_mean``, ``<name>_rms``, ``<name>_p2p``."""
    out: dict[str, tuple[tuple[()], float, dict[str, str]]] = {}
    for name in COORDS:
        var = run.variables[name]  # an xarray Variable: no DataArray built per access
        x = np.asarray(var.values, dtype=float)
        mean = float(x.mean())
        values = {"mean": mean, "rms": float(np.sqrt(np.mean((x - mean) ** 2))),
                  "p2p": float(x.max() - x.min())}  # fmt: skip
        attrs = var.attrs
        for key, value in values.items():
            out[f"{name}_{key}"] = ((), value, {"units": attrs["units"],
                                                "long_name": f"{STATS[key]} {attrs['long_name']}"})
    return out


def summary(run: xr.Dataset) -> xr.Dataset:
    """The summary of a full run (see the module docstring): Poincare section, statistics,
    fields without time, scalar coordinates and attributes; no ``time`` dimension."""
    import xarray as xr

    from . import poincare

    sec = poincare.sample(run)
    data: dict[str, Any] = {f"{_SECTION}{k}": sec.variables[k] for k in sec.data_vars}
    data.update(statistics(run))
    variables = run.variables
    for name in run.data_vars:
        if "time" not in variables[name].dims:
            data[str(name)] = variables[name]
    coords: dict[str, Any] = {str(k): variables[k] for k in run.coords if variables[k].ndim == 0}
    coords["section_time"] = sec.variables["section_time"]
    attrs = dict(run.attrs)
    attrs.update(sec.attrs)  # section_period_s, section_phase
    attrs["store"] = "summary"
    attrs["store_note"] = ("summary of the run (gearpipe.storage): Poincare section once per "
                           "revolution of the driven gear (section_<name>), mean, rms about the "
                           "mean and peak-to-peak of each coordinate over the kept window; the "
                           "time series is not kept")
    attrs["kept_window_s"] = [float(run.time.values[0]), float(run.time.values[-1])]
    return xr.Dataset(data, coords=coords, attrs=attrs)


#: units of a per-point attribute stored as a variable of a chunk file, by name suffix
_ATTR_UNITS = {"_Hz": "Hz", "_s": "s", "_m": "m"}


def _attr_variable(name: str, values: list[Any]) -> tuple[tuple[str, ...], Any, dict[str, str]]:
    """An attribute that differs between the points of a chunk, as a variable along
    ``point`` (text, numbers, or 1-D arrays along ``<name>_index``)."""
    long_name = f"attribute {name} of each point's summary"
    if all(isinstance(v, str) for v in values):
        return ("point",), np.array(values, dtype=object), {"long_name": long_name}
    arr = np.asarray(values, dtype=float)
    if arr.ndim > 2:
        raise ValueError(f"attribute {name}: not a number or a 1-D array")
    units = next((u for sfx, u in _ATTR_UNITS.items() if name.endswith(sfx)), "1")
    dims = ("point",) if arr.ndim == 1 else ("point", f"{name}_index")
    return dims, arr, {"units": units, "long_name": long_name}


def stack(summaries: list[xr.Dataset], ids: list[str]) -> xr.Dataset:
    """The summaries of a chunk's points (:func:`summary`, point ``ids[i]`` the i-th) in one
    Dataset along dim ``point`` (see the module docstring), stacked with numpy (xarray's
    concat of a hundred Datasets costs 6 ms a point)."""
    import xarray as xr

    if len(summaries) != len(ids) or not ids:
        raise ValueError("stack: one point id per summary, at least one")
    first = summaries[0]
    for s in summaries[1:]:
        if set(s.variables) != set(first.variables):
            raise ValueError("stack: the summaries do not hold the same variables")
    counts = [s.sizes.get("section", 0) for s in summaries]
    width = max(counts)

    def column(name: str) -> tuple[tuple[str, ...], np.ndarray]:
        """Variable ``name`` of every point along ``point`` (sections padded with NaN)."""
        dims = first.variables[name].dims
        rows = [np.asarray(s.variables[name].values) for s in summaries]
        if "section" in dims:
            if dims != ("section",):
                raise ValueError(f"stack: {name} has dims {dims}")
            out = np.full((len(rows), width), np.nan)
            for k, r in enumerate(rows):
                out[k, : r.size] = r
            return ("point", "section"), out
        return ("point", *dims), np.stack(rows)

    data = {str(k): (*column(str(k)), dict(first.variables[k].attrs)) for k in first.data_vars}
    coords: dict[str, Any] = {}
    for k in first.coords:
        dims, values = column(str(k))
        attrs = dict(first.variables[k].attrs)
        if dims == ("point",) and all(_same(v, values[0]) for v in values):
            coords[str(k)] = ((), values[0], attrs)  # shared by every point: scalar
        else:
            coords[str(k)] = (dims, values, attrs)
    coords["point"] = ("point", np.array(ids, dtype=object),
                       {"long_name": "point of the sweep", "units": "1"})
    data["n_sections"] = ("point", np.array(counts, dtype=np.int32),
                          {"units": "1", "long_name": "Poincare sections of each point "
                           "(section_<name> is NaN beyond them)"})  # fmt: skip
    common, varying = {}, {}
    for key in dict.fromkeys(k for s in summaries for k in s.attrs):
        values = [s.attrs.get(key) for s in summaries]
        if key != "config" and all(_same(v, values[0]) for v in values):
            common[key] = values[0]
        else:
            varying[key] = values
    for key, values in varying.items():
        data[key] = _attr_variable(key, values)
    data["config"][2]["long_name"] = "resolved configuration of each point (YAML)"
    common["points"] = len(ids)
    return xr.Dataset(data, coords=coords, attrs=common)


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray) or isinstance(a, list):
        return np.array_equal(np.asarray(a), np.asarray(b))
    return bool(a == b)


def kept(run: xr.Dataset, store: str) -> xr.Dataset:
    """What is written of ``run`` for storage kind ``store``."""
    if check_kind(store) == "full":
        return run
    return summary(run)


def sections(path: str | os.PathLike[str], point: str | None = None) -> xr.Dataset:
    """The Poincare section of the point stored at ``path`` (a run file of either kind;
    for a chunk file of a summary sweep, its point ``point``), as
    :func:`gearpipe.poincare.sample` gives it: every coordinate along dim ``section``,
    coordinate ``section_time`` (s), attributes ``section_period_s`` and ``section_phase``.

    A full run is sampled (once per revolution of the driven gear); a summary is read back.
    A damaged file raises :class:`gearpipe.integrity.DamagedFileError`.
    """
    from . import dataset, poincare

    ds = dataset.read(path)
    if "time" in ds.dims:
        return poincare.sample(ds)
    if "point" in ds.dims:
        if point is None:
            raise ValueError(f"{path}: a chunk of {ds.sizes['point']} points: name the point")
        one = ds.sel(point=point)
        ds = one.isel(section=slice(0, int(one["n_sections"]))).drop_vars("point")
        ds.attrs.update({k: one[k].item() for k in ("section_period_s", "section_phase")
                         if k in one.data_vars})  # fmt: skip
    names = [str(k) for k, v in ds.data_vars.items()
             if str(k).startswith(_SECTION) and "section" in v.dims]  # fmt: skip
    out = ds[names].rename({n: n.removeprefix(_SECTION) for n in names})
    out = out.drop_vars([c for c in out.coords if c != "section_time"])
    out.attrs = {"section_period_s": ds.attrs["section_period_s"],
                 "section_phase": ds.attrs["section_phase"]}
    return out
