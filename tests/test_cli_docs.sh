#!/usr/bin/env bash
# The CLI tables of docs/sw.md match the programs: every long option that
# `specvla_eval --help` / `specvla_train --help` prints is a row of its table,
# every option a table names exists, and every key the --config file accepts
# (sw/src/config.cpp) is named in the specvla_eval table.
# Usage: test_cli_docs.sh <specvla_eval> <specvla_train> <source dir>
set -u
EVAL=$1 TRAIN=$2 SRC=$3
DOC="$SRC/docs/sw.md"
fails=0
# The rows of the markdown table that follows the line matching $1.
table() { awk -v start="$1" 'index($0, start) { on = 1; next } on && /^\|/ { print; seen = 1; next } on && seen && !/^\|/ { exit }' "$DOC"; }
opts_help() { "$1" --help | grep -oE -- '(^|[ ,])--[A-Za-z][A-Za-z0-9-]*' | grep -oE -- '--[A-Za-z0-9-]+' | sort -u; }
opts_doc() { grep -oE -- '`--[A-Za-z][A-Za-z0-9-]*' | tr -d '`' | sort -u; }
compare() {  # name, help options file, doc options file
  local missing extra
  missing=$(comm -23 "$2" "$3"); extra=$(comm -13 "$2" "$3")
  if [ -n "$missing" ]; then echo "FAIL: $1 --help options not in docs/sw.md: $missing"; fails=$((fails + 1)); fi
  if [ -n "$extra" ]; then echo "FAIL: docs/sw.md names $1 options --help does not print: $extra"; fails=$((fails + 1)); fi
  [ -z "$missing$extra" ] && echo "ok: $1: $(wc -l < "$2") options, docs table matches --help"
}
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
opts_help "$EVAL" > "$T/eval_help"
table '| option / JSON key | default | meaning |' > "$T/eval_table"
opts_doc < "$T/eval_table" > "$T/eval_doc"
[ -s "$T/eval_help" ] && [ -s "$T/eval_doc" ] || { echo "FAIL: no options read (help or table missing)"; exit 1; }
compare specvla_eval "$T/eval_help" "$T/eval_doc"
opts_help "$TRAIN" > "$T/train_help"
table '| specvla_train option | default | meaning |' | opts_doc > "$T/train_doc"
compare specvla_train "$T/train_help" "$T/train_doc"
# JSON keys of the config file: every `k == "key"` in load_config_file.
grep -oE 'k == "[a-z_A-Z]+"' "$SRC/sw/src/config.cpp" | cut -d'"' -f2 | sort -u > "$T/keys"
[ -s "$T/keys" ] || { echo "FAIL: no config keys found in sw/src/config.cpp"; exit 1; }
nk=0
while read -r k; do
  grep -q "\`$k\`" "$T/eval_table" || { echo "FAIL: config key '$k' is not in the docs/sw.md CLI table"; fails=$((fails + 1)); }
  nk=$((nk + 1))
done < "$T/keys"
echo "checked $nk config keys"
[ "$fails" -eq 0 ] && echo "ok: CLI docs match" || exit 1
