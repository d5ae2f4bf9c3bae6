# Thin wrapper over CMake/CTest. Every target first runs scripts/setup.sh, which
# installs missing Debian packages (as root) or says exactly which are missing.
# On a machine without make, `bash kit <target>` installs make first.
# Each target's `## ` comment is its line in `make help` (tests/test_make_help.sh
# checks every target has one).
BUILD ?= build
JOBS  ?= $(shell nproc)
LONG  ?= OFF
CTEST  = ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

.PHONY: all help setup configure build test test-long lint demo bench synth synth-osu018 clean

all: build ## same as build

help: ## this list
	@awk -F':.*## ' '/^[a-zA-Z0-9_-]+:.*## / { printf "  make %-10s %s\n", $$1, $$2 }' $(firstword $(MAKEFILE_LIST))

setup: ## install the missing Debian packages (as root) or print the apt-get line
	@bash scripts/setup.sh

configure: setup ## configure the CMake build (directory BUILD, default build/)
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSPECVLA_LONG=$(LONG) >/dev/null

build: configure ## build everything: libraries, Verilated models, tests, benchmarks, tools
	@cmake --build $(BUILD) -j$(JOBS)

# The default suite (everything not labelled "long").
test: build ## build everything, then the default test suite (ctest -LE long)
	@$(CTEST) -LE long

# Long regressions: full-size configurations, 10^6+ block sweeps.
test-long: setup ## long regressions: full-size configurations, 2x10^6-block sweeps, 500-seed runs (label "long")
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSPECVLA_LONG=ON >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)
	@$(CTEST) -L long

lint: setup ## verilator --lint-only, yosys and iverilog on every rtl/*.v
	@bash scripts/lint_rtl.sh

# The main job: builds only its own targets, then results/report.html.
demo: configure ## the main job: short evaluation + preprocessing RTL demo -> results/report.html
	@bash scripts/demo.sh $(BUILD) $(JOBS)

bench: build ## throughput benchmarks (build/bin/bench_*)
	@bash scripts/bench.sh $(BUILD)

synth: build ## area / power / Fmax table (build/synth/synth_report.{txt,json})
	@cmake --build $(BUILD) --target synth

synth-osu018: build ## the same table on the OSU 0.18 um cells (fetched by scripts/setup.sh osu018)
	@d=$$(bash scripts/setup.sh osu018) && LIBERTY=$$d/osu018_stdcells.lib cmake --build $(BUILD) --target synth

clean: ## remove the build directory
	rm -rf $(BUILD)
