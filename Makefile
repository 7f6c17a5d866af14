# Two entry points for a fresh machine:  make figures  |  make test
# Both create .venv from environment.lock (hash-checked) when it is missing or stale.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: env figures gallery test bench clean-results

env: $(STAMP)

$(STAMP): environment.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --require-hashes -r environment.lock
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

# The main job: every figure, table and the validation report (Snakefile).
JOBS ?= 2
figures: $(STAMP)
	$(VENV)/bin/snakemake -j$(JOBS) figures

gallery: $(STAMP)
	$(VENV)/bin/snakemake -j$(JOBS) gallery

test: $(STAMP)
	$(PY) -m pip check
	$(VENV)/bin/ruff check src tests benchmarks workflow/scripts
	$(PY) -m pytest
	$(VENV)/bin/snakemake -n figures --quiet rules

bench: $(STAMP)
	$(PY) benchmarks/convergence.py
	$(PY) benchmarks/bench_simulate.py

clean-results:
	rm -rf results/runs results/spectra results/waterfall results/figures results/tables \
		results/logs results/benchmarks results/report.* results/hydra results/.numba_cache
