"""gearpipe: nonlinear vibration of a spur gear-rotor-bearing system (Zhou et al., 2015)."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("gearpipe")
except PackageNotFoundError:  # pragma: no cover - source tree without an install
    __version__ = "0+unknown"

REFERENCE = (
    "Zhou, Ren, Song, Wen (2015), Int. J. Rotating Machinery, 371408, doi:10.1155/2015/371408"
)
