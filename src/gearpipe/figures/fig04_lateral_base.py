"""Figure 4: lateral response at the base case (n1 = 500 r/min).

Waveforms over the kept window (t in s) above one-sided amplitude spectra (0-900 Hz), in m
from ``inputs.runs["fig04"]`` and ``inputs.spectra["fig04"]``; peaks labelled f1..fm.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waveforms import LATERAL, waveform_spectrum_figure


def draw(inputs: Inputs) -> Figure:
    """x1, y1, xb1, yb1, x2, y2, xb3, yb3 (m): waveforms (a1-h1), spectra (a2-h2)."""
    return waveform_spectrum_figure(
        inputs.runs["fig04"], inputs.spectra["fig04"], LATERAL, fmax=900
    )
