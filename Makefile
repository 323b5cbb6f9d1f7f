# dvpp — set-up, demo, tests and benchmarks on a machine with only python3.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: demo test bench install clean studies studies-fresh studies-report

# (Re)create the virtual environment when it is missing or pyproject.toml changed.
$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(PY) -m dvpp simulate boats/ultime32.yaml --scenario scenarios/heave_dirac.yaml --out demo-output

# The demo run first fills the numba cache (src/**/__pycache__) in one process: on a fresh
# clone both test workers would otherwise compile every kernel at the same time.
# The browser tests (tests/viewer) drive Debian's chromium: installed here through apt when it
# is missing and we are root; otherwise they skip with a one-line reason.
test: $(STAMP)
	@command -v chromium > /dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get > /dev/null \
	  && (apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium) \
	  > /dev/null 2>&1; } || echo "chromium could not be installed: the browser tests will skip"
	$(VENV)/bin/ruff check src tests bench boats docs
	$(VENV)/bin/lint-imports
	@tmp=$$(mktemp -d) && $(PY) -m dvpp simulate boats/ultime32.yaml \
	  --scenario scenarios/heave_dirac.yaml --out $$tmp/warm-up > /dev/null; \
	  status=$$?; rm -rf $$tmp; test $$status -eq 0
	$(PY) -m pytest -q -n 2

bench: $(STAMP)
	$(PY) bench/run_bench.py --out bench/results.json

clean:
	rm -rf demo-output out bench/results.json .pytest_cache
	find . -name __pycache__ -prune -exec rm -rf {} +

# Thesis Part III stability studies (studies/*.yaml, Fig. 29-37) into studies-output/<name>/;
# an existing output is resumed; studies-fresh re-runs everything (after a physics change);
# studies-report prints the tables that docs/stability-report.md quotes.
studies: $(STAMP)
	$(PY) studies/run_all.py --workers 2 --out studies-output

studies-fresh: $(STAMP)
	$(PY) studies/run_all.py --workers 2 --out studies-output --fresh

studies-report: $(STAMP)
	$(PY) studies/report_tables.py --out studies-output > studies-output/report_tables.md
	@echo "wrote studies-output/report_tables.md"
