#!/usr/bin/env bash
# Long: `specvla_eval --full` (one episode per point) regenerates the speculation
# table for all seven suites, the ablation and the five sweeps, with every output
# file and plot. Usage: test_cli_full.sh <specvla_eval> <scratch dir>
set -eu
BIN=$1
OUT=$2
rm -rf "$OUT"
"$BIN" --full --episodes 1 --out "$OUT" >"$OUT.log" 2>"$OUT.err" || { tail -20 "$OUT.err"; exit 1; }
for f in results.json summaries.csv calibration.csv timeline.csv sweep_ts.csv sweep_td.csv sweep_tz.csv \
         sweep_th.csv sweep_L.csv; do
  [ -s "$OUT/$f" ] || { echo "missing $OUT/$f"; exit 1; }
done
for t in "Speculation metrics" "Ablation" "Sweep of ts" "Sweep of td" "Sweep of tz" "Sweep of th" "Sweep of L" \
         "GPU model calibration"; do
  grep -q "$t" "$OUT.log" || { echo "no '$t' table in the output"; exit 1; }
done
/usr/bin/python3 - "$OUT/results.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert len(j["suites"]) == 7, len(j["suites"])
assert all(len(s["summaries"]) == 7 for s in j["suites"])  # v1-v4, v5 per hardware scenario (2), corki
assert set(j["sweeps"]) == {"ts", "td", "tz", "th", "L"}, j["sweeps"].keys()
PY
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  for p in timeline ablation sweep_ts sweep_td sweep_tz sweep_th sweep_L; do
    [ -s "$OUT/$p.png" ] || { echo "missing $OUT/$p.png"; exit 1; }
  done
fi
echo "ok: --full regenerated every table, CSV/JSON file and plot in $OUT"
