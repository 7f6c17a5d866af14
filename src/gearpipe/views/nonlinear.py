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


def orbit_findings(*paths: str | Path) -> list[str]:
    """"Orbits and Poincare sections" from positional paths, as the report's registry passes
    them: for each case of :data:`orbits.CASES` in order, its run file then its sections."""
    from . import orbits

    cases = list(orbits.CASES)
    if len(paths) != 2 * len(cases):
        raise ValueError(f"orbit_findings: need {2 * len(cases)} paths (run, sections per case)")
    return orbits.findings(dict(zip(cases, paths[0::2])), dict(zip(cases, paths[1::2])))


def bifurcation_findings(*paths: str | Path) -> list[str]:
    """"Bifurcation diagrams" from the diagram files (``bifurcation_<axis>.nc``)."""
    from . import bifurcation

    return bifurcation.findings({Path(p).stem.removeprefix("bifurcation_"): p for p in paths})


def hysteresis_findings(*paths: str | Path) -> list[str]:
    """"Up and down sweeps" from the sweep files (``hysteresis_<sweep>.nc``)."""
    from . import hysteresis

    return hysteresis.findings({Path(p).stem.removeprefix("hysteresis_"): p for p in paths})
