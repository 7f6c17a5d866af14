"""Figure 11: Figure 11 as colour maps.

Amplitude spectra of x1, y1 (m), theta1 (rad) of the driving gear (a1-c1) and x2, y2, theta2
of the driven gear (a2-c2) from ``inputs.waterfalls["eccentricity"]``, against rho1 (gear 1) and
rho2 (gear 2), 0-1000 Hz, log colour scale, derived frequencies dashed.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waterfalls import map_figure


def draw(inputs: Inputs) -> Figure:
    """Colour maps (log amplitude) of x, y, theta of both gears over f x eccentricity."""
    return map_figure(inputs.waterfalls["eccentricity"], fmax=1000.0)
