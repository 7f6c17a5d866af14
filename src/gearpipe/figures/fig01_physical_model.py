"""Figure 1: physical model of the spur gear rotor bearing system.

(a) side view of the layout: driver, shaft I on bearings 1, 2 with the driving gear, shaft II
on bearings 3, 4 with the driven gear, load; gear and bearing radii to scale (metres),
gear positions from the position weights xi, axial lengths schematic.
(b) end view of the gear pair to scale: teeth, pitch and base circles, line of action.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Rectangle

from ..params import derive
from . import Inputs
from .schematic import (
    ACCENT,
    INK,
    SOFT,
    STEEL,
    angle_arc,
    arrow,
    axes_triad,
    bare,
    block,
    curved_arrow,
    gear,
    num,
    panel_label,
)
from .style import plt

SPAN = 1.6  #: drawn bearing span of each shaft (m, schematic)
FACE = 0.16  #: drawn face width of the gears (m, schematic)


def gear_fraction(shaft: Mapping[str, Any]) -> float:
    """Position of the gear between the shaft's first (0) and second (1) bearing.

    The gear point is xi_first b_first + xi_second b_second, so it lies at
    xi_second/(xi_first + xi_second) of the span.
    """
    total = shaft["xi_first"] + shaft["xi_second"]
    return 0.5 if total == 0 else shaft["xi_second"] / total


def _bearing_side(ax: Axes, z: float, y: float, bore: float, bearing: Mapping[str, Any],
                  label: str, above: bool) -> None:  # fmt: skip
    """Side view of a ball bearing centred at (z, y): inner ring from the shaft (``bore``)
    to r, balls between r and R, outer ring and hatched housing beyond R."""
    R, r = bearing["R"], bearing["r"]
    w = 2.4 * (R - r)
    ring = 0.45 * (R - r)
    for sign in (1, -1):
        ax.add_patch(Rectangle((z - w / 2, y + sign * R), w, sign * ring, fc=STEEL, ec=INK,
                               lw=0.5, hatch="/////", zorder=3))  # fmt: skip
        ax.add_patch(Rectangle((z - w / 2, y + sign * bore), w, sign * (r - bore), fc=STEEL,
                               ec=INK, lw=0.5, zorder=3))  # fmt: skip
        ax.add_patch(Circle((z, y + sign * (R + r) / 2), 0.45 * (R - r), fc="white", ec=INK,
                            lw=0.5, zorder=4))  # fmt: skip
    edge = R + ring + 0.025
    ax.text(z, y + edge if above else y - edge, label, ha="center",
            va="bottom" if above else "top", fontsize=7)  # fmt: skip


def _side(ax: Axes, model: Mapping[str, Any]) -> None:
    d = derive(model)
    m = model["module"]
    rp1, rp2 = m * model["gear1"]["z"] / 2, m * model["gear2"]["z"] / 2
    a = rp1 + rp2  # centre distance
    b1, b2 = model["bearing1"], model["bearing2"]
    zg = 0.0
    z_b1 = zg - gear_fraction(model["shaft1"]) * SPAN
    z_b3 = zg - gear_fraction(model["shaft2"]) * SPAN
    y1, y2 = 0.0, a
    s1, s2 = 0.5 * b1["r"], 0.5 * b2["r"]  # shaft radii (schematic: half the inner race)
    z_drv, z_load = min(z_b1, z_b3) - 0.5, max(z_b1, z_b3) + SPAN + 0.5
    # shafts and their axes
    ax.add_patch(Rectangle((z_drv + 0.1, y1 - s1), z_b1 + SPAN + 0.15 - z_drv - 0.1, 2 * s1,
                           fc=SOFT, ec=INK, lw=0.6, zorder=1))  # fmt: skip
    ax.add_patch(Rectangle((z_b3 - 0.15, y2 - s2), z_load - 0.1 - z_b3 + 0.15, 2 * s2,
                           fc=SOFT, ec=INK, lw=0.6, zorder=1))  # fmt: skip
    for y in (y1, y2):
        ax.plot([z_drv - 0.32, z_load + 0.32], [y, y], color="0.5", lw=0.4,
                ls=(0, (8, 2, 1, 2)), zorder=0)  # fmt: skip
    # gears (side view: rectangle of the tip diameter, pitch lines dashed)
    for y, rp, face, zo in ((y1, rp1, STEEL, 2), (y2, rp2, "#d9e3ee", 2.5)):
        ra = rp + m
        ax.add_patch(Rectangle((zg - FACE / 2, y - ra), FACE, 2 * ra, fc=face, ec=INK, lw=0.7,
                               zorder=zo))  # fmt: skip
        for yy in (y - rp, y + rp):
            ax.plot([zg - FACE / 2, zg + FACE / 2], [yy, yy], color=INK, lw=0.4, ls="--",
                    zorder=zo)  # fmt: skip
    g1, g2 = model["gear1"], model["gear2"]
    ax.text(zg + FACE / 2 + 0.03, y1 - 0.5 * rp1,
            f"driving gear\n$z_1={g1['z']}$\n$m_1={num(g1['m'])}$ kg", ha="left",
            va="center", fontsize=7)  # fmt: skip
    ax.text(zg - FACE / 2 - 0.03, y2 + rp2 + 0.02,
            f"driven gear\n$z_2={g2['z']}$\n$m_2={num(g2['m'])}$ kg", ha="right",
            va="bottom", fontsize=7)  # fmt: skip
    # bearings
    for z, y, bore, brg, lab, up in ((z_b1, y1, s1, b1, "$B_1$", False),
                                     (z_b1 + SPAN, y1, s1, b1, "$B_2$", False),
                                     (z_b3, y2, s2, b2, "$B_3$", True),
                                     (z_b3 + SPAN, y2, s2, b2, "$B_4$", True)):  # fmt: skip
        _bearing_side(ax, z, y, bore, brg, lab, up)
    # driver and load with couplings
    block(ax, (z_drv - 0.1, y1), 0.34, 0.34, f"driver\n$J_d={num(model['Jd'])}$\nkg m$^2$",
          fontsize=6.5)  # fmt: skip
    block(ax, (z_load + 0.1, y2), 0.34, 0.34, f"load\n$J_l={num(model['Jl'])}$\nkg m$^2$",
          fontsize=6.5)  # fmt: skip
    for z, y, s in ((z_drv + 0.1, y1, s1), (z_load - 0.14, y2, s2)):
        ax.add_patch(Rectangle((z, y - 1.6 * s), 0.04, 3.2 * s, fc="0.6", ec=INK, lw=0.5,
                               zorder=2))  # fmt: skip
    ax.text(z_drv + 0.12, y1 - 1.7 * s1, "coupling", ha="left", va="top", fontsize=6)
    # rotations and speeds
    zr = zg - FACE / 2 - 0.1
    for z, y, sh, lab in (
        (z_drv + 0.36, y1, s1, r"$\varphi_d$"),
        (zr, y1, s1, r"$\varphi_1$"),
        (zr, y2, s2, r"$\varphi_2$"),
        (z_load - 0.36, y2, s2, r"$\varphi_l$"),
    ):
        curved_arrow(ax, (z, y - 1.6 * sh), (z, y + 1.6 * sh), rad=-0.6)
        right = lab == r"$\varphi_l$"
        ax.text(z + (0.03 if right else -0.02), y + 1.6 * sh, lab, ha="left" if right else "right",
                va="bottom", color=ACCENT)  # fmt: skip
    ax.text((z_b1 + zg) / 2, y1 - s1 - 0.02, f"shaft I\n$n_1={num(model['n1'])}$ r/min",
            ha="center", va="top", fontsize=6.5)  # fmt: skip
    ax.text((zg + z_b3 + SPAN) / 2, y2 + s2 + 0.02, f"shaft II\n$n_2={num(d.n2)}$ r/min",
            ha="center", va="bottom", fontsize=6.5)  # fmt: skip
    # gear-centre points A1, A2 (fixed frames A_i-x_i y_i z_i, x out of the page)
    for y, lab in ((y1, "1"), (y2, "2")):
        ax.plot([zg], [y], "o", ms=2, color=ACCENT, zorder=6)
        ax.text(zg - 0.02, y - 0.015, f"$A_{lab}$", ha="right", va="top", color=ACCENT,
                fontsize=7, zorder=6)  # fmt: skip
    axes_triad(ax, (z_load - 0.25, y1 - 0.3), 0.2, ("$z$", "$y$"), out_label="$x$")
    ax.set_xlim(z_drv - 0.3, z_load + 0.3)
    ax.set_ylim(y1 - rp1 - 0.06, y2 + max(b2["R"] * 1.45, rp2) + 0.2)


def _end(ax: Axes, model: Mapping[str, Any]) -> None:
    d = derive(model)
    m, alpha = model["module"], math.radians(model["pressure_angle_deg"])
    z1, z2 = model["gear1"]["z"], model["gear2"]["z"]
    rp1, rp2 = m * z1 / 2, m * z2 / 2
    a = rp1 + rp2
    # y along the line of action: the centre line is inclined by the pressure angle
    o1 = np.zeros(2)
    o2 = a * np.array([math.cos(alpha), math.sin(alpha)])
    gear(ax, o1, z1, m, phase=alpha)
    gear(ax, o2, z2, m, phase=alpha + math.pi + math.pi / z2, face=SOFT)
    for o, rp, rb in ((o1, rp1, d.rb1), (o2, rp2, d.rb2)):
        ax.add_patch(Circle(tuple(o), rp, fill=False, ec="0.4", lw=0.4, ls="--", zorder=3))
        ax.add_patch(Circle(tuple(o), rb, fill=False, ec=ACCENT, lw=0.5, ls=":", zorder=3))
        ax.plot(*o, "o", ms=2, color=INK, zorder=4)
    ax.plot(*np.array([o1, o2]).T, color="0.4", lw=0.4, zorder=3)
    t1, t2 = np.array([d.rb1, 0.0]), o2 - np.array([d.rb2, 0.0])
    ext = 0.12
    ax.plot([t1[0], t2[0]], [t1[1] - ext, t2[1] + ext], color=ACCENT, lw=0.9, zorder=4)
    ax.text(t1[0] + 0.05, t1[1] - ext, "line of action ($y$)", color=ACCENT, ha="left",
            va="center", fontsize=6.5)  # fmt: skip
    angle_arc(ax, o1, 0.55 * rp1, 0, math.degrees(alpha), color=INK, head=False, lw=0.5)
    ax.plot([0, 0.62 * rp1], [0, 0], color="0.4", lw=0.4, zorder=3)
    ax.text(0.56 * rp1 * math.cos(alpha / 2) + 0.015, 0.56 * rp1 * math.sin(alpha / 2),
            r"$\alpha$", ha="left", va="center", fontsize=7)  # fmt: skip
    ax.text(-0.05, -0.05, "$O_1$", ha="right", va="top", fontsize=7)
    ax.text(o2[0], o2[1] + rp2 + 0.03, "$O_2$", ha="center", va="bottom", fontsize=7)
    arrow(ax, (0, 0), (-d.rb1 * math.cos(1.1), -d.rb1 * math.sin(1.1)), color=ACCENT, lw=0.5)
    ax.text(-0.55 * d.rb1 * math.cos(1.1) - 0.02, -0.55 * d.rb1 * math.sin(1.1),
            f"$r_{{b1}}={num(d.rb1)}$ m", ha="right", va="center", fontsize=6.5,
            color=ACCENT, bbox={"fc": "white", "ec": "none", "pad": 0.5, "alpha": 0.85},
            zorder=5)  # fmt: skip
    ax.text(o2[0] + rp2 + 0.03, o2[1] - 0.02, f"$r_{{b2}}={num(d.rb2)}$ m", ha="left",
            va="top", fontsize=6.5, color=ACCENT)  # fmt: skip
    ax.text(0.5, 0.01,
            rf"$z_1={z1}$, $z_2={z2}$, $m={num(m * 1e3)}$ mm, "
            rf"$\alpha={num(model['pressure_angle_deg'])}^\circ$" "\n"
            r"pitch circles dashed, base circles dotted",
            transform=ax.transAxes, ha="center", va="bottom", fontsize=6.5)  # fmt: skip
    ax.set_xlim(-rp1 - 0.25, o2[0] + rp2 + 0.35)
    ax.set_ylim(-rp1 - 0.3, rp1 + 0.12)


def draw(inputs: Inputs) -> Figure:
    """Figure 1 from ``inputs.model``."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7.2, 2.9),
                                   gridspec_kw={"width_ratios": [2.2, 1]})  # fmt: skip
    for ax in (ax1, ax2):
        bare(ax)
    _side(ax1, inputs.model)
    _end(ax2, inputs.model)
    panel_label(ax1, "(a)")
    panel_label(ax2, "(b)")
    fig.subplots_adjust(left=0.01, right=0.99, top=0.98, bottom=0.02, wspace=0.04)
    return fig
