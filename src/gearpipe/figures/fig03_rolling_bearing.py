"""Figure 3: rolling-ball bearing model, bearing sets I and II side by side, to one scale.

Ball count, race radii, clearance and cage speed come from the resolved model
(``model.bearing1``, ``model.bearing2``) and :func:`gearpipe.params.derive`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Wedge

from ..params import derive
from . import Inputs
from .schematic import (
    ACCENT,
    INK,
    SOFT,
    STEEL,
    angle_arc,
    arrow,
    bare,
    num,
)
from .style import plt

CAGE_DEG = 20.0  #: cage angle w_c t of the snapshot drawn (deg)
GAP_FRACTION = 0.14  #: drawn clearance as a fraction of R - r (exaggerated)


def ball_centres(bearing: Mapping[str, Any], cage_angle: float = 0.0) -> np.ndarray:
    """Centres (Nb, 2) of the balls of a bearing set, about the bearing centre (m).

    Ball j (j = 1..Nb) sits at phi_j = cage_angle + 2 pi (j - 1)/Nb (eq 9) on the pitch
    circle (R + r)/2.
    """
    nb = int(bearing["Nb"])
    phi = cage_angle + 2 * math.pi * np.arange(nb) / nb
    rm = (bearing["R"] + bearing["r"]) / 2
    return rm * np.column_stack((np.cos(phi), np.sin(phi)))


def ball_radius(bearing: Mapping[str, Any]) -> float:
    """Drawn ball radius (m): (R - r)/2 less half the exaggerated clearance."""
    return (bearing["R"] - bearing["r"]) * (1 - GAP_FRACTION) / 2


def _bearing(ax: Axes, bearing: Mapping[str, Any], detail: bool) -> None:
    R, r, nb = bearing["R"], bearing["r"], int(bearing["Nb"])
    ring = 0.45 * (R - r)
    cage = math.radians(CAGE_DEG)
    # outer ring (fixed, hatched housing), inner ring on the shaft
    ax.add_patch(Wedge((0, 0), R + ring, 0, 360, width=ring, fc=STEEL, ec=INK, lw=0.6,
                       hatch="////", zorder=1))  # fmt: skip
    ax.add_patch(Wedge((0, 0), r, 0, 360, width=ring, fc=STEEL, ec=INK, lw=0.6, zorder=1))
    ax.add_patch(Circle((0, 0), r - ring, fc=SOFT, ec=INK, lw=0.4, zorder=1))
    ax.add_patch(Circle((0, 0), (R + r) / 2, fill=False, ec="0.55", lw=0.4, ls=(0, (4, 3)),
                        zorder=1))  # fmt: skip
    rb = ball_radius(bearing)
    for j, (x, y) in enumerate(ball_centres(bearing, cage)):
        ax.add_patch(Circle((x, y), rb, fc="white" if j else "#f4d5d5", ec=INK, lw=0.6,
                            zorder=2, gid="ball"))  # fmt: skip
    # axes and the centre
    L = 1.22 * (R + ring)
    arrow(ax, (-L, 0), (L, 0), color="0.35", lw=0.5)
    arrow(ax, (0, -L), (0, L), color="0.35", lw=0.5)
    ax.text(L, -0.03 * L, "$x$", ha="right", va="top")
    ax.text(0.03 * L, L, "$y$", ha="left", va="top")
    ax.plot([0], [0], "o", ms=2, color=INK, zorder=4)
    ax.text(-0.03 * L, -0.03 * L, "$O$", ha="right", va="top", zorder=4)
    # race radii R (to the outer track) and r (to the inner track)
    aR, ar = math.radians(118), math.radians(208)
    arrow(ax, (0, 0), (R * math.cos(aR), R * math.sin(aR)), color=INK, lw=0.6)
    ax.text(0.55 * R * math.cos(aR) - 0.02 * L, 0.55 * R * math.sin(aR), "$R$",
            ha="right", va="bottom")  # fmt: skip
    arrow(ax, (0, 0), (r * math.cos(ar), r * math.sin(ar)), color=INK, lw=0.6)
    ax.text(0.6 * r * math.cos(ar), 0.6 * r * math.sin(ar) + 0.03 * L, "$r$",
            ha="center", va="bottom")  # fmt: skip
    # clearance, drawn exaggerated at the top ball nearest 90 deg
    centres = ball_centres(bearing, cage)
    angles = np.degrees(np.arctan2(centres[:, 1], centres[:, 0])) % 360
    top = int(np.argmin(np.abs(angles - 90)))
    ct = centres[top]
    u = ct / np.hypot(*ct)
    scale = (R - r) * GAP_FRACTION / 2 / bearing["gamma0"]
    gap_text = (rf"$\gamma_0={num(bearing['gamma0'], 2)}$ m" "\n"
                rf"(gap drawn $\times{num(scale, 2)}$)")  # fmt: skip
    ax.annotate(gap_text,
                xy=tuple(ct + u * (rb + 0.25 * (R - r) * GAP_FRACTION)),
                xytext=(0.55 * L, 0.98 * L), ha="left", va="bottom", fontsize=6.5,
                arrowprops={"arrowstyle": "-", "lw": 0.5, "color": ACCENT},
                color=ACCENT)  # fmt: skip
    if not detail:
        return
    # ball 1 at the cage angle w_c t, ball 2 at phi_2 = w_c t + 2 pi/Nb (eq 9)
    p2 = CAGE_DEG + 360 / nb
    for c in centres[:2]:
        ax.plot([0, c[0]], [0, c[1]], color=ACCENT, lw=0.4, ls=(0, (3, 2)), zorder=3)
    for rad, a0, a1, label, ha in (
        (0.8 * r, 0, CAGE_DEG, r"$\omega_c t$", "left"),
        (0.58 * r, CAGE_DEG, p2, r"$2\pi/N_b$", "left"),
        (0.36 * r, 0, p2, r"$\varphi_2$", "left"),
    ):
        mid = angle_arc(ax, (0, 0), rad, a0, a1, head=label != r"$2\pi/N_b$")
        ax.text(*(mid * 1.06), label, ha=ha, va="bottom" if a0 else "center", color=ACCENT,
                fontsize=7, zorder=5, bbox={"fc": "white", "ec": "none", "pad": 0.3,
                                            "alpha": 0.8})  # fmt: skip
    for k, (c, side) in enumerate(zip(centres[:2], (-1, 1)), start=1):
        ax.annotate(f"ball {k}", xy=tuple(c), xytext=(1.18 * (R + ring), c[1] + side * 0.2 * R),
                    ha="left", va="center", fontsize=6.5,
                    arrowprops={"arrowstyle": "-", "lw": 0.4, "color": INK})  # fmt: skip
    # contact deformation: the loaded balls are those the inner ring is pushed onto (-y)
    low = int(np.argmin(np.abs(angles - 270)))
    cl = centres[low]
    ax.annotate(r"contact $\delta_j>0$:" + "\n" + r"$f_j=k_b\,\delta_j^{1.5}$",
                xy=tuple(cl * (1 - rb / np.hypot(*cl))),
                xytext=(0.85 * (R + ring), -1.0 * (R + ring)), ha="left", va="center",
                fontsize=6.5, color=ACCENT,
                arrowprops={"arrowstyle": "-", "lw": 0.5, "color": ACCENT})  # fmt: skip


def _legend(bearing: Mapping[str, Any], w_cage: float, shaft: str) -> str:
    return "\n".join([
        rf"$N_b={int(bearing['Nb'])}$,  $R={num(bearing['R'])}$ m,  $r={num(bearing['r'])}$ m",
        rf"$k_b={num(bearing['kb'], 2)}$ N/m$^{{1.5}}$,  $\gamma_0={num(bearing['gamma0'], 2)}$ m",
        rf"$\omega_c=\omega_{{{shaft}}}\,r/(R+r)={num(w_cage)}$ rad/s",
    ])  # fmt: skip


def draw(inputs: Inputs) -> Figure:
    """Figure 3 from ``inputs.model``."""
    model = inputs.model
    d = derive(model)
    sets = (("bearing1", d.wc1, "Set I: bearings 1, 2 (shaft I)", "1", "(a)"),
            ("bearing2", d.wc2, "Set II: bearings 3, 4 (shaft II)", "2", "(b)"))  # fmt: skip
    size = max(model[k]["R"] + 0.45 * (model[k]["R"] - model[k]["r"]) for k, *_ in sets)
    width, height = 7.2, 4.1  # figure (in)
    ax_w, ax_h, ax_bottom = width / 2, 2.9, 0.95  # each panel (in)
    per_m = ax_h / (2.65 * size)  # one scale for both sets (in/m)
    fig = plt.figure(figsize=(width, height))
    for k, (key, wc, title, shaft, tag) in enumerate(sets):
        ax = fig.add_axes((k / 2, ax_bottom / height, ax_w / width, ax_h / height))
        bare(ax)
        ax.set_xlim(-ax_w / 2 / per_m, ax_w / 2 / per_m)
        ax.set_ylim(-1.25 * size, -1.25 * size + ax_h / per_m)
        _bearing(ax, model[key], detail=key == "bearing1")
        ax.text(0.5, 1.0, title, transform=ax.transAxes, ha="center", va="bottom")
        ax.text(0.04, 1.0, tag, transform=ax.transAxes, ha="left", va="bottom",
                fontweight="bold")  # fmt: skip
        fig.text((k + 0.5) / 2, (ax_bottom - 0.03) / height, _legend(model[key], wc, shaft),
                 ha="center", va="top", fontsize=7, linespacing=1.5)  # fmt: skip
    law = (r"ball $j$: $\varphi_j=\omega_c t+2\pi(j-1)/N_b$,   "
           r"$\delta_j=x_b\cos\varphi_j+y_b\sin\varphi_j-\gamma_0$,   "
           r"Hertz contact $f_j=k_b\,\delta_j^{1.5}$ for $\delta_j>0$, else 0." "\n"
           "Outer ring fixed (hatched), inner ring on the shaft; both sets to one scale; "
           rf"snapshot at $\omega_c t={CAGE_DEG:g}^\circ$.")  # fmt: skip
    fig.text(0.5, 0.01, law, ha="center", va="bottom", fontsize=6.5, linespacing=1.5)
    return fig
