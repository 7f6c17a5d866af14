"""Figure 12: Figure 12 as colour maps.

Amplitude spectra of x1, y1 (m), theta1 (rad) of the driving gear (a1-c1) and x2, y2, theta2
of the driven gear (a2-c2) from ``inputs.waterfalls["clearance"]``, against the clearance
gamma0 of both bearing sets, 0-1000 Hz, log colour scale, derived frequencies dashed.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waterfalls import map_figure


def draw(inputs: Inputs) -> Figure:
    """Colour maps (log amplitude) of x, y, theta of both gears over f x clearance."""
    return map_figure(inputs.waterfalls["clearance"], fmax=1000.0)
