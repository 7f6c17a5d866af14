"""YAML text of a list of configurations, joined and split without a YAML round trip.

A waterfall keeps its runs' resolved configurations as one YAML document, the list of
them in the order of its axis. Loading and dumping 1001 configurations again took about
2 s of a fine sweep's final job (8.0 s, now 6.1 s); these functions build that text from
the configurations' own YAML and split it back, so that only a reader loads it.
"""

from __future__ import annotations

import re


def yaml_item(doc: str) -> str:
    """The YAML mapping document ``doc`` (as :func:`gearpipe.config.to_yaml` writes it)
    as an item of a block list: ``"- "`` before its first line, two spaces before the
    others. The joined items of several documents are the document of the list of their
    mappings, the text ``yaml.dump`` gives for it (tests/test_experiments.py), built
    without loading and dumping each again. A document with markers (``---``, ``...``, a
    directive) cannot be indented so and raises ValueError."""
    lines = doc.splitlines(keepends=True)
    if not lines or any(ln.startswith(("---", "...", "%")) for ln in lines):
        raise ValueError(f"not a single YAML mapping document: {doc[:60]!r}")
    text = "- " + lines[0] + "".join("  " + ln for ln in lines[1:])
    return text if text.endswith("\n") else text + "\n"


def yaml_items(text: str) -> list[str]:
    """The items of a block list document made of :func:`yaml_item` texts, each as
    :func:`yaml_item` gave it (every line of an item after its first is indented)."""
    if not text.startswith("- "):
        raise ValueError(f"not a block list of yaml_item texts: {text[:60]!r}")
    return re.split(r"(?m)^(?=- )", text)[1:]
