"""A sweep's spectra stacked from their files, one file in memory at a time.

:func:`gearpipe.spectra.waterfall` stacks Datasets with ``xr.concat``: for the 1001 spectra
of a fine sweep that takes 40 s and 0.9 GB, holding every spectrum twice. :func:`waterfall`
gives the same Dataset (``tests/test_batch.py`` checks it is identical) from the files, filling
preallocated arrays row by row: the result itself is the only large allocation.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator, Sequence
from typing import Any

import numpy as np
import xarray as xr

from .yamltext import yaml_item, yaml_items

PathLike = str | os.PathLike[str]


def _equivalent(a: Any, b: Any) -> bool:
    """xarray's attribute equivalence (arrays by value, NaN equal to NaN)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and bool(np.all((a == b) | (pd_isnull(a) & pd_isnull(b))))
    if isinstance(a, float) and isinstance(b, float) and np.isnan(a) and np.isnan(b):
        return True
    try:
        return bool(a == b)
    except ValueError:  # pragma: no cover - sequences compared elementwise
        return bool(np.all(np.asarray(a) == np.asarray(b)))


def pd_isnull(a: np.ndarray) -> np.ndarray:
    return np.isnan(a) if a.dtype.kind == "f" else np.zeros(a.shape, bool)


class _DropConflicts:
    """``combine_attrs="drop_conflicts"`` of xarray, one set of attributes at a time."""

    def __init__(self) -> None:
        self.result: dict[str, Any] = {}
        self.dropped: set[str] = set()

    def add(self, attrs: dict[str, Any]) -> None:
        self.result.update({k: v for k, v in attrs.items()
                            if k not in self.result and k not in self.dropped})  # fmt: skip
        self.result = {k: v for k, v in self.result.items()
                       if k not in attrs or _equivalent(attrs[k], v)}  # fmt: skip
        self.dropped |= {k for k in attrs if k not in self.result}


class _File:
    """One spectrum file: ``variables`` name -> (dims, values, attrs), the names of its
    coordinates, its attributes; as xarray decodes them."""

    def __init__(self, variables: dict[str, tuple[tuple[str, ...], Any, dict[str, Any]]],
                 coords: Sequence[str], attrs: dict[str, Any]):  # fmt: skip
        self.variables, self.coords, self.attrs = variables, tuple(coords), attrs


def _read(path: PathLike) -> _File:
    """A spectrum file through :func:`gearpipe.ncread.load` (numpy, no xarray Dataset: the
    stacking of a thousand files is dominated by opening them), or xarray where the file
    needs CF decoding that the light reader hands to it."""
    from . import ncread

    ds = ncread.load(path)
    if isinstance(ds, xr.Dataset):
        return _of_dataset(ds)
    return _File({k: (v.dims, v.values, dict(v.attrs)) for k, v in ds.items()},
                 ds.coords, dict(ds.attrs))


def _of_dataset(ds: xr.Dataset) -> _File:
    """One spectrum held as an xarray Dataset (in memory, or opened by xarray), as
    :func:`_read` gives it from its file."""
    return _File({str(k): (tuple(map(str, v.dims)), v.values, dict(v.attrs))
                  for k, v in ds.variables.items()},
                 [str(c) for c in ds.coords], dict(ds.attrs))  # fmt: skip


def _files(paths: Sequence[PathLike]) -> Iterator[tuple[PathLike, _File]]:
    from . import integrity

    for path in paths:
        integrity.verify(path)
        try:
            yield path, _read(path)
        except (OSError, RuntimeError) as e:
            raise integrity.DamagedFileError(path, " ".join(str(e).split())) from None


def waterfall(paths: Sequence[PathLike], axis: str) -> xr.Dataset:
    """The waterfall of the spectra files ``paths`` along ``axis``: the Dataset that
    :func:`gearpipe.spectra.waterfall` gives for ``[dataset.read(p) for p in paths]``."""
    return _stack(_files(paths), len(paths), axis)


def waterfall_of(spectra: Sequence[xr.Dataset], axis: str) -> xr.Dataset:
    """:func:`waterfall` of spectra held in memory (a chunk of a summary sweep)."""
    return _stack(((i, _of_dataset(s)) for i, s in enumerate(spectra)), len(spectra), axis)


def _stack(files: Iterable[tuple[Any, _File]], n: int, axis: str) -> xr.Dataset:
    """The waterfall of ``n`` spectra ``(label, file)`` along ``axis``, filled row by row."""
    from . import spectra as sp

    if axis not in sp.AXES:
        raise ValueError(f"sweep axis {axis!r}: not one of {sorted(sp.AXES)}")
    if not n:
        raise ValueError("a waterfall needs at least one spectrum")
    members = sp.AXES[axis]
    arrays: dict[str, np.ndarray] = {}
    dims: dict[str, tuple[str, ...]] = {}
    var_attrs: dict[str, _DropConflicts] = {}
    attrs = _DropConflicts()
    scalars: dict[str, list[Any]] = {}
    coord_attrs: dict[str, dict[str, Any]] = {}
    values: list[float] = []
    configs: list[str] = []
    freq = None
    ref_attrs: dict[str, Any] = {}
    for i, (path, f) in enumerate(files):
        if freq is None:
            freq = f.variables["frequency"]
        elif f.variables["frequency"][1].size != freq[1].size or not np.allclose(
                f.variables["frequency"][1], freq[1]):  # fmt: skip
            raise ValueError("the spectra of a sweep must share one frequency grid")
        v = [float(f.variables[m][1]) for m in members]
        if not np.allclose(v, v[0], rtol=1e-12, atol=0):
            raise ValueError(f"{' and '.join(members)} differ in one run: {v}")
        values.append(v[0])
        if i == 0:
            ref_attrs = dict(f.variables[members[0]][2])
        data_vars = {k: f.variables[k] for k in f.variables if k not in f.coords}
        data_vars.update({x: ((), np.float64(f.attrs[f"{x}_Hz"]), {})
                          for x in sp.FREQUENCY_NAMES})  # fmt: skip
        if i == 0:
            for name, (vdims, vals, _) in data_vars.items():
                arrays[name] = np.empty((n, *np.shape(vals)), dtype=np.asarray(vals).dtype)
                dims[name] = (axis, *vdims)
                var_attrs[name] = _DropConflicts()
        elif set(data_vars) != set(arrays):
            raise ValueError(f"{path}: not the variables of the sweep's first spectrum")
        for name, (_, vals, vattrs) in data_vars.items():
            arrays[name][i] = vals
            var_attrs[name].add(dict(vattrs))
        for name in f.coords:
            cdims, cvals, cattrs = f.variables[name]
            if not cdims and name not in members:
                scalars.setdefault(name, []).append(np.asarray(cvals)[()])
                coord_attrs.setdefault(name, dict(cattrs))
        attrs.add(dict(f.attrs))
        configs.append(str(f.attrs["config"]))
    if len(set(values)) != len(values):
        raise ValueError(f"two runs of the sweep share {axis} = a value")
    assert freq is not None
    data = {k: (dims[k], a, var_attrs[k].result) for k, a in arrays.items()}
    coords: dict[str, Any] = {axis: (axis, np.array(values)), "frequency": freq}
    for name, vals in scalars.items():
        if len(vals) != n:
            continue  # a coordinate not every run has: xarray's concat would refuse it
        if all(_equivalent(x, vals[0]) for x in vals):
            coords[name] = ((), vals[0], coord_attrs[name])
        else:
            coords[name] = (axis, np.array(vals), coord_attrs[name])
    out = xr.Dataset(data, coords=coords, attrs=attrs.result)
    order = np.argsort(values, kind="stable")
    if np.any(order != np.arange(n)):
        out = out.isel({axis: order})
    text = "".join(yaml_item(configs[i]) for i in order)
    return sp.finish_waterfall(out, axis, ref_attrs, n, text)


def merge(paths: Sequence[PathLike], axis: str) -> xr.Dataset:
    """The waterfall of a sweep from the waterfalls of its chunks (files of
    :func:`waterfall_of`, each sorted along ``axis``): the Dataset :func:`waterfall` gives
    for the spectra of all their rows (``tests/test_batch.py`` checks it is identical).

    Rows are concatenated and sorted along ``axis``; a coordinate is scalar where every
    row shares its value, else along ``axis``; attributes that differ between chunks are
    dropped (as between spectra), and the resolved configurations follow their rows."""
    from . import dataset
    from . import spectra as sp

    if not paths:
        raise ValueError("a waterfall needs at least one chunk")
    parts = [dataset.read(p) for p in paths]
    n = sum(p.sizes[axis] for p in parts)
    scalars = {str(c) for p in parts for c, v in p.coords.items() if v.ndim == 0}
    along = []
    for p in parts:
        # every coordinate along the axis, to be made scalar again where all rows agree
        extra = {c: (axis, np.repeat(p[c].values[()], p.sizes[axis]), p[c].attrs)
                 for c in scalars if c in p.coords and p[c].ndim == 0}  # fmt: skip
        along.append(p.drop_vars([*extra, "n2"], errors="ignore").assign_coords(extra))
    out = xr.concat(along, dim=axis, data_vars="minimal", coords="minimal", compat="equals",
                    combine_attrs="drop_conflicts", join="exact")
    for c in scalars:
        if c in out.coords and out[c].ndim == 1 and len(out[c]) == n:
            vals = out[c].values
            if all(_equivalent(np.asarray(v)[()], np.asarray(vals[0])[()]) for v in vals):
                out = out.assign_coords({c: ((), vals[0], out[c].attrs)})
    if len(np.unique(out[axis].values)) != n:
        raise ValueError(f"two runs of the sweep share {axis} = a value")
    items = [c for p in parts for c in yaml_items(str(p.attrs["configs"]))]
    if len(items) != n:
        raise ValueError(f"the chunks hold {len(items)} configurations for {n} rows")
    order = np.argsort(out[axis].values, kind="stable")
    if np.any(order != np.arange(n)):
        out = out.isel({axis: order})
    axis_attrs = dict(parts[0][axis].attrs)
    return sp.finish_waterfall(out, axis, axis_attrs, n, "".join(items[i] for i in order))
