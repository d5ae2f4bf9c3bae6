#!/usr/bin/env bash
# `make bench`: runs every benchmark binary (build/bin/bench_*); figures are printed, never asserted.
set -euo pipefail
BUILD=${1:-build}
shopt -s nullglob
b=("$BUILD"/bin/bench_*)
[ ${#b[@]} -gt 0 ] || { echo "bench: no bench_* binaries under $BUILD/bin" >&2; exit 1; }
for x in "${b[@]}"; do echo "==> $(basename "$x")"; "$x"; done
