"""Figure rendering: each figure job of `snakemake figures`, old code against new, one run.

    python benchmarks/bench_figures.py [--baseline REV] [--repeat N] [--results DIR] [names...]

The baseline package (``src/gearpipe`` at ``REV``, default the commit before the figure
speed-up) is exported to a temporary directory; each figure is then rendered as its job does
(a fresh Python process: imports, reading the inputs, drawing, saving PNG at 200 dpi and PDF)
by the old and the new code in turn, ``N`` times each, interleaved so that load on the
machine hits both alike. Printed per figure: median wall and CPU seconds of the whole process
(old, new, ratio) and whether the old and new PNG and PDF files are byte-identical. The
cost of a figure grows with its text (tick and peak labels: mathtext layout in five draws)
and, little, with the points drawn; the import saving is per process. Figures whose inputs
are missing under ``results/`` are skipped.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BASELINE = "7bb21ad"  # main before the figure speed-up (xarray + scipy.signal per job)

WORKER = r"""
import json, sys, time
w0, c0 = time.perf_counter(), time.process_time()
from gearpipe import pipeline
name, inputs, model, outs = json.loads(sys.argv[1])
pipeline.figure_files(name, inputs, model, outs)
print(json.dumps([time.perf_counter() - w0, time.process_time() - c0]))
"""


def _inputs(name: str, results: Path) -> dict[str, str] | None:
    from gearpipe.figures import BY_NAME

    spec = BY_NAME[name]
    named = {}
    for e in spec.runs:
        named[f"run_{e}"] = results / "runs" / e / "000.nc"
        named[f"spectrum_{e}"] = results / "spectra" / e / "000.nc"
    for s in spec.waterfalls:
        named[f"waterfall_{s}"] = results / "waterfall" / f"{s}.nc"
    if not all(p.exists() for p in named.values()):
        return None
    return {k: str(p) for k, p in named.items()}


def _export(rev: str, into: Path) -> Path:
    blob = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "src/gearpipe"],
                          check=True, capture_output=True).stdout  # fmt: skip
    with tarfile.open(fileobj=BytesIO(blob)) as tar:
        tar.extractall(into, filter="data")
    return into / "src"


def _job(src: Path, name: str, inputs: dict, model: dict, out: Path) -> tuple[float, float]:
    outs = [str(out / f"{name}.png"), str(out / f"{name}.pdf")]
    arg = json.dumps([name, inputs, model, outs])
    env = {"PYTHONPATH": str(src), "PATH": "/usr/bin:/bin"}
    r = subprocess.run([sys.executable, "-c", WORKER, arg], check=True, capture_output=True,
                       text=True, env=env)  # fmt: skip
    wall, cpu = json.loads(r.stdout.strip().splitlines()[-1])
    return wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*")
    ap.add_argument("--baseline", default=BASELINE)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    args = ap.parse_args()
    from gearpipe import experiments
    from gearpipe.figures import BY_NAME, FIGURES

    model = experiments.config(experiments.points("fig04", [])[0])["model"]
    names = args.names or [f.name for f in FIGURES]
    tmp = Path(tempfile.mkdtemp(prefix="bench_figures_"))
    srcs = {"old": _export(args.baseline, tmp / "old"), "new": ROOT / "src"}
    print(f"{'figure':32s} {'old s':>6s} {'new s':>6s} {'ratio':>6s}  {'old cpu':>7s} "
          f"{'new cpu':>7s} {'ratio':>6s}  same PNG/PDF")  # fmt: skip
    tot = {"old": [0.0, 0.0], "new": [0.0, 0.0]}
    for name in names:
        inputs = _inputs(name, args.results)
        if inputs is None:
            print(f"{name:32s} (inputs missing under {args.results}: skipped)")
            continue
        mdl = model if BY_NAME[name].model else {}
        t: dict[str, list[tuple[float, float]]] = {"old": [], "new": []}
        for _ in range(args.repeat):
            for which in ("old", "new"):
                out = tmp / which
                out.mkdir(exist_ok=True)
                t[which].append(_job(srcs[which], name, inputs, mdl, out))
        med = {k: [statistics.median(x[i] for x in v) for i in (0, 1)] for k, v in t.items()}
        same = ["yes" if (tmp / "old" / f"{name}.{e}").read_bytes()
                == (tmp / "new" / f"{name}.{e}").read_bytes() else "NO"
                for e in ("png", "pdf")]  # fmt: skip
        for k in tot:
            tot[k] = [tot[k][i] + med[k][i] for i in (0, 1)]
        (ow, oc), (nw, nc) = med["old"], med["new"]
        print(f"{name:32s} {ow:6.2f} {nw:6.2f} {ow / nw:6.2f}  {oc:7.2f} {nc:7.2f} "
              f"{oc / nc:6.2f}  {'/'.join(same)}", flush=True)  # fmt: skip
    (ow, oc), (nw, nc) = tot["old"], tot["new"]
    if nw:
        print(f"{'sum':32s} {ow:6.2f} {nw:6.2f} {ow / nw:6.2f}  {oc:7.2f} {nc:7.2f} "
              f"{oc / nc:6.2f}")  # fmt: skip


if __name__ == "__main__":
    main()
