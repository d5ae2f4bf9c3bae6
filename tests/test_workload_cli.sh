#!/usr/bin/env bash
# specvla_workload: a configuration the hardware cannot run is rejected with a
# message naming the limit and a non-zero exit; the bounds and the design-space
# table are printed where they should be.
# Usage: test_workload_cli.sh <path to specvla_workload> <tests/data dir>
set -u
BIN=$1
DATA=$2
fails=0 n=0

source "$(dirname "$0")/cli_expect.sh"
# expect_out "<stdout regex>" args...
expect_out() {
  local re=$1; shift
  n=$((n + 1))
  local out
  if ! out=$("$BIN" "$@" 2>&1); then
    echo "FAIL: '$*' failed: $(tail -n2 <<<"$out")"; fails=$((fails + 1)); return
  fi
  if ! grep -Eq -- "$re" <<<"$out"; then
    echo "FAIL: '$*': output does not match /$re/"; fails=$((fails + 1)); return
  fi
  echo "ok: '$*' prints /$re/"
}

# A DRAM the port cannot carry: the message names both bandwidths and the ports needed.
expect_fail "hbm2e' sustains 2709.0 B/cycle .* port carries 512 B/cycle .*PortWords = 8.* at least 6 ports" openvla7b --dram hbm2e --no-clip
expect_fail "lpddr5-6400' sustains 143.4 B/cycle .* at least 3 ports" openvla7b --dram lpddr5-6400 --port-words 1 --no-clip
expect_fail "port_words = 3 must be a power of two" openvla7b --port-words 3
expect_fail "port_words = 8 must be a power of two and at most lanes = 4" openvla7b --lanes 4
expect_fail "channels = 33 must be in 1 .. pe_per_line = 32" openvla7b --channels 33
expect_fail "memory port 0 x 512 bytes" openvla7b --ports 0
expect_fail "must be a number or 'auto'" openvla7b --ports many
expect_fail "memory port 1 x 100 bytes: the width must be a multiple of 64" openvla7b --port-bytes 100
# Buffers that cannot hold one row; K beyond the accumulator bound; bad sizes.
expect_fail "block buffer \(1 entries per lane\) must hold one high block" openvla7b --bb-depth 1
expect_fail "k = 200000, m = 64 out of range \(1..131040" "$DATA/workload_k_too_large.json"
expect_fail "lanes = 3 must be a power of two" openvla7b --lanes 3
expect_fail "wb-depth" openvla7b --wb-depth 0
expect_fail "unknown DRAM preset 'ddr9'" openvla7b --dram ddr9

# Shown as clipped, never silently; bounds beside every total.
expect_out "CLIPPED to the port's 256.0 GB/s" openvla7b --dram hbm2e
# The headline (issue 12): the paper-mix prefill at hbm2e within 1.15x the compute bound, the bounds on the
# same line; the analytic model is deterministic, so the figure is exact (docs/perf_model.md).
expect_out "time at 500 MHz: 293 ms per frame; compute bound 279.7 ms, DRAM bound 66.03 ms \\(hbm2e CLIPPED to the 256.0 GB/s port\\), time / max\\(bounds\\) = 1.05" openvla7b --dram hbm2e
expect_out "DRAM bound .* \\(hbm2e CLIPPED to the 256.0 GB/s port\\)" openvla7b --dram hbm2e --clip
expect_fail "excludes" openvla7b --dram hbm2e --clip --no-clip
expect_out "CLIPPED to the port's 32.0 GB/s" openvla7b --dram lpddr5-6400 --clip --port-words 1
expect_out "port 1 x 512 B = 256.0 GB/s \(RTL PortWords = 8" openvla7b --dram lpddr5-6400
expect_out "TOTAL .*time / max\(bounds\)|time / max\(bounds\) = [0-9.]+" openvla7b --dram hbm2e --ports auto
expect_out "compute bound 279.7 ms, DRAM bound .* \(hbm2e\)" openvla7b --dram hbm2e --ports 6
expect_out "compute 1.146e\+12 passes / \(8192 multipliers x 500 MHz\) = 0.2797 s" openvla7b
expect_out "7 steps per frame" openvla7b_decode
# --dse: the bound table and the RTL-timed mode (perf::DseTiming::kRtl), one run for all its checks.
dse_out=$("$BIN" openvla7b --dse 2>&1) || { echo "FAIL: 'openvla7b --dse' failed"; fails=$((fails + 1)); }
expect_in() {  # expect_in "<regex>" "<what>": in the saved --dse output
  n=$((n + 1))
  if grep -Eq -- "$1" <<<"$dse_out"; then echo "ok: --dse prints /$1/"; else echo "FAIL: --dse: no /$1/ ($2)"; fails=$((fails + 1)); fi
}
expect_in "smallest configuration that reaches 27.33 ms" "bound mode"
expect_in "the paper's configuration .* NOT reachable" "bound mode"
# The bound's design on the RTL: 16 x 192 at hbm2e with the read port the sweep times fastest
# (perf::dse_port_candidates): PortWords 16 on 4 memory channels (32-Kbit read bus), 29.78 ms = 1.28x its
# 23.31 ms bound; PortWords 8 on 8 channels, the same bus, 32.09 ms = 1.38x (deterministic model; 31.22 and
# 33.53 ms before issue 24 part 3's ridden row ends and ResDepth 16; 70.35 ms = 3.02x on one port before
# issue 24 part 1).
expect_in "^  98304  16 x 192 hbm2e +16x4 32K +512 +29.78 +23.31 +1.28 \\|" "RTL-timed row"
expect_in "the bound mode's answer there: 98304 multipliers \\(16 x 192\\) at hbm2e, bound 23.31 ms; on the RTL 29.78 ms = 1.28x" "bound answer on the RTL"
expect_in "^  \\* PortWords 16 x 4 channels = 32768-bit read bus, Y_\\{t-1\\} FIFO  512 words \\(262144 bits\\): 29.78 ms = 1.28x" "chosen port"
expect_in "^    PortWords  8 x 8 channels = 32768-bit read bus, Y_\\{t-1\\} FIFO  384 words \\(196608 bits\\): 32.09 ms = 1.38x" "port candidate"
expect_in "smallest design the RTL reaches 27.33 ms at the operating point: 131072 multipliers \\(32 lanes x 128 PEs.*PortWords 32 x 2 memory channels = 32768-bit read bus\\): RTL 21.88 ms = 1.25x its 17.48 ms bound" "RTL-timed answer"
expect_in "skipped: [0-9]+ x 'the RTL's weights are W_W = 16 bits" "8-bit points skipped with the reason"
expect_fail "--target-ms nan must be a positive number" openvla7b --dse --target-ms nan
expect_fail "--target-ms: Value 0 not in range" openvla7b --dse --target-ms 0
# 300 ms: the paper's array at hbm2e since issue 24 part 3 (16384 at lpddr5-6400, 287.23 ms, before)
expect_out "smallest design the RTL reaches 300.00 ms at the operating point: 8192 multipliers \\(8 lanes x 32 PEs.*hbm2e.*RTL 292.75 ms = 1.05x its 279.68 ms bound" \
  openvla7b --dse --target-ms 300

echo "$((n - fails)) of $n checks passed"
[ $fails -eq 0 ]
