"""Figure 5: torsional response at the base case (n1 = 500 r/min).

Waveforms over the kept window (t in s) above one-sided amplitude spectra (0-900 Hz), in
rad, from ``inputs.runs["fig04"]`` and ``inputs.spectra["fig04"]``; peaks labelled f1..fm.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waveforms import TORSIONAL, waveform_spectrum_figure


def draw(inputs: Inputs) -> Figure:
    """theta1, theta2 (rad): waveforms (a1, b1) above spectra (a2, b2)."""
    return waveform_spectrum_figure(
        inputs.runs["fig04"], inputs.spectra["fig04"], TORSIONAL, fmax=900, ncols=2
    )
