#!/usr/bin/env bash
# Lints the RTL with the three tools the kit promises to support:
#   1. every rtl/*.v file at its default parameters: Verilator 5.006 --lint-only -Wall
#      (zero warnings), with and without +define+SPECVLA_ASSERT and with the coverage
#      build's +define+SPECVLA_ASSERT +define+SPECVLA_COVER; Yosys 0.23
#      read_verilog -sv; Icarus Verilog 11 -g2012;
#   2. every Verilated configuration the tests build (each specvla_verilate() call in
#      tb/*.cmake, long-only ones included), with its own top, parameters and defines,
#      under Verilator --lint-only -Wall. The builds themselves also fail on any
#      warning (cmake/specvla_verilate.cmake has no -Wno-fatal); this script checks
#      the same without building.
# Exits non-zero if any tool complains, after reporting every failure.
set -uo pipefail
cd "$(dirname "$0")/.."
shopt -s nullglob
files=(rtl/*.v rtl/*.sv)
if [ ${#files[@]} -eq 0 ]; then
  echo "lint: no RTL files under rtl/" >&2; exit 1
fi
fail=0
nlint=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# verilator_lint <label> <args...>: a run that prints anything counts as a failure.
verilator_lint() {
  local label=$1; shift
  nlint=$((nlint + 1))
  if ! out=$(verilator --lint-only -Wall -Irtl -y rtl "$@" 2>&1) || [ -n "$out" ]; then
    echo "FAIL verilator $label"; echo "$out" | sed 's/^/  /'; fail=1
  fi
}

for f in "${files[@]}"; do
  top=$(basename "$f"); top=${top%.*}
  verilator_lint "$f" --top-module "$top" "$f"
  verilator_lint "$f +define+SPECVLA_ASSERT" --top-module "$top" +define+SPECVLA_ASSERT "$f"
  # the coverage build's defines (make coverage: cover points as well)
  verilator_lint "$f +define+SPECVLA_ASSERT +define+SPECVLA_COVER" --top-module "$top" +define+SPECVLA_ASSERT \
    +define+SPECVLA_COVER "$f"
  if ! out=$(yosys -q -p "read_verilog -sv -Irtl $f" 2>&1) || echo "$out" | grep -qi 'warning\|error'; then
    echo "FAIL yosys $f"; echo "$out" | sed 's/^/  /'; fail=1
  fi
  if ! out=$(iverilog -g2012 -Irtl -yrtl -s "$top" -o "$tmp/a.out" "$f" 2>&1) || [ -n "$out" ]; then
    echo "FAIL iverilog $f"; echo "$out" | sed 's/^/  /'; fail=1
  fi
done

# The tested configurations: "specvla_verilate(<target> TOP <m> ... PARAMS <args...>)".
# Only TOP and PARAMS matter here (sources are found with -y rtl).
nconf=0
while IFS=$'\t' read -r target top params; do
  [ -n "$target" ] || continue
  nconf=$((nconf + 1))
  # shellcheck disable=SC2086  # params are separate Verilator arguments
  verilator_lint "configuration $target ($top $params)" --top-module "$top" $params "rtl/$top.v"
done < <(python3 - <<'EOF'
import glob, re
for path in sorted(glob.glob("tb/*.cmake")):
    text = re.sub(r"#[^\n]*", "", open(path).read())
    for m in re.finditer(r"specvla_verilate\(([^)]*)\)", text):
        tok = m.group(1).split()
        top = tok[tok.index("TOP") + 1]
        params = []
        if "PARAMS" in tok:
            for t in tok[tok.index("PARAMS") + 1:]:
                if re.fullmatch(r"[A-Z_]+", t):  # the next keyword (TOP, PREFIX, PAPER_SIZE, ...)
                    break
                params.append(t)
        print(f"{tok[0]}\t{top}\t{' '.join(params)}")
EOF
)
if [ "$nconf" -eq 0 ]; then
  echo "FAIL no specvla_verilate() configurations found in tb/*.cmake"; fail=1
fi

if [ $fail -eq 0 ]; then
  echo "lint: ${#files[@]} RTL files clean under verilator -Wall (plain, SPECVLA_ASSERT, +SPECVLA_COVER)," \
       "yosys read_verilog -sv, iverilog -g2012; $nconf Verilated test configurations clean under" \
       "verilator -Wall; $nlint Verilator runs, 0 warnings"
fi
exit $fail
