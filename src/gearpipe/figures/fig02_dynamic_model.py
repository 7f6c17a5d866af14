"""Figure 2: the 16-DOF lumped dynamic model of the spur gear rotor bearing system.

(a) transverse plane (x, y) at the gears, y along the line of action, gravity along -y:
gears (base circles to scale) with their mass-centre offsets rho, mesh spring k_m and
damper c_m with the transmission error e(t), shaft bending k_s, c_s to the lumped bearing
masses m_b, and the Hertz contacts k_b with clearance gamma0 and dampers c_b to the
housing. (b) the torsional chain: driver, gears and load joined by k_t, c_t and the mesh.
Every number is read from the resolved model or :func:`gearpipe.params.derive`.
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
    STEEL,
    angle_arc,
    arrow,
    bare,
    block,
    ground,
    num,
    panel_label,
    spring_damper,
)
from .style import plt

GEAR2_DRAWN = 0.6  #: smallest drawn radius of gear 2, as a fraction of rb1
RHO_DRAWN = 0.35  #: drawn eccentricity as a fraction of the base radius (exaggerated)
MESH_DRAWN = 0.8  #: drawn length of the mesh element along the line of action (m)


def _gap(ax: Axes, p0: np.ndarray, p1: np.ndarray, width: float) -> None:
    """Clearance element: two plates facing each other across a gap, p0 -> p1."""
    t = (p1 - p0) / np.hypot(*(p1 - p0))
    n = np.array([-t[1], t[0]]) * width / 2
    for p in (p0, p1):
        ax.plot(*np.array([p - n, p + n]).T, color=INK, lw=1.1)


def _support(ax: Axes, start: np.ndarray, direction: np.ndarray, names: dict[str, str],
             scale: float) -> np.ndarray:  # fmt: skip
    """Gear centre -> k_s || c_s -> bearing mass -> gap + k_b || c_b -> housing.

    Returns the centre of the bearing mass (for its label).
    """
    u = direction / np.hypot(*direction)
    p = start
    q = p + 0.3 * scale * u
    mid_k, mid_c = spring_damper(ax, p, q, gap=0.09 * scale, width=0.05 * scale, n=5)
    off = np.array([-u[1], u[0]]) * 0.07 * scale
    for mid, text in ((mid_k, names["ks"]), (mid_c, names["cs"])):
        side = 1 if np.dot(mid - (p + q) / 2, off) > 0 else -1
        ax.text(*(mid + side * off * 1.4), text, ha="center", va="center", fontsize=6.5)
    size = 0.11 * scale
    c = q + u * size / 2
    block(ax, c, size, size)
    b0 = c + u * size / 2
    g0, g1 = b0 + 0.03 * scale * u, b0 + 0.06 * scale * u
    ax.plot(*np.array([b0, g0]).T, color=INK, lw=0.8)
    _gap(ax, g0, g1, 0.05 * scale)
    end = g1 + 0.28 * scale * u
    mid_k, mid_c = spring_damper(ax, g1, end, gap=0.09 * scale, width=0.05 * scale, n=5)
    for mid, text in ((mid_k, names["kb"]), (mid_c, names["cb"])):
        side = 1 if np.dot(mid - (g1 + end) / 2, off) > 0 else -1
        ax.text(*(mid + side * off * 1.5), text, ha="center", va="center", fontsize=6.5)
    ax.text(*((g0 + g1) / 2 - off * 1.2), r"$\gamma_0$", ha="center", va="center",
            fontsize=6.5, color=ACCENT)  # fmt: skip
    ang = math.degrees(math.atan2(u[1], u[0]))
    ground(ax, end, ang + 180, 0.16 * scale)
    return c


def _transverse(ax: Axes, model: Mapping[str, Any]) -> None:
    d = derive(model)
    # gear 2 pulled apart from gear 1 along the line of action (MESH_DRAWN) for legibility
    o1 = np.zeros(2)
    # gear 2 drawn at least 0.6 rb1 in radius (legibility; Figure 1(b) has both to scale)
    r2 = max(d.rb2, GEAR2_DRAWN * d.rb1)
    o2 = np.array([d.rb1 + r2, MESH_DRAWN])
    s = 1.0  # length scale of the elements (m)
    for o, rb, face in ((o1, d.rb1, STEEL), (o2, r2, "#d9e3ee")):
        ax.add_patch(Circle(tuple(o), rb, fc=face, ec=INK, lw=0.7, zorder=1))
    # supports: gear 1 to the left and downwards, gear 2 to the right and upwards
    n1 = {"ks": "$k_{s1}$", "cs": "$c_{s1}$", "kb": "$k_{b1}$", "cb": "$c_{b1}$"}
    n2 = {"ks": "$k_{s2}$", "cs": "$c_{s2}$", "kb": "$k_{b2}$", "cb": "$c_{b2}$"}
    links = []
    for o, rb, u, names, lab in (
        (o1, d.rb1, np.array([-1.0, 0.0]), n1, "$m_b$\n$x_{b1},x_{b2}$"),
        (o1, d.rb1, np.array([0.0, -1.0]), n1, "$m_b$\n$y_{b1},y_{b2}$"),
        (o2, r2, np.array([1.0, 0.0]), n2, "$m_b$\n$x_{b3},x_{b4}$"),
        (o2, r2, np.array([0.0, 1.0]), n2, "$m_b$\n$y_{b3},y_{b4}$"),
    ):
        start = o + u * (rb + 0.03)
        ax.plot(*np.array([o, start]).T, color=INK, lw=0.8, zorder=2)
        c = _support(ax, start, u, names, s)
        links.append((c, u, lab))
    for c, u, lab in links:
        if u[0] == 0:
            ax.text(c[0] + 0.08, c[1], lab, ha="left", va="center", fontsize=6)
        else:
            ax.text(c[0], c[1] - 0.08, lab, ha="center", va="top", fontsize=6)
    # mesh along the line of action (x = rb1 between the two tangent points)
    t1, t2 = np.array([d.rb1, 0.0]), o2 - np.array([r2, 0.0])
    ax.plot([t1[0], t2[0]], [t1[1] - 0.08, t2[1] + 0.08], color=ACCENT, lw=0.4, ls="--")
    clear = min(0.05, d.rb1)  # the element starts where it clears gear 1 by this much
    lift = min(math.sqrt(d.rb1**2 - (d.rb1 - clear) ** 2), 0.5 * MESH_DRAWN)
    lo, hi = t1 + (0.0, lift), t2 - (0.0, 0.03)
    ax.plot(*np.array([t1, lo]).T, color=INK, lw=0.8)
    ax.plot(*np.array([hi, t2]).T, color=INK, lw=0.8)
    mk, _ = spring_damper(ax, lo, hi, gap=0.07, width=0.045, n=4, end=0.1)
    ax.text(mk[0] - 0.05, mk[1], "$k_m$, $c_m$", ha="right", va="center", fontsize=6.5)
    ax.annotate("$e(t)=e_m+e_r\\sin(\\omega_e t+\\varphi_e)$\nalong the line of action $y$",
                xy=tuple(hi + (-0.01, 0.0)), xytext=(t2[0] - 0.1, t2[1] + 0.3),
                ha="right", va="bottom", fontsize=6.5,
                arrowprops={"arrowstyle": "-", "lw": 0.4, "color": INK})  # fmt: skip
    # coordinates, rotations, mass centres
    for o, rb, k, sense, rho_ang in ((o1, d.rb1, "1", -1, -35.0), (o2, r2, "2", 1, -60.0)):
        L = 0.55 * rb
        arrow(ax, o, o + (L, 0))
        arrow(ax, o, o + (0, L))
        ax.text(o[0] + L, o[1] + 0.01, f"$x_{k}$", color=ACCENT, ha="left", va="bottom",
                fontsize=7)  # fmt: skip
        ax.text(o[0] + 0.01, o[1] + L, f"$y_{k}$", color=ACCENT, ha="left", va="bottom",
                fontsize=7)  # fmt: skip
        r_arc = 0.35 * rb
        a0, a1 = (110.0, 160.0) if k == "1" else (200.0, 250.0)
        if sense < 0:
            a0, a1 = a1, a0
        mid = angle_arc(ax, o, r_arc, a0, a1)
        ax.text(*(o + (mid - o) * 1.35), rf"$\theta_{k}$", color=ACCENT, ha="center",
                va="center", fontsize=7)  # fmt: skip
        g = o + RHO_DRAWN * rb * np.array([math.cos(math.radians(rho_ang)),
                                           math.sin(math.radians(rho_ang))])  # fmt: skip
        ax.plot(*np.array([o, g]).T, color=INK, lw=0.6, zorder=3)
        ax.plot(*g, "o", ms=3, mfc="white", mec=INK, mew=0.6, zorder=4)
        ax.plot(*o, "o", ms=2.5, color=INK, zorder=4)
        ax.text(*(g + (0.02, -0.02)), f"$G_{k}$", ha="left", va="top", fontsize=7)
        if k == "1":
            ax.text(*((o + g) / 2 + (-0.025, -0.03)), rf"$\rho_{k}$", ha="right", va="top",
                    fontsize=7)  # fmt: skip
        else:
            ax.text(*(g + (0.04, 0.0)), rf"$\rho_{k}$", ha="left", va="bottom", fontsize=7)
        ax.text(*(o + (-0.03, 0.02) if k == "1" else o + (-0.03, 0.03)), f"$O_{k}$",
                ha="right", va="bottom", fontsize=7)  # fmt: skip
    ax.text(*(o1 + (0.04, -0.62 * d.rb1)), "gear 1: $m_1, J_1$\n(base circle $r_{b1}$)",
            ha="left", va="center", fontsize=6.5)  # fmt: skip
    ax.annotate("gear 2: $m_2, J_2$\n(base circle $r_{b2}$)",
                xy=tuple(o2 + r2 * np.array([math.cos(-1.2), math.sin(-1.2)])),
                xytext=(d.rb1 + 0.1, 0.3 * MESH_DRAWN), ha="left", va="center", fontsize=6.5,
                arrowprops={"arrowstyle": "-", "lw": 0.4, "color": INK})  # fmt: skip
    # gravity
    gx, gy = o2[0] + 0.45, -0.55
    arrow(ax, (gx, gy + 0.2), (gx, gy), color=INK)
    ax.text(gx + 0.03, gy + 0.1, "$g$", ha="left", va="center")
    ax.text(
        0.99,
        0.01,
        f"gear 2 drawn apart along $y$, $\\times{num(r2 / d.rb2, 2)}$ in size;\n"
        f"$\\rho$ drawn $\\times{num(RHO_DRAWN * d.rb1 / model['gear1']['rho'], 2)}$"
        f" ($\\rho_1$), $\\times{num(RHO_DRAWN * r2 / model['gear2']['rho'], 2)}$"
        " ($\\rho_2$)",
        transform=ax.transAxes,
        ha="left",
        va="top",
        fontsize=6,
    )
    ax.set_xlim(-d.rb1 - 0.82, o2[0] + r2 + 0.86)
    ax.set_ylim(-d.rb1 - 0.82, o2[1] + r2 + 0.84)


def _torsional(ax: Axes, model: Mapping[str, Any]) -> None:
    d = derive(model)
    y1, y2 = 0.0, 1.0
    h1, h2 = 0.7, 0.7 * d.rb2 / d.rb1  # gear discs to scale with each other
    disc_w = 0.12
    items = [(0.0, y1, 0.45, r"$J_d$", r"$\theta_d$", "0.75"), (1.0, y1, h1, r"$J_1$",
             r"$\theta_1$", STEEL), (1.0, y2, max(h2, 0.22), r"$J_2$", r"$\theta_2$",
             "#d9e3ee"), (2.0, y2, 0.4, r"$J_l$", r"$\theta_l$", "0.75")]  # fmt: skip
    for z, y, h, name, dof, face in items:
        ax.add_patch(Rectangle((z - disc_w / 2, y - h / 2), disc_w, h, fc=face, ec=INK, lw=0.7,
                               zorder=2))  # fmt: skip
        up = name == r"$J_2$"
        ax.text(z, y + h / 2 + 0.04 if up else y - h / 2 - 0.04, f"{name}, {dof}", ha="center",
                va="bottom" if up else "top", fontsize=7)  # fmt: skip
    for (z0, y), (z1, _), k, c in (
        ((0.0, y1), (1.0, y1), "$k_{t1}$", "$c_{t1}$"),
        ((1.0, y2), (2.0, y2), "$k_{t2}$", "$c_{t2}$"),
    ):
        mk, mc = spring_damper(ax, (z0 + disc_w / 2, y), (z1 - disc_w / 2, y), gap=0.16,
                               width=0.1, n=5)  # fmt: skip
        ax.text(mk[0], mk[1] + 0.09, k, ha="center", va="bottom", fontsize=6.5)
        ax.text(mc[0], mc[1] - 0.09, c, ha="center", va="top", fontsize=6.5)
    # mesh between the gear discs, acting at r_b1 and r_b2
    p0, p1 = np.array([1.0, y1 + h1 / 2]), np.array([1.0, y2 - max(h2, 0.22) / 2])
    mk, mc = spring_damper(ax, p0, p1, gap=0.12, width=0.08, n=3, end=0.15)
    ax.text(mk[0] - 0.07, mk[1], "$k_m$, $e(t)$", ha="right", va="center", fontsize=6.5)
    ax.text(mc[0] + 0.07, mc[1], "$c_m$", ha="left", va="center", fontsize=6.5)
    ax.text(1.0, -0.5, "drive: $T_d$ on $J_d$;  load: $T_l$ on $J_l$", ha="center",
            va="top", fontsize=6.5)  # fmt: skip
    ax.text(0.0, y1 + 0.3, r"$T_d\rightarrow$", ha="center", va="bottom", fontsize=6.5)
    ax.text(2.0, y2 + 0.25, r"$\leftarrow T_l$", ha="center", va="bottom", fontsize=6.5)
    ax.set_xlim(-0.25, 2.3)
    ax.set_ylim(-0.75, 1.55)


def _parameters(model: Mapping[str, Any]) -> list[str]:
    """Lines of the parameter box: every value shown in the drawing, from the config."""
    d = derive(model)
    g1, g2, s1, s2 = model["gear1"], model["gear2"], model["shaft1"], model["shaft2"]
    b1, b2, me = model["bearing1"], model["bearing2"], model["mesh"]
    return [
        rf"$m_1={num(g1['m'])}$ kg, $J_1={num(g1['J'])}$ kg m$^2$, $\rho_1={num(g1['rho'], 2)}$ m, "
        rf"$r_{{b1}}={num(d.rb1)}$ m;   "
        rf"$m_2={num(g2['m'])}$ kg, $J_2={num(g2['J'])}$ kg m$^2$, $\rho_2={num(g2['rho'], 2)}$ m, "
        rf"$r_{{b2}}={num(d.rb2)}$ m",
        rf"$k_m={num(me['km'], 2)}$ N/m, $c_m={num(d.cm)}$ N s/m, $e_m={num(me['e_m'], 2)}$ m, "
        rf"$e_r={num(me['e_r'], 2)}$ m, $f_m={num(d.fm)}$ Hz;   "
        rf"$J_d={num(model['Jd'])}$, $J_l={num(model['Jl'])}$ kg m$^2$, "
        rf"$g={num(model['g'])}$ m/s$^2$",
        rf"$k_{{s1}}={num(s1['ks'], 2)}$, $k_{{s2}}={num(s2['ks'], 2)}$ N/m, "
        rf"$c_{{s1}}={num(d.cs1)}$, $c_{{s2}}={num(d.cs2)}$ N s/m;   "
        rf"$k_{{t1}}={num(s1['kt'], 2)}$, $k_{{t2}}={num(s2['kt'], 2)}$ N m/rad, "
        rf"$c_{{t1}}={num(d.ct1)}$, $c_{{t2}}={num(d.ct2)}$ N m s/rad",
        rf"bearings 1, 2: $m_b={num(b1['mb'])}$ kg, $k_b={num(b1['kb'], 2)}$ N/m$^{{1.5}}$, "
        rf"$\gamma_0={num(b1['gamma0'], 2)}$ m, $c_b={num(d.cb1)}$ N s/m;   "
        rf"bearings 3, 4: $m_b={num(b2['mb'])}$ kg, $k_b={num(b2['kb'], 2)}$ N/m$^{{1.5}}$, "
        rf"$\gamma_0={num(b2['gamma0'], 2)}$ m, $c_b={num(d.cb2)}$ N s/m",
        r"DOF: $\theta_d, x_1, y_1, \theta_1, x_2, y_2, \theta_2, x_{b1}, y_{b1}, \ldots,"
        r" x_{b4}, y_{b4}, \theta_l$ (16);   gear point on the shaft chord: "
        rf"$\xi_1={num(s1['xi_second'])}$, $\xi_2={num(s1['xi_first'])}$, "
        rf"$\xi_3={num(s2['xi_second'])}$, $\xi_4={num(s2['xi_first'])}$",
    ]  # fmt: skip


def draw(inputs: Inputs) -> Figure:
    """Figure 2 from ``inputs.model``."""
    fig = plt.figure(figsize=(7.2, 4.9))
    ax1 = fig.add_axes((0.0, 0.2, 0.6, 0.79))
    ax2 = fig.add_axes((0.61, 0.3, 0.38, 0.62))
    for ax in (ax1, ax2):
        bare(ax)
    _transverse(ax1, inputs.model)
    _torsional(ax2, inputs.model)
    panel_label(ax1, "(a) transverse plane $x$-$y$")
    ax2.text(0.0, 1.05, "(b) torsional chain", transform=ax2.transAxes, ha="left",
             va="bottom", fontweight="bold")  # fmt: skip
    fig.text(0.5, 0.005, "\n".join(_parameters(inputs.model)), ha="center", va="bottom",
             fontsize=6, linespacing=1.6,
             bbox={"fc": "white", "ec": "0.6", "lw": 0.5, "pad": 3})  # fmt: skip
    return fig
