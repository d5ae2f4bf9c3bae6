#!/usr/bin/env bash
# The demo report (scripts/report.py, docs/sw.md "Demo report"): renders from a
# one-episode run, every image it references is a non-empty PNG, every section
# is there, the optional inputs are optional, and bad input fails clearly.
# Usage: test_report.sh <specvla_eval> <preproc_demo> <source dir> <scratch dir>
set -u
EVAL=$1 PRE=$2 SRC=$3 TMP=$4
REPORT="/usr/bin/python3 $SRC/scripts/report.py"
rm -rf "$TMP" && mkdir -p "$TMP"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# Every <img src> of an HTML file exists next to it and starts with the PNG signature.
check_images() {
  /usr/bin/python3 - "$1" <<'PY'
import os, re, sys
page = sys.argv[1]
srcs = re.findall(r'<img[^>]*\bsrc="([^"]+)"', open(page).read())
if not srcs:
    sys.exit("no <img> in %s" % page)
for s in srcs:
    if re.match(r"[a-z]+:", s):
        sys.exit("image %s is not a local file" % s)
    p = os.path.join(os.path.dirname(page), s)
    if not os.path.isfile(p) or os.path.getsize(p) < 1000:
        sys.exit("image %s missing or nearly empty" % p)
    with open(p, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            sys.exit("image %s is not a PNG" % p)
print("ok: %d images: %s" % (len(srcs), ", ".join(srcs)))
PY
}

OUT=$TMP/run
# One episode per configuration; maniskill_pickcube's 50-step cap keeps it short.
"$EVAL" --suite maniskill_pickcube --episodes 1 --out "$OUT" --no-plots >"$TMP/eval.log" 2>&1 ||
  { cat "$TMP/eval.log"; fail "specvla_eval small run"; }
grep -q "episodes\] .* ETA" "$TMP/eval.log" || fail "no 'episodes done / total, ETA' progress line on stderr"
"$PRE" --frames 3 --rows 16 --cols 64 --json "$OUT/preproc_demo.json" >"$TMP/pre.log" 2>&1 ||
  { cat "$TMP/pre.log"; fail "preproc_demo small run"; }

if $REPORT "$OUT" --synth "$TMP/no_synth.json" >"$TMP/report.log" 2>&1; then
  page=$OUT/report.html
  check_images "$page" || fail "images of $page"
  for want in 'alt="timeline"' 'alt="ablation"' 'alt="block mix"' "Speculation metrics beside the paper" \
              "RTL matches the golden model" "make synth" "accepted" "rejected"; do
    grep -q "$want" "$page" || fail "report lacks '$want'"
  done
  grep -Eq 'https?://' "$page" && fail "report refers to the network"
  # The timeline has the four lanes and marks accepts / rejects.
  grep -q "verify (accept)\|verify (reject)" "$OUT/timeline.csv" || fail "timeline.csv has no verify verdicts"
else
  cat "$TMP/report.log"; fail "report.py on a good run"
fi

# Optional inputs: without preproc_demo.json the report still renders and says how to get it.
mkdir -p "$TMP/nopre" && cp "$OUT/results.json" "$OUT/timeline.csv" "$TMP/nopre/"
if $REPORT "$TMP/nopre" --synth "$TMP/no_synth.json" >"$TMP/nopre.log" 2>&1; then
  grep -q "preproc_demo --json" "$TMP/nopre/report.html" || fail "no hint for the missing preproc_demo.json"
else
  cat "$TMP/nopre.log"; fail "report.py without preproc_demo.json"
fi

# A synthesis report is shown when it exists; unknown fields are ignored.
cat >"$TMP/synth.json" <<'J'
{"rows": [{"module": "PE array", "status": "ok", "area28_mm2": 1.5, "power28_mw": 400, "fmax28_mhz": 600,
           "paper": {"area_mm2": 1.2, "power_mw": 300}, "new_field": 1},
          {"module": "buffers", "status": "skipped", "reason": "black box", "paper": {"area_mm2": 0.5}}],
 "total": {"area28_mm2": 1.5, "power28_mw": 400}, "paper_total": {"area_mm2": 1.93, "power_mw": 567.74}}
J
if $REPORT "$OUT" --synth "$TMP/synth.json" >/dev/null 2>&1; then
  grep -q "PE array" "$OUT/report.html" && grep -q ">1.93<" "$OUT/report.html" ||
    fail "synthesis table not rendered"
else
  fail "report.py with a synthesis report"
fi

# Added fields in results.json are ignored.
/usr/bin/python3 - "$OUT/results.json" "$TMP/extra" <<'PY'
import json, os, shutil, sys
j = json.load(open(sys.argv[1]))
j["future_section"] = {"x": 1}
for s in j["suites"]:
    for x in s["summaries"]:
        x["future_metric"] = 3.0
os.makedirs(sys.argv[2], exist_ok=True)
json.dump(j, open(os.path.join(sys.argv[2], "results.json"), "w"))
shutil.copy(os.path.join(os.path.dirname(sys.argv[1]), "timeline.csv"), sys.argv[2])
PY
$REPORT "$TMP/extra" --synth "$TMP/no_synth.json" >/dev/null 2>&1 || fail "report.py with added fields"

# Bad input: missing or malformed results.json, wrong format: exit 2 and a message naming the file.
expect_fail() {
  local re=$1 dir=$2 out rc
  out=$($REPORT "$dir" --synth "$TMP/no_synth.json" 2>&1); rc=$?
  if [ $rc -ne 2 ] || ! grep -Eq "$re" <<<"$out"; then fail "report.py $dir: exit $rc, '$out' (want 2 and /$re/)"
  else echo "ok: $dir -> exit 2: $out"; fi
}
mkdir -p "$TMP/empty" "$TMP/bad" "$TMP/wrong" "$TMP/notl"
expect_fail "cannot read specvla_eval results .*empty/results.json" "$TMP/empty"
echo '{"format": "specvla_eval results", ' >"$TMP/bad/results.json"
expect_fail "bad/results.json.* not valid JSON" "$TMP/bad"
echo '{"format": "something else", "version": 1}' >"$TMP/wrong/results.json"
expect_fail "not a version-1 specvla_eval results file" "$TMP/wrong"

# A sweep-only run (no table, no timeline.csv) still renders, with the sweep plots.
if "$EVAL" --suite maniskill_pickcube --episodes 1 --modes v1,v5 --sweep L --out "$TMP/notl" --no-plots \
     >"$TMP/sweep.log" 2>&1 && $REPORT "$TMP/notl" --synth "$TMP/no_synth.json" >>"$TMP/sweep.log" 2>&1; then
  grep -q "No timeline" "$TMP/notl/report.html" || fail "sweep-only report does not say why there is no timeline"
  grep -q 'src="sweep_L.png"' "$TMP/notl/report.html" || fail "sweep-only report has no sweep plot"
  check_images "$TMP/notl/report.html" || fail "images of the sweep-only report"
else
  cat "$TMP/sweep.log"; fail "sweep-only run and report"
fi

[ $fails -eq 0 ] && echo "test_report: all checks passed" || echo "test_report: $fails check(s) failed"
[ $fails -eq 0 ]
