"""Figure 7: torsional response at n1 = 700 r/min.

Waveforms over the kept window (t in s) above one-sided amplitude spectra (0-1200 Hz), in
rad, from ``inputs.runs["fig06"]`` and ``inputs.spectra["fig06"]``; peaks labelled f1..fm.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waveforms import TORSIONAL, waveform_spectrum_figure


def draw(inputs: Inputs) -> Figure:
    """theta1, theta2 (rad): waveforms (a1, b1) above spectra (a2, b2)."""
    return waveform_spectrum_figure(
        inputs.runs["fig06"], inputs.spectra["fig06"], TORSIONAL, fmax=1200, ncols=2
    )
