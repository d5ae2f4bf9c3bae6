#!/usr/bin/env bash
# scripts/regress end to end (ctest regress_planted_failure, regress_bad_input):
#   tests/test_regress.sh bad-input
#       unknown suite, configuration, seed range and option: exit 2, the message names the valid ones
#   tests/test_regress.sh planted BUILD_DIR
#       the pe suite (one configuration, 3 seeds) with a planted failing seed (SPECVLA_PLANT_FAIL,
#       tb/tb_seeds.hpp): regress exits 1, the summary counts 2 passed / 1 failed, junit.xml has
#       one testcase per seed with the failure message (first mismatch + rerun line), and the
#       printed rerun line, run alone, fails on the same mismatch and leaves an FST. Then
#       `regress collect` of the same directory agrees, and without the plant all 3 pass.
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
R="$ROOT/scripts/regress"
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# expect_rc RC REGEX ARGS...: exit status RC and stdout+stderr matching REGEX (grep -E).
expect_rc() {
  local want=$1 re=$2; shift 2
  local out rc
  out=$("$@" 2>&1); rc=$?
  if [ "$rc" -ne "$want" ]; then bad "$* -> rc $rc, expected $want"; echo "$out" | sed 's/^/  /'; return; fi
  if ! grep -qE -- "$re" <<<"$out"; then bad "$* -> output does not match '$re'"; echo "$out" | sed 's/^/  /'; return; fi
  echo "ok: $* -> rc $rc"
}

# The top suite's valid configurations: the spec's quick ones, l2p4_sequence, the spec's long ones
# (scripts/regress's order; read from rtl/specvla_top_spec.toml, so a new configuration needs no edit here).
top_valid() {
  local q l
  q=$(python3 "$ROOT/scripts/top_spec.py" --list | awk '$2 == "quick" { printf "%s, ", $1 }')
  l=$(python3 "$ROOT/scripts/top_spec.py" --list | awk '$2 == "long" { printf ", %s", $1 }')
  [ -n "$q" ] || return 1
  echo "${q}l2p4_sequence${l}"
}

bad_input() {
  local tops
  tops=$(top_valid) || { bad "scripts/top_spec.py --list failed"; return; }
  expect_rc 2 "unknown suite 'nosuch' \(valid: preproc, pe, state_predictor, top, cosim, long, collect, list\)" \
    "$R" nosuch
  expect_rc 2 "unknown configuration 'l9p9' of suite pe \(valid: l2p4, l3p8, l2p3a32, l3p8r4, l2p3r2, full\)" \
    "$R" pe --configs l9p9
  expect_rc 2 "unknown configuration 'x' of suite top \(valid: $tops\)" \
    "$R" top --configs l2p4,x
  expect_rc 2 "bad seed range '7\.\.3': 7 > 3 \(valid: a count N >= 1 .* or a range A\.\.B" "$R" pe --seeds 7..3
  expect_rc 2 "bad seed range '0' \(valid: " "$R" state_predictor --seeds 0
  expect_rc 2 "bad seed range '1-5' \(valid: " "$R" preproc --seeds 1-5
  expect_rc 2 "--first-seed must be an integer >= 0 \(got '-4'\)" "$R" pe --first-seed -4
  expect_rc 2 "bad seed range '0\.\.2000000': more than 1000000 seeds" "$R" pe --seeds 0..2000000
  expect_rc 2 "unknown option '--frobnicate'" "$R" cosim --frobnicate
  expect_rc 2 "--blocks does not apply to 'pe' \(only to: preproc\)" "$R" pe --blocks 5
  expect_rc 2 "--lanes must be 2 or 8 \(got '4'\)" "$R" preproc --lanes 4
  expect_rc 2 "build directory '/nonexistent' does not exist" "$R" pe --build /nonexistent
  expect_rc 2 "no shards.json" "$R" collect /tmp
}

planted() {
  local build=$1 out
  out=$(mktemp -d "${TMPDIR:-/tmp}/regress-test.XXXXXX")
  trap 'rm -rf "$out"' RETURN
  local log="$out/regress.txt"
  grep -q '^SPECVLA_LONG:BOOL=ON' "$build/CMakeCache.txt" ||
    expect_rc 2 "configuration full of suite pe exists in a SPECVLA_LONG build only" "$R" pe --configs full \
      --build "$build"
  SPECVLA_PLANT_FAIL=500001 "$R" pe --build "$build" --configs l2p4 --seeds 500000..500002 -j 2 --out "$out/run" \
    >"$log" 2>&1
  local rc=$?
  sed 's/^/  | /' "$log"
  [ $rc -eq 1 ] || bad "regress with a planted failing seed: rc $rc, expected 1"
  grep -qE '^pe +l2p4 +500000\.\.500002 +2 +1 +66\.7%' "$log" || bad "summary row: 2 passed, 1 failed expected"
  grep -qE '^FAIL pe\.l2p4\.500001: .*first mismatch at row 0 column 0' "$log" ||
    bad "no FAIL line with the first mismatch of seed 500001"
  local rerun
  rerun=$(grep -m1 '^  rerun: ' "$log" | sed 's/^  rerun: //')
  grep -qE '^SPECVLA_SEED=500001 SPECVLA_PLANT_FAIL=500001 SPECVLA_WAVE_DIR=[^ ]+ [^ ]+/test_pe_array --gtest_filter=PeArray/[0-9]+\.[A-Za-z]' \
    <<<"$rerun" || bad "rerun line '$rerun' is not SPECVLA_SEED=... SPECVLA_WAVE_DIR=... test_pe_array --gtest_filter=..."
  [ "$(grep -c '^  rerun: ' "$log")" -eq 1 ] || bad "one rerun line expected (one failing seed)"
  python3 - "$out/run/junit.xml" <<'PY' || bad "junit.xml"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
cases = root.findall(".//testcase")
assert root.tag == "testsuites" and root.get("tests") == "3" and root.get("failures") == "1", root.attrib
assert sorted(c.get("name") for c in cases) == ["seed 500000", "seed 500001", "seed 500002"], cases
f = [c.find("failure") for c in cases if c.find("failure") is not None]
assert len(f) == 1 and "first mismatch" in f[0].get("message") and "rerun: SPECVLA_SEED=500001" in f[0].get("message")
print("ok: junit.xml: 3 testcases, 1 failure: " + f[0].get("message")[:100] + "...")
PY
  # The rerun line alone: the same failure, and a waveform in its own directory.
  local wdir
  wdir=$(sed -E 's/.*SPECVLA_WAVE_DIR=([^ ]+) .*/\1/' <<<"$rerun")
  (cd "$out" && sh -c "$rerun") >"$out/rerun.txt" 2>&1
  rc=$?
  [ $rc -ne 0 ] || bad "the rerun line passed (rc 0); expected the planted failure"
  grep -q 'seed 500001: RTL vs model: first mismatch at row 0 column 0' "$out/rerun.txt" ||
    bad "the rerun line did not reproduce the first mismatch"
  local fst
  fst=$(find "$wdir" -name '*.fst' -size +1k 2>/dev/null | head -1)
  [ -n "$fst" ] && grep -qF "$fst" "$out/rerun.txt" || bad "no FST in $wdir named by the rerun's report"
  [ -n "$fst" ] && echo "ok: rerun rc $rc, mismatch reproduced, waveform $fst ($(stat -c %s "$fst") bytes)"
  expect_rc 1 "^pe +l2p4 +500000\.\.500002 +2 +1 " "$R" collect "$out/run"
  # Without the plant the same seeds pass.
  expect_rc 0 "^pe +l2p4 +500000\.\.500002 +3 +0 +100\.0%" "$R" pe --build "$build" --configs l2p4 \
    --seeds 500000..500002 -j 2 --out "$out/clean"
}

case "${1:-}" in
  bad-input) bad_input ;;
  planted) planted "${2:?build directory}" ;;
  *) echo "usage: $0 bad-input | planted BUILD_DIR" >&2; exit 2 ;;
esac
[ $fail -eq 0 ] && echo "test_regress $1: all checks passed"
exit $fail
