"""Cost of the kernel per right-hand-side evaluation (ns): this kernel against a previous
one (by default the commit before the kernel work, 7bb21ad), timed in the same process.

The previous ``kernel.py`` is taken from git (``git show <commit>:src/gearpipe/kernel.py``)
into a temporary module, compiled without the on-disk cache; its packed parameter array is
built by name from today's (the entries it had are the same quantities; the pitch
cos/sin it needs are computed from Nb). Two measurements per kernel, each the median (and
minimum) of ``--repeats`` interleaved repeats (wall clock, ``time.perf_counter``, one core,
compiled before timing):

1. ``rhs`` alone in a compiled loop along a stored trajectory of the base case (the states
   of a 0.2 s run, every 4th step: contacts and phases change as in a run);
2. the RK4 integration ``rk4_steps`` from the static equilibrium (``--steps`` steps at the
   default dt), time / (4 steps): the cost in a run, where the new kernel evaluates the
   time-only terms once per distinct time (``kernel.clock``).

The cost is linear in the number of evaluations (steps): the ns per evaluation does not
depend on ``--steps``. Also printed: the largest difference of the two kernels' rhs along
the trajectory (relative to each component's largest value), a check that the same
equations are timed.

    .venv/bin/python benchmarks/bench_kernel.py [--repeats 15] [--steps 20000] [--baseline 7bb21ad]
"""

from __future__ import annotations

import argparse
import importlib.util
import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

from gearpipe import kernel as K
from gearpipe.config import job_config, load
from gearpipe.equilibrium import static_equilibrium
from gearpipe.params import pack
from gearpipe.simulate import run

ROOT = Path(__file__).resolve().parents[1]


def previous_kernel(commit: str):
    """The module ``src/gearpipe/kernel.py`` of ``commit``, compiled without the cache."""
    src = subprocess.run(["git", "-C", str(ROOT), "show", f"{commit}:src/gearpipe/kernel.py"],
                         check=True, capture_output=True, text=True).stdout  # fmt: skip
    src = src.replace("cache=True", "cache=False")
    # the package's own imports (e.g. ``from .coordinates import COORDS``) from the package
    src = src.replace("from . import ", "from gearpipe import ").replace("from .", "from gearpipe.")
    path = Path(tempfile.mkdtemp()) / f"kernel_{commit}.py"
    path.write_text(src)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    sys.modules[path.stem] = module
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module


def previous_params(old, p: np.ndarray) -> np.ndarray:
    """Today's packed parameters in the layout of the previous kernel ``old``."""
    now = dict(zip(K.PARAM_NAMES, p.tolist()))
    for s in ("1", "2"):
        nb = now["nb" + s]
        now["cd" + s], now["sd" + s] = math.cos(2 * math.pi / nb), math.sin(2 * math.pi / nb)
    return np.array([now[name] for name in old.PARAM_NAMES])


def rhs_loop_of(rhs):
    @njit(cache=False)
    def rhs_loop(times: np.ndarray, states: np.ndarray, p: np.ndarray, sweeps: int) -> float:
        out = np.empty(states.shape[1])
        acc = 0.0
        for _ in range(sweeps):
            for i in range(times.shape[0]):
                rhs(times[i], states[i], p, out)
                acc += out[19]
        return acc

    return rhs_loop


def timed(call) -> float:
    t0 = time.perf_counter()
    call()
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--sweeps", type=int, default=10)
    ap.add_argument("--baseline", default="7bb21ad", help="commit of the previous kernel")
    args = ap.parse_args()

    base = ["solver.progress=false"]
    cfg = load(base)
    p = pack(job_config(cfg)["model"])
    ds = run(load(base + ["solver.t_end=0.2", "solver.t_keep=0.0", "solver.save_every=4"]))
    times = ds.time.values.copy()
    states = np.ascontiguousarray(
        np.column_stack([ds[c].values for c in K.COORDS]
                        + [ds[f"{c}_dot"].values for c in K.COORDS]))  # fmt: skip
    q0 = static_equilibrium(p)
    s0 = np.concatenate([q0, np.zeros(K.NDOF)])
    dt = float(cfg.solver.dt)
    z = np.zeros(K.NDOF)
    inv = np.full(K.NDOF, 1e-9)  # limits of 1e9 m: no divergence check can trigger
    dummy = np.empty((1, K.NSTATE))

    old = previous_kernel(args.baseline)
    kernels = {f"previous ({args.baseline})": (old, previous_params(old, p)), "now": (K, p)}
    calls = {}
    for name, (mod, pk) in kernels.items():
        loop = rhs_loop_of(mod.rhs)

        def rhs_only(loop=loop, pk=pk) -> None:
            loop(times, states, pk, args.sweeps)

        def integrate(mod=mod, pk=pk) -> None:
            mod.rk4_steps(s0.copy(), 0, args.steps, dt, pk, q0, z, z, inv, 0, dummy)

        rhs_only()  # compile / warm up
        integrate()
        calls[name] = {"rhs": (rhs_only, times.size * args.sweeps),
                       "rk4": (integrate, 4 * args.steps)}  # fmt: skip

    # the same equations: rhs of both kernels along the trajectory
    outs = []
    for mod, pk in kernels.values():
        o = np.empty_like(states)
        for i in range(times.size):
            mod.rhs(times[i], states[i], pk, o[i])
        outs.append(o)
    rel = np.abs(outs[1] - outs[0]).max(axis=0) / np.abs(outs[0]).max(axis=0)
    print(f"largest rhs difference along {times.size} states (relative to each component's "
          f"largest value): {rel.max():.2e}")  # fmt: skip

    samples: dict[tuple[str, str], list[float]] = {}
    for _ in range(args.repeats):  # kernels interleaved: a load change hits both alike
        for name, kinds in calls.items():
            for kind, (call, n_eval) in kinds.items():
                samples.setdefault((name, kind), []).append(timed(call) / n_eval * 1e9)
    med = {key: statistics.median(v) for key, v in samples.items()}
    low = {key: min(v) for key, v in samples.items()}
    print(f"ns per rhs evaluation, median (min) of {args.repeats} interleaved repeats")
    for name in calls:
        print(f"{name:22s} rhs {med[name, 'rhs']:7.1f} ({low[name, 'rhs']:6.1f})   "
              f"in RK4 {med[name, 'rk4']:7.1f} ({low[name, 'rk4']:6.1f})")  # fmt: skip
    prev, now = list(calls)
    for kind in ("rhs", "rk4"):
        print(f"ratio now / previous, {kind}: median {med[now, kind] / med[prev, kind]:.3f}, "
              f"min {low[now, kind] / low[prev, kind]:.3f}")  # fmt: skip


if __name__ == "__main__":
    main()
