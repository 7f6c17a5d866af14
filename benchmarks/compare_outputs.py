"""Compare the outputs of two pipeline runs, every variable of every NetCDF file.

    python benchmarks/compare_outputs.py LOCAL_DIR OTHER_DIR [--rtol 0] [--subset]

Each directory is a Snakemake working directory (its ``results/``). For every NetCDF file
under ``results/`` (runs, spectra, waterfalls, modal and dynamics data) the two copies must
hold the same variables and coordinates, with equal values (NaN equal to NaN; ``--rtol``
allows a relative difference, default 0: bit for bit), equal variable attributes and equal
global attributes (``history``, the creation time, excepted). Table 1 and the report's
Markdown must be equal line for line (timestamps excepted), the figures' PNGs pixel for
pixel. Prints one line per kind of output (files, variables, values, largest relative
difference) and exits non-zero if a file is missing on either side (with ``--subset``:
missing in LOCAL_DIR; OTHER_DIR may hold fewer targets) or differs.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import xarray as xr

IGNORED_GLOBAL_ATTRS = {"history"}  # the creation time of the file
#: the report's "Generated <time>" stamp: the only text allowed to differ
TIMESTAMP = re.compile(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?([+-]\d\d:\d\d|Z)?")


def _rel_diff(a: np.ndarray, b: np.ndarray) -> float:
    """Largest |a - b| / max(|a|, |b|) over the finite entries (0 where both are 0)."""
    if a.dtype.kind not in "fc" or a.size == 0:
        return 0.0 if np.array_equal(a, b) else float("inf")
    dtype = np.complex128 if a.dtype.kind == "c" or b.dtype.kind == "c" else np.float64
    a, b = a.astype(dtype), b.astype(dtype)
    both_nan = np.isnan(a) & np.isnan(b)
    if np.any(np.isnan(a) != np.isnan(b)):
        return float("inf")
    scale = np.maximum(np.abs(a), np.abs(b))
    diff = np.abs(a - b)
    ok = ~both_nan & (scale > 0)
    return float(np.max(diff[ok] / scale[ok])) if np.any(ok) else 0.0


def _attrs_equal(a: dict, b: dict) -> bool:
    if a.keys() != b.keys():
        return False
    return all(np.array_equal(np.asarray(a[k]), np.asarray(b[k])) for k in a)


def compare_netcdf(a: Path, b: Path, rtol: float) -> tuple[int, int, float, list[str]]:
    """(variables, values, largest relative difference, problems) of one pair of files."""
    problems: list[str] = []
    with xr.open_dataset(a) as da, xr.open_dataset(b) as db:
        names_a = set(da.variables)
        names_b = set(db.variables)
        if names_a != names_b:
            problems.append(f"variables differ: {sorted(names_a ^ names_b)}")
        ga = {k: v for k, v in da.attrs.items() if k not in IGNORED_GLOBAL_ATTRS}
        gb = {k: v for k, v in db.attrs.items() if k not in IGNORED_GLOBAL_ATTRS}
        if not _attrs_equal(ga, gb):
            problems.append("global attributes differ")
        worst, values = 0.0, 0
        for name in sorted(names_a & names_b):
            va, vb = da[name], db[name]
            if va.dims != vb.dims or va.shape != vb.shape:
                problems.append(f"{name}: shape {va.shape} vs {vb.shape}")
                continue
            if not _attrs_equal(va.attrs, vb.attrs):
                problems.append(f"{name}: attributes differ")
            x, y = va.values, vb.values
            values += x.size
            r = _rel_diff(x, y)
            worst = max(worst, r)
            if r > rtol:
                problems.append(f"{name}: relative difference {r:.3g}")
    return len(names_a & names_b), values, worst, problems


def _pixels(path: Path) -> np.ndarray:
    import matplotlib.image as mpimg

    return np.asarray(mpimg.imread(path))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("local", type=Path)
    p.add_argument("other", type=Path)
    p.add_argument("--rtol", type=float, default=0.0,
                   help="largest relative difference allowed (default 0: identical)")
    p.add_argument("--subset", action="store_true",
                   help="OTHER_DIR built fewer targets: compare the files it has")
    args = p.parse_args(argv)
    ra, rb = args.local / "results", args.other / "results"
    patterns = ("**/*.nc", "tables/*", "report.md", "figures/*.png")
    files_a = {f.relative_to(ra) for pat in patterns for f in ra.glob(pat)}
    files_b = {f.relative_to(rb) for pat in patterns for f in rb.glob(pat)}
    files_a = {f for f in files_a if ".tmp" not in f.parts}
    files_b = {f for f in files_b if ".tmp" not in f.parts}
    bad: list[str] = [] if args.subset else [
        f"missing in {args.other}: {f}" for f in sorted(files_a - files_b)]
    bad += [f"missing in {args.local}: {f}" for f in sorted(files_b - files_a)]
    stats: dict[str, list[float]] = defaultdict(lambda: [0, 0, 0, 0.0])
    for rel in sorted(files_a & files_b):
        kind = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        s = stats[kind]
        s[0] += 1
        if rel.suffix == ".nc":
            nvar, nval, worst, problems = compare_netcdf(ra / rel, rb / rel, args.rtol)
            s[1] += nvar
            s[2] += nval
            s[3] = max(s[3], worst)
            bad += [f"{rel}: {m}" for m in problems]
        elif rel.suffix == ".png":
            x, y = _pixels(ra / rel), _pixels(rb / rel)
            s[2] += x.size
            if x.shape != y.shape or not np.array_equal(x, y):
                bad.append(f"{rel}: pixels differ")
        else:
            la = TIMESTAMP.sub("<time>", (ra / rel).read_text()).splitlines()
            lb = TIMESTAMP.sub("<time>", (rb / rel).read_text()).splitlines()
            s[2] += len(la)
            if la != lb:
                bad.append(f"{rel}: text differs")
    print(f"{'output':<12} {'files':>6} {'variables':>10} {'values':>10} {'max rel diff':>13}")
    for kind, (nf, nvar, nval, worst) in sorted(stats.items()):
        print(f"{kind:<12} {nf:>6} {nvar:>10} {nval:>10} {worst:>13.3g}")
    for line in bad:
        print(f"DIFFERENT {line}")
    total = sum(s[0] for s in stats.values())
    verdict = "identical" if args.rtol == 0 else f"equal to rtol {args.rtol:g}"
    print(f"{verdict}: {'yes' if not bad else 'no'} ({total} files compared, "
          f"{sum(s[1] for s in stats.values())} NetCDF variables)")
    return 1 if bad or not total else 0


if __name__ == "__main__":
    sys.exit(main())
