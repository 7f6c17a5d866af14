"""Wall time and peak memory of the pipeline's jobs, from Snakemake's benchmark files.

    snakemake -j2 figures && python benchmarks/pipeline_jobs.py [results/benchmarks]

Prints, per rule, the number of jobs, their summed and largest wall time and the largest
peak resident memory (max_rss), then the largest job overall; exits non-zero if a job
exceeded 1 GiB.
"""

from __future__ import annotations

import csv
import sys
from collections import defaultdict
from pathlib import Path

LIMIT_MB = 1024.0


def main(root: Path) -> int:
    rows: dict[str, list[tuple[str, float, float]]] = defaultdict(list)
    for f in sorted(root.rglob("*.tsv")):
        with f.open() as fh:
            (rec,) = list(csv.DictReader(fh, delimiter="\t"))[-1:]
        rule = f.relative_to(root).parts[0].removesuffix(".tsv")
        rows[rule].append((str(f.relative_to(root)), float(rec["s"]), float(rec["max_rss"])))
    if not rows:
        print(f"no benchmark files under {root}", file=sys.stderr)
        return 1
    head = ('rule', 'jobs', 'wall sum (s)', 'wall max (s)', 'max RSS (MB)')
    print(f"{head[0]:<10} {head[1]:>5} {head[2]:>13} {head[3]:>13} {head[4]:>13}")
    worst = ("", 0.0, 0.0)
    for rule, jobs in sorted(rows.items()):
        wall = [j[1] for j in jobs]
        rss = [j[2] for j in jobs]
        print(f"{rule:<10} {len(jobs):>5} {sum(wall):>13.1f} {max(wall):>13.2f} {max(rss):>13.0f}")
        worst = max(worst, max(jobs, key=lambda j: j[2]), key=lambda j: j[2])
    print(f"largest job: {worst[0]}, {worst[2]:.0f} MB peak RSS ({worst[2] / 1024:.2f} GiB)")
    return 0 if worst[2] < LIMIT_MB else 1


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else "results/benchmarks")))
