# dvpp — set-up, demo, tests and benchmarks on a machine with only python3.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

.PHONY: demo test bench perf-doc bench-peers install clean studies studies-fresh studies-report tables avl-tables

# (Re)create the virtual environment when it is missing or pyproject.toml changed.
$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $(STAMP)

# The replay and play pages inline plotly.js. The plotly package ships the full bundle (4.8 MB,
# about 1.2 s to evaluate in a browser); the pages need only scatter, scatter3d and mesh3d,
# all in the gl3d partial bundle (1.75 MB), fetched here from the npm registry at the
# version of the plotly package's bundle (plotly.offline.get_plotlyjs_version(); a test checks
# the pin), its sha512 checked against the pinned one. Not in git (.gitignore): without npm the
# pages inline the full bundle (dvpp view says which); a checksum mismatch stops make.
PLOTLY_JS_VERSION := 4.1.1
PLOTLY_JS_SHA512 := HNdhOi/mVr29u6BbzJvz1kAjEzCxwfaZNLipjNCxg33JE3RmRHhPDUd0LCuQMDcRR5LLFFfaSMMdtOWl0bERZA==
PLOTLY_TGZ := build/npm/plotly.js-gl3d-dist-min-$(PLOTLY_JS_VERSION).tgz
PLOTLY_GL3D := src/dvpp/viz/static/vendor/plotly-gl3d-$(PLOTLY_JS_VERSION).min.js

$(PLOTLY_GL3D):
	@mkdir -p build/npm $(@D)
	@if ! command -v npm > /dev/null 2>&1; then \
	  echo "npm not found: the viewer pages will inline the plotly package's full plotly.js"; \
	elif ! (cd build/npm && npm pack --silent plotly.js-gl3d-dist-min@$(PLOTLY_JS_VERSION) > /dev/null); then \
	  echo "npm pack failed: the viewer pages will inline the plotly package's full plotly.js"; \
	else \
	  sum=$$($(PYTHON) -c "import base64, hashlib, sys; \
	    print(base64.b64encode(hashlib.sha512(open(sys.argv[1], 'rb').read()).digest()).decode())" \
	    $(PLOTLY_TGZ)) && \
	  if [ "$$sum" != "$(PLOTLY_JS_SHA512)" ]; then \
	    echo "$(PLOTLY_TGZ): sha512 $$sum, not the pinned one" >&2; exit 1; fi && \
	  tar -xzf $(PLOTLY_TGZ) -O package/plotly-gl3d.min.js > $@.part && mv $@.part $@ && \
	  echo "fetched $@ (plotly.js-gl3d-dist-min $(PLOTLY_JS_VERSION), sha512 checked)"; \
	fi

install: $(STAMP) $(PLOTLY_GL3D)

demo: $(STAMP)
	$(PY) -m dvpp simulate boats/ultime32.yaml --scenario scenarios/demo.yaml --out demo-output

# One run (the thesis's fixed-control heave test, scenarios/heave_dirac.yaml) first fills the numba
# cache (~/.cache/dvpp/numba/<hash>) in one process: on a fresh clone both test workers would
# otherwise compile every kernel at the same time.
# The browser tests (tests/viewer) drive Debian's chromium: installed here through apt when it
# is missing and we are root; otherwise they skip with a one-line reason.
test: $(STAMP) $(PLOTLY_GL3D)
	@command -v chromium > /dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get > /dev/null \
	  && (apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium) \
	  > /dev/null 2>&1; } || echo "chromium could not be installed: the browser tests will skip"
	$(VENV)/bin/ruff check src tests bench boats docs
	$(VENV)/bin/lint-imports
	@tmp=$$(mktemp -d) && $(PY) -m dvpp simulate boats/ultime32.yaml \
	  --scenario scenarios/heave_dirac.yaml --out $$tmp/warm-up > /dev/null; \
	  status=$$?; rm -rf $$tmp; test $$status -eq 0
	$(PY) -m pytest -q -n 2

bench: $(STAMP) $(PLOTLY_GL3D)
	$(PY) bench/run_bench.py --out bench/results.json

# Response-surface tables of the example boats, rebuilt from their data (docs/surfaces.md):
# boats/yd41_delft.yaml's canoe body from the Delft series tank data; boats/ultime32_tables.yaml's
# appendages from AVL (avl-tables).
tables: $(STAMP) avl-tables
	$(PY) boats/tools/yd41_delft.py

# AVL (optvl) tables of ultime32's L-foils, T-rudders and board into boats/tables/ultime32/ (not in
# git), for boats/ultime32_tables.yaml; cached by geometry (~/.cache/dvpp/avl, DVPP_AVL_CACHE):
# an unchanged appendage is copied from the cache, never recomputed.
AVL_WORKERS ?= 2
avl-tables: $(STAMP)
	$(PY) -m dvpp surfaces avl boats/ultime32.yaml --out boats/tables/ultime32 --workers $(AVL_WORKERS)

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
	rm -rf demo-output out build/npm bench/results.json bench/peers_results.json bench/peers/*.json .pytest_cache boats/tables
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
