# Two entry points for a fresh machine:  make figures  |  make test
# Both create .venv from environment.lock (hash-checked) when it is missing or stale.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   ?= .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: env figures gallery test test-fast mutation mutation-summary bench clean-results

env: $(STAMP)

# uv (pinned and hashed in the lock itself) installs the hashed lock in seconds; where uv
# cannot be installed, pip installs the same lock (1-3 min).
$(STAMP): environment.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	sed -n '/^uv==/,/# via/p' environment.lock > $(VENV)/uv-requirement.txt
	if $(PY) -m pip install --quiet --require-hashes -r $(VENV)/uv-requirement.txt; then \
		$(VENV)/bin/uv pip install --quiet --python $(PY) --require-hashes -r environment.lock && \
		$(VENV)/bin/uv pip install --quiet --python $(PY) --no-deps -e . ; \
	else \
		echo "uv not available: installing with pip" >&2 && \
		$(PY) -m pip install --quiet --require-hashes -r environment.lock && \
		$(PY) -m pip install --quiet --no-deps -e . ; \
	fi
	touch $@

# The commands below run with PYTHONDONTWRITEBYTECODE unset (it is set on this machine):
# the first process to import a module of the venv or of src/ writes its bytecode there, the
# others load it (otherwise every job recompiled matplotlib, xarray and the rest as it
# imported them: 2.9 s of imports a job instead of 0.9 s). uv installs no bytecode, and
# compiling all of it at install took 13 s, mostly of modules no job imports (D18).
RUN := env -u PYTHONDONTWRITEBYTECODE

# The main job: every figure, table and the validation report (Snakefile).
JOBS ?= 2
figures: $(STAMP)
	$(RUN) $(VENV)/bin/snakemake -j$(JOBS) figures

gallery: $(STAMP)
	$(RUN) $(VENV)/bin/snakemake -j$(JOBS) gallery

# pytest-xdist workers: TEST_JOBS=2 runs whole files on two workers (tests/conftest.py
# warms numba first; full suite 5 min on a fresh clone of the 2-core machine, 2026-12-15); TEST_JOBS=0
# runs the suite in the pytest process itself
TEST_JOBS ?= 2
test: $(STAMP)
	$(PY) -m pip check
	$(VENV)/bin/ruff check src tests benchmarks workflow/scripts
	$(RUN) $(PY) -m pytest -n $(TEST_JOBS)
	$(RUN) $(VENV)/bin/snakemake -n figures --quiet rules

# Between edits: ruff and the suite without the slow and the Snakemake tests (about a
# minute on 2 cores; `make test` stays the whole suite).
test-fast: $(STAMP)
	$(VENV)/bin/ruff check src tests benchmarks workflow/scripts
	$(RUN) $(PY) -m pytest -q -n $(TEST_JOBS) -m "not slow and not workflow"

# Mutation testing (mutmut 2.5.1), one module at a time with its own tests, in a scratch
# copy of the tree: make mutation MODULES="spectra atomic" MUTATION_JOBS=2
# Scores: results/mutation/<module>.json; make mutation-summary prints them.
MODULES ?=
MUTATION_JOBS ?= 1
mutation: $(STAMP)
	$(PY) benchmarks/mutation.py -j$(MUTATION_JOBS) $(MODULES)

mutation-summary:
	$(PY) benchmarks/mutation.py --summary

bench: $(STAMP)
	$(PY) benchmarks/convergence.py
	$(PY) benchmarks/bench_simulate.py

clean-results:
	rm -rf results/runs results/spectra results/waterfall results/figures results/tables \
		results/logs results/benchmarks results/report.* results/hydra results/.numba_cache \
		results/mutation
