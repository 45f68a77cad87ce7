# pipeCfdDem: the only entry points.  `make run` and `make test` do all set-up.
SHELL := /bin/bash
VENV  := .venv
PY    := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: deps build test run bench reference docs clean

deps: $(STAMP)
	@bash openfoam/deps.sh

# The venv is rebuilt when the package's dependencies change.
$(STAMP): pyproject.toml
	@bash openfoam/deps.sh
	@test -x $(PY) || python3 -m venv $(VENV)
	@$(PY) -m pip install -q --upgrade pip
	@$(PY) -m pip install -q -e '.[test]'
	@touch $@

build: deps
	@bash openfoam/Allwmake

# Two pytest workers, one test module each at a time (--dist loadfile: a
# module's fixture runs are made once): the smoke runs of
# test_smoke_run.py and of test_parallel_and_interrupted_runs.py then share
# the two cores.  TEST_WORKERS=0 runs in one process.
TEST_WORKERS ?= 2
test: build
	@$(PY) -m pytest -ra -n $(TEST_WORKERS) --dist loadfile $(PYTEST_ARGS)

run: build
	@$(VENV)/bin/run-case run --preset quick $(RUN_ARGS)

# Regenerate the CI's reference data (tests/reference/): deliberate, review the diff
reference: build
	@$(PY) tools/make_reference.py

# Stock DPMFoam against denseParticleFoamLoth on the same pre-filled pipe:
# bench/latest.json (issue 8; about 10-15 minutes)
bench: build
	@$(PY) -m pycase.bench

# The documentation site (docs/, mkdocs.yml) into build/site; strict: a
# broken link or anchor fails (the test suite builds it the same way)
docs: $(STAMP)
	@$(VENV)/bin/mkdocs build --strict --quiet

clean:
	rm -rf build openfoam/platforms openfoam/src/*/Make/linux64* openfoam/src/*/lnInclude runs
