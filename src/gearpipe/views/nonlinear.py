"""The report's nonlinear-dynamics findings in one call: orbits and Poincare sections,
bifurcation diagrams, up and down sweeps (Markdown lines, figure links ``figures/<name>.png``
relative to ``results/``), computed from the files of the ``dynamics`` target."""

from __future__ import annotations

from pathlib import Path


def findings(results: str | Path = "results") -> list[str]:
    """Markdown lines of the three parts, from the data under ``results`` (files missing:
    their part is left out)."""
    import yaml

    from ..config import CONF_DIR
    from . import bifurcation, hysteresis, orbits

    root = Path(results)
    runs = {c: root / "runs" / exp / "000.nc" for c, (exp, _) in orbits.CASES.items()}
    secs = {c: root / "dynamics" / f"sections_{c}.nc" for c in orbits.CASES}
    ok = {c for c in orbits.CASES if runs[c].is_file() and secs[c].is_file()}
    lines: list[str] = []
    if ok:
        lines += orbits.findings({c: runs[c] for c in ok}, {c: secs[c] for c in ok})
    diagrams = {a: root / "dynamics" / f"bifurcation_{a}.nc" for a in ("n1", "gamma0")}
    diagrams = {a: p for a, p in diagrams.items() if p.is_file()}
    if diagrams:
        lines += bifurcation.findings(diagrams)
    names = yaml.safe_load((CONF_DIR / "dynamics" / "continuation.yaml").read_text())["sweeps"]
    sweeps = {n: root / "dynamics" / f"hysteresis_{n}.nc" for n in names}
    sweeps = {n: p for n, p in sweeps.items() if p.is_file()}
    if sweeps:
        lines += hysteresis.findings(sweeps)
    return lines
