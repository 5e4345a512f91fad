# Two commands: `make demo` and `make test` (the suite on two worker processes, then the browser test). Each creates .venv on first use.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: demo test lint bench clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

demo: $(STAMP)
	mkdir -p out
	$(VENV)/bin/hydrowalk run diagrams/demo.yaml --record out/demo.html --plot out/demo.png --metrics out/demo.json

# The real-browser test runs after the others, alone: it drives a live simulation and a software
# renderer in real time, which a second worker's simulation on two cores starves past its timeouts.
test: $(STAMP)
	$(VENV)/bin/pytest -q -n 2 --ignore=tests/test_live_browser.py
	$(VENV)/bin/pytest -q tests/test_live_browser.py

lint: $(STAMP)
	$(VENV)/bin/ruff check .

bench: $(STAMP)
	$(VENV)/bin/hydrowalk bench

clean:
	rm -rf out build *.egg-info
