""""Beyond the paper": the report of the analyses the paper does not make, from a registry.

The registry (``conf/validation/beyond.yaml``) lists one :class:`Section` per analysis: its
title, the result files it reads (``data``), the ``findings`` function that turns them into
Markdown lines (every number computed from the files) and its figures with captions.
:func:`build` writes ``results/beyond.md`` and a self-contained ``results/beyond.html``
(figures embedded, :func:`gearpipe.report.html_from_markdown`); the paper's report
(``results/report.md``) only points to it (:func:`pointer`), so ``snakemake figures``
stays the paper's job (docs/decisions.md).
"""

from __future__ import annotations

import datetime as _dt
import importlib
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from . import __version__
from .atomic import write_text
from .config import CONF_DIR

REGISTRY = CONF_DIR / "validation" / "beyond.yaml"
TITLE = "Beyond the paper"


class RegistryError(ValueError):
    """The registry is off its format: one line naming the file, the section and the key."""


@dataclass(frozen=True)
class Figure:
    """One figure of a section: its PNG (the PDF beside it) and caption."""

    path: str
    caption: str

    @property
    def stem(self) -> str:
        return Path(self.path).stem


@dataclass(frozen=True)
class Section:
    """One analysis beyond the paper: what it reads, how its findings are computed."""

    name: str
    title: str
    findings: str  # "package.module.function", called with the data paths in order
    data: tuple[str, ...]
    figures: tuple[Figure, ...] = ()
    target: str = ""

    @property
    def inputs(self) -> list[str]:
        """Every file the section needs (data, then figures): the rule's inputs."""
        return [*self.data, *(f.path for f in self.figures)]

    def function(self) -> Callable[..., list[str]]:
        """The findings function, imported by name."""
        module, _, name = self.findings.rpartition(".")
        return getattr(importlib.import_module(module), name)


_KEYS = {"name": str, "title": str, "findings": str, "data": list, "figures": list,
         "target": str}  # fmt: skip
_REQUIRED = ("name", "title", "findings", "data")


def load(path: str | os.PathLike = REGISTRY) -> list[Section]:
    """The sections of a registry file, in order; :class:`RegistryError` if off format."""
    doc = yaml.safe_load(Path(path).read_text()) or {}
    out: list[Section] = []
    for i, s in enumerate(doc.get("sections") or []):
        where = f"{path}: section {s.get('name', i) if isinstance(s, dict) else i}"
        if not isinstance(s, dict):
            raise RegistryError(f"{where}: not a mapping")
        for key in _REQUIRED:
            if key not in s:
                raise RegistryError(f"{where}: missing key {key!r}")
        for key, value in s.items():
            if key not in _KEYS:
                raise RegistryError(f"{where}: unknown key {key!r} (one of {sorted(_KEYS)})")
            if not isinstance(value, _KEYS[key]):
                raise RegistryError(f"{where}: {key} must be a {_KEYS[key].__name__}")
        if not str(s["findings"]).startswith("gearpipe.") or "." not in s["findings"][9:]:
            raise RegistryError(f"{where}: findings must name gearpipe.<module>.<function>")
        figs = []
        for f in s.get("figures") or []:
            if not isinstance(f, dict) or set(f) != {"path", "caption"}:
                raise RegistryError(f"{where}: each figure needs exactly path and caption")
            figs.append(Figure(str(f["path"]), " ".join(str(f["caption"]).split())))
        out.append(Section(str(s["name"]), str(s["title"]), str(s["findings"]),
                           tuple(str(d) for d in s["data"]), tuple(figs),
                           " ".join(str(s.get("target", "")).split())))  # fmt: skip
    names = [s.name for s in out]
    if len(set(names)) != len(names):
        raise RegistryError(f"{path}: a section name appears twice: {names}")
    return out


def pointer(sections: Sequence[Section], html: str = "beyond.html") -> list[str]:
    """The short "Beyond the paper" section of the paper's report: where and what."""
    if not sections:
        return []
    return [f"## {TITLE}", "",
            f"The analyses the paper does not make are a separate report, [{html}]({html}) "
            f"(and its Markdown beside it), built by `snakemake -j2 dynamics` so that "
            f"`snakemake -j2 figures` stays the paper's job. It holds, each with its figures "
            f"and findings computed from the data:", "",
            *(f"- {s.title}" for s in sections), ""]  # fmt: skip


def markdown(sections: Sequence[Section], md_dir: Path) -> str:
    """The "Beyond the paper" report as Markdown (figures relative to ``md_dir``)."""
    now = _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")
    lines = [f"# {TITLE}", "",
             f"Generated {now} by gearpipe {__version__}: the analyses beyond Zhou et al. "
             f"(2015), one section each (registry `conf/validation/beyond.yaml`). Every number "
             f"is computed from the result files named in each section.", "",
             *(f"- [{s.title}](#{s.name})" for s in sections), ""]  # fmt: skip
    for s in sections:
        lines += [f'<a id="{s.name}"></a>', "", f"## {s.title}", ""]
        made = f"Made by {s.target}; " if s.target else ""
        lines += [f"*{made}data: " + ", ".join(f"`{d}`" for d in s.data) + ".*", ""]
        lines += list(s.function()(*s.data))
        for f in s.figures:
            rel = Path(os.path.relpath(Path(f.path).resolve(), md_dir)).as_posix()
            lines += [f"**{f.stem}.** {f.caption}", "", f"![{f.stem}]({rel})", ""]
    return "\n".join(lines) + "\n"


def build(registry: str | os.PathLike, markdown_path: str | os.PathLike,
          html_path: str | os.PathLike) -> None:  # fmt: skip
    """Write results/beyond.md and the self-contained results/beyond.html (both atomic)."""
    from .report import html_from_markdown

    sections = load(registry)
    md_path = Path(markdown_path)
    md_dir = md_path.parent.resolve()
    md = markdown(sections, md_dir)
    figs: dict[str, Any] = {f.stem: Path(f.path) for s in sections for f in s.figures}
    write_text(md_path, md)
    write_text(Path(html_path), html_from_markdown(md, figs, md_dir, title=TITLE))


def figures(registry: str | os.PathLike = REGISTRY) -> list[Figure]:
    """Every figure of the registry's sections (the gallery's beyond-the-paper previews)."""
    return [f for s in load(registry) for f in s.figures]
