"""Cost of a speed sweep through the batched route (gearpipe.batch), against one process
per point, in one run; and where a point's time goes.

    python benchmarks/bench_sweep.py                 # sweeps of 10, 100, 1000 points
    python benchmarks/bench_sweep.py --points 10,50  # quicker

Every sweep is the base model (the paper's 1.6 s runs) at evenly spaced n1 in 200-1000 r/min.
Batched: one process (one chunk, as a Snakemake job runs it) simulates all points with summary
storage and writes each point's summary and spectra, ``--threads`` points at once. Baseline:
the first sweep again with two processes per point, a run and its spectrum (full storage),
as the one-point-per-job route ran them. Printed: wall and CPU time and peak resident memory
of each; the breakdown of one point (imports, equilibrium, modes, integration, the rest of
the run, spectrum, write), median over a few points; ns per right-hand-side evaluation;
the cost of a point beyond its integration; and a fit wall = a + b N (how cost grows).
Timings are noisy on a shared machine: compare the rows of one run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

CHUNK = """
import sys, yaml
from gearpipe import batch
configs = yaml.safe_load(open(sys.argv[1]))
out = sys.argv[2]
n = len(configs)
times = batch.simulate_summary_chunk(configs, [f"{i:04d}" for i in range(n)], f"{out}/run.nc",
                                     f"{out}/spectra.nc", {"window": "hann", "detrend": True},
                                     "n1", threads=int(sys.argv[3]))
print(sum(t["write_s"] for t in times) / n)  # the chunk's write, per point
"""
RUN = "import sys; from gearpipe import pipeline; pipeline.simulate_point(open(sys.argv[1]).read(), sys.argv[2])"  # noqa: E501
SPEC = ("import sys; from gearpipe import pipeline; "
        "pipeline.spectrum_file(sys.argv[1], {'window': 'hann', 'detrend': True}, sys.argv[2])")
IMPORTS = ("import time; t = time.perf_counter(); import gearpipe.batch, gearpipe.simulate, "
           "gearpipe.dataset, gearpipe.spectra, gearpipe.storage, yaml; "
           "print(time.perf_counter() - t)")


def configs(n: int) -> list[str]:
    from gearpipe.config import job_config, load, to_yaml

    base = job_config(load(["solver.progress=false"]))
    out = []
    for n1 in np.linspace(200.0, 1000.0, n):
        c = {"model": dict(base["model"]), "solver": base["solver"]}
        c["model"]["n1"] = float(round(n1, 9))
        out.append(to_yaml(c))
    return out


def timed(cmd: list[str]) -> tuple[float, float, float, str]:
    """(wall s, CPU s, peak resident MiB, stdout) of a child process."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    out = proc.stdout.read() if proc.stdout else ""
    _, status, ru = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"failed: {' '.join(cmd[:3])}")
    return wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024, out


def batched(n: int, threads: int, tmp: Path) -> tuple[float, float, float, int, float]:
    """(wall s, CPU s, peak MiB, bytes on disk, seconds of writing a point) of one chunk."""
    import yaml

    out = tmp / f"batched{n}"
    out.mkdir()
    cfg = tmp / f"configs{n}.yaml"
    cfg.write_text(yaml.safe_dump(configs(n)))
    wall, cpu, rss, text = timed([sys.executable, "-c", CHUNK, str(cfg), str(out), str(threads)])
    disk = sum(f.stat().st_size for f in out.rglob("*") if f.is_file())
    return wall, cpu, rss, disk, float(text.split()[-1])


def per_process(n: int, tmp: Path) -> tuple[float, float, float]:
    out = tmp / f"perpoint{n}"
    out.mkdir()
    wall = cpu = rss = 0.0
    for i, c in enumerate(configs(n)):
        cfg = out / f"{i}.yaml"
        cfg.write_text(c)
        for cmd in ([sys.executable, "-c", RUN, str(cfg), str(out / f"{i}.nc")],
                    [sys.executable, "-c", SPEC, str(out / f"{i}.nc"), str(out / f"s{i}.nc")]):
            w, u, r, _ = timed(cmd)
            wall, cpu, rss = wall + w, cpu + u, max(rss, r)
    return wall, cpu, rss


def breakdown(k: int, tmp: Path) -> dict[str, float]:
    """Median seconds of each stage of a point, in this process (kernel loaded)."""
    import yaml

    from gearpipe import batch, dataset, kernel, simulate, spectra, storage
    from gearpipe.integrate import Grid, Guard, rk4
    from gearpipe.linear import modes

    stages: dict[str, list[float]] = {}

    def add(name: str, seconds: float) -> None:
        stages.setdefault(name, []).append(seconds)

    for i, text in enumerate(configs(k + 1)):
        config = yaml.safe_load(text)
        t0 = time.perf_counter()
        p, q0, _, _ = simulate._static_start(config)
        t1 = time.perf_counter()
        modes(q0, p)
        t2 = time.perf_counter()
        s = config["solver"]
        grid = Grid.from_solver(s["dt"], s["t_end"], s["t_keep"], s["save_every"])
        guard = Guard.around_equilibrium(q0, p, float(s["divergence_factor"]))
        rk4(np.concatenate([q0, np.zeros(kernel.NDOF)]), p, grid, guard, progress=False)
        t3 = time.perf_counter()
        ds = simulate.run(config)
        t4 = time.perf_counter()
        batch._float32(spectra.spectrum(ds, {"window": "hann", "detrend": True}))
        t5 = time.perf_counter()
        storage.summary(ds)
        t6 = time.perf_counter()
        dataset.write(ds, tmp / f"bf{i}.nc")
        t7 = time.perf_counter()
        if i == 0:
            continue  # the first point loads the kernel from numba's cache
        add("equilibrium", t1 - t0)
        add("modes", t2 - t1)
        add("integration", t3 - t2)
        add("rest of run (forces, Dataset)", (t4 - t3) - (t3 - t0))
        add("spectrum", t5 - t4)
        add("summary (sections, statistics)", t6 - t5)
        add("write full run", t7 - t6)
        add("steps", grid.n_steps)
    return {k: statistics.median(v) for k, v in stages.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", default="10,100,1000", help="sweep sizes (comma-separated)")
    ap.add_argument("--threads", type=int, default=1, help="points a chunk integrates at once")
    ap.add_argument("--repeat", type=int, default=5, help="points of the breakdown")
    args = ap.parse_args()
    sizes = [int(x) for x in args.points.split(",")]
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        imports = statistics.median(
            float(subprocess.run([sys.executable, "-c", IMPORTS], capture_output=True,
                                 text=True, check=True, cwd=ROOT).stdout) for _ in range(3))
        stages = breakdown(args.repeat, tmp)
        rows = [(f"batched, {n} points", n, *batched(n, args.threads, tmp)) for n in sizes]
        # a point's share of writing its chunk (the largest sweep's: one file of summaries,
        # one of spectra, for all its points)
        stages["write (share of its chunk)"] = rows[-1][-1]
        base = per_process(sizes[0], tmp)
    print(f"\nsweep of the base model, 1.6 s runs, n1 in 200-1000 r/min; threads {args.threads}")
    print(f"{'route':<34}{'wall s':>9}{'CPU s':>9}{'s/point':>9}{'peak MiB':>10}{'disk MB':>9}")
    for name, n, wall, cpu, rss, disk, _ in rows:
        print(f"{name:<34}{wall:9.2f}{cpu:9.2f}{wall / n:9.3f}{rss:10.0f}{disk / 1e6:9.1f}")
    n0 = sizes[0]
    print(f"{f'one process per point, {n0} points':<34}{base[0]:9.2f}{base[1]:9.2f}"
          f"{base[0] / n0:9.3f}{base[2]:10.0f}{'':>9}")
    print(f"\none point (median of {args.repeat}, kernel loaded)")
    print(f"  {'imports (fresh process)':<34}{imports * 1e3:9.1f} ms")
    steps = stages.pop("steps")
    for name, sec in stages.items():
        print(f"  {name:<34}{sec * 1e3:9.1f} ms")
    integ = stages["integration"]
    print(f"  ns per right-hand-side evaluation {integ / (4 * steps) * 1e9:9.1f}"
          f"  ({int(steps)} RK4 steps, 4 evaluations each)")
    beyond = sum(v for k, v in stages.items() if k not in ("integration", "write full run"))
    print(f"  beyond the integration (summary)  {beyond * 1e3:9.1f} ms")
    if len(rows) >= 2:
        ns = np.array([r[1] for r in rows], float)
        walls = np.array([r[2] for r in rows])
        b, a = np.polyfit(ns, walls, 1)
        print(f"\nwall = {a:.2f} s + {b * 1e3:.1f} ms x points (batched; a: start-up of the "
              f"process; b - integration = {(b - integ) * 1e3:.1f} ms of overhead a point)")
        print(f"one process per point: {base[0] / n0:.2f} s a point, "
              f"{base[0] / n0 / b:.0f}x the batched cost of a point")


if __name__ == "__main__":
    main()
