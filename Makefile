# forceguard — the README's two commands (`make demo`, `make test`), the docs and the benchmarks.
# Each target creates or refreshes .venv and installs the project with what it needs.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
OUT    ?= out
SWEEP_SAMPLES ?= 2
TRACE_PROFILE ?= quick

.PHONY: demo test lint docs pytest bench experiments graphviz chromium render clean

$(STAMP): pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

# Debian's graphviz: installed when `dot` is missing and we are root; otherwise say how.
# Without it everything still works and rendering falls back to DOT text.
graphviz:
	@if command -v dot >/dev/null 2>&1; then :; \
	elif [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "installing Debian's graphviz (dot is missing)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq graphviz >/dev/null; \
	else \
	  echo "note: Graphviz 'dot' not found; fault trees are written as DOT text."; \
	  echo "      install it with: sudo apt-get install graphviz"; \
	fi

# Debian's chromium, for the report's headless-browser test (skipped when absent).
chromium:
	@if command -v chromium >/dev/null 2>&1; then :; \
	elif [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "installing Debian's chromium (for the report's browser test)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; \
	else \
	  echo "note: chromium not found; the report's browser test is skipped."; \
	  echo "      install it with: sudo apt-get install chromium"; \
	fi

# Debian's EGL with Mesa's software renderer, for `forceguard simulate --video` and the stills
# in the safety report (MuJoCo's offscreen renderer, headless): installed when missing and we
# are root; otherwise say how. Without it the videos and stills are skipped with a note.
render:
	@if ldconfig -p 2>/dev/null | grep -q 'libEGL_mesa\.so\.0'; then :; \
	elif [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "installing Debian's EGL and Mesa (for the run videos and stills)"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    libegl1 libegl-mesa0 libgl1-mesa-dri >/dev/null; \
	else \
	  echo "note: no EGL (Mesa) found; videos and stills are skipped."; \
	  echo "      install it with: sudo apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri"; \
	fi

# The main job: the model summary, the six schemes' circle tasks (figures, traces, metrics, a
# still of each run), a small stability sweep, the hazard-trace tests with their mutation proof
# (quick hypothesis profile; `forceguard trace` alone uses the thorough one), then the safety
# report built from the records, the evidence and those outputs.
demo: $(STAMP) graphviz render
	$(VENV)/bin/forceguard info
	$(VENV)/bin/forceguard simulate --scheme all --out $(OUT) --still
	$(VENV)/bin/forceguard sweep --samples $(SWEEP_SAMPLES) --workers 2 --out $(OUT)/sweep
	FORCEGUARD_TRACE_PROFILE=$(TRACE_PROFILE) $(VENV)/bin/forceguard trace --mutate --junit $(OUT)/evidence/trace-junit.xml
	$(VENV)/bin/forceguard report --out $(OUT) --evidence $(OUT)/evidence/trace-junit.xml
	@echo "safety report: $(OUT)/safety-report.html (Markdown twin: $(OUT)/safety-report.md)"

lint: $(STAMP)
	$(VENV)/bin/ruff check controllers sim monitors safety tests benchmarks docs
	$(VENV)/bin/ruff format --check controllers sim monitors safety tests benchmarks docs
	$(VENV)/bin/mypy
	$(VENV)/bin/lint-imports

pytest: $(STAMP) graphviz chromium render
	$(PY) -m pytest -q

# The documentation site (mkdocs, Material): any warning fails the build. The API and CLI
# references are generated from the code while it builds (docs/_hooks/generate.py).
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --quiet

test: lint docs pytest

# Runs every benchmark and writes docs/performance.md (+ docs/performance.json) from that run.
bench: $(STAMP)
	$(PY) -m pip install --quiet -e '.[bench]'
	$(PY) benchmarks/run_all.py

# Re-runs the nominal tasks and the sweep behind the docs' experiment tables (docs/generated/):
# the paper's Puma 560, every built-in arm side by side (benchmarks/robots_table.py), and the
# curved-surface comparison.
EXPERIMENT_SAMPLES ?= 10
experiments: $(STAMP)
	$(PY) docs/_scripts/experiments.py --samples $(EXPERIMENT_SAMPLES) --workers 2
	$(PY) benchmarks/robots_table.py --out docs/generated --sweep-samples $(EXPERIMENT_SAMPLES) --workers 2
	$(PY) docs/_scripts/curved.py --samples 3 --workers 2

clean:
	rm -rf $(VENV) $(OUT) site .pytest_cache .mypy_cache .ruff_cache .hypothesis
