# pipeCfdDem: the only entry points.  `make run` and `make test` do all set-up.
SHELL := /bin/bash
VENV  := .venv
PY    := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: deps build test run bench reference clean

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

test: build
	@$(PY) -m pytest -ra $(PYTEST_ARGS)

run: build
	@$(VENV)/bin/run-case run --preset quick $(RUN_ARGS)

# Regenerate the CI's reference data (tests/reference/): deliberate, review the diff
reference: build
	@$(PY) tests/make_reference.py

# Stock DPMFoam against denseParticleFoamLoth on the same pre-filled pipe:
# bench/latest.json (issue 8; about 10 minutes)
bench: build
	@$(PY) -m pycase.bench

clean:
	rm -rf openfoam/platforms openfoam/src/*/Make/linux64* openfoam/src/*/lnInclude runs
