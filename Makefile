# Two entry points (see README): `make demo` and `make test` (lint, docs, the suite). Both create
# .venv when missing.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test test-fast lint docs format clean

$(STAMP): pyproject.toml setup.py tracker/navigation/_ekfc.c autopilot/_apc.c
	test -d $(VENV) || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[dev,docs]"
	touch $(STAMP)

# The package's bytecode, as a regular (wheel) install has it: an editable install gets none
# from pip, and under PYTHONDONTWRITEBYTECODE no import writes it, so every process (each test's
# subprocess, the bench's start-up) would compile every module it imports from source (~60 ms
# before a first step). compileall rewrites only what changed since.
BYTECODE := $(VENV)/.bytecode
SOURCES := $(shell find tracker autopilot aircraft -name '*.py' 2>/dev/null)
$(BYTECODE): $(STAMP) $(SOURCES)
	$(BIN)/python -m compileall -q tracker autopilot aircraft
	touch $(BYTECODE)

demo: $(STAMP) $(BYTECODE)
	$(BIN)/uavtrack-sim scenarios/low2010_auto.yaml --out runs/demo --force

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/lint-imports
	$(BIN)/python tools/check_sizes.py

# the documentation site, warnings as errors; the reference pages are generated from the code
docs: $(STAMP)
	$(BIN)/sphinx-build -W --keep-going -q -b html docs build/docs

test: lint docs $(BYTECODE)
	$(BIN)/python -m pytest -q -n auto --dist loadfile

# the unit tier alone (pure numerics, no JSBSim flight): under a minute
test-fast: $(STAMP) $(BYTECODE)
	$(BIN)/python -m pytest -q tests/unit

format: $(STAMP)
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

clean:
	rm -rf $(VENV) runs build *.egg-info tracker/navigation/*.so autopilot/*.so docs/reference/_generated
	find tracker autopilot aircraft -name __pycache__ -type d -prune -exec rm -rf {} +
