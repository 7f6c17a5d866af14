"""The rules' code inputs, derived from the package's imports (gearpipe.provenance): checked
against two independent routes (the standard library's modulefinder, and the modules a
rule's function really imports when it runs) and on a synthetic package."""

from __future__ import annotations

import json
import modulefinder
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from test_workflow import FIGURE_RULE

from gearpipe import provenance as P

SRC = Path(P.__file__).resolve().parents[1]
PKG = SRC / "gearpipe"
ALL_MODULES = sorted(
    ".".join(("gearpipe", *p.relative_to(PKG).with_suffix("").parts)).removesuffix(".__init__")
    for p in PKG.rglob("*.py")
)

#: rule -> the function its script calls (workflow/scripts/<rule>.py)
RULE_FUNCTIONS = {
    "warm_numba": "gearpipe.pipeline.warm_numba",
    "simulate": "gearpipe.batch.simulate_chunk",  # rules simulate_<experiment>_<chunk>
    "spectrum": "gearpipe.batch.spectrum_chunk",  # rules spectrum_<experiment>_<chunk>
    "waterfall": "gearpipe.pipeline.waterfall_file",
    "table1": "gearpipe.pipeline.table1_files",
    "report": "gearpipe.report.report_files",
    "gallery": "gearpipe.pipeline.gallery_files",
    "figure": "gearpipe.pipeline.figure_job",  # rules figure_<label>
    "mesh_run": "gearpipe.pipeline.mesh_run_file",
    "mesh_figures": "gearpipe.pipeline.mesh_figure_files",
    "mesh_map": "gearpipe.pipeline.impact_map_files",
    "mesh_map_chunk": "gearpipe.impact_map.chunk_file",
}


def test_scripts_call_the_functions_the_rules_derive_from() -> None:
    scripts = SRC.parent / "workflow" / "scripts"
    for rule, func in RULE_FUNCTIONS.items():
        module, _, name = func.rpartition(".")
        call = f"{module.rpartition('.')[2]}.{name}("
        assert call in (scripts / f"{rule}.py").read_text(), (rule, call)


def test_the_modules_the_hand_written_lists_missed() -> None:
    run = P.code_modules(RULE_FUNCTIONS["simulate"])
    assert {"gearpipe.config", "gearpipe.kernel", "gearpipe.params", "gearpipe.simulate",
            "gearpipe.batch", "gearpipe"} <= set(run)  # fmt: skip
    assert "gearpipe.params" in P.code_modules(RULE_FUNCTIONS["table1"])
    fig1 = P.code_modules(RULE_FUNCTIONS["figure"], "gearpipe.figures.fig01_physical_model")
    assert {"gearpipe.params", "gearpipe.figures.schematic", "gearpipe.figures.style"} <= set(fig1)
    # a function's module counts, not what the module's other functions import
    assert not {"gearpipe.simulate", "gearpipe.figures", "gearpipe.report"} & set(
        P.code_modules(RULE_FUNCTIONS["table1"]))
    assert "gearpipe.figures.fig04_lateral_base" not in fig1
    files = P.code_inputs(RULE_FUNCTIONS["simulate"])
    assert files == sorted(files) and str(PKG / "config.py") in files
    assert all(Path(f).is_file() for f in files)


def test_report_reads_no_physics() -> None:
    """The report is a function of the results: no model code in its code inputs."""
    deps = set(P.code_modules(RULE_FUNCTIONS["report"]))
    assert not {"gearpipe.equilibrium", "gearpipe.reference", "gearpipe.linear",
                "gearpipe.integrate", "gearpipe.simulate"} & deps  # fmt: skip


class _PackageOnly(modulefinder.ModuleFinder):
    """modulefinder restricted to the gearpipe package (third-party imports skipped)."""

    def import_module(self, partname, fqname, parent):  # type: ignore[no-untyped-def]
        if fqname.split(".")[0] != "gearpipe":
            return None
        return super().import_module(partname, fqname, parent)


@pytest.mark.parametrize("module", ALL_MODULES)
def test_module_closure_agrees_with_modulefinder(module: str) -> None:
    finder = _PackageOnly(path=[str(SRC)])
    finder.import_hook(module)
    found = sorted(m for m in finder.modules if m.split(".")[0] == "gearpipe")
    assert P.code_modules(module) == found


_PROBE = """
import json, sys, tempfile
from pathlib import Path
from gearpipe import experiments as E
from gearpipe.config import load_model
(q,) = E.points("fig04", ["solver.t_end=0.002", "solver.t_keep=0.001"])
cfg, model, d = E.config_yaml(q), load_model(), Path(tempfile.mkdtemp())
from gearpipe import pipeline
for m in sorted(sys.modules, reverse=True):  # forget what the preparation imported
    if m.split(".")[0] == "gearpipe" and m not in ("gearpipe", "gearpipe.pipeline",
                                                    "gearpipe.atomic"):
        parent, _, child = m.rpartition(".")
        if hasattr(sys.modules.get(parent), child):
            delattr(sys.modules[parent], child)
        del sys.modules[m]
name = sys.argv[1]
if name == "table1_files":
    pipeline.table1_files(model, d / "t.md", d / "t.csv")
elif name == "figure_job":
    pipeline.figure_job(["fig01_physical_model"], {}, model, [[d / "f.png"]])
elif name == "simulate_point":
    pipeline.simulate_point(cfg, d / "run.nc")
    pipeline.spectrum_file(d / "run.nc", {"window": "hann", "detrend": True}, d / "s.nc")
after = {m for m in sys.modules if m.split(".")[0] == "gearpipe"}
print(json.dumps(sorted(after | {"gearpipe.pipeline"})))
"""


@pytest.mark.parametrize(("func", "roots"), [
    ("table1_files", ["gearpipe.pipeline.table1_files"]),
    ("figure_job", ["gearpipe.pipeline.figure_job", "gearpipe.figures.fig01_physical_model"]),
    ("simulate_point", ["gearpipe.pipeline.simulate_point", "gearpipe.pipeline.spectrum_file"]),
])  # fmt: skip
def test_modules_a_function_imports_when_it_runs_are_derived(func: str, roots: list[str]) -> None:
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1", "PYTHONPATH": str(SRC)}
    r = subprocess.run([sys.executable, "-c", _PROBE, func], capture_output=True, text=True,
                       env=env, timeout=300)  # fmt: skip
    assert r.returncode == 0, r.stderr[-3000:]
    used = set(json.loads(r.stdout.strip().splitlines()[-1]))
    assert used, r.stdout
    assert used <= set(P.code_modules(*roots)), used - set(P.code_modules(*roots))


def _write(root: Path, files: dict[str, str]) -> Path:
    pkg = root / "gearpipe"
    for name, text in files.items():
        (pkg / name).parent.mkdir(parents=True, exist_ok=True)
        (pkg / name).write_text(textwrap.dedent(text))
    return pkg


def test_every_import_form_on_a_synthetic_package(tmp_path: Path) -> None:
    pkg = _write(tmp_path, {
        "__init__.py": "",
        "entry.py": """
            from typing import TYPE_CHECKING
            from .util import helper
            if TYPE_CHECKING:
                from . import typed
            def run():
                from . import lazy
                import gearpipe.absolute as a
                return _helper()
            def _helper():
                from . import helped
            def other():
                from . import unrelated
        """,
        "typed.py": "",
        "helped.py": "",
        "cycle.py": "def f():\n    from . import entry\n",
        "util.py": "import numpy\n",
        "lazy.py": "from .sub import leaf\n",
        "absolute.py": "from gearpipe.sub import deep as d\n",
        "unrelated.py": "",
        "sub/__init__.py": "from .. import util\n",
        "sub/leaf.py": "def f():\n    from ..sub.deep import x\n",
        "sub/deep.py": "x = 1\n",
        "unused.py": "",
    })  # fmt: skip
    mods = P.code_modules("gearpipe.entry.run", root=pkg)
    assert mods == ["gearpipe", "gearpipe.absolute", "gearpipe.entry", "gearpipe.helped",
                    "gearpipe.lazy", "gearpipe.sub", "gearpipe.sub.deep", "gearpipe.sub.leaf",
                    "gearpipe.typed", "gearpipe.util"]  # fmt: skip
    assert "gearpipe.unrelated" in P.code_modules("gearpipe.entry", root=pkg)
    # a function's module imported whole by another root counts whole
    assert "gearpipe.unrelated" in P.code_modules("gearpipe.entry.run", "gearpipe.cycle",
                                                  root=pkg)  # fmt: skip
    assert P.code_inputs("gearpipe.sub.deep", root=pkg) == sorted(
        str(pkg / f) for f in ("__init__.py", "sub/__init__.py", "sub/deep.py", "util.py"))
    with pytest.raises(ValueError, match="defines no 'missing'"):
        P.code_modules("gearpipe.entry.missing", root=pkg)
    with pytest.raises(ValueError, match="no module"):
        P.code_modules("gearpipe.nowhere.f", root=pkg)


@pytest.mark.workflow
def test_every_rule_takes_its_derived_code_inputs(tmp_path: Path) -> None:
    """In a dry run of every target, the package files among each job's inputs are exactly
    the derived code inputs of its rule's function (and figure module)."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    r = subprocess.run([sys.executable, "-m", "snakemake", "--snakefile",
                        str(SRC.parent / "Snakefile"), "--directory", str(tmp_path), "-n",
                        "figures", "gallery", "mesh", "mesh_map"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)  # fmt: skip
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    seen = set()
    for block in re.split(r"\n\s*\n", r.stdout):
        m = re.search(r"^\s*(?:local)?rule (\w+):", block, re.M)  # indented in group jobs
        if m is None:
            continue
        rule = re.sub(r"^(simulate|spectrum)_\w+_\d+_\d+$", r"\1", m.group(1))  # chunk rules
        rule = FIGURE_RULE.sub(r"\1", rule)  # figure jobs: figure_<label>
        if rule not in RULE_FUNCTIONS:
            continue
        inputs = re.search(r"^\s+input: (.*)$", block, re.M)
        assert inputs is not None, block
        code = sorted(f for f in inputs.group(1).split(", ") if f.startswith(str(PKG)))
        roots = [RULE_FUNCTIONS[rule]]
        if rule == "figure":  # and the modules of the job's figures, named by its outputs
            names = re.findall(r"results/figures/(\w+)\.png", block)
            assert names, block
            roots += [f"gearpipe.figures.{n}" for n in names]
        assert code == P.code_inputs(*roots), rule
        seen.add(rule)
    assert seen == set(RULE_FUNCTIONS)
