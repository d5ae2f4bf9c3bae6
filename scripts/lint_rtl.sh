#!/usr/bin/env bash
# Lints every RTL file with the three tools the kit promises to support:
#   Verilator 5.006 --lint-only -Wall (zero warnings), Yosys 0.23 read_verilog -sv,
#   Icarus Verilog 11 -g2012. Exits non-zero on the first tool that complains,
#   after reporting every file.
set -uo pipefail
cd "$(dirname "$0")/.."
shopt -s nullglob
files=(rtl/*.v rtl/*.sv)
if [ ${#files[@]} -eq 0 ]; then
  echo "lint: no RTL files under rtl/" >&2; exit 1
fi
fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for f in "${files[@]}"; do
  top=$(basename "$f"); top=${top%.*}
  if ! out=$(verilator --lint-only -Wall -Irtl -y rtl --top-module "$top" "$f" 2>&1) || [ -n "$out" ]; then
    echo "FAIL verilator $f"; echo "$out" | sed 's/^/  /'; fail=1
  fi
  if ! out=$(yosys -q -p "read_verilog -sv -Irtl $f" 2>&1) || echo "$out" | grep -qi 'warning\|error'; then
    echo "FAIL yosys $f"; echo "$out" | sed 's/^/  /'; fail=1
  fi
  if ! out=$(iverilog -g2012 -Irtl -yrtl -s "$top" -o "$tmp/a.out" "$f" 2>&1) || [ -n "$out" ]; then
    echo "FAIL iverilog $f"; echo "$out" | sed 's/^/  /'; fail=1
  fi
done
if [ $fail -eq 0 ]; then
  echo "lint: ${#files[@]} RTL files clean under verilator -Wall, yosys read_verilog -sv, iverilog -g2012"
fi
exit $fail
