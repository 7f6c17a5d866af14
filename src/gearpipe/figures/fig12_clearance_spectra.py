"""Figure 12: 3D spectra versus bearing clearance.

Amplitude spectra of x1, y1 (m), theta1 (rad) of the driving gear (a1-c1) and x2, y2, theta2
of the driven gear (a2-c2) from ``inputs.waterfalls["clearance"]``, against the clearance
gamma0 of both bearing sets, 0-1000 Hz.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waterfalls import waterfall_figure


def draw(inputs: Inputs) -> Figure:
    """3D waterfalls of the spectra of x, y, theta of both gears versus clearance."""
    return waterfall_figure(inputs.waterfalls["clearance"], fmax=1000.0)
