"""Batched runs: a chunk of one experiment's points simulated in one process.

Starting Python and importing xarray, numba and the rest costs a job about 1.5 s, the
integration of one paper run about 0.1 s: one process per point spends most of its time
starting. A chunk (``chunk_size`` points of one experiment, ``conf/pipeline/defaults.yaml``)
is one Snakemake job: it loads the kernel once and simulates its points one after the other,
or ``threads`` of them at once (the compiled RK4 loop releases the GIL). Every point is
computed by :func:`gearpipe.simulate.run` from its own resolved configuration, exactly as a
job of one point computes it, and written to its own file with that configuration in its
attributes; only the process is shared. A summary sweep (``sweep.store: summary``) writes
one file per chunk instead (:func:`simulate_summary_chunk`): its points' summaries along
dim ``point``, each with its configuration, and the waterfall of their spectra.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from .atomic import PathLike

log = logging.getLogger("gearpipe.batch")


def chunks(ids: Sequence[str], size: int) -> list[list[str]]:
    """``ids`` in contiguous chunks of at most ``size`` (a positive int), as even as
    possible: 33 points in chunks of 25 are 17 + 16, not 25 + 8."""
    if not (isinstance(size, int) and size >= 1):
        raise ValueError(f"chunk_size={size!r}: not a positive integer")
    ids = list(ids)
    if not ids:
        return []
    k = math.ceil(len(ids) / size)
    q, r = divmod(len(ids), k)
    out, i = [], 0
    for j in range(k):
        n = q + (1 if j < r else 0)
        out.append(ids[i : i + n])
        i += n
    return out


def label(ids: Sequence[str]) -> str:
    """The name of a chunk: its first and last point (``"000_016"``)."""
    return f"{ids[0]}_{ids[-1]}"


def _float32(ds: Any) -> Any:
    """``ds`` with its variables along ``frequency`` stored as float32 (7 significant
    digits): the spectra of a summary sweep (docs/decisions.md)."""
    import numpy as np
    import xarray as xr

    v = ds.variables  # Variables, not DataArrays: 1 ms instead of 9 for a run's spectra
    return ds.assign({k: xr.Variable(v[k].dims, v[k].values.astype(np.float32), v[k].attrs)
                      for k in ds.data_vars if "frequency" in v[k].dims})  # fmt: skip


def simulate_chunk(
    configs: Sequence[str],
    outputs: Sequence[PathLike],
    store: str = "full",
    threads: int = 1,
    also: tuple[Sequence[PathLike], Callable[[Any], Any]] | None = None,
) -> list[dict[str, float]]:
    """Simulate the points whose resolved configurations (YAML) are ``configs`` and write
    point ``i`` to ``outputs[i]`` as storage kind ``store`` (:mod:`gearpipe.storage`).

    ``threads`` points are integrated at once. ``also = (paths, f)`` writes ``f(run)`` of
    point ``i`` to ``paths[i]`` too (:func:`simulate_summary_chunk`). If a point fails, the
    files the chunk wrote are removed and its error is raised with a note naming the
    point. Returns, per point, the seconds of simulation and of writing.
    """
    from . import dataset, storage
    from . import simulate as sim
    from .config import from_yaml
    from .integrity import sidecar

    storage.check_kind(store)
    if len(configs) != len(outputs) or (also and len(also[0]) != len(outputs)):
        raise ValueError("simulate_chunk: one output per configuration")
    lock = threading.Lock()  # HDF5 is not thread-safe: one writer at a time
    written: list[Path] = []

    def one(i: int) -> dict[str, float]:
        t0 = time.perf_counter()
        ds = sim.run(from_yaml(configs[i]))
        extra = also[1](ds) if also else None
        kept = storage.kept(ds, store)
        t1 = time.perf_counter()
        with lock:
            written.append(dataset.write(kept, outputs[i]))
            if also:
                written.append(dataset.write(extra, also[0][i]))
        t2 = time.perf_counter()
        log.info("point %s: simulated in %.3f s, written in %.3f s", outputs[i], t1 - t0, t2 - t1)
        return {"simulate_s": t1 - t0, "write_s": t2 - t1}

    def guarded(i: int) -> dict[str, float]:
        try:
            return one(i)
        except Exception as e:
            e.add_note(f"in the point written to {outputs[i]}")
            raise

    try:
        if threads <= 1 or len(configs) <= 1:
            return [guarded(i) for i in range(len(configs))]
        with ThreadPoolExecutor(max_workers=threads) as pool:
            return list(pool.map(guarded, range(len(configs))))
    except BaseException:
        for path in written:
            for f in (path, sidecar(path)):
                f.unlink(missing_ok=True)
        raise


def simulate_summary_chunk(
    configs: Sequence[str],
    ids: Sequence[str],
    output: PathLike,
    spectra: PathLike,
    settings: Mapping[str, Any],
    axis: str,
    threads: int = 1,
) -> list[dict[str, float]]:
    """Simulate the points ``ids`` of a summary sweep along ``axis`` whose resolved
    configurations (YAML) are ``configs`` and write the chunk as two files: ``output``,
    their summaries along dim ``point`` (:func:`gearpipe.storage.stack`), and ``spectra``,
    the waterfall of their spectra (:func:`gearpipe.spectra.spectrum` with ``settings``,
    float32; :func:`gearpipe.stack.waterfall_of`), from which the sweep's is merged.

    ``threads`` points are integrated at once. Nothing is written if a point fails; its
    error is raised with a note naming the point. Returns, per point, the seconds of its
    simulation and its share of writing the chunk.
    """
    from . import dataset, stack, storage
    from . import simulate as sim
    from . import spectra as sp
    from .config import from_yaml

    if len(configs) != len(ids):
        raise ValueError("simulate_summary_chunk: one point id per configuration")

    def one(i: int) -> tuple[Any, Any, float]:
        t0 = time.perf_counter()
        try:
            run = sim.run(from_yaml(configs[i]))
            got = storage.summary(run), _float32(sp.spectrum(run, settings))
        except Exception as e:
            e.add_note(f"in point {ids[i]} of the chunk written to {output}")
            raise
        dt = time.perf_counter() - t0
        log.info("point %s: simulated in %.3f s", ids[i], dt)
        return (*got, dt)

    if threads <= 1 or len(configs) <= 1:
        done = [one(i) for i in range(len(configs))]
    else:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            done = list(pool.map(one, range(len(configs))))
    t0 = time.perf_counter()
    summaries = storage.stack([d[0] for d in done], list(ids))
    waterfall = stack.waterfall_of([d[1] for d in done], axis)
    written = dataset.write(summaries, output)
    try:
        dataset.write(waterfall, spectra, compress=False)  # temporary: merged, then removed
    except BaseException:
        written.unlink(missing_ok=True)
        from .integrity import sidecar

        sidecar(written).unlink(missing_ok=True)
        raise
    dt = time.perf_counter() - t0
    log.info("chunk %s: %d points written in %.3f s", output, len(ids), dt)
    return [{"simulate_s": d[2], "write_s": dt / len(ids)} for d in done]


def spectrum_chunk(runs: Sequence[PathLike], settings: Mapping[str, Any],
                   outputs: Sequence[PathLike]) -> None:
    """Amplitude spectra (:func:`gearpipe.spectra.spectrum`) of each run of a chunk, one
    file each, in one process."""
    from . import dataset
    from . import spectra as sp

    if len(runs) != len(outputs):
        raise ValueError("spectrum_chunk: one output per run")
    for run, out in zip(runs, outputs, strict=True):
        dataset.write(sp.spectrum(dataset.read(run), settings), out)
