# Thin wrapper over CMake/CTest. Every target first runs scripts/setup.sh, which
# installs missing Debian packages (as root) or says exactly which are missing.
BUILD ?= build
JOBS  ?= $(shell nproc)
LONG  ?= OFF
CTEST  = ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

.PHONY: all setup configure build test test-long lint demo bench synth clean

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSPECVLA_LONG=$(LONG) >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The default suite (everything not labelled "long").
test: build
	@$(CTEST) -LE long

# Long regressions: full-size configurations, 10^6+ block sweeps.
test-long: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSPECVLA_LONG=ON >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)
	@$(CTEST) -L long

lint: setup
	@bash scripts/lint_rtl.sh

# The main job: the end-to-end demo on built-in defaults.
demo: build
	@bash scripts/demo.sh $(BUILD)

bench: build
	@bash scripts/bench.sh $(BUILD)

synth: build
	@cmake --build $(BUILD) --target synth

clean:
	rm -rf $(BUILD)
