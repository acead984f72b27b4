# `make book` and `make test` each set up .venv from environment.txt on a fresh clone.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
# pytest's workers: one per core of this 2-core machine (pytest-xdist).
JOBS ?= 2
# Every file a figure depends on; figures/ is regenerated only when one of them changed.
SOURCES := $(shell find src data -type f \( -name '*.py' -o -name '*.csv' \) 2>/dev/null)
FIGURES_STAMP := .cache/figures.stamp

.PHONY: setup figures notebooks book render render-committed browser check-book pdf determinism test lint bench clean

setup: $(STAMP)

# uv (pinned in environment.txt) installs the same pinned releases as pip does, in
# seconds instead of a minute and a half; pip does it where uv cannot be had.
$(STAMP): environment.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	if $(PY) -m pip install --quiet --disable-pip-version-check "$$(grep '^uv==' environment.txt)"; then \
	  $(VENV)/bin/uv pip install --quiet --python $(PY) -r environment.txt && \
	  $(VENV)/bin/uv pip install --quiet --python $(PY) --no-deps --no-build-isolation -e .; \
	else \
	  $(PY) -m pip install --quiet --disable-pip-version-check -r environment.txt && \
	  $(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .; \
	fi
	touch $(STAMP)

# `python -m repro figures` when the package, its data or the environment changed
# since the last run (`make -B figures` forces it).
figures: $(FIGURES_STAMP)

$(FIGURES_STAMP): $(STAMP) $(SOURCES)
	$(PY) -m repro figures
	mkdir -p $(dir $@) && touch $@

# Re-execute every chapter in place (after a change of src/repro) so that nbval
# compares against current outputs.
notebooks: figures
	$(PY) scripts/execute_notebooks.py

# Execute the chapters whose code, or whose package, changed since their last
# execution (two at a time, into the build's execution cache), then render.
book: figures
	$(PY) scripts/execute_notebooks.py --cache
	$(MAKE) render

# -W: a Sphinx warning fails the build; -n: nitpicky references; --keep-going: list them all.
# The build reads the chapters' outputs from the execution cache (execute_notebooks:
# cache in book/_config.yml); a chapter missing from it is executed by the build.
render: $(STAMP)
	$(VENV)/bin/jupyter-book build book -W -n --keep-going

# CI: render the committed outputs, which nbval compares with a fresh execution in
# the same run (images included, book/conftest.py), instead of executing twice.
render-committed: $(STAMP)
	$(PY) scripts/execute_notebooks.py --committed
	$(MAKE) render

# Debian's Chromium, installed when missing, for check-book.
browser:
	test -x /usr/bin/chromium || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium)

# Open every page in headless Chromium.
check-book: $(STAMP) browser
	$(PY) scripts/check_book.py

# The whole book as one PDF (not in CI): after `make book` has filled the execution
# cache, the one-page HTML build printed by headless Chromium (scripts/book_pdf.py).
pdf: book browser
	$(VENV)/bin/jupyter-book build book --builder singlehtml
	$(PY) scripts/book_pdf.py

# After `make book`: the outputs of its executions equal the committed ones, images included.
determinism: $(STAMP)
	$(PY) scripts/compare_outputs.py

lint: $(STAMP)
	$(VENV)/bin/ruff check src tests scripts benchmarks book/_ext book/conftest.py

# figures/ is committed: regenerating it on a clean checkout must change no byte.
# The tests and the docstrings' >>> examples (doctests of src/repro) share one run on
# both workers, a file whole on one worker; nbval executes every chapter once and
# compares every output with the committed one, images included, each chapter whole on
# one worker, the costliest first (book/conftest.py).
test: figures lint
	if git rev-parse --git-dir >/dev/null 2>&1; then git diff --stat --exit-code -- figures; fi
	$(PY) -m pytest -n $(JOBS) --dist loadfile --durations=15 --doctest-modules tests src/repro
	$(PY) -m pytest -n $(JOBS) --dist loadfile --no-loadscope-reorder --durations=10 --nbval --nbval-current-env -p no:cacheprovider --ignore=book/_build book

bench: $(STAMP)
	cd benchmarks && ../$(PY) jump_speed.py && ../$(PY) atlas_speed.py && ../$(PY) design_speed.py && ../$(PY) outcome_maps.py

clean:
	rm -rf book/_build
