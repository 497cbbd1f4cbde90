# The two commands a user needs: `make demo` and `make test`. Both run `make setup` first.
# `make test PY=python3.12` sets up and tests with another Python (3.10 to 3.13: a name on
# PATH or a path), in a venv of its own (.venv-3.12), from that version's lock.
# Default: python3.11 (the CI's), else python3.
PY ?= $(shell command -v python3.11 >/dev/null 2>&1 && echo python3.11 || echo python3)
PYVER := $(shell $(PY) -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
# 3.11, the CI's version, in .venv; every other version beside it.
VENV ?= $(if $(filter 3.11,$(PYVER)),.venv,.venv-$(PYVER))
BIN := $(VENV)/bin
STAMP := $(VENV)/.setup-stamp
# The exact, hashed package set for this Python (requirements/compile.sh writes it).
LOCK := requirements/py$(PYVER).txt
# libusb: open3d; libgl1/libegl1: open3d and headless VTK rendering (EGL); graphviz: diagrams;
# chromium: the test that renders a Meshcat recording headless.
APT_PACKAGES := libusb-1.0-0 libgl1 libegl1 graphviz chromium

.PHONY: setup demo test lint docs lock clean

setup: $(STAMP)

$(STAMP): pyproject.toml $(wildcard $(LOCK))
	@[ -n "$(PYVER)" ] || { echo "$(PY) not found: pass PY=python3.X (3.10 to 3.13) or a path to one"; exit 2; }
	@[ -f $(LOCK) ] || { echo "no lock for Python $(PYVER) ($(LOCK)): supported are 3.10 to 3.13"; exit 2; }
	@missing=""; for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi
	@[ -x $(BIN)/python ] || $(PY) -m venv $(VENV)
	@$(BIN)/python -m pip install -q --upgrade pip
	@# Every package at the version and hash of the lock, [dev,hardware] included (franky and
	@# pyrealsense2: the driver tests run against franky-sim and librealsense software devices).
	@# On 3.11 the lock's torch is 2.13.0+cpu, the CPU build on this kind of machine's disk.
	@$(BIN)/python -m pip install -q --require-hashes -r $(LOCK)
	@# The project itself, editable; its build backend (setuptools) is in the lock.
	@$(BIN)/python -m pip install -q --no-deps --no-build-isolation -e .
	@touch $(STAMP)
	@echo "setup done: $(VENV) (Python $(PYVER), $(LOCK))"

demo: setup
	$(BIN)/ttp-drake demo

test: setup
	$(BIN)/python -m pytest -q

lint: setup
	$(BIN)/ruff check .

# The API reference, from the docstrings, into out/docs/api (docs/build_api.py).
docs: setup
	$(BIN)/python docs/build_api.py out/docs/api

# Rewrites requirements/py3.1X.txt from pyproject.toml's ranges (UPGRADE=1: newest releases).
lock: setup
	@[ -x $(BIN)/uv ] || $(BIN)/python -m pip install -q uv
	UV=$(BIN)/uv requirements/compile.sh

clean:
	rm -rf .venv .venv-3.* out .pytest_cache build
