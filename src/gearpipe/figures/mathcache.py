"""One mathtext layout cache per process, shared by every renderer.

matplotlib caches the layout of a mathtext string (``"$x_{b1}$ (m)"``, a tick label
``"$\\mathdefault{0.5}$"``) per parser object: ``MathTextParser._parse_cached`` is an
``lru_cache`` with ``self`` in its key, and each renderer makes its own parser. A figure
saved as PNG and PDF with tight bounding boxes is drawn by five renderers (the draw that
fixes the layout at the figure's dpi, then a measuring and a drawing pass per file), so
pyparsing parsed every label once per renderer: Figure 4 parsed 86 strings 429 times,
about 40 % of its drawing time. A layout depends only on the parser's output type and the
arguments of ``_parse_cached`` (string, dpi, font properties, antialiasing, glyph-loading
flags), and the cache here keys on exactly those: each label is parsed once per (dpi,
font), and the images are the same bytes (``tests/test_figure_speed.py``).

:func:`install` replaces the method only where matplotlib's has the signature this was
written for; otherwise matplotlib's own cache stays (slower, the same images).
"""

from __future__ import annotations

import functools
import inspect
from typing import Any

from matplotlib.mathtext import MathTextParser

#: matplotlib's own method, as installed at import (its lru_cache wrapper)
ORIGINAL = MathTextParser._parse_cached
_PARSE = getattr(ORIGINAL, "__wrapped__", None)  # the uncached layout
_SIGNATURE = ["self", "s", "dpi", "prop", "antialiased", "load_glyph_flags"]
#: MathTextParser's constructor argument for each of its output types
_OUTPUT = {"vector": "path", "raster": "agg"}
#: distinct (output, string, dpi, font) layouts kept (a figure needs a few hundred)
SIZE = 4096


@functools.lru_cache(maxsize=SIZE)
def _layout(output_type: str, s: str, dpi: float, prop: Any, antialiased: bool,
            load_glyph_flags: Any) -> Any:  # fmt: skip
    assert _PARSE is not None
    return _PARSE(MathTextParser(_OUTPUT[output_type]), s, dpi, prop, antialiased,
                  load_glyph_flags)  # fmt: skip


def _parse_cached(self: MathTextParser, s: str, dpi: float, prop: Any, antialiased: bool,
                  load_glyph_flags: Any) -> Any:  # fmt: skip
    return _layout(self._output_type, s, dpi, prop, antialiased, load_glyph_flags)


def supported() -> bool:
    """Whether matplotlib's ``_parse_cached`` is the cached method this module replaces."""
    return (_PARSE is not None
            and list(inspect.signature(_PARSE).parameters) == _SIGNATURE
            and all(MathTextParser(o)._output_type == t for t, o in _OUTPUT.items()))


def install() -> bool:
    """Share one layout cache between all mathtext parsers; whether it was installed."""
    if not supported():
        return False
    MathTextParser._parse_cached = _parse_cached  # type: ignore[method-assign]
    return True

