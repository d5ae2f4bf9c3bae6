#!/usr/bin/env bash
# make coverage: RTL coverage of the quick suite's RTL tests.
#   scripts/coverage.sh [build dir (default build-cov)] [jobs]
# 1. configures its own build directory with -DSPECVLA_COVERAGE=ON (every
#    Verilated configuration gets --coverage and the PRIM_COVER points; the
#    default build stays fast), builds only the RTL test targets;
# 2. runs the quick RTL tests there (ctest -L rtl -LE 'long|icarus': the
#    Verilator tests, x-initial seeds included; the Icarus runs have no
#    Verilator coverage), each process writing its counts to <build>/coverage;
# 3. prints the per-module table (scripts/coverage_report.py) and fails unless
#    line coverage of rtl/ >= 95 % and every cover point is hit; an annotated
#    copy of the RTL (verilator_coverage --annotate) goes to <build>/coverage-annotated.
# A test that fails fails the run, after the table.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-cov}
jobs=${2:-$(nproc)}
targets=(test_preproc_rtl test_pe_array test_state_predictor_rtl test_top test_top_sequence specvla_workload
         test_cosim specvla_cosim)
t0=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSPECVLA_COVERAGE=ON -DSPECVLA_LONG=OFF >/dev/null || exit 2
cmake --build "$build" -j"$jobs" --target "${targets[@]}" || exit 2
t1=$(date +%s)
rm -rf "$build/coverage" "$build/coverage-annotated"
mkdir -p "$build/coverage"
SPECVLA_COVERAGE_DIR="$PWD/$build/coverage" ctest --test-dir "$build" -j"$jobs" -L rtl -LE 'long|icarus' \
  --output-on-failure >"$build/coverage-ctest.log" 2>&1
test_rc=$?
grep -E "tests passed|tests failed|Total Test time" "$build/coverage-ctest.log"
t2=$(date +%s)
python3 scripts/coverage_report.py "$build/coverage" --merged "$build/coverage/merged.all"
rc=$?
verilator_coverage --annotate "$build/coverage-annotated" --annotate-min 1 "$build/coverage/merged.all" \
  >/dev/null 2>&1 && echo "annotated RTL (lines below 1 hit marked %000000): $build/coverage-annotated"
echo "coverage: build $((t1 - t0)) s, tests $((t2 - t1)) s (ctest log: $build/coverage-ctest.log)"
if [ $test_rc -ne 0 ]; then
  echo "coverage: FAIL: a test failed under the coverage build (see $build/coverage-ctest.log)"; exit 1
fi
exit $rc
