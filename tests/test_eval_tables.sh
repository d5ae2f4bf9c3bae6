#!/usr/bin/env bash
# The generator of docs/sw.md's evaluation tables (make eval-tables) on a tiny
# configuration: 1 episode, two suites, the T_s sweep on one suite, the policy
# timing run. Checks the runs' outputs (one sweep entry per value and hardware
# scenario), the spliced blocks (every table row has the header's columns, the
# expected rows), that the text outside the blocks is untouched, that docs/sw.md's
# blocks have the generator's headers (--check), and that --check fails on a
# changed header.
# Usage: test_eval_tables.sh <specvla_eval> <source dir> <scratch dir>
set -euo pipefail
BIN=$1
SRC=$2
OUT=$3
rm -rf "$OUT"
mkdir -p "$OUT"
cp "$SRC/docs/sw.md" "$OUT/sw.md"
EPISODES=1 SEED=3 JOBS=1 NICE=0 SUITES="maniskill_pickcube maniskill_pushcube" SWEEPS=ts \
  SWEEP_SUITES=maniskill_pickcube TIMING_SUITES=maniskill_pickcube \
  bash "$SRC/scripts/eval_tables.sh" "$BIN" "$OUT/runs" "$OUT/sw.md" >"$OUT/log" 2>&1 || {
  tail -20 "$OUT/log"
  exit 1
}
cat "$OUT/log"
/usr/bin/python3 - "$OUT" "$SRC/docs/sw.md" <<'PY'
import json, re, sys
out, doc = sys.argv[1], sys.argv[2]
BLOCK = re.compile(r"<!-- eval_tables:begin (\S+) -->\n(.*?)<!-- eval_tables:end \1 -->", re.S)
fails = []
def check(cond, what):
    if not cond:
        fails.append(what)
        print("FAIL:", what)

# The sweep keeps every hardware scenario's points (6 values x 2 scenarios).
j = json.load(open(out + "/runs/sweep_ts_maniskill_pickcube/results.json"))
pts = j["sweeps"]["ts"]
scen = sorted({p["hw_scenario"] for p in pts})
check(scen == ["dse_27ms", "paper_array"], "sweep scenarios %s" % scen)
check(len(pts) == 12, "sweep has %d entries, expected 6 values x 2 scenarios" % len(pts))
check(all(p["episodes"] == 1 for p in pts), "sweep episodes")
check(j["policy"]["payload_fnv1a64"] and j["policy"]["suites"], "results.json has the policy record")

orig, new = open(doc).read(), open(out + "/sw.md").read()
strip = lambda t: BLOCK.sub(lambda m: m.group(1), t)
check(strip(orig) == strip(new), "text outside the generated blocks changed")
blocks = {m.group(1): m.group(2) for m in BLOCK.finditer(new)}
old = {m.group(1): m.group(2) for m in BLOCK.finditer(orig)}
want_rows = {"success": 2, "latency": 2, "speculation": 2, "ablation": 2, "discrimination": 4, "blocks": 2,
             "policy_timing": 1, "sweep_ts": 6, "runs": 4, "training": 7}
for name, n in want_rows.items():
    t = [l for l in blocks.get(name, "").splitlines() if l.startswith("|")]
    check(len(t) == n + 2, "block %s: %d table lines, expected header + separator + %d rows" % (name, len(t), n))
    cols = [l.count("|") for l in t]
    check(len(set(cols)) == 1, "block %s: rows with different column counts %s" % (name, cols))
for name in ["sweep_td", "sweep_tz", "sweep_th", "sweep_L"]:
    check(blocks.get(name) == old.get(name), "block %s (not run here) kept as it was" % name)
sweep = [l for l in blocks["sweep_ts"].splitlines() if l.startswith("| maniskill")]
check(all(re.search(r"\| \d+ / \d+ \|", l) for l in sweep), "sweep rows carry both scenarios' ms/action")
check("--sweep ts" in blocks["runs"] and "--svla-timing policy" in blocks["runs"], "runs table has the commands")
sys.exit(1 if fails else 0)
PY
# docs/sw.md's blocks have the generator's headers; a changed header is found.
/usr/bin/python3 "$SRC/scripts/eval_tables.py" "$OUT/runs" --check "$SRC/docs/sw.md"
sed 's/| suite | mode | verified | truly bad |/| suite | mode | checked | truly bad |/' "$SRC/docs/sw.md" >"$OUT/bad.md"
if /usr/bin/python3 "$SRC/scripts/eval_tables.py" "$OUT/runs" --check "$OUT/bad.md" >"$OUT/bad.log"; then
  echo "FAIL: --check accepted a changed header"
  exit 1
fi
grep -q "block 'discrimination' header differs" "$OUT/bad.log" || { cat "$OUT/bad.log"; exit 1; }
# No results: a clear message and a non-zero exit.
mkdir -p "$OUT/empty"
if /usr/bin/python3 "$SRC/scripts/eval_tables.py" "$OUT/empty" 2>"$OUT/empty.err"; then
  echo "FAIL: no results accepted"
  exit 1
fi
grep -q "no \*/results.json" "$OUT/empty.err" || { cat "$OUT/empty.err"; exit 1; }
echo "ok: eval_tables regenerated the blocks from a 1-episode run; docs/sw.md's blocks match the generator's headers"
