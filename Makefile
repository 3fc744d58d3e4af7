# Two-command quick start on a fresh Debian machine with Python 3.11:
#   make crawl   # set up .venv, run the default flat crawl: metrics table, plots, video
#   make test    # set up .venv, run the test suite
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
OUT ?= out
DURATION ?= 40
export MPLBACKEND := Agg

.PHONY: setup system-deps crawl test models bench check-wheel clean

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

test: system-deps setup
	bash scripts/run_tests.sh $(BIN)/python

models: setup
	$(BIN)/caterpillar-mj generate

bench: setup
	$(BIN)/python scripts/benchmark.py --json $(OUT)/bench.json

# Build the wheel and check it in a fresh virtual environment outside the checkout (as CI does).
check-wheel:
	PYTHON=$(PYTHON) bash scripts/check_wheel.sh

clean:
	rm -rf $(OUT) .pytest_cache
