"""``python -m gearpipe [overrides]`` runs :mod:`gearpipe.simulate` (``-m`` for multirun)."""

from .simulate import main

main()
