"""Figure 11: 3D spectra versus eccentricity.

Amplitude spectra of x1, y1 (m), theta1 (rad) of the driving gear (a1-c1) and x2, y2, theta2
of the driven gear (a2-c2) from ``inputs.waterfalls["eccentricity"]``, against rho1 (gear 1) and
rho2 = 10 rho1 (gear 2), 0-1000 Hz.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waterfalls import waterfall_figure


def draw(inputs: Inputs) -> Figure:
    """3D waterfalls of the spectra of x, y, theta of both gears versus eccentricity."""
    return waterfall_figure(inputs.waterfalls["eccentricity"], fmax=1000.0)
