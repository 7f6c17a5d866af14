"""Step convergence of RK4 on the base case, against a tight DOP853 reference.

The base case (conf/ defaults, 0 to 1.6 s, kept window 1.0-1.6 s) is run through
``gearpipe.simulate.run(gearpipe.config.load([...]))`` with RK4 at dt = 4e-5, 2e-5, 1e-5,
5e-6 and 2.5e-6 s, stored every 1e-4 s (``solver.save_every = 1e-4 s / dt``; 4e-5 s does
not divide 1e-4 s, so that run is stored every 2e-4 s), and with ``solver=dop853`` at
rtol 1e-12, atol 1e-16 as the reference. DOP853 at rtol 1e-10, atol 1e-14 and at the
configured rtol 1e-9, atol 1e-13 is run too and its distance to the reference printed: at
1e-10 it is about 1e-7 (bearing coordinates), which would hide the RK4 error below
dt = 1e-5 s, hence the tighter reference.

The error of a run is the largest absolute difference over the kept window divided by the
peak-to-peak of the reference signal, worst over x1, y1, theta1, x2, y2, theta2, xb1, yb1,
xb3, yb3, at the instants both runs store. The markdown table gives, for each step: the
wall time of ``run`` (equilibrium, modes, integration, Dataset; kernel already compiled;
median of 3), the error against DOP853, the difference to the run with the next finer
step, and the observed order log2(e(dt)/e(dt/2)) of both. The highest natural frequency
and the RK4 stability limit are the Dataset attributes ``natural_frequencies_Hz`` and
``rk4_stability_limit_s``.

Run from the repository root (about 40 s)::

    .venv/bin/python benchmarks/convergence.py
"""

from __future__ import annotations

import itertools
import math
import statistics
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import xarray as xr

from gearpipe.config import load
from gearpipe.simulate import run

STEPS = (4e-5, 2e-5, 1e-5, 5e-6, 2.5e-6)  # RK4 steps (s), each half the previous
SAMPLE = 1e-4  # storage interval (s)
SIGNALS = ("x1", "y1", "theta1", "x2", "y2", "theta2", "xb1", "yb1", "xb3", "yb3")
REFERENCE = ("solver=dop853", "solver.rtol=1e-12", "solver.atol=1e-16")
#: DOP853 runs compared with the reference: (description, overrides)
CHECKS = (
    ("rtol 1e-10, atol 1e-14", ("solver=dop853", "solver.rtol=1e-10", "solver.atol=1e-14")),
    ("rtol 1e-9, atol 1e-13 (configured)", ("solver=dop853",)),
)
REPEATS = 3  # timed RK4 runs per step (median)


@dataclass(frozen=True)
class Run:
    """One simulation and the wall time of ``simulate.run`` (median of the repeats)."""

    ds: xr.Dataset
    seconds: float


@dataclass(frozen=True)
class Error:
    """Worst relative error over SIGNALS and the signal where it occurs."""

    value: float
    signal: str


def save_every(dt: float) -> int:
    """Smallest number of steps whose duration is a multiple of SAMPLE (SAMPLE / dt when dt
    divides it)."""
    k = 1
    while True:
        r = k * dt / SAMPLE
        if round(r) >= 1 and math.isclose(r, round(r), rel_tol=0.0, abs_tol=1e-9):
            return k
        k += 1


def simulate(overrides: Sequence[str], repeats: int = 1) -> Run:
    cfg = load(list(overrides) + ["solver.progress=false"])
    seconds = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        ds = run(cfg)
        seconds.append(time.perf_counter() - t0)
    return Run(ds=ds, seconds=statistics.median(seconds))


def rk4_run(dt: float) -> Run:
    return simulate([f"solver.dt={dt!r}", f"solver.save_every={save_every(dt)}"], REPEATS)


def relative_error(a: xr.Dataset, b: xr.Dataset, ref: xr.Dataset) -> Error:
    """max |a - b| / peak-to-peak(ref) over the instants stored by both, worst signal."""
    ia = np.rint(a.time.values / SAMPLE).astype(np.int64)
    ib = np.rint(b.time.values / SAMPLE).astype(np.int64)
    _, ka, kb = np.intersect1d(ia, ib, assume_unique=True, return_indices=True)
    worst = Error(value=-1.0, signal="")
    for name in SIGNALS:
        diff = np.abs(a[name].values[ka] - b[name].values[kb]).max()
        value = float(diff / np.ptp(ref[name].values))
        if value > worst.value:
            worst = Error(value=value, signal=name)
    return worst


def order(coarse: Error | None, fine: Error | None) -> str:
    """log2(e(dt) / e(dt/2)), or "-" where one of them does not exist."""
    if coarse is None or fine is None:
        return "-"
    return f"{math.log2(coarse.value / fine.value):.2f}"


def main() -> None:
    simulate(["solver.t_end=0.01", "solver.t_keep=0.0"])  # compile or load the kernels
    ref = simulate(REFERENCE)
    checks = [(text, simulate(overrides)) for text, overrides in CHECKS]
    runs = [rk4_run(dt) for dt in STEPS]

    f_max = float(np.max(ref.ds.attrs["natural_frequencies_Hz"]))
    dt_limit = float(ref.ds.attrs["rk4_stability_limit_s"])
    vs_ref: list[Error | None] = [relative_error(r.ds, ref.ds, ref.ds) for r in runs]
    vs_finer: list[Error | None] = [
        relative_error(r.ds, finer.ds, ref.ds) for r, finer in itertools.pairwise(runs)
    ]
    vs_ref.append(None)
    vs_finer += [None, None]

    print("## RK4 step convergence, base case (0-1.6 s, errors over the kept window 1.0-1.6 s)")
    print()
    print(f"- highest natural frequency: {f_max:.1f} Hz; RK4 stability limit: {dt_limit:.4g} s "
          f"(undamped bound 2 sqrt(2) / (2 pi f_max) = "
          f"{2 * math.sqrt(2) / (2 * math.pi * f_max):.4g} s)")  # fmt: skip
    print("- error: max |difference| / peak-to-peak of the reference, worst over "
          + ", ".join(SIGNALS))  # fmt: skip
    print(f"- reference: DOP853 rtol 1e-12, atol 1e-16 ({ref.seconds:.2f} s)")
    for text, check in checks:
        e = relative_error(check.ds, ref.ds, ref.ds)
        print(f"  - DOP853 {text} ({check.seconds:.2f} s) differs from it by {e.value:.2e} "
              f"({e.signal})")  # fmt: skip
    print(f"- wall: `gearpipe.simulate.run` (equilibrium, modes, integration, Dataset), "
          f"kernel compiled, median of {REPEATS}")  # fmt: skip
    print()
    print(
        "| dt (s) | dt / limit | save_every | wall (s) | error vs DOP853 | worst signal "
        "| order | error vs dt/2 | worst signal | order |"
    )
    print("|---:|---:|---:|---:|---:|:---|---:|---:|:---|---:|")
    for i, (dt, r) in enumerate(zip(STEPS, runs)):
        e_ref, e_finer = vs_ref[i], vs_finer[i]
        cells = [
            f"{dt:g}",
            f"{dt / dt_limit:.3f}",
            str(save_every(dt)),
            f"{r.seconds:.2f}",
            f"{e_ref.value:.2e}" if e_ref else "-",
            e_ref.signal if e_ref else "-",
            order(e_ref, vs_ref[i + 1]),
            f"{e_finer.value:.2e}" if e_finer else "-",
            e_finer.signal if e_finer else "-",
            order(e_finer, vs_finer[i + 1]),
        ]
        print("| " + " | ".join(cells) + " |")
    print()
    print(
        "order: log2(e(dt) / e(dt/2)) of the error to its left; 4 for RK4 in its asymptotic range."
    )


if __name__ == "__main__":
    main()
