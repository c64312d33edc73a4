# Set-up and entry points. The README's two commands are `make figures` and `make test`;
# both install what they need (Debian packages as root, the Python environment, the
# engine) and are idempotent.
SHELL  := /bin/bash
VENV   := .venv
CORES  ?= $(shell nproc)
SNAKE  := $(VENV)/bin/snakemake
# the set-up steps of a command (the venv, the engine, the rendering libraries) run side by side, the
# venv's downloads while the engine compiles (the commands themselves one after another); their
# apt-get calls take turns on one lock
SETUP  := @$(MAKE) --no-print-directory -j3
APT    := flock $${TMPDIR:-/tmp}/bed-impact-dem-apt.lock env DEBIAN_FRONTEND=noninteractive apt-get

# Debian libraries VTK (PyVista) renders with off screen: EGL through Mesa's software rasterizer
RENDER_PKGS := libegl1 libegl-mesa0 libgbm1 libgl1 libgl1-mesa-dri libx11-6 libx11-xcb1 libxrender1

.PHONY: figures studies mechanisms history test check lint engine venv render-libs report bench clean

# every figure and table of the thesis's own study (minutes), then the HTML report
figures:
	$(SETUP) venv engine render-libs
	$(VENV)/bin/python tools/run.py all --cores $(CORES)
	$(SNAKE) --cores $(CORES) --report results/report.html

# the two large studies, the gap ledger and the fouling study (says how long before it starts)
studies:
	$(SETUP) venv engine render-libs
	$(VENV)/bin/python tools/run.py studies --cores $(CORES)
	$(SNAKE) studies --cores $(CORES) --report results/report_studies.html

# the mechanism study of the fouling study's powdery bed (says how long before it starts)
mechanisms:
	$(SETUP) venv engine render-libs
	$(VENV)/bin/python tools/run.py mechanisms --cores $(CORES)

# the bed-history study: fouling beds whose contacts have already yielded (says how long before it starts)
history:
	$(SETUP) venv engine render-libs
	$(VENV)/bin/python tools/run.py history --cores $(CORES)

# the suite on every core, one test file per worker, the longest files first (tests/conftest.py
# LONGEST_FIRST), after lint and the formatters' check; an engine not yet built builds while
# `make check` runs (lint, formatters, the tests that need neither the engine nor a whole workflow),
# and the rest of the suite follows
PYTEST := $(VENV)/bin/pytest -n $(CORES) --dist loadfile --no-loadscope-reorder
test:
	@if bash custom_contact/build_engine.sh --cached; then \
	  $(MAKE) --no-print-directory venv engine lint && $(PYTEST) tests; \
	else \
	  $(MAKE) --no-print-directory -j3 engine check && $(PYTEST) -m "engine or workflow" tests; \
	fi

lint: venv
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/snakefmt --check Snakefile rules

# the inner loop of a change (CONTRIBUTING.md): lint (ruff for Python, snakefmt for the Snakefile and
# rules/; settings in pyproject.toml), the formatters' check and the tests that need neither the
# engine nor a whole workflow, on every core
check: lint
	$(VENV)/bin/pytest -q -n $(CORES) -m "not engine and not workflow" tests

engine:
	bash custom_contact/build_engine.sh

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt pyproject.toml
	@python3 -c 'import venv, ensurepip' 2>/dev/null || { \
	  if [ "$$(id -u)" = 0 ]; then $(APT) update -qq && $(APT) install -y -qq python3-venv; \
	  else echo "missing Debian package python3-venv (sudo apt-get install python3-venv)"; exit 1; fi; }
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install -q -r requirements.txt
	$(VENV)/bin/pip install -q --no-deps -e .
	touch $@

render-libs:
	@missing=$$(for p in $(RENDER_PKGS); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then $(APT) update -qq && $(APT) install -y -qq --no-install-recommends $$missing; \
	  else echo "missing Debian packages for off-screen rendering: $$missing (sudo apt-get install $$missing)"; exit 1; fi; fi

report:
	$(SETUP) venv engine render-libs
	$(SNAKE) --cores $(CORES) --report results/report.html

bench:
	$(SETUP) venv engine
	bash bench/run_all.sh

clean:
	find results -mindepth 1 -maxdepth 1 ! -name README.md -exec rm -rf {} +
	rm -rf logs .snakemake
