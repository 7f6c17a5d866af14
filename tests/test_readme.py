"""The README's examples run, so that they stay true.

Convention: an example is an indented code block of README.md (four or more spaces after a
blank line, as Markdown renders code). Each of its lines is classified by its first word:

- ``python -m gearpipe...`` / ``.venv/bin/python -m gearpipe...``: run (with this venv's
  Python) in a scratch directory with the short-run overrides SHORT appended, so each takes
  a second; the README's outputs (``output=run.nc``) stay inside the scratch directory.
- ``$ python -m gearpipe...`` followed by output lines: a transcript; run with
  TRANSCRIPT_WINDOW appended (long enough for the divergence example's 0.028 s) and the
  exit status (2) and stderr compared with the README's lines exactly.
- ``snakemake ...``: dry-run (``-n``; ``--directory`` moved to a scratch directory): it
  must plan without error. Running them is the pipeline's own job (the tiny end-to-end run
  is in test_workflow.py).
- ``import ...`` / Python statements: run as one script in the scratch directory after the
  shell examples (so ``run.nc`` exists), with matplotlib's Agg backend; a waterfall file at
  the README's path is made from two short runs.
- Anything else must be listed in SKIPPED with the reason (diagrams, file layouts, ``make``
  targets); an unclassified example fails ``test_every_example_is_classified``.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
SHORT = ["solver.t_end=0.002", "solver.t_keep=0.001"]
TRANSCRIPT_WINDOW = ["solver.t_end=0.04", "solver.t_keep=0.02"]

_NOT_CODE = "a diagram of the pipeline or the repository layout, not a command"
#: first words of README lines that are not run, and why
SKIPPED = {
    "make figures": "the whole pipeline (3-4 min, 199 jobs); its plan is dry-run by "
    "`snakemake -n figures` here and its tiny version runs in test_workflow.py",
    "make test": "the test suite itself (recursion)",
    "conf/experiment/*.yaml": _NOT_CODE,
    "->": _NOT_CODE,
    "table1": _NOT_CODE,
    "report": _NOT_CODE,
    "(gallery": _NOT_CODE,
    "Snakefile": _NOT_CODE,
}
_LAYOUT = re.compile(r"^[\w./-]+/?\s{2,}\S")  # "src/gearpipe/    ..." lines of the layout


def code_blocks(text: str) -> list[list[str]]:
    """Indented code blocks (lines with >= 4 leading spaces after a blank line)."""
    blocks: list[list[str]] = []
    prev_blank, current = True, None
    for line in text.splitlines():
        indented = line.startswith("    ") and line.strip()
        if indented and (current is not None or prev_blank):
            if current is None:
                current = []
                blocks.append(current)
            current.append(line.strip())
        elif line.strip():
            current = None
        prev_blank = not line.strip()
    return blocks


def _command(line: str) -> str:
    """The line without its trailing comment (outside quotes)."""
    return " ".join(shlex.split(line, comments=True)) if "#" in line else line


def classify() -> dict[str, list]:
    out: dict[str, list] = {"run": [], "transcript": [], "dry": [], "python": [],
                            "skipped": [], "unclassified": []}  # fmt: skip
    for block in code_blocks(README.read_text()):
        if block[0].startswith("$ "):
            i = 0
            while i < len(block):
                cmd, expected = block[i][2:], []
                i += 1
                while i < len(block) and not block[i].startswith("$ "):
                    expected.append(block[i])
                    i += 1
                out["transcript"].append((cmd, expected))
            continue
        if block[0].startswith(("import ", "from ")) or re.match(r"^[A-Za-z_]\w* = \w", block[0]):
            out["python"].append(block)
            continue
        for line in block:
            cmd = _command(line)
            words = cmd.split()
            if re.match(r"^(\.venv/bin/)?python -m gearpipe(\.simulate)?\b", cmd):
                out["run"].append(cmd)
            elif words[0] == "snakemake":
                out["dry"].append(cmd)
            elif any(line.startswith(k) for k in SKIPPED) or _LAYOUT.match(line) or (
                    out["skipped"] and out["skipped"][-1][1] == _NOT_CODE
                    and not words[0].startswith(("python", "snakemake"))):  # fmt: skip
                reason = next((r for k, r in SKIPPED.items() if line.startswith(k)),
                              _NOT_CODE)  # fmt: skip
                out["skipped"].append((line, reason))
            else:
                out["unclassified"].append(line)
    return out


EXAMPLES = classify()


def test_every_example_is_classified() -> None:
    assert not EXAMPLES["unclassified"], EXAMPLES["unclassified"]
    # the README's examples as of this test: simulate runs, error transcripts, dry runs
    assert len(EXAMPLES["run"]) >= 4 and len(EXAMPLES["transcript"]) >= 4
    assert len(EXAMPLES["dry"]) >= 4 and len(EXAMPLES["python"]) >= 2
    skipped = {line for line, _ in EXAMPLES["skipped"]}
    assert any(s.startswith("make figures") for s in skipped)


def _env() -> dict[str, str]:
    env = dict(os.environ, MPLBACKEND="Agg")
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env['PATH']}"
    return env


def _python_argv(cmd: str) -> list[str]:
    words = shlex.split(cmd)
    assert words[0] in ("python", ".venv/bin/python"), cmd
    return [sys.executable, *words[1:]]


@pytest.fixture(scope="module")
def scratch(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("readme")


@pytest.mark.slow
@pytest.mark.parametrize("cmd", EXAMPLES["run"])
def test_simulate_example_runs(cmd: str, scratch: Path) -> None:
    r = subprocess.run([*_python_argv(cmd), *SHORT], cwd=scratch, env=_env(),
                       capture_output=True, text=True, timeout=300)  # fmt: skip
    assert r.returncode == 0, r.stderr[-2000:]
    for out in re.findall(r"\boutput=(\S+)", cmd):
        assert (scratch / out).stat().st_size > 1000, out
    if " -m model." in cmd or cmd.split()[3:4] == ["-m"]:  # a multirun: one run.nc per job
        n = len(re.search(r"-m \S+=(\S+)", cmd).group(1).split(","))  # type: ignore[union-attr]
        assert len(list((scratch / "results/hydra/multirun").glob("*/*/run.nc"))) >= n


@pytest.mark.slow
@pytest.mark.parametrize(("cmd", "expected"), EXAMPLES["transcript"],
                         ids=[c for c, _ in EXAMPLES["transcript"]])  # fmt: skip
def test_error_transcript_is_what_the_command_prints(cmd: str, expected: list[str],
                                                     tmp_path: Path) -> None:  # fmt: skip
    r = subprocess.run([*_python_argv(cmd), *TRANSCRIPT_WINDOW], cwd=tmp_path, env=_env(),
                       capture_output=True, text=True, timeout=300)  # fmt: skip
    assert r.returncode == 2, (r.returncode, r.stderr[-2000:])
    assert r.stderr.strip().splitlines() == expected
    assert not list(tmp_path.rglob("*.nc"))  # "and no file"


@pytest.mark.workflow
@pytest.mark.slow
@pytest.mark.parametrize("cmd", EXAMPLES["dry"])
def test_snakemake_example_plans(cmd: str, tmp_path: Path) -> None:
    words = shlex.split(cmd)
    if "--directory" in words:  # keep the dry run's .snakemake out of the README's place
        words[words.index("--directory") + 1] = str(tmp_path / "wd")
        (tmp_path / "wd").mkdir()
    if "--configfile" in words:
        i = words.index("--configfile") + 1
        words[i] = str(ROOT / words[i])
    argv = [str(Path(sys.executable).parent / "snakemake"), *words[1:], "-n", "--quiet", "rules",
            "--snakefile", str(ROOT / "Snakefile")]
    if "--directory" not in cmd:
        argv += ["--directory", str(ROOT)]
    r = subprocess.run(argv, cwd=ROOT, env=_env(), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, (r.stdout[-1500:], r.stderr[-1500:])


def _waterfall(path: Path) -> None:
    from gearpipe import experiments as E
    from gearpipe import spectra
    from gearpipe.simulate import run

    pts = E.points("speed", ["model.n1=500,700", "solver.t_end=0.02", "solver.t_keep=0.01"])
    sps = [spectra.spectrum(run(E.config(q)), E.spectrum_settings()) for q in pts]
    path.parent.mkdir(parents=True, exist_ok=True)
    spectra.waterfall(sps, E.sweep_axis("speed")).to_netcdf(path, engine="netcdf4")


def _summary_chunk(path: Path) -> None:
    """A chunk file of the fine sweep (summary storage) at the README's path: three short
    points at n1 = 400, 500, 600 r/min."""
    from gearpipe import batch
    from gearpipe import experiments as E

    pts = E.points("speed_fine", ["model.n1=400,500,600", "solver.t_end=0.06",
                                  "solver.t_keep=0.03"])  # fmt: skip
    path.parent.mkdir(parents=True, exist_ok=True)
    batch.simulate_summary_chunk([E.config_yaml(q) for q in pts], [q.id for q in pts], path,
                                 path.with_suffix(".spectra.nc"), E.spectrum_settings(), "n1")


#: README Python blocks that are wrong as written: first line -> (the error they must still
#: raise, the reason); they xfail only with that error and fail once they run
BROKEN: dict[str, tuple[str, str]] = {}  # first line of a block -> (its known error, why)


@pytest.mark.slow
@pytest.mark.parametrize("block", EXAMPLES["python"],
                         ids=[b[0][:40] for b in EXAMPLES["python"]])  # fmt: skip
def test_python_example_runs(block: list[str], tmp_path: Path) -> None:
    """Each block runs after the README's Python blocks before it (one session: the
    waterfall example uses the ``xr`` imported by the dataset example)."""
    session = EXAMPLES["python"][: EXAMPLES["python"].index(block) + 1]
    subprocess.run([sys.executable, "-m", "gearpipe.simulate", "output=run.nc", *SHORT],
                   cwd=tmp_path, env=_env(), check=True, capture_output=True)  # fmt: skip
    _waterfall(tmp_path / "results/waterfall/speed.nc")
    for chunk in {m for line in (x for b in session for x in b)
                  for m in re.findall(r"results/runs/speed_fine/\d+_\d+\.nc", line)}:
        _summary_chunk(tmp_path / chunk)
    script = tmp_path / "example.py"
    script.write_text("import matplotlib\nmatplotlib.use('Agg')\ndel matplotlib\n"
                      + "\n".join(line for b in session for line in b) + "\n")  # fmt: skip
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=_env(),
                       capture_output=True, text=True, timeout=300)  # fmt: skip
    if block[0] in BROKEN:
        error, reason = BROKEN[block[0]]
        assert r.returncode != 0, "the README example runs now: remove it from BROKEN"
        assert error in r.stderr, r.stderr[-2000:]
        pytest.xfail(reason)
    assert r.returncode == 0, r.stderr[-2000:]
