"""The excitation lines: one vocabulary for the figures' peak labels and the report's names.

A run's derived frequencies (Hz) are the rotational frequencies f1, f2 of the driving and
the driven gear, the bearing variable-compliance frequencies f3, f4 and the mesh frequency
fm (:data:`BASE`; attributes ``<name>_Hz`` of a run or spectrum, variables of the same names
along a waterfall). A *line* is a harmonic or a combination of them, named by a *label*:
``"f3"``, ``"2f3"`` (second harmonic), ``"f4+2f2"`` (combination), ``"fm-f1"`` (sideband of
the mesh frequency). The same label names the same line in a figure (:func:`tex`), in the
report (:func:`label`, :func:`name_of`) and in a frequency expression (:func:`frequency`,
which also reads the claims file's ``"2*f3"``, ``"f4 + 2*f2"``).
"""

from __future__ import annotations

import ast
import operator
import re
from collections.abc import Callable, Mapping

import numpy as np

#: the derived frequencies of a run, as dataset attributes ``<name>_Hz`` (also
#: ``gearpipe.spectra.FREQUENCY_NAMES``)
BASE: tuple[str, ...] = ("f1", "f2", "f3", "f4", "fm")
#: the harmonics the report also names (beyond :func:`candidates`): k * base, k = 2..6
HARMONICS = range(2, 7)


def from_attrs(attrs: Mapping[str, object]) -> dict[str, float]:
    """The derived frequencies ``f1..fm`` (Hz) from a run's or spectrum's attributes."""
    return {k: float(attrs[f"{k}_Hz"]) for k in BASE}  # type: ignore[arg-type]


def frequencies(ds: object, index: Mapping[str, int] | None = None) -> dict[str, float]:
    """f1 .. fm (Hz) of a run or spectrum (its attributes) or, with ``index`` (the sweep
    axis -> point), of one point of a waterfall (its variables ``f1 .. fm``)."""
    if index is None:
        return from_attrs(ds.attrs)  # type: ignore[attr-defined]
    out = {}
    for f in BASE:  # numpy indexing of the Variable: a report asks this for every point
        v = ds.variables[f]  # type: ignore[attr-defined]
        if not set(index) <= set(v.dims):
            raise ValueError(f"{f}: no dims {sorted(set(index) - set(v.dims))}")
        out[f] = float(v.values[tuple(index.get(d, slice(None)) for d in v.dims)])
    return out


def candidates(base: Mapping[str, float]) -> dict[str, float]:
    """Label -> frequency (Hz) of the lines the paper labels, in priority order.

    The fundamentals first, then harmonics (2f2..6f2, 2f3..6f3, 2fm) and combinations
    (f4 + k f2, fm +- f1, f2, f3); a label reads like ``"f4+2f2"`` (see :func:`tex`).
    """
    f1, f2, f3, f4, fm = (base[k] for k in BASE)
    out = {"f1": f1, "f2": f2, "f3": f3, "f4": f4, "fm": fm}
    out |= {f"{k}f3": k * f3 for k in range(2, 7)}
    out |= {f"{k}f2": k * f2 for k in range(2, 7)}
    out |= {"f4+f2": f4 + f2, "f4+2f2": f4 + 2 * f2, "f4+3f2": f4 + 3 * f2, "f4-f2": f4 - f2}
    out |= {"2f1": 2 * f1, "2f4": 2 * f4, "2fm": 2 * fm}
    out |= {"fm-f1": fm - f1, "fm+f1": fm + f1, "fm-f2": fm - f2, "fm+f2": fm + f2}
    out |= {"fm-f3": fm - f3, "fm+f3": fm + f3}
    return out


def named_lines(base: Mapping[str, float]) -> dict[str, float]:
    """Every line the report names: :func:`candidates` (in their order), then the low
    harmonics k * base (k in :data:`HARMONICS`) and the mesh :func:`sidebands` not among
    them: every label a figure draws."""
    out = candidates(base)
    for k in BASE:
        for n in HARMONICS:
            out.setdefault(f"{n}{k}", n * base[k])
    for k, v in sidebands(base).items():
        out.setdefault(k, v)
    return out


def sidebands(base: Mapping[str, float], harmonics: int = 2) -> dict[str, float]:
    """Label -> frequency (Hz) of the mesh harmonics and their sidebands: k fm and
    k fm -+ f1, k fm -+ f2 for k = 1..``harmonics`` (``"fm"``, ``"2fm-f1"``, ...)."""
    out: dict[str, float] = {}
    for k in range(1, harmonics + 1):
        m = "" if k == 1 else str(k)
        out[f"{m}fm"] = k * base["fm"]
        for name in ("f1", "f2"):
            out[f"{m}fm-{name}"] = k * base["fm"] - base[name]
            out[f"{m}fm+{name}"] = k * base["fm"] + base[name]
    return out


def tex(label: str) -> str:
    """Mathtext of a label: ``"f4+2f2"`` -> ``"$f_4+2f_2$"``, ``"fm"`` -> ``"$f_m$"``."""
    return "$" + re.sub(r"f([0-9m])", r"f_\1", label) + "$"


_NUM = r"\d+(?:\.\d*)?|\.\d+"


def label(expr: str | float) -> str:
    """The label of a frequency expression: ``"2*f3"`` -> ``"2f3"``, ``"f4 + 2*f2"`` ->
    ``"f4+2f2"``, ``"f3*2"`` -> ``"2f3"``; a number reads as itself."""
    if isinstance(expr, int | float):
        return f"{expr:g}"
    s = re.sub(r"\s+", "", str(expr))
    s = re.sub(rf"(f[0-9m])\*({_NUM})", r"\2\1", s)
    return re.sub(rf"({_NUM})\*(f[0-9m])", r"\1\2", s)


_OPS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
    ast.Div: operator.truediv, ast.USub: operator.neg, ast.UAdd: operator.pos,
}  # fmt: skip


def frequency(expr: str | float, freqs: Mapping[str, float]) -> float:
    """Value (Hz) of a frequency expression or label over ``freqs`` (f1 .. fm):
    ``"4*f3"``, ``"4f3"``, ``"f4 + 2*f2"``, ``"fm-f1"``."""
    if isinstance(expr, int | float):
        return float(expr)

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
            return float(node.value)
        if isinstance(node, ast.Name):
            if node.id not in freqs:
                raise ValueError(f"frequency expression {expr!r}: unknown name {node.id!r}")
            return float(freqs[node.id])
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.operand))
        raise ValueError(f"frequency expression {expr!r}: not allowed")

    text = re.sub(rf"(?<![\w.])({_NUM})(f[0-9m])\b", r"\1*\2", str(expr))  # 2f3 -> 2*f3
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as e:
        raise ValueError(f"frequency expression {expr!r}: not allowed") from e
    return ev(tree)


def name_of(f: float, base: Mapping[str, float], freq: np.ndarray) -> str | None:
    """The label of the named line (:func:`named_lines`) nearest ``f`` (Hz), earlier in
    their order on a tie, if ``f`` is within the :func:`line_tolerance` of that line on the
    spectrum's frequency axis ``freq``; else None."""
    lines = named_lines(base)
    best = min(lines, key=lambda k: abs(lines[k] - f))
    return best if abs(lines[best] - f) <= line_tolerance(freq, lines[best]) else None


def line_tolerance(freq: np.ndarray, f0: float) -> float:
    """Half-width (Hz) within which a spectral bin belongs to the line at ``f0``: 1.5 bins,
    or 0.5 % of the line's frequency where that is wider."""
    res = float(freq[1] - freq[0])
    return max(1.5 * res, 0.005 * f0)
