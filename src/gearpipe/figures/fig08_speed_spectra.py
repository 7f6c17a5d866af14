"""Figure 8: 3D spectra versus speed.

Amplitude spectra of x1, y1 (m), theta1 (rad) of the driving gear (a1-c1) and x2, y2, theta2
of the driven gear (a2-c2) from ``inputs.waterfalls["speed"]``, against n1 (gear 1) and
n2 (gear 2); frequency up to 1.05 x the
largest mesh frequency fm of the sweep (fmax=None): fm = n1 z1/60 grows with speed and is the
highest labelled component, so a fixed range would either cut it off or waste the top half.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from . import Inputs
from .waterfalls import waterfall_figure


def draw(inputs: Inputs) -> Figure:
    """3D waterfalls of the spectra of x, y, theta of both gears versus speed."""
    # fmax=None: up to 1.05 x the largest fm of the sweep (fm grows with n1), see above
    return waterfall_figure(inputs.waterfalls["speed"], fmax=None)
