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
  echo "setup: not root; install them as root with:" >&2
  echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
  echo "setup: (or with sudo: sudo apt-get install -y --no-install-recommends ${missing[*]})" >&2
  exit 1
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: apt-get not found; this kit expects Debian 12. Install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
log=$(mktemp /tmp/specvla-setup.XXXXXX.log)
echo "setup: installing ${#missing[@]} packages and their dependencies with apt-get (a bare Debian 12:"
echo "       about 260 MB download, 311 packages, several minutes; log: $log)"

# No network (or no mirror): say so and name the packages instead of showing apt's errors.
no_mirror() {
  echo "setup: cannot reach a Debian mirror (apt-get $1 failed; details in $log)." >&2
  echo "setup: connect this machine to the network (or a local mirror in /etc/apt/sources.list) and rerun," >&2
  echo "setup: or install these packages by other means: ${missing[*]}" >&2
  exit 1
}
net_err='Temporary failure resolving|Could not resolve|Could not connect|Unable to connect|Failed to fetch|Network is unreachable|No route to host|Connection timed out|Connection refused'
apt-get update >"$log" 2>&1 || no_mirror update
if grep -Eq "$net_err" "$log"; then
  # apt-get update exits 0 even when every mirror failed; stop only if there is no package list at all.
  compgen -G "/var/lib/apt/lists/*_Packages*" >/dev/null || no_mirror update
  echo "setup: warning: apt-get update could not reach every mirror; trying the package lists already here"
fi
if ! apt-get install -y --no-install-recommends "${missing[@]}" >>"$log" 2>&1; then
  grep -Eq "$net_err" "$log" && no_mirror install
  echo "setup: apt-get install failed for: ${missing[*]}; the last lines of $log:" >&2
  tail -n 15 "$log" >&2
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
rm -f "$log"
echo "setup: installed ${missing[*]}"
