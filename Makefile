# Two entry points for a fresh machine:  make figures  |  make test
# Both create .venv from environment.lock (hash-checked) when it is missing or stale.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: env figures test bench clean-results

env: $(STAMP)

$(STAMP): environment.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --require-hashes -r environment.lock
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

# The main job. Until the pipeline lands it is the base-case simulation.
figures: $(STAMP)
	$(PY) -m gearpipe.simulate output=results/runs/base/base.nc

test: $(STAMP)
	$(PY) -m pip check
	$(VENV)/bin/ruff check src tests benchmarks
	$(PY) -m pytest

bench: $(STAMP)
	$(PY) benchmarks/convergence.py
	$(PY) benchmarks/bench_simulate.py

clean-results:
	rm -rf results/runs results/hydra
