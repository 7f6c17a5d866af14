"""Figure 10: torsional response at doubled eccentricity (rho1 = 4e-6 m).

Waveforms over the kept window (t in s) above one-sided amplitude spectra (0-900 Hz), in
rad, from ``inputs.runs["fig09"]`` and ``inputs.spectra["fig09"]``; peaks labelled f1..fm.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waveforms import TORSIONAL, waveform_spectrum_figure


def draw(inputs: Inputs) -> Figure:
    """theta1, theta2 (rad): waveforms (a1, b1) above spectra (a2, b2)."""
    return waveform_spectrum_figure(
        inputs.runs["fig09"], inputs.spectra["fig09"], TORSIONAL, fmax=900, ncols=2
    )
