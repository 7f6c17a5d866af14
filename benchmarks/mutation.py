"""Mutation testing of the core modules with mutmut 2.5.1, one module at a time.

    python benchmarks/mutation.py                      # every module of MODULES
    python benchmarks/mutation.py spectra atomic       # some of them
    python benchmarks/mutation.py kernel --jit off     # kernel tests in pure Python
    python benchmarks/mutation.py --summary            # print the recorded scores only
    python benchmarks/mutation.py --list               # modules, scopes and test commands
    python benchmarks/mutation.py linear --tests tests/test_linear.py   # a quick first pass,
    python benchmarks/mutation.py linear --recheck     # then its survivors on the whole list

Each module is mutated with only the tests relevant to it (``MODULES``; the runner stops at
the first failure, ``-x``) in a scratch copy of the source tree (``src``, ``tests``,
``conf``, ...; ``PYTHONPATH`` points the venv's Python at the copy), so the working tree is
never mutated and several modules can run at once (``-j``). mutmut 2.5.1 mutates the file
in place, numba-decorated functions included. Per module the mutmut cache is kept as
``results/mutation/<module>.cache`` and the counts, with every survivor's diff, as
``results/mutation/<module>.json``; ``--summary`` prints killed / survived / timeout /
suspicious per module from those files. mutmut's own config (``[tool.mutmut]`` of
pyproject.toml, read by 2.5.1 through ``toml``) holds the defaults for a plain
``mutmut run``; this script passes everything explicitly.

A *scope* limits the mutated lines of a module to some of its functions (by name, found
with ``ast`` on the current source, so it follows edits): for ``measures`` all but ``fmt``,
the report's number format. ``TEXT_LINES_OUT`` also leaves out the lines whose code is all
inside f-strings (``claim_checks``: the report's sentences). mutmut 2.5.1 supports a line
whitelist only through a patch file (``--use-patch-file``, which needs the ``whatthepatch``
package, not in environment.lock); this script hands mutmut the same whitelist in-process.
Do not run ``mutmut show`` (or ``results``) in a scratch copy while its run is going: it
re-reads the source, which is mutated at that moment, into the cache, and mutmut then fails
on that line ("Attribute Mutant.line is required").

``skip_types`` leaves out mutation types per module (for the check modules
``claim_checks``, ``measures``, ``lines``, ``torque_fit``: ``string`` and ``fstring``, which
there only change the report's wording; ``--all-types`` keeps them).

Numba: ``--jit on`` recompiles the kernel for every mutant of ``kernel.py`` (the on-disk
cache is keyed on the source file); ``--jit off`` sets ``NUMBA_DISABLE_JIT=1`` so the same
tests run the kernel as plain Python. ``--jit auto`` (default): off for ``kernel`` (its tests
evaluate the right-hand side and forces at single states, no long integration), on for the
rest. Measured on this 2-core machine under load (load average 13), tests/test_kernel.py +
tests/test_bearing.py: unmutated 33 s with JIT (17 s in the tests, compiling) and 17 s
without (1.7 s in the tests); a killed mutant (Hertz force kb/d sqrt(d)) 28 s and 20 s. Do not
use ``--jit off`` with tests that integrate (test_dynamics.py: 80 000 steps in Python).
"""

from __future__ import annotations

import argparse
import ast
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = Path("src/gearpipe")
OUT = ROOT / "results" / "mutation"
#: what a scratch copy needs to import gearpipe and run the tests
COPY = ("src", "tests", "conf", "workflow", "profiles", "benchmarks", "Snakefile", "README.md",
        "pyproject.toml", "docs")
#: modules whose tests run the kernel as plain Python under ``--jit auto``
JIT_OFF = {"kernel"}
#: mutation types left out per module (see the module docstring)
SKIP_TYPES = {m: "string,fstring" for m in ("claim_checks", "measures", "lines", "torque_fit")}

#: the claims' check logic, in the modules it lives in since validation.py was split
#: (validation.py itself is now only the ``evaluate`` loop; claims.py and claims_schema.py
#: load and validate the claims file, tested by tests/test_validation.py's schema tests).
#: Every check kind is tested on small synthetic results (tests/test_validation_checks.py,
#: tests/test_claim_checks_mutants.py); no test here runs the pipeline.
_CHECK_TESTS = ["tests/test_validation_checks.py", "tests/test_claim_checks_mutants.py"]
_CLAIM_CHECKS_TESTS = [
    *_CHECK_TESTS, "tests/test_validation_lines.py", "tests/test_report_campbell.py",
    *(f"tests/test_validation.py::test_{t}" for t in (
        "rigid_drift_reads_the_runs_rigid_body_part", "a_missing_run_field_is_a_clear_error")),
]
_MEASURES_TESTS = [
    *_CHECK_TESTS,
    *(f"tests/test_validation.py::test_{t}" for t in (
        "line_visibility_of_a_sine", "spearman_and_misfit")),
]
_LINES_TESTS = [
    "tests/test_validation_lines.py", *_CHECK_TESTS, "tests/test_figure_labels.py",
    "tests/test_validation.py::test_frequency_expressions",
]
_TORQUE_FIT_TESTS = [
    *(f"tests/test_validation.py::test_{t}" for t in (
        "spearman_and_misfit", "torque_fit_finds_the_torque_of_linear_levels")),
    *_CHECK_TESTS,
]
#: measures.py without ``fmt`` (the report's number format, 3 significant digits: wording)
_MEASURES_SCOPE = ["line_amplitude", "line_visibility", "_stat", "measure", "sweep_line",
                   "spearman"]
#: modules whose lines holding code only inside f-strings are not mutated: there a number
#: or operator changes only the report's wording (``100 * v['rel']`` of "% of the largest
#: line", the digits of a ``:.2g``), never a verdict or an evidence value
TEXT_LINES_OUT = {"claim_checks"}

#: module -> (tests run against its mutants, functions to mutate or None for the whole file)
MODULES: dict[str, tuple[list[str], list[str] | None]] = {
    "atomic": (["tests/test_atomic_writes.py", "tests/test_dataset.py"], None),
    "spectra": (["tests/test_spectra.py", "tests/test_offdefault.py::"
                 "test_odd_length_window_grid_and_on_bin_amplitudes",
                 "tests/test_offdefault.py::test_odd_length_run_spectrum_dataset",
                 "tests/test_offdefault.py::test_two_samples_are_the_shortest_spectrum"], None),
    "claim_checks": (_CLAIM_CHECKS_TESTS, None),
    "measures": (_MEASURES_TESTS, _MEASURES_SCOPE),
    "lines": (_LINES_TESTS, None),
    "torque_fit": (_TORQUE_FIT_TESTS, None),
    # the mesh fields of build() are tested on synthetic columns (test_dataset_build.py),
    # not through test_mesh.py's long option runs
    "dataset": (["tests/test_dataset_build.py", "tests/test_dataset.py",
                 "tests/test_data_schema.py", "tests/test_integrity.py"], None),
    "params": (["tests/test_params.py", "tests/test_config.py", "tests/test_oracles.py",
                "tests/test_equilibrium.py", "tests/test_offdefault.py", "tests/test_checks.py",
                "tests/test_mesh.py", "tests/test_driver.py"], None),
    # kernel mutants run with the JIT off (--jit auto): only tests that stay fast in Python
    "kernel": (["tests/test_rk4_steps.py", "tests/test_kernel.py", "tests/test_bearing.py",
                "tests/test_oracles.py", "tests/test_lagrangian.py",
                # the run-up's reference time and inertial terms, the divergence check: the
                # kernel's own code, tested at single states (a 24-mutant sample, seed 3, left
                # 5 survivors that only these tests kill)
                "tests/test_runup.py::test_inertial_terms_of_an_accelerating_reference_sympy",
                "tests/test_runup.py::"
                "test_ramp_rhs_is_the_constant_speed_rhs_at_the_instantaneous_speed",
                "tests/test_runup.py::test_reference_time_is_the_integral_of_the_speed",
                "tests/test_divergence.py::test_rigid_rotation_is_not_divergence",
                "tests/test_divergence.py::"
                "test_a_deviation_exactly_at_the_limit_passes_in_both_checks",
                # NB_MAX is the 48 of the ball-count check (which does not import numba)
                "tests/test_checks.py::test_the_ball_count_stops_at_the_kernels_table"], None),
    "equilibrium": (["tests/test_static_scale.py", "tests/test_equilibrium.py",
                     "tests/test_oracles.py", "tests/test_divergence.py", "tests/test_driver.py",
                     "tests/test_mesh.py"], None),
    # the fast files first (the runner stops at the first failure); test_modal.py tests the
    # undamped and damped modes of linear.py against closed forms and free vibration
    "linear": (["tests/test_linear.py", "tests/test_inertia.py", "tests/test_modal.py",
                "tests/test_dynamics.py", "tests/test_cli.py"], None),
    "integrate": (["tests/test_rk4_steps.py", "tests/test_dynamics.py",
                   "tests/test_offdefault.py", "tests/test_divergence.py"], None),
    "checks": (["tests/test_checks_limits.py", "tests/test_checks.py", "tests/test_config.py"],
               None),
    "integrity": (["tests/test_integrity.py", "tests/test_atomic_writes.py"], None),
    "inertia": (["tests/test_inertia.py", "tests/test_oracles.py"], None),
    "grid": (["tests/test_grid.py", "tests/test_divergence.py"], None),
}

STATUS = {"ok_killed": "killed", "bad_survived": "survived", "bad_timeout": "timeout",
          "ok_suspicious": "suspicious", "skipped": "skipped", "untested": "untested"}  # fmt: skip


def function_lines(path: Path, names: list[str]) -> set[int]:
    """1-based line numbers of the named top-level functions of ``path`` (body and header)."""
    tree = ast.parse(path.read_text())
    found, lines = set(), set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name in names:
            found.add(node.name)
            lines.update(range(node.lineno, (node.end_lineno or node.lineno) + 1))
    missing = set(names) - found
    if missing:
        raise SystemExit(f"{path}: no function(s) {sorted(missing)} (update MODULES)")
    return lines


def text_only_lines(path: Path) -> set[int]:
    """1-based numbers of the lines of ``path`` whose mutable code (operators, comparisons,
    numbers, ``True``/``False``/``None``, ``and``/``or``, ``in``/``is``) all sits inside
    f-strings: there a mutant changes only a text."""
    tree = ast.parse(path.read_text())
    inside: set[int] = set()
    outside: set[int] = set()
    mutable = (ast.BinOp, ast.Compare, ast.BoolOp, ast.UnaryOp, ast.AugAssign, ast.Constant,
               ast.Break, ast.Continue)

    def visit(node: ast.AST, in_text: bool) -> None:
        if isinstance(node, mutable) and not (
                isinstance(node, ast.Constant) and isinstance(node.value, str)):
            (inside if in_text else outside).add(node.lineno)
        for child in ast.iter_child_nodes(node):
            visit(child, in_text or isinstance(node, ast.JoinedStr))

    visit(tree, False)
    return inside - outside


#: the runner of a mutant's tests: pytest, any failure as exit code 1. mutmut 2.5.1 counts
#: only exit code 1 as killed (``tests_pass``: ``returncode != 1``), so a mutant that breaks
#: the import (``{**v, ...}`` -> ``{*v, ...}``, a SyntaxError: pytest exits 2) "survived"
_PYTEST = "import sys, pytest; sys.exit(1 if pytest.main(sys.argv[1:]) else 0)"


#: ``--types core``: the mutations that invert or loosen logic (comparisons and arithmetic
#: operators, True/False/and/or/is/in keywords, numbers, and/or tests)
CORE_TYPES = "operator,keyword,number,and_test,or_test"


def worker(module: str, jit: bool, all_types: bool, types: str | None = None,
           sample: int | None = None, seed: int = 0, only: list[str] | None = None) -> int:
    """Run inside the child process, in the scratch copy: ``mutmut run`` on one module
    (``types``: the mutation types to apply; ``sample``: that many mutants drawn at random
    with ``seed``, for a quick estimate of the score; ``only``: these tests instead of the
    module's, for a quick first pass whose survivors are then tried on the whole list)."""
    import random

    import mutmut.__main__ as mm

    if sample is not None:
        parse = mm.parse_run_argument

        def sampled(*args, **kwargs):  # type: ignore[no-untyped-def]
            parse(*args, **kwargs)
            by_file = args[3]
            for name, ids in by_file.items():
                if len(ids) > sample:
                    keep = sorted(random.Random(seed).sample(range(len(ids)), sample))
                    by_file[name] = [ids[i] for i in keep]

        mm.parse_run_argument = sampled

    tests, scope = MODULES[module]
    tests = only or tests
    path = SRC / f"{module}.py"
    limited = scope is not None or module in TEXT_LINES_OUT
    if limited:
        lines = (function_lines(path, scope) if scope is not None
                 else set(range(1, len(path.read_text().split("\n")) + 1)))
        if module in TEXT_LINES_OUT:
            lines -= text_only_lines(path)
        whitelist = {os.path.normpath(str(path)): lines}
        mm.read_patch_data = lambda _: whitelist  # the in-process --use-patch-file
    if not jit:
        os.environ["NUMBA_DISABLE_JIT"] = "1"
    skip = None if all_types or types else SKIP_TYPES.get(module)
    enable = CORE_TYPES if types == "core" else types
    runner = f"{sys.executable} -c {shlex.quote(_PYTEST)} -x -q -p no:cacheprovider " \
        f"{' '.join(tests)}"
    return mm.do_run(None, str(path), skip, enable, runner, "tests/", 2.0, 5.0, False, False, "",
                     None, None, "scope" if limited else None, "", True, True, True,
                     False)


def applied_types(module: str, all_types: bool, types: str | None) -> set[str]:
    """The mutation types a run applies (as the worker computes them)."""
    from mutmut import mutations_by_type

    if types:
        return set((CORE_TYPES if types == "core" else types).split(","))
    skip = set() if all_types else set((SKIP_TYPES.get(module) or "").split(",")) - {""}
    return set(mutations_by_type) - skip


def mutant_diff(source: str, line: str, index: int, line_number: int, types: set[str]) -> str:
    """The diff of one mutant, rebuilt with the run's mutation types (``mutmut show``
    numbers a line's mutants over all types, so it shows another mutant when some types
    were left out)."""
    import difflib
    from types import SimpleNamespace

    from mutmut import Context, RelativeMutationID, mutate

    cfg = SimpleNamespace(mutation_types_to_apply=types, covered_lines_by_filename=None,
                          coverage_data=None)
    ctx = Context(source=source, mutation_id=RelativeMutationID(line, index, line_number),
                  config=cfg)
    new, _ = mutate(ctx)
    return "\n".join(difflib.unified_diff(source.split("\n"), new.split("\n"), lineterm="",
                                          n=0))


def results(cache: Path) -> dict[str, object]:
    """Counts per status and the survivors (id, line, diff) of a mutmut cache."""
    import sqlite3

    con = sqlite3.connect(cache)
    rows = con.execute(
        "SELECT m.id, m.status, l.line_number, l.line, m.`index` FROM mutant m "
        "JOIN line l ON m.line = l.id"
    ).fetchall()
    counts = {v: 0 for v in STATUS.values()}
    bad = []
    for mid, status, lineno, line, index in rows:
        counts[STATUS.get(status, status)] += 1
        if status in ("bad_survived", "bad_timeout", "ok_suspicious"):
            bad.append({"id": mid, "status": STATUS[status], "line": lineno + 1,
                        "source": line, "index": index})
    return {"counts": counts, "total": len(rows), "not_killed": bad}


def scratch_copy(work: Path) -> dict[str, str]:
    """Copy what the tests need (:data:`COPY`) into ``work``; the environment that points
    the venv's Python (and numba's cache) at the copy."""
    for name in COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, work / name, ignore=shutil.ignore_patterns(
                "__pycache__", "*.pyc", ".pytest_cache"))
        elif src.exists():
            shutil.copy2(src, work / name)
    return dict(os.environ, PYTHONPATH=str(work / "src"),
                NUMBA_CACHE_DIR=str(work / ".numba_cache"))


def apply_diff(source: str, diff: str) -> str:
    """``source`` with the one-line mutant ``diff`` (as :func:`mutant_diff` writes it)."""
    number = old = new = None
    for line in diff.split("\n"):
        if line.startswith("@@"):
            number = int(line.split()[1].lstrip("-").split(",")[0])
        elif line.startswith("-") and not line.startswith("---"):
            old = line[1:]
        elif line.startswith("+") and not line.startswith("+++"):
            new = line[1:]
    lines = source.split("\n")
    if number is None or old is None or new is None or lines[number - 1] != old:
        raise ValueError(f"the mutant does not apply to the current source:\n{diff}")
    lines[number - 1] = new
    return "\n".join(lines)


def recheck(module: str, jit: bool) -> dict[str, object]:
    """Try each mutant that the recorded run of ``module`` left alive (for instance a quick
    first pass with ``--tests``) on the module's whole test list, one at a time in a scratch
    copy, and record in its JSON (``rechecked``) which of them the list kills."""
    path = OUT / f"{module}.json"
    rec = json.loads(path.read_text())
    tests = MODULES[module][0]
    done = []
    with tempfile.TemporaryDirectory(prefix=f"recheck-{module}-") as tmp:
        work = Path(tmp)
        env = scratch_copy(work)
        if not jit:
            env["NUMBA_DISABLE_JIT"] = "1"
        target = work / SRC / f"{module}.py"
        original = target.read_text()
        argv = [sys.executable, "-c", _PYTEST, "-x", "-q", "-p", "no:cacheprovider", *tests]
        t0 = time.perf_counter()
        if subprocess.run(argv, cwd=work, env=env, capture_output=True).returncode:
            raise SystemExit(f"{module}: its tests fail without a mutant")
        limit = 5 * (time.perf_counter() - t0) + 30  # s; beyond: a timeout, as in mutmut
        # a timeout counts as killed (mutmut's convention; often an endless loop)
        alive = [b for b in rec["not_killed"] if b["status"] == "survived"]  # type: ignore[attr-defined]
        for b in alive:
            target.write_text(apply_diff(original, b["diff"]))
            try:
                rc = subprocess.run(argv, cwd=work, env=env, capture_output=True,
                                    timeout=limit).returncode
                verdict = "killed" if rc else "survived"
            except subprocess.TimeoutExpired:
                verdict = "timeout"
            done.append({"id": b["id"], "line": b["line"], "killed": verdict != "survived",
                         "verdict": verdict})
            print(f"{module} mutant {b['id']} (line {b['line']}): {verdict}", flush=True)
        target.write_text(original)
    rec["rechecked"] = {"tests": tests, "mutants": done}
    path.write_text(json.dumps(rec, indent=1))
    return rec


def _option(extra: list[str] | None, name: str) -> str | None:
    """The value of ``--name=value`` among the worker's options ``extra``, or None."""
    return next((x.split("=", 1)[1] for x in extra or [] if x.startswith(f"--{name}=")), None)


def run_module(module: str, jit: bool, all_types: bool, extra: list[str] | None = None
               ) -> dict[str, object]:
    with tempfile.TemporaryDirectory(prefix=f"mutation-{module}-") as tmp:
        work = Path(tmp)
        env = scratch_copy(work)
        t0 = time.perf_counter()
        argv = [sys.executable, str(work / "benchmarks" / "mutation.py"), "--worker", module,
                "--jit", "on" if jit else "off"] + (["--all-types"] if all_types else [])
        argv += extra or []
        log = OUT / f"{module}.log"
        OUT.mkdir(parents=True, exist_ok=True)
        with open(log, "w") as fh:
            rc = subprocess.run(argv, cwd=work, env=env, stdout=fh, stderr=subprocess.STDOUT
                                ).returncode
        wall = time.perf_counter() - t0
        cache = work / ".mutmut-cache"
        res = results(cache)
        source = (ROOT / SRC / f"{module}.py").read_text()
        types = applied_types(module, all_types, _option(extra, "types"))
        for b in res["not_killed"]:  # type: ignore[attr-defined]
            b["diff"] = mutant_diff(source, b["source"], b["index"], b["line"] - 1, types)
            b["source"] = b["source"].strip()
        shutil.copy2(cache, OUT / f"{module}.cache")
    res.update({"module": module, "jit": jit, "wall_s": round(wall, 1), "exit": rc,
                "tests": (_option(extra, "tests") or ",".join(MODULES[module][0])).split(","),
                "scope": MODULES[module][1],
                "skipped_types": None if all_types else SKIP_TYPES.get(module),
                "options": extra or []})
    (OUT / f"{module}.json").write_text(json.dumps(res, indent=1))
    return res


def summary() -> None:
    print(f"{'module':<12} {'total':>5} {'untested':>8} {'killed':>6} {'survived':>8} "
          f"{'timeout':>7} {'suspicious':>10} {'score':>6} {'wall (s)':>8}  options")  # fmt: skip
    for f in sorted(OUT.glob("*.json")):
        r = json.loads(f.read_text())
        c = r["counts"]
        tested = c["killed"] + c["survived"] + c["timeout"] + c["suspicious"]
        # suspicious: killed, but slower than mutmut's time limit (a loaded machine)
        score = (c["killed"] + c["timeout"] + c["suspicious"]) / tested if tested else \
            float("nan")
        rechecked = ""
        if "rechecked" in r:  # the survivors tried again on the whole list (--recheck)
            tried = r["rechecked"]["mutants"]
            rechecked = (f"  (--recheck: {sum(x['killed'] for x in tried)} of {len(tried)} "
                         "survivors killed by the whole list)")
        print(f"{r['module']:<12} {r['total']:>5} {c['untested']:>8} {c['killed']:>6} "
              f"{c['survived']:>8} {c['timeout']:>7} {c['suspicious']:>10} {score:>6.1%} "
              f"{r['wall_s']:>8}  {' '.join(r.get('options', []))}{rechecked}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("modules", nargs="*", help=f"default: all of {', '.join(MODULES)}")
    ap.add_argument("--jit", choices=("auto", "on", "off"), default="auto")
    ap.add_argument("--all-types", action="store_true", help="ignore SKIP_TYPES")
    ap.add_argument("-j", "--jobs", type=int, default=1, help="modules at once")
    ap.add_argument("--types", help=f"mutation types to apply, or 'core' ({CORE_TYPES})")
    ap.add_argument("--sample", type=int, help="run only this many mutants (random)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tests", help="comma-separated tests to run instead of the module's "
                    "(a quick first pass: try its survivors on the module's whole list)")
    ap.add_argument("--recheck", action="store_true", help="try the survivors of the recorded "
                    "run on the module's whole test list")
    ap.add_argument("--summary", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        rc = worker(a.worker, a.jit != "off", a.all_types, a.types, a.sample, a.seed,
                    a.tests.split(",") if a.tests else None)
        sys.stdout.flush()
        os._exit(rc)  # mutmut's queues can keep the process alive after an error
    if a.list:
        for m, (tests, scope) in MODULES.items():
            print(f"{m}: {' '.join(tests)}" + (f"  [functions: {', '.join(scope)}]" if scope
                                                else "")
                  + ("  [not the lines with code only in f-strings]" if m in TEXT_LINES_OUT
                     else ""))
        return
    if not a.summary:
        mods = a.modules or list(MODULES)
        for m in mods:
            if m not in MODULES:
                raise SystemExit(f"unknown module {m!r}: one of {', '.join(MODULES)}")

        extra = ([f"--types={a.types}"] if a.types else []) + (
            [f"--sample={a.sample}", f"--seed={a.seed}"] if a.sample else []) + (
            [f"--tests={a.tests}"] if a.tests else [])

        def jit(m: str) -> bool:
            return a.jit == "on" or (a.jit == "auto" and m not in JIT_OFF)

        def one(m: str) -> None:
            r = run_module(m, jit(m), a.all_types, extra)
            print(f"{m}: {r['counts']} in {r['wall_s']} s", flush=True)

        if a.recheck:
            for m in mods:
                r = recheck(m, jit(m))
                alive = [x["id"] for x in r["rechecked"]["mutants"] if not x["killed"]]
                print(f"{m}: {len(alive)} of {len(r['rechecked']['mutants'])} survive the "
                      f"whole list: {alive}")
            return
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            list(pool.map(one, mods))
    summary()


if __name__ == "__main__":
    main()
