"""Drawing primitives of the schematic Figures 1-3: springs, dashpots, grounds, gears, arrows.

All positions are in data coordinates of an axes with equal aspect; lengths in the same
units (the figures use metres, so that the radii are to scale).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Arc, Circle, FancyArrowPatch, Polygon, Rectangle

from .style import plt  # noqa: F401  (applies the rcParams and the Agg backend)

Point = Sequence[float]

LW = 0.8  #: line width of the mechanical elements (pt)
INK = "0.1"  #: colour of the mechanical elements
ACCENT = "#b2182b"  #: colour of coordinates and displacements
STEEL = "0.82"  #: fill of solid bodies
SOFT = "0.93"  #: fill of secondary bodies


def num(value: float, digits: int = 3) -> str:
    """A value as mathtext without the dollars: ``6.0\\times10^{8}``, ``0.207``, ``500``."""
    v = float(value)
    if v == 0:
        return "0"
    exp = math.floor(math.log10(abs(v)))
    if -2 <= exp < 4:
        text = f"{v:.{max(digits - 1 - exp, 0)}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    mant = float(f"{v / 10**exp:.{digits - 1}f}")
    if abs(mant) >= 10:
        mant, exp = mant / 10, exp + 1
    m_text = f"{mant:.{digits - 1}f}".rstrip("0")
    m_text = m_text + "0" if m_text.endswith(".") else m_text
    return rf"{m_text}\times10^{{{exp}}}"


def _unit(p0: Point, p1: Point) -> tuple[np.ndarray, np.ndarray, float]:
    a, b = np.asarray(p0, float), np.asarray(p1, float)
    d = b - a
    length = float(np.hypot(*d))
    t = d / length
    return t, np.array([-t[1], t[0]]), length


def spring(ax: Axes, p0: Point, p1: Point, width: float, n: int = 6, lead: float = 0.2,
           **kw: object) -> None:  # fmt: skip
    """Zig-zag spring from ``p0`` to ``p1`` (``n`` coils, straight leads of ``lead`` each)."""
    t, nrm, length = _unit(p0, p1)
    a = np.asarray(p0, float)
    s = np.concatenate(([0, lead], lead + (1 - 2 * lead) * (np.arange(2 * n) + 0.5) / (2 * n),
                        [1 - lead, 1]))  # fmt: skip
    off = np.concatenate(([0, 0], width / 2 * (-1) ** np.arange(2 * n), [0, 0]))
    pts = a + np.outer(s * length, t) + np.outer(off, nrm)
    ax.plot(pts[:, 0], pts[:, 1], color=kw.pop("color", INK), lw=kw.pop("lw", LW),
            solid_joinstyle="miter", **kw)  # type: ignore[arg-type]  # fmt: skip


def dashpot(ax: Axes, p0: Point, p1: Point, width: float, **kw: object) -> None:
    """Viscous damper from ``p0`` (cylinder side) to ``p1`` (piston rod side)."""
    t, nrm, length = _unit(p0, p1)
    a = np.asarray(p0, float)
    color, lw = kw.pop("color", INK), kw.pop("lw", LW)

    def at(s: float, o: float = 0.0) -> np.ndarray:
        return a + s * length * t + o * width / 2 * nrm

    c0, c1, piston = 0.35, 0.68, 0.55
    lines = [
        [at(0), at(c0)],
        [at(c1, -1), at(c0, -1), at(c0, 1), at(c1, 1)],
        [at(piston, -0.75), at(piston, 0.75)],
        [at(piston), at(1)],
    ]
    for pts in lines:
        xy = np.array(pts)
        ax.plot(xy[:, 0], xy[:, 1], color=color, lw=lw, **kw)  # type: ignore[arg-type]


def spring_damper(ax: Axes, p0: Point, p1: Point, gap: float, width: float,
                  n: int = 6, end: float = 0.12) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Spring and dashpot in parallel between ``p0`` and ``p1``, ``gap`` apart.

    Returns the midpoints of the spring and of the dashpot (for their labels).
    """
    t, nrm, length = _unit(p0, p1)
    a, b = np.asarray(p0, float), np.asarray(p1, float)
    e = end * length
    a1, b1 = a + e * t, b - e * t
    h = gap / 2 * nrm
    for p, q in ((a, a1), (b1, b)):
        ax.plot(*np.array([p, q]).T, color=INK, lw=LW)
    for q in (a1, b1):
        ax.plot(*np.array([q - h, q + h]).T, color=INK, lw=LW)
    spring(ax, a1 + h, b1 + h, width, n=n, lead=0.15)
    dashpot(ax, a1 - h, b1 - h, width)
    return (a1 + b1) / 2 + h, (a1 + b1) / 2 - h


def ground(ax: Axes, p: Point, normal_deg: float, width: float, n: int = 7) -> None:
    """Fixed support: a line of ``width`` through ``p`` hatched away from ``normal_deg``."""
    nrm = np.array([math.cos(math.radians(normal_deg)), math.sin(math.radians(normal_deg))])
    t = np.array([-nrm[1], nrm[0]])
    c = np.asarray(p, float)
    ax.plot(*np.array([c - t * width / 2, c + t * width / 2]).T, color=INK, lw=1.2 * LW)
    h = width / n
    for s in np.linspace(-width / 2 + h / 2, width / 2 - h / 2, n):
        q = c + s * t
        ax.plot(*np.array([q, q - 0.9 * h * nrm - 0.7 * h * t]).T, color=INK, lw=0.5 * LW)


def arrow(ax: Axes, p0: Point, p1: Point, color: str = ACCENT, lw: float = LW,
          both: bool = False, **kw: object) -> FancyArrowPatch:  # fmt: skip
    """Straight arrow from ``p0`` to ``p1`` (double-headed with ``both``)."""
    style = "<|-|>" if both else "-|>"
    patch = FancyArrowPatch(tuple(p0), tuple(p1), arrowstyle=style, mutation_scale=6,
                            color=color, lw=lw, shrinkA=0, shrinkB=0, **kw)  # fmt: skip
    ax.add_patch(patch)
    return patch


def curved_arrow(ax: Axes, p0: Point, p1: Point, rad: float = -0.5, color: str = ACCENT,
                 lw: float = LW) -> None:  # fmt: skip
    """Curved arrow from ``p0`` to ``p1`` (a rotation about the axis between them)."""
    ax.add_patch(FancyArrowPatch(tuple(p0), tuple(p1), arrowstyle="-|>", mutation_scale=6,
                                 connectionstyle=f"arc3,rad={rad}", color=color, lw=lw,
                                 shrinkA=0, shrinkB=0))  # fmt: skip


def angle_arc(ax: Axes, centre: Point, radius: float, a0_deg: float, a1_deg: float,
              color: str = ACCENT, head: bool = True, lw: float = LW) -> np.ndarray:  # fmt: skip
    """Arc of an angle from ``a0_deg`` to ``a1_deg`` about ``centre``, arrowhead at the end.

    Returns the point at the middle of the arc (for the label).
    """
    lo, hi = sorted((a0_deg, a1_deg))
    ax.add_patch(Arc(tuple(centre), 2 * radius, 2 * radius, theta1=lo, theta2=hi,
                     color=color, lw=lw))  # fmt: skip
    c = np.asarray(centre, float)
    if head:
        end = math.radians(a1_deg)
        step = math.copysign(math.radians(min(8.0, abs(a1_deg - a0_deg) / 3)), a1_deg - a0_deg)
        q0 = c + radius * np.array([math.cos(end - step), math.sin(end - step)])
        q1 = c + radius * np.array([math.cos(end), math.sin(end)])
        arrow(ax, q0, q1, color=color, lw=lw)
    mid = math.radians((a0_deg + a1_deg) / 2)
    return c + radius * np.array([math.cos(mid), math.sin(mid)])


def axes_triad(ax: Axes, origin: Point, length: float, labels: tuple[str, str],
               out_label: str | None = None, color: str = ACCENT) -> None:  # fmt: skip
    """Two in-plane axes (right, up) at ``origin`` and optionally a third out of the page."""
    o = np.asarray(origin, float)
    arrow(ax, o, o + (length, 0), color=color)
    arrow(ax, o, o + (0, length), color=color)
    ax.text(o[0] + length * 1.08, o[1], labels[0], color=color, ha="left", va="center")
    ax.text(o[0], o[1] + length * 1.08, labels[1], color=color, ha="center", va="bottom")
    if out_label is not None:
        rr = 0.09 * length
        ax.add_patch(Circle(tuple(o), rr, fill=False, color=color, lw=0.6 * LW))
        ax.add_patch(Circle(tuple(o), rr * 0.3, color=color))
        ax.text(o[0] - rr * 1.5, o[1] - rr * 1.5, out_label, color=color, ha="right", va="top")


def gear_outline(centre: Point, z: int, module: float, phase: float = 0.0) -> np.ndarray:
    """Polygon (N, 2) of a spur gear with ``z`` trapezoidal teeth (tip m, root 1.25 m).

    ``phase`` is the angle (rad) of the centre line of the first tooth.
    """
    rp = module * z / 2
    ra, rf = rp + module, rp - 1.25 * module
    pitch = 2 * math.pi / z
    pts = []
    for k in range(z):
        c = phase + k * pitch
        for ang, rad in ((c - 0.5 * pitch, rf), (c - 0.27 * pitch, rf), (c - 0.13 * pitch, ra),
                         (c + 0.13 * pitch, ra), (c + 0.27 * pitch, rf)):  # fmt: skip
            pts.append((centre[0] + rad * math.cos(ang), centre[1] + rad * math.sin(ang)))
    return np.array(pts)


def gear(ax: Axes, centre: Point, z: int, module: float, phase: float = 0.0,
         face: str = STEEL, zorder: float = 1) -> Polygon:  # fmt: skip
    """Draw a spur gear (teeth as in :func:`gear_outline`)."""
    patch = Polygon(gear_outline(centre, z, module, phase), closed=True, fc=face, ec=INK,
                    lw=0.4 * LW, zorder=zorder)  # fmt: skip
    ax.add_patch(patch)
    return patch


def block(ax: Axes, centre: Point, w: float, h: float, label: str = "", face: str = SOFT,
          **text_kw: object) -> Rectangle:  # fmt: skip
    """A lumped mass: rectangle ``w`` by ``h`` centred at ``centre``, optional label inside."""
    rect = Rectangle((centre[0] - w / 2, centre[1] - h / 2), w, h, fc=face, ec=INK, lw=LW,
                     zorder=2)  # fmt: skip
    ax.add_patch(rect)
    if label:
        ax.text(centre[0], centre[1], label, ha="center", va="center", zorder=3,
                **text_kw)  # type: ignore[arg-type]  # fmt: skip
    return rect


def bare(ax: Axes) -> None:
    """Equal aspect, no frame, no ticks, no grid: a drawing, not a plot."""
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.grid(False)


def panel_label(ax: Axes, text: str) -> None:
    """``(a)``-style label at the upper left corner of ``ax``."""
    ax.text(0.0, 1.0, text, transform=ax.transAxes, ha="left", va="top", fontweight="bold")
