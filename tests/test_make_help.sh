#!/usr/bin/env bash
# `make help` lists every target of the Makefile, one line each, and README.md's
# "All targets" block shows the same lines.
# Usage: test_make_help.sh <source dir>
set -u
cd "$1" || exit 1
targets=$(grep -Eo '^[a-zA-Z0-9_-]+:' Makefile | tr -d : | sort -u)
help=$(make --no-print-directory help) || { echo "FAIL: make help exited non-zero"; exit 1; }
fails=0
for t in $targets; do
  n=$(grep -Ec "^  make $t " <<<"$help")
  [ "$n" -eq 1 ] || { echo "FAIL: target '$t' appears $n times in make help (add a '## ' comment)"; fails=$((fails + 1)); }
done
# README's "All targets" block is the same list, line for line.
readme=$(sed -n '/^## All targets/,/^Any of them/s/^    \(make [a-zA-Z0-9_-]* .*\)$/  \1/p' README.md)
if [ "$readme" != "$help" ]; then
  echo "FAIL: README.md's make lines differ from make help:"; diff <(echo "$readme") <(echo "$help")
  fails=$((fails + 1))
fi
echo "$help"
[ $fails -eq 0 ] && echo "ok: $(wc -w <<<"$targets") targets, each on one line"
[ $fails -eq 0 ]
