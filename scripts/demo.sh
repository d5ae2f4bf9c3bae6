#!/usr/bin/env bash
# The main job (`make demo`): runs every demo the build produced, on built-in defaults.
set -euo pipefail
BUILD=${1:-build}
ran=0
for d in specvla_eval preproc_demo; do
  if [ -x "$BUILD/bin/$d" ]; then
    echo "==> $d"
    "$BUILD/bin/$d"
    ran=1
  fi
done
[ $ran = 1 ] || { echo "demo: no demo binary found under $BUILD/bin" >&2; exit 1; }
