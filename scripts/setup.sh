#!/usr/bin/env bash
# Installs (as root) or lists (otherwise) the Debian packages the kit needs.
# Called by `make`, `make test`, `make demo` and .ci/run; safe to run again.
set -euo pipefail

# package:command-or-file that proves it is installed
REQ=(
  "cmake:/usr/bin/cmake"
  "g++:/usr/bin/g++"
  "make:/usr/bin/make"
  "verilator:/usr/bin/verilator"
  "yosys:/usr/bin/yosys"
  "iverilog:/usr/bin/iverilog"
  "opensta:/usr/bin/sta"
  "libeigen3-dev:/usr/include/eigen3/Eigen/Core"
  "libfmt-dev:/usr/include/fmt/format.h"
  "libgtest-dev:/usr/include/gtest/gtest.h"
  "libgmock-dev:/usr/include/gmock/gmock.h"
  "libbenchmark-dev:/usr/include/benchmark/benchmark.h"
  "nlohmann-json3-dev:/usr/include/nlohmann/json.hpp"
  "libcli11-dev:/usr/include/CLI/CLI.hpp"
  "python3-matplotlib:/usr/lib/python3/dist-packages/matplotlib/__init__.py"
)

missing=()
for r in "${REQ[@]}"; do
  pkg=${r%%:*}; probe=${r#*:}
  [ -e "$probe" ] || missing+=("$pkg")
done

if [ ${#missing[@]} -eq 0 ]; then
  [ "${SPECVLA_SETUP_QUIET:-0}" = 1 ] || echo "setup: all required Debian packages are installed"
  exit 0
fi

echo "setup: missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: not root; install them with:" >&2
  echo "  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: apt-get not found; this kit expects Debian 12. Install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq || { echo "setup: apt-get update failed (no Debian mirror reachable?)" >&2; exit 1; }
if ! apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  echo "setup: apt-get install failed for: ${missing[*]}" >&2
  exit 1
fi
still=()
for r in "${REQ[@]}"; do
  pkg=${r%%:*}; probe=${r#*:}
  [ -e "$probe" ] || still+=("$pkg")
done
if [ ${#still[@]} -ne 0 ]; then
  echo "setup: still missing after install: ${still[*]}" >&2
  exit 1
fi
echo "setup: installed ${missing[*]}"
