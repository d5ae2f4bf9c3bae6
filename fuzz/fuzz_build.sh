#!/usr/bin/env bash
# Builds the libFuzzer binaries for the default build's fuzz tests (fuzz/CMakeLists.txt):
# a Clang tree (ASan + UBSan + libFuzzer, no RTL) inside the default build tree, only the
# three fuzz_<name> targets. Configures once; later runs only rebuild what changed.
#
#   fuzz_build.sh <source dir> <clang build dir> <clang++>
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: fuzz_build.sh <source dir> <clang build dir> <clang++>" >&2; exit 2; }
src=$1 dir=$2 cxx=$3
t0=$(date +%s)
if [ ! -f "$dir/CMakeCache.txt" ]; then
  cmake -S "$src" -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$cxx" -DSPECVLA_SANITIZE=ON \
    >"$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; echo "fuzz_build: configure failed"; exit 1; }
fi
cmake --build "$dir" --target fuzz_trace fuzz_workload fuzz_config -j"$(nproc)"
echo "fuzz_build: $dir/bin/fuzz_{trace,workload,config} built in $(( $(date +%s) - t0 )) s"
