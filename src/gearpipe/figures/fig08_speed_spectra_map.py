"""Figure 8: Figure 8 as colour maps.

Amplitude spectra of x1, y1 (m), theta1 (rad) of the driving gear (a1-c1) and x2, y2, theta2
of the driven gear (a2-c2) from ``inputs.waterfalls["speed"]``, against n1 (gear 1) and
n2 (gear 2), log colour scale, derived frequencies dashed; frequency up to 1.05 x the
largest mesh frequency fm of the sweep (fmax=None): fm = n1 z1/60 grows with speed and is the
highest labelled component, so a fixed range would either cut it off or waste the top half.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waterfalls import map_figure


def draw(inputs: Inputs) -> Figure:
    """Colour maps (log amplitude) of x, y, theta of both gears over f x speed."""
    # fmax=None: up to 1.05 x the largest fm of the sweep (fm grows with n1), see above
    return map_figure(inputs.waterfalls["speed"], fmax=None)
