"""Claims of Zhou et al. (2015) as checks, evaluated on the pipeline's NetCDF results.

The entry point (:func:`evaluate`, :func:`evaluate_file`) over modules with one job each:

- :mod:`gearpipe.claims`: the claims file as :class:`Claim` objects, a :class:`Result`, the
  verdicts (``agree``, ``disagree``, ``n.a.``) and the check defaults;
- :mod:`gearpipe.resultfiles`: the runs, spectra and waterfalls by name (:class:`Data`) and
  the run fields the checks read (:data:`RUN_FIELDS`);
- :mod:`gearpipe.lines`: the excitation lines' names and values (shared with the figures);
- :mod:`gearpipe.measures`: line amplitudes and visibility, statistics, sweep lines;
- :mod:`gearpipe.claim_checks`: the check kinds (:data:`CHECKS`, documented there);
- :mod:`gearpipe.torque_fit`: the input torque fitted to the paper's static levels.

The names of those modules that the report and the tests use are re-exported here.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

from .claim_checks import CHECKS, run_check
from .claims import AGREE, CAUSES, DEFAULTS, DISAGREE, NA, Claim, Result, fill, load_claims
from .lines import frequencies as derived_frequencies
from .lines import frequency
from .measures import line_amplitude, line_visibility, measure, spearman, sweep_line
from .resultfiles import (
    RUN_FIELDS,
    Data,
    MissingData,
    MissingField,
    require,
    rigid_component,
    static_levels,
)
from .torque_fit import TorqueFit, log_misfit, torque_fit

__all__ = [
    "AGREE", "CAUSES", "CHECKS", "DEFAULTS", "DISAGREE", "NA", "RUN_FIELDS", "Claim", "Data",
    "MissingData", "MissingField", "Result", "TorqueFit", "derived_frequencies", "evaluate",
    "evaluate_file", "fill", "frequency", "line_amplitude", "line_visibility", "load_claims",
    "log_misfit", "measure", "require", "rigid_component", "run_check", "spearman",
    "static_levels", "sweep_line", "torque_fit",
]  # fmt: skip


def evaluate(claims: list[Claim], data: Data, settings: Mapping[str, object] | None = None
             ) -> list[Result]:  # fmt: skip
    """Evaluate every claim (and its evidence checks) on ``data``."""
    st = dict(DEFAULTS if settings is None else settings)
    out = []
    for c in claims:
        ours, verdict, ev = run_check(data, c.check, st, c.paper_value, claims)
        res = Result(c.id, c.paper, ours, verdict, ev, c)
        for e in c.evidence:
            chk = e.get("check") or {**c.check, "experiment": e["repeat_on"]}
            eo, everdict, eev = run_check(data, chk, st, c.paper_value, claims)
            res.extra.append(Result(c.id, "", eo, everdict, eev, None, str(e.get("label", ""))))
        out.append(res)
    return out


def evaluate_file(claims_path: str | Path, runs: Mapping[str, Path] | None = None,
                  spectra: Mapping[str, Path] | None = None,
                  waterfalls: Mapping[str, Path] | None = None) -> list[Result]:  # fmt: skip
    """:func:`evaluate` the claims of a file on the given result files."""
    claims, settings = load_claims(claims_path)
    return evaluate(claims, Data(runs, spectra, waterfalls), settings)
