"""One run as a self-describing xarray Dataset, and its atomic NetCDF write.

Variables: the 16 coordinates of eq 14 (m or rad), their velocities ``<name>_dot``, the
mesh force ``Fm`` and deflection ``delta``, and the ball forces on each inner ring
``Fx1 .. Fy4`` (N), all along ``time`` (s); with the mesh options on also the mesh
stiffness ``km_t`` (N/m, time-varying stiffness) and the contact state ``mesh_contact``
(backlash; attributes ``mesh_separated_fraction``, ``mesh_back_contact_fraction``).
Scalar coordinates hold the parameters a sweep varies, so runs concatenate into a real
parameter dimension. Global attributes hold the resolved configuration (YAML), the package
version and the derived frequencies.
"""

from __future__ import annotations

import datetime as _dt
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
import yaml

from . import REFERENCE, __version__, integrity
from .atomic import replacing
from .params import Derived, lookup, mesh_options

_LONG = {
    "theta_d": "torsional vibration angle of the driver",
    "x1": "lateral displacement of the driving gear centre along x",
    "y1": "lateral displacement of the driving gear centre along y (line of action)",
    "theta1": "torsional vibration angle of the driving gear",
    "x2": "lateral displacement of the driven gear centre along x",
    "y2": "lateral displacement of the driven gear centre along y (line of action)",
    "theta2": "torsional vibration angle of the driven gear",
    "theta_l": "torsional vibration angle of the load",
}
for _i in range(1, 5):
    _LONG[f"xb{_i}"] = f"displacement of bearing {_i} along x"
    _LONG[f"yb{_i}"] = f"displacement of bearing {_i} along y"
    _LONG[f"Fx{_i}"] = f"ball force on the inner ring of bearing {_i} along x"
    _LONG[f"Fy{_i}"] = f"ball force on the inner ring of bearing {_i} along y"
_LONG["Fm"] = "dynamic mesh force along the line of action, km delta + cm d(delta)/dt"
_LONG["delta"] = "mesh deflection along the line of action (eq 3)"
_LONG["km_t"] = "mesh stiffness at the mesh position z1 phi1/(2 pi) (time-varying stiffness)"
_LONG["mesh_contact"] = "tooth contact: 1 drive side, 0 separated (in the backlash), -1 back side"
_UNITS = {"delta": "m", "km_t": "N/m", "mesh_contact": "1"}

#: swept parameters stored as scalar coordinates: (name, path in model, units, long name)
SCALAR_COORDS = (
    ("n1", "n1", "rpm", "driving speed"),
    ("rho1", "gear1.rho", "m", "eccentricity of the driving gear"),
    ("rho2", "gear2.rho", "m", "eccentricity of the driven gear"),
    ("gamma01", "bearing1.gamma0", "m", "radial clearance of bearing set I"),
    ("gamma02", "bearing2.gamma0", "m", "radial clearance of bearing set II"),
    ("Td", "Td", "N m", "input torque"),
)
#: libyaml's dumper where PyYAML has it (the same text as yaml.safe_dump, in a tenth the time)
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
_ENCODING = {"zlib": True, "complevel": 4, "shuffle": True}
#: variables with fewer elements are stored contiguous, uncompressed: HDF5 spends about
#: 0.5 ms creating each chunked, filtered variable, most of a summary file's write (its
#: statistics are scalars, its Poincare sections a few dozen values), for no saving
COMPRESS_MIN = 1024
#: the CF version every file of the pipeline follows (checked by compliance-checker)
CONVENTIONS = "CF-1.11"


def _unit(name: str, velocity: bool = False) -> str:
    base = "rad" if name.startswith("theta") else "m"
    return base + "/s" if velocity else base


def build(
    times: np.ndarray,
    states: np.ndarray,
    forces: np.ndarray,
    config: Mapping[str, Any],
    config_yaml: str,
    derived: Derived,
    extra_attrs: Mapping[str, Any] | None = None,
    extra_vars: Mapping[str, Any] | None = None,
) -> xr.Dataset:
    """Dataset of one run from the stored states (n, 32) and forces (n, NFORCE);
    ``extra_vars`` (name -> (dims, values, attrs)) are added after them, in one construction
    (a later ``assign`` would copy and align every variable again: 2-3 ms a run)."""
    from . import kernel as K  # here: reading and writing files need no numba

    data: dict[str, Any] = {}
    for i, name in enumerate(K.COORDS):
        data[name] = ("time", states[:, i], {"units": _unit(name), "long_name": _LONG[name]})
    for i, name in enumerate(K.COORDS):
        data[f"{name}_dot"] = (
            "time",
            states[:, K.NDOF + i],
            {"units": _unit(name, velocity=True), "long_name": "rate of " + _LONG[name]},
        )
    model = config["model"]
    opt = mesh_options(model)
    skip = set()
    if opt["tvms"] == "none":
        skip.add("km_t")
    if not opt["backlash"] > 0:
        skip.add("mesh_contact")
    for i, name in enumerate(K.FORCE_NAMES):
        if name not in skip:
            data[name] = ("time", forces[:, i], {"units": _UNITS.get(name, "N"),
                                                 "long_name": _LONG[name]})  # fmt: skip
    mesh_attrs: dict[str, Any] = {}
    if "mesh_contact" not in skip:
        contact = forces[:, K.FORCE_NAMES.index("mesh_contact")]
        n = max(contact.size, 1)
        mesh_attrs = {
            "mesh_separated_fraction": float(np.count_nonzero(contact == 0.0) / n),
            "mesh_back_contact_fraction": float(np.count_nonzero(contact == -1.0) / n),
            "mesh_contact_note": "fractions of the stored samples with the teeth separated "
            "(in the backlash) and in back-side contact",
        }
    coords: dict[str, Any] = {
        "time": (
            "time",
            times,
            {"units": "s", "long_name": "time since start of simulation", "standard_name": "time"},
        ),
    }
    for name, path, units, long_name in SCALAR_COORDS:
        coords[name] = ((), float(lookup(model, path)), {"units": units, "long_name": long_name})
    d = derived
    attrs: dict[str, Any] = {
        "Conventions": CONVENTIONS,
        "title": "Coupled lateral-torsional vibration of a spur gear-rotor-bearing system",
        "institution": "gearpipe",
        "source": f"gearpipe {__version__}",
        "gearpipe_version": __version__,
        "references": REFERENCE,
        "history": f"{_dt.datetime.now(_dt.UTC).isoformat(timespec='seconds')}: "
        f"created by gearpipe {__version__}",
        "config": config_yaml,
        "comment": "coordinates of eq 14 are vibrations about the rotation w t; "
        "gravity along -y; y is the mesh line of action",
        "f1_Hz": d.f1,
        "f2_Hz": d.f2,
        "f3_Hz": d.f3,
        "f4_Hz": d.f4,
        "fm_Hz": d.fm,
        "frequencies_note": "f1, f2 rotational (n/60); f3, f4 variable-compliance of bearing "
        "sets I, II (Nb w_cage / 2 pi); fm mesh (n1 z1/60); all in Hz",
        "derived": yaml.dump(d.as_dict(), Dumper=_DUMPER, sort_keys=False),
        "derived_note": "quantities derived from config (gearpipe.params.Derived): SI units, "
        "frequencies in Hz, n2 in rpm (revolutions per minute)",
    }
    attrs.update(mesh_attrs)
    if extra_attrs:
        attrs.update(extra_attrs)
    data.update(extra_vars or {})
    return xr.Dataset(data, coords=coords, attrs=attrs)


def write(ds: xr.Dataset, path: str | os.PathLike[str], compress: bool = True) -> Path:
    """Write ``ds`` to NetCDF4 at ``path`` atomically (temporary file, then rename) and seal
    it with its SHA-256 sidecar ``<path>.sha256`` (:mod:`gearpipe.integrity`). Data
    variables of :data:`COMPRESS_MIN` elements or more are compressed (zlib, shuffle)
    unless ``compress`` is false (a temporary file read once); coordinates get no
    ``_FillValue`` (CF 2.5.1)."""
    encoding: dict[str, dict[str, Any]] = {
        name: dict(_ENCODING) if compress and v.size >= COMPRESS_MIN else {}
        for name, v in ds.data_vars.items()
    }
    for name in ds.coords:
        encoding[str(name)] = {"_FillValue": None}
    with replacing(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=encoding)
        hexdigest = integrity.digest(tmp)
    integrity.seal(path, hexdigest)
    return Path(path)


def read(path: str | os.PathLike[str]) -> xr.Dataset:
    """Load a file written by :func:`write` fully into memory (file closed). A damaged file
    (checksum mismatch, truncated, not NetCDF) raises
    :class:`gearpipe.integrity.DamagedFileError`, one line naming it."""
    integrity.verify(path)
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            return ds.load()
    except FileNotFoundError:
        raise
    except (OSError, RuntimeError) as e:
        raise integrity.DamagedFileError(path, " ".join(str(e).split())) from None
