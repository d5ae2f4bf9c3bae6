#!/usr/bin/env bash
# C++ formatting against .clang-format (clang-format 14, Debian clang-format).
#
#   scripts/format.sh [--check] [BASE]   lines changed since git revision BASE (default HEAD,
#                                         i.e. uncommitted changes); --check: report, exit 1 if
#                                         any changed line is not formatted; otherwise fix them
#   scripts/format.sh --all [--check]    every tracked C++ file (the tree predates the config:
#                                         --all --check lists the files that differ)
#
# The tree was written before .clang-format existed, so the gate is on changed lines
# (git clang-format), not a one-shot reformat of every file.
set -euo pipefail
cd "$(dirname "$0")/.."
CF=${CLANG_FORMAT:-clang-format}
command -v "$CF" >/dev/null || { echo "format: $CF not found (Debian package clang-format; scripts/setup.sh)" >&2; exit 2; }
check=0 all=0 base=HEAD
for a in "$@"; do
  case "$a" in
    --check) check=1 ;;
    --all) all=1 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "format: unknown option $a (use --check, --all, or a git revision)" >&2; exit 2 ;;
    *) base=$a ;;
  esac
done

if [ $all = 1 ]; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
  if [ $check = 0 ]; then "$CF" -i "${files[@]}"; echo "format: formatted ${#files[@]} files"; exit 0; fi
  bad=0
  for f in "${files[@]}"; do
    "$CF" "$f" | cmp -s - "$f" || { echo "format: differs: $f"; bad=$((bad + 1)); }
  done
  echo "format: $bad of ${#files[@]} files differ from .clang-format"
  [ $bad = 0 ]
  exit
fi

git rev-parse --verify -q "$base^{commit}" >/dev/null || { echo "format: '$base' is not a git revision" >&2; exit 2; }
gcf=$(command -v git-clang-format || echo /usr/lib/llvm-14/bin/git-clang-format)
[ -x "$gcf" ] || { echo "format: git-clang-format not found (Debian package clang-format)" >&2; exit 2; }
if [ $check = 1 ]; then
  out=$("$gcf" --binary "$(command -v "$CF")" --diff "$base" -- '*.cpp' '*.hpp' '*.h' 2>&1 || true)
  case "$out" in
    ""|"no modified files to format"*|"clang-format did not modify any files"*)
      echo "format: lines changed since $base follow .clang-format"; exit 0 ;;
  esac
  printf '%s\n' "$out"
  echo "format: the lines above changed since $base are not formatted; run scripts/format.sh $base" >&2
  exit 1
fi
"$gcf" --binary "$(command -v "$CF")" -f "$base" -- '*.cpp' '*.hpp' '*.h'
