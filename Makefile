# Two-command quick start on a fresh Debian machine with Python 3.11:
#   make crawl   # set up .venv, run the default flat crawl: metrics table, plots, video
#   make test    # set up .venv, run the test suite (make test-fast: the fast tier)
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
OUT ?= out
DURATION ?= 40
export MPLBACKEND := Agg

.PHONY: setup system-deps crawl test test-fast models bench bench-readme check-wheel clean

$(BIN)/caterpillar-mj: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	@touch $@

setup: $(BIN)/caterpillar-mj

# Debian packages for headless software rendering (EGL through Mesa llvmpipe) and video (ffmpeg).
# Installed only when missing; needs root or sudo.
system-deps:
	@bash scripts/install_system_deps.sh

crawl: system-deps setup
	mkdir -p $(OUT)
	$(BIN)/caterpillar-mj crawl --terrain flat --duration $(DURATION) --json $(OUT)/crawl.json \
	  --plots $(OUT)/plots --video $(OUT)/crawl.mp4 --progress

# The full suite (CI's); test-fast: the fast tier for the edit loop (no test marked slow).
test: system-deps setup
	bash scripts/run_tests.sh $(BIN)/python

test-fast: system-deps setup
	bash scripts/run_tests.sh $(BIN)/python -m "not slow"

models: setup
	$(BIN)/caterpillar-mj generate

# The benchmark writes docs/benchmarks.md (generated: the figures) and copies its headline
# block into README.md; BENCH=--quick for the short run. bench-readme copies the block again
# from docs/benchmarks.md without benchmarking.
bench: setup
	mkdir -p $(OUT)
	$(BIN)/caterpillar-mj bench $(BENCH) --json $(OUT)/bench.json \
	  --markdown docs/benchmarks.md --readme README.md

bench-readme: setup
	$(BIN)/caterpillar-mj bench --no-run --markdown docs/benchmarks.md --readme README.md

# Build the wheel and check it in a fresh virtual environment outside the checkout (as CI does).
check-wheel:
	PYTHON=$(PYTHON) bash scripts/check_wheel.sh

clean:
	rm -rf $(OUT) .pytest_cache
