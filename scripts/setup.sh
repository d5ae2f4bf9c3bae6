#!/usr/bin/env bash
# Installs (as root) or lists (otherwise) the Debian packages the kit needs.
# Called by `make`, `make test`, `make demo` and .ci/run; safe to run again.
#   scripts/setup.sh osu018   fetches the second real cell library of the synthesis
#                             flow (docs/synth.md "Libraries") and prints its folder
set -euo pipefail

# The OSU 0.18 um standard cells of the Debian package qflow-tech-osu018 (liberty
# and Verilog models), unpacked with `apt-get download` + `dpkg -x` into a cache
# folder: qflow itself and its dependencies are not installed.
fetch_osu018() {
  local cache=${SPECVLA_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/specvla}/osu018
  local dir=$cache/usr/share/qflow/tech/osu018
  if [ ! -f "$dir/osu018_stdcells.lib" ]; then
    command -v apt-get >/dev/null 2>&1 || { echo "setup: apt-get not found (Debian 12 expected)" >&2; exit 1; }
    mkdir -p "$cache"
    (cd "$cache" && rm -f qflow-tech-osu018_*.deb && apt-get download -qq qflow-tech-osu018 2>/dev/null) || {
      echo "setup: 'apt-get download qflow-tech-osu018' failed (no Debian mirror reachable? run apt-get update)" >&2
      exit 1; }
    dpkg -x "$cache"/qflow-tech-osu018_*.deb "$cache"
    [ -f "$dir/osu018_stdcells.lib" ] || { echo "setup: $dir/osu018_stdcells.lib missing in the package" >&2; exit 1; }
  fi
  echo "$dir"
}
if [ "${1:-}" = osu018 ]; then
  fetch_osu018
  exit 0
fi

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
  # formatting (make format-check), libFuzzer targets (fuzz/), sharded regressions (scripts/regress)
  "clang-format:/usr/bin/clang-format"
  "clang-14:/usr/bin/clang++-14"
  "libclang-rt-14-dev:/usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a"
  "parallel:/usr/bin/parallel"
)
# Optional: installed as root (so CI builds and tests them), only reported otherwise;
# the build detects them and works without (docs/sw.md "MuJoCo backend").
#   libmujoco-dev 2.2.2: the MuJoCo physics backend (specvla_eval --env mujoco); headless,
#   no GUI stack: it pulls libmujoco2.2.2, libccd2, liblodepng0 (about 2.1 MB installed).
OPT=(
  "libmujoco-dev:/usr/include/mujoco/mujoco.h"
)

missing=()
for r in "${REQ[@]}"; do
  pkg=${r%%:*}; probe=${r#*:}
  [ -e "$probe" ] || missing+=("$pkg")
done
opt_missing=()
for r in "${OPT[@]}"; do
  pkg=${r%%:*}; probe=${r#*:}
  [ -e "$probe" ] || opt_missing+=("$pkg")
done

if [ ${#missing[@]} -eq 0 ] && { [ ${#opt_missing[@]} -eq 0 ] || [ "$(id -u)" -ne 0 ]; }; then
  if [ ${#opt_missing[@]} -ne 0 ]; then
    echo "setup: optional Debian packages not installed: ${opt_missing[*]} (the MuJoCo backend is not built);" \
         "install as root with: apt-get install -y --no-install-recommends ${opt_missing[*]}"
  fi
  [ "${SPECVLA_SETUP_QUIET:-0}" = 1 ] || echo "setup: all required Debian packages are installed"
  exit 0
fi

[ ${#missing[@]} -eq 0 ] || echo "setup: missing Debian packages: ${missing[*]}"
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
if [ ${#missing[@]} -ne 0 ]; then
  echo "setup: installing ${#missing[@]} packages and their dependencies with apt-get (a bare Debian 12:"
  echo "       about 260 MB download, 311 packages, several minutes; log: $log)"
fi

# No network (or no mirror): say so and name the packages instead of showing apt's errors.
no_mirror() {
  if [ ${#missing[@]} -eq 0 ]; then  # only optional packages were wanted: the build works without them
    echo "setup: warning: cannot reach a Debian mirror; optional packages not installed: ${opt_missing[*]}" >&2
    exit 0
  fi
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
if [ ${#missing[@]} -ne 0 ] && ! apt-get install -y --no-install-recommends "${missing[@]}" >>"$log" 2>&1; then
  grep -Eq "$net_err" "$log" && no_mirror install
  echo "setup: apt-get install failed for: ${missing[*]}; the last lines of $log:" >&2
  tail -n 15 "$log" >&2
  exit 1
fi
if [ ${#opt_missing[@]} -ne 0 ]; then
  if apt-get install -y --no-install-recommends "${opt_missing[@]}" >>"$log" 2>&1; then
    missing+=("${opt_missing[@]}")
  else
    echo "setup: warning: optional packages failed to install: ${opt_missing[*]} (the build works without them; $log)" >&2
  fi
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
