"""Run-up: a run whose driving speed ramps (docs/model.md, "Run-up"), analysed as a test
rig would: spectrograms against speed, order lines of f1, f2, f3, f4 and fm, natural
frequencies and their crossings with the orders, and the resonance passages found in the
data (peaks of an order's amplitude against speed).

    gearpipe.runup.run_file(overrides, "results/dynamics/runup.nc")   # simulate + analyse
    gearpipe.runup.findings("results/dynamics/runup.nc")            # Markdown lines

The settings (run overrides, signals, window, overlap, peak prominence) are in
``conf/runup/runup.yaml``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr
import yaml

from .config import CONF_DIR

SETTINGS = CONF_DIR / "runup" / "runup.yaml"
#: the excitation orders drawn and tracked: names of gearpipe.params.Derived (Hz)
ORDERS = ("f1", "f2", "f3", "f4", "fm")
#: a passage is explained by a crossing when its speed is within this fraction of it (the
#: linear modes are taken at the start's static load; the ramp's inertial torques and the
#: speed change the load, and so the bearings' stiffness, by tens of percent)
CROSSING_TOLERANCE = 0.05
ORDER_LONG = {
    "f1": "rotational frequency of gear 1",
    "f2": "rotational frequency of gear 2",
    "f3": "variable-compliance (ball-pass) frequency of bearing set I",
    "f4": "variable-compliance (ball-pass) frequency of bearing set II",
    "fm": "mesh frequency",
}


def settings(path: str | Path = SETTINGS) -> dict[str, Any]:
    """The run-up settings (``conf/runup/runup.yaml``), checked: a bad value stops with one
    line naming it (:class:`gearpipe.params.ConfigError`)."""
    from .params import ConfigError

    s = yaml.safe_load(Path(path).read_text())
    w, ov = s["stft"]["window_s"], s["stft"]["overlap"]
    if not (isinstance(w, int | float) and w > 0):
        raise ConfigError(f"runup stft.window_s={w!r}: must be a positive number (s)")
    if not (isinstance(ov, int | float) and 0 <= ov < 1):
        raise ConfigError(f"runup stft.overlap={ov!r}: must lie in [0, 1)")
    if not s.get("signals"):
        raise ConfigError("runup signals: must name at least one coordinate")
    return s


def reference(times: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Reference angle w1 tau(t) of the driving shaft (rad) and its set-point speed
    n1 tau'(t) (r/min) at ``times`` (``kernel.reference_time``, the kernel's own clock)."""
    from . import kernel as K

    tt = np.array([K.reference_time(float(t), p)[:2] for t in times]).reshape(-1, 2)
    return p[K.P_W1] * tt[:, 0], p[K.P_W1] * 60 / (2 * math.pi) * tt[:, 1]


def speed(times: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Set-point (reference) speed n1 tau'(t) of the driving shaft (r/min) at ``times``."""
    return reference(times, p)[1]


def frames_of(x: np.ndarray, n: int, hop: int) -> np.ndarray:
    """Frames of ``n`` samples of ``x`` advancing by ``hop``, each with its mean and linear
    trend removed (the quasi-static deflection changes with speed: it would leak into the
    lowest bins)."""
    frames = np.lib.stride_tricks.sliding_window_view(x, n)[::hop]
    u = np.arange(n) - 0.5 * (n - 1)
    b = (frames * u).sum(axis=1, keepdims=True) / (u * u).sum()
    return frames - frames.mean(axis=1, keepdims=True) - b * u


def stft(
    x: np.ndarray, fs: float, window_s: float, overlap: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Short-time amplitude spectra of ``x`` sampled at ``fs`` (Hz): periodic Hann frames
    of ``window_s`` (s) advancing by (1 - overlap) of a window (:func:`frames_of`),
    scaled so that a sinusoid of amplitude A on a bin reads A (2 |X| / sum(w)).

    Returns (frame centre offsets from the first sample (s), frequencies (Hz), amplitudes
    (frames, frequencies)).
    """
    n = round(window_s * fs)
    hop = max(1, round(n * (1 - overlap)))
    if x.size < n:
        raise ValueError(f"{x.size} samples are shorter than one window ({n})")
    frames = frames_of(x, n, hop)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    spec = np.fft.rfft(frames * w, axis=1)
    amp = 2 * np.abs(spec) / w.sum()
    centres = (np.arange(frames.shape[0]) * hop + 0.5 * (n - 1)) / fs
    return centres, np.fft.rfftfreq(n, 1 / fs), amp


def order_amplitude(x: np.ndarray, angle: np.ndarray, ratio: float, n: int, hop: int) -> np.ndarray:
    """Computed order tracking: the amplitude of order ``ratio`` (its frequency over f1) of
    ``x`` in each STFT frame (``n`` samples, advancing by ``hop``), demodulated with the
    known reference angle phi1(t) = w1 tau(t) (rad) instead of read off a bin:

        A_k = 2 |sum_i w_i x_i exp(-j ratio phi1(t_i))| / sum_i w_i

    (Hann w, frames of :func:`frames_of`). The chirp of the order is followed
    exactly, so neither the bin grid (scalloping) nor the sweep within a frame (smear)
    enters; a sinusoid of amplitude A locked to the order reads A.
    """
    frames = frames_of(x, n, hop)
    phase = np.lib.stride_tricks.sliding_window_view(angle, n)[::hop]
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    return 2 * np.abs((frames * w * np.exp(-1j * ratio * phase)).sum(axis=1)) / w.sum()


def passages(amplitude: np.ndarray, prominence_dB: float, min_width: float) -> np.ndarray:
    """Indices of the resonance passages along one order: peaks of 20 log10(amplitude)
    standing at least ``prominence_dB`` above their surroundings and at least
    ``min_width`` frames wide at half that prominence (scipy's ``find_peaks``)."""
    from scipy.signal import find_peaks

    good = np.isfinite(amplitude) & (amplitude > 0)
    level = np.where(good, 20 * np.log10(np.where(good, amplitude, 1.0)), np.nan)
    fill = np.nanmin(level) if np.any(good) else 0.0
    peaks, _ = find_peaks(np.where(good, level, fill), prominence=prominence_dB, width=min_width)
    return peaks


def crossings(
    natural_Hz: np.ndarray, ratios: Mapping[str, float], n_lo: float, n_hi: float
) -> list[tuple[str, int, float, float]]:
    """Speeds where an order line crosses a natural frequency: order k at n1 has the
    frequency r_k n1/60 (r_k = f_k/f1), so it meets mode j at n1 = 60 f_j/r_k. Returns
    (order, mode index, natural frequency (Hz), n1 (r/min)) inside [n_lo, n_hi]."""
    out = []
    for name, r in ratios.items():
        for j, f in enumerate(natural_Hz):
            n = 60 * f / r
            if f > 1.0 and n_lo <= n <= n_hi:
                out.append((name, j, float(f), float(n)))
    return sorted(out, key=lambda c: c[3])


def analyse(
    run: xr.Dataset, cfg: Mapping[str, Any], p: np.ndarray, s: Mapping[str, Any]
) -> xr.Dataset:
    """The run-up dataset: the run's coordinates and mesh force, the set-point speed, the
    spectrograms of ``s["signals"]``, the order amplitudes, the natural frequencies and
    their crossings with the orders, and the resonance passages found."""
    from .params import derive

    d = derive(cfg["model"])
    times = run.time.values
    fs = 1.0 / float(times[1] - times[0])
    angle, n_t = reference(times, p)
    ratios = {k: getattr(d, k) / d.f1 for k in ORDERS}
    keep = [v for v in run.data_vars if run[v].dims == ("time",) and not v.endswith("_dot")]
    ds = run[keep].copy()
    ds.attrs = dict(run.attrs)
    ds["n1_ref"] = (
        "time",
        n_t,
        {
            "units": "rpm",
            "long_name": "set-point (reference) speed of the driving shaft, n1 tau'(t)",
        },
    )
    w, ov = float(s["stft"]["window_s"]), float(s["stft"]["overlap"])
    centres = None
    for sig in s["signals"]:
        c, freqs, amp = stft(run[sig].values, fs, w, ov)
        sel = freqs <= float(s["f_max_Hz"])
        if centres is None:
            centres = c
            ft = times[0] + c
            ds = ds.assign_coords(
                frame=("frame", ft, {"units": "s", "long_name": "centre time of the STFT frame"}),
                frequency=("frequency", freqs[sel], {"units": "Hz", "long_name": "frequency"}),
                order=(
                    "order",
                    list(ORDERS),
                    {"long_name": "excitation order (name in gearpipe.params.Derived)"},
                ),
            )
            n_frame = speed(ft, p)
            ds["frame_n1"] = (
                "frame",
                n_frame,
                {"units": "rpm", "long_name": "set-point speed at the frame centre"},
            )
            ds["order_ratio"] = (
                "order",
                [ratios[k] for k in ORDERS],
                {"units": "1", "long_name": "order frequency over f1 (f_k/f1, speed-independent)"},
            )
            ds["order_frequency"] = (
                ("order", "frame"),
                np.outer([ratios[k] for k in ORDERS], n_frame / 60),
                {"units": "Hz", "long_name": "frequency of the order line at the frame's speed"},
            )
        unit = run[sig].attrs.get("units", "")
        ds[f"spectrogram_{sig}"] = (
            ("frame", "frequency"),
            amp[:, sel],
            {
                "units": unit,
                "long_name": f"short-time amplitude spectrum of {sig} (Hann "
                f"{w:g} s, overlap {ov:g})",
            },
        )
        n_win = round(w * fs)
        hop = max(1, round(n_win * (1 - ov)))
        oa = np.array(
            [order_amplitude(run[sig].values, angle, ratios[k], n_win, hop) for k in ORDERS]
        )
        ds[f"order_amplitude_{sig}"] = (
            ("order", "frame"),
            oa,
            {
                "units": unit,
                "long_name": f"amplitude of {sig} along each order line (computed "
                "order tracking: frames demodulated with the reference angle)",
            },
        )
    nat = np.asarray(run.attrs["natural_frequencies_Hz"], dtype=float)
    ds = ds.assign_coords(
        mode=("mode", np.arange(nat.size), {"long_name": "mode index (ascending frequency)"})
    )
    ds["natural_frequency"] = (
        "mode",
        nat,
        {
            "units": "Hz",
            "long_name": "undamped natural "
            "frequency, linearised at the static equilibrium at the start speed (gearpipe.linear)",
        },
    )
    n_lo, n_hi = float(n_t.min()), float(n_t.max())
    cross = crossings(nat, ratios, n_lo, n_hi)
    ds["crossing_order"] = (
        "crossing",
        [c[0] for c in cross],
        {"long_name": "order of the crossing"},
    )
    ds["crossing_mode"] = (
        "crossing",
        np.array([c[1] for c in cross], dtype=np.int64),
        {"long_name": "mode index of the crossing"},
    )
    ds["crossing_frequency"] = (
        "crossing",
        np.array([c[2] for c in cross]),
        {"units": "Hz", "long_name": "natural frequency the order line crosses"},
    )
    ds["crossing_n1"] = (
        "crossing",
        np.array([c[3] for c in cross]),
        {"units": "rpm", "long_name": "speed at which the order line crosses it, 60 f/r_k"},
    )
    rows = []
    # frames per window length of speed travel: a passage must last min_width_windows of them
    per_window = w / (float(ds.frame.values[1] - ds.frame.values[0]))
    min_width = float(s["min_width_windows"]) * per_window
    for sig in s["signals"]:
        for i, k in enumerate(ORDERS):
            oa = ds[f"order_amplitude_{sig}"].values[i]
            for j in passages(oa, float(s["prominence_dB"]), min_width):
                f = float(ds.order_frequency.values[i, j])
                jm = int(np.argmin(np.abs(nat - f)))
                rows.append(
                    (sig, k, float(ds.frame_n1.values[j]), f, float(oa[j]), jm, float(nat[jm]))
                )
    cols = (
        ("signal", None, "signal of the passage"),
        ("order", None, "order line"),
        ("n1", "rpm", "speed at the peak"),
        ("frequency", "Hz", "order frequency there"),
        ("amplitude", None, "order amplitude at the peak"),
        ("mode", None, "nearest mode (index)"),
        ("mode_frequency", "Hz", "natural frequency of the nearest mode"),
    )
    for c, (name, unit, long) in enumerate(cols):
        vals = [r[c] for r in rows]
        attrs = {"long_name": f"resonance passage: {long}"}
        if unit:
            attrs["units"] = unit
        if name == "amplitude":
            attrs["units"] = "m"  # the signals are displacements
            attrs["note"] = "in the units of the passage's signal"
        arr = np.array(
            vals,
            dtype=object
            if name in ("signal", "order")
            else (np.int64 if name == "mode" else float),
        )
        ds[f"passage_{name}"] = ("passage", arr.astype(str) if arr.dtype == object else arr, attrs)
    ds.attrs.update(
        {
            "title": "gearpipe run-up: ramped speed, spectrograms against speed, order lines",
            "runup_signals": list(s["signals"]),
            "stft_window": "hann",
            "stft_window_s": w,
            "stft_overlap": ov,
            "passage_prominence_dB": float(s["prominence_dB"]),
            "passage_min_width_windows": float(s["min_width_windows"]),
            "runup_n1_start_rpm": n_lo,
            "runup_n1_end_rpm": n_hi,
            "runup_ramp_start_s": d.ramp_start,
            "runup_ramp_duration_s": d.ramp_duration,
        }
    )
    return ds


def run_overrides(extra: Sequence[str] = ()) -> list[str]:
    """The run-up's Hydra overrides (``conf/runup/runup.yaml``) followed by ``extra``."""
    return [str(o) for o in settings()["overrides"]] + ["solver.progress=false", *extra]


def run_file(extra_overrides: Sequence[str], output: str | Path) -> Path:
    """Simulate the run-up (its overrides, then ``extra_overrides``), analyse it and write
    the dataset to ``output`` (``gearpipe.dataset.write``)."""
    from . import dataset
    from .config import job_config, load
    from .params import pack
    from .simulate import run

    cfg = load(run_overrides(extra_overrides))
    config = job_config(cfg)
    ds = analyse(run(config), config, pack(config["model"]), settings())
    return dataset.write(ds, output)


def findings(path: str | Path) -> list[str]:
    """Markdown lines of the run-up for the report's "Beyond the paper" section, computed
    from the run-up dataset at ``path``."""
    from . import dataset

    ds = dataset.read(path)
    sig = ds.attrs["runup_signals"]
    sig = [sig] if isinstance(sig, str) else list(sig)
    lines = [
        "### Run-up",
        "",
        "![Run-up spectrogram](figures/runup_spectrogram.png)",
        "",
        f"Speed ramp {ds.attrs['runup_n1_start_rpm']:.0f} -> "
        f"{ds.attrs['runup_n1_end_rpm']:.0f} r/min in {ds.attrs['runup_ramp_duration_s']:g} s "
        '(speed-controlled driver with a ramped set point, docs/model.md "Run-up"). '
        f"Spectrograms of {', '.join(sig)}: Hann {ds.attrs['stft_window_s']:g} s, "
        f"{100 * ds.attrs['stft_overlap']:.0f} % overlap. Resonance passages: peaks of an "
        f"order's amplitude against speed at least {ds.attrs['passage_prominence_dB']:g} dB "
        "above their surroundings, with the nearest natural frequency.",
        "",
    ]
    if ds.sizes.get("passage", 0) == 0:
        lines.append("No resonance passage stands out along any order.")
        return lines
    lines += [
        "| signal | order | n1 at the peak (r/min) | frequency (Hz) | amplitude (m) | "
        "nearest mode (Hz) | its crossing with the order, n1 (r/min) |",
        "|---|---|---|---|---|---|---|",
    ]
    explained = 0
    for i in range(ds.sizes["passage"]):
        order = str(ds.passage_order.values[i])
        mode = int(ds.passage_mode.values[i])
        n_peak = float(ds.passage_n1.values[i])
        hit = [
            float(n)
            for o, m, n in zip(
                ds.crossing_order.values, ds.crossing_mode.values, ds.crossing_n1.values
            )
            if str(o) == order and m == mode
        ]
        near = bool(hit) and abs(hit[0] - n_peak) <= CROSSING_TOLERANCE * hit[0]
        explained += near
        pred = (f"{hit[0]:.0f}" + ("" if near else " (not this peak)")) if hit else "none in range"
        lines.append(
            f"| {ds.passage_signal.values[i]} | {order} | {n_peak:.0f} | "
            f"{ds.passage_frequency.values[i]:.1f} | "
            f"{ds.passage_amplitude.values[i]:.3g} | "
            f"{ds.passage_mode_frequency.values[i]:.1f} | {pred} |"
        )
    lines += [
        "",
        f"{explained} of {ds.sizes['passage']} passages lie within "
        f"{100 * CROSSING_TOLERANCE:.0f} % of the speed where the order line crosses the "
        "nearest natural frequency of the linearised model (gearpipe.linear, static "
        "equilibrium at the start speed); the others have no such crossing nearby.",
    ]
    return lines
