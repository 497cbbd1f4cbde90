# The two commands a user needs: `make demo` and `make test`. Both run `make setup` first.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.setup-stamp
# libusb: open3d; libgl1/libegl1: open3d and headless VTK rendering (EGL); graphviz: diagrams;
# chromium: the test that renders a Meshcat recording headless.
APT_PACKAGES := libusb-1.0-0 libgl1 libegl1 graphviz chromium

.PHONY: setup demo test lint clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	@missing=""; for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi
	@[ -x $(BIN)/python ] || $(PY) -m venv $(VENV) || python3 -m venv $(VENV)
	@$(BIN)/python -m pip install -q --upgrade pip
	@# torch first, pinned, so pip takes the CPU build on this machine's disk and nothing pulls CUDA.
	@$(BIN)/python -m pip install -q torch==2.13.0
	@# [hardware]: franky and pyrealsense2, so the driver tests run against franky-sim and
	@# librealsense software devices on loopback.
	@$(BIN)/python -m pip install -q -e '.[dev,hardware]'
	@touch $(STAMP)
	@echo "setup done: $(VENV)"

demo: setup
	$(BIN)/ttp-drake demo

test: setup
	$(BIN)/python -m pytest -q

lint: setup
	$(BIN)/ruff check .

clean:
	rm -rf $(VENV) out .pytest_cache
