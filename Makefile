# `make book` and `make test` each set up .venv from environment.txt on a fresh clone.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: setup figures notebooks book render check-book determinism test lint bench clean

setup: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r environment.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

figures: $(STAMP)
	$(PY) -m repro figures

# Re-execute every chapter in place (after a change of src/repro) so that nbval
# compares against current outputs.
notebooks: figures
	$(PY) scripts/execute_notebooks.py

# -W: a Sphinx warning fails the build; -n: nitpicky references; --keep-going: list them all.
# execute.raise_on_error in book/_config.yml makes a notebook that raises fail it too.
book: figures
	$(MAKE) render

# The build alone, on the figures/ already there (.ci/run runs it beside `make test`).
render: $(STAMP)
	$(VENV)/bin/jupyter-book build book --all -W -n --keep-going

# Open every page in headless Chromium (Debian's package, installed when missing).
check-book: $(STAMP)
	test -x /usr/bin/chromium || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium)
	$(PY) scripts/check_book.py

# The outputs of the book build's execution equal the committed ones, images included.
determinism: $(STAMP)
	$(PY) scripts/compare_outputs.py

lint: $(STAMP)
	$(VENV)/bin/ruff check src tests scripts benchmarks book/_ext

# figures/ is committed: regenerating it on a clean checkout must change no byte.
# The docstrings' >>> examples run as doctests (src/repro, with pyproject's warnings as errors).
test: figures lint
	if git rev-parse --git-dir >/dev/null 2>&1; then git diff --stat --exit-code -- figures; fi
	$(PY) -m pytest tests
	$(PY) -m pytest --doctest-modules -p no:cacheprovider src/repro
	$(PY) -m pytest --nbval --nbval-current-env -p no:cacheprovider --ignore=book/_build book

bench: $(STAMP)
	cd benchmarks && ../$(PY) jump_speed.py && ../$(PY) atlas_speed.py && ../$(PY) design_speed.py && ../$(PY) outcome_maps.py

clean:
	rm -rf book/_build
