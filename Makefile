# dvpp — set-up, demo, tests and benchmarks on a machine with only python3.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: demo test bench perf-doc bench-peers install clean studies studies-fresh studies-report

# (Re)create the virtual environment when it is missing or pyproject.toml changed.
$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(PY) -m dvpp simulate boats/ultime32.yaml --scenario scenarios/heave_dirac.yaml --out demo-output

# The demo run first fills the numba cache (~/.cache/dvpp/numba/<hash>) in one process: on a fresh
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

# The "Current figures" table of docs/performance.md, from that bench/results.json.
perf-doc: bench
	$(PY) docs/tools/performance_figures.py --results bench/results.json --doc docs/performance.md

# YD-41 side by side with python-vpp 1.0.0 (issue 19 item 7): python-vpp in its own virtual
# environment bench/peers/.venv (never dvpp's), dvpp on boats/yd41.yaml in dvpp's, merged into
# bench/peers_results.json. PEERS_DVPP_POINTS=N limits dvpp to the first N grid points (default
# all: about 1 s per point with run_peers.py's default rule heel_limited), 0 skips the dvpp side.
PEERS_VENV := bench/peers/.venv
PEERS_DVPP_POINTS ?= all
# PEERS_RULE=polar runs the dvpp side through dvpp.polar.compute (course angles, rule fastest)
PEERS_RULE ?= heel_limited
bench-peers: $(STAMP)
	test -x $(PEERS_VENV)/bin/python || $(PYTHON) -m venv $(PEERS_VENV)
	$(PEERS_VENV)/bin/python -m pip install --quiet python-vpp==1.0.0
	$(PEERS_VENV)/bin/python bench/peers/run_peers.py python-vpp --out bench/peers/python_vpp.json
	@if [ "$(PEERS_DVPP_POINTS)" = "0" ]; then \
	  $(PY) bench/peers/run_peers.py merge bench/peers/python_vpp.json --out bench/peers_results.json; \
	else \
	  $(PY) bench/peers/run_peers.py dvpp --out bench/peers/dvpp.json --rule $(PEERS_RULE) \
	    $$( [ "$(PEERS_DVPP_POINTS)" = "all" ] || echo --points $(PEERS_DVPP_POINTS) ) && \
	  $(PY) bench/peers/run_peers.py merge bench/peers/python_vpp.json bench/peers/dvpp.json \
	    --out bench/peers_results.json; \
	fi

clean:
	rm -rf demo-output out bench/results.json bench/peers_results.json bench/peers/*.json .pytest_cache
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
