#!/usr/bin/env bash
# Runs the README's two commands the way a new user would: in a minimal Debian 12
# root (debootstrap --variant=minbase: bash and apt, no make, cmake, git or
# compiler), on a fresh clone of this repository's committed HEAD, and prints
# how long each step took. Needs root, debootstrap and a reachable Debian mirror
# on the host; not part of CI (it installs ~1 GB and builds everything).
#
# Usage (as root): scripts/bare_machine_check.sh [--dir DIR] [--base DIR] [--repo PATH] [--keep]
#   --dir DIR    work directory (default /var/tmp/specvla-bare); the root is DIR/root
#   --base DIR   an existing minbase root to copy instead of running debootstrap
#                (default DIR/base, created by the first run and reused)
#   --repo PATH  repository to clone (default: the one this script is in)
#   --keep       keep DIR/root afterwards (default: removed after a successful run)
# Environment: MIRROR (default http://deb.debian.org/debian), NICE (default 10).
#
# Steps inside the root (each timed, output in DIR/logs/):
#   1. bash kit demo as an unprivileged user: must fail with the apt-get line
#   2. bash kit demo with no network (unshare -n): must fail naming the packages
#   3. bash kit demo            (installs the packages, builds the demo, report)
#   4. bash kit test            (builds everything, default test suite)
set -euo pipefail

DIR=/var/tmp/specvla-bare
BASE=
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
KEEP=0
while [ $# -gt 0 ]; do
  case $1 in
    --dir) DIR=$2; shift 2 ;;
    --base) BASE=$2; shift 2 ;;
    --repo) REPO=$2; shift 2 ;;
    --keep) KEEP=1; shift ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "bare_machine_check: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
MIRROR=${MIRROR:-http://deb.debian.org/debian}
NICE=${NICE:-10}
BASE=${BASE:-$DIR/base}
ROOT=$DIR/root
LOGS=$DIR/logs

die() { echo "bare_machine_check: $*" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, chroot, mounts)"
for c in debootstrap chroot unshare git mount umount; do
  command -v $c >/dev/null || die "'$c' not found on the host (apt-get install debootstrap git util-linux coreutils)"
done
git -C "$REPO" rev-parse --verify -q HEAD >/dev/null || die "'$REPO' is not a git repository with a commit"

mounted() { awk -v r="$ROOT" '$2 == r || index($2, r "/") == 1 { print $2 }' /proc/mounts | sort -r; }
unmount_all() {
  local m
  for m in $(mounted); do umount -l "$m" 2>/dev/null || true; done
}
cleanup() {
  unmount_all
  if [ -n "$(mounted)" ]; then
    echo "bare_machine_check: could not unmount: $(mounted | tr '\n' ' '); $ROOT left in place" >&2
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

remove_root() {
  unmount_all
  [ -z "$(mounted)" ] || die "mounts left under $ROOT; not removing it"
  rm -rf --one-file-system "$ROOT"
}

mkdir -p "$DIR" "$LOGS"
rm -f "$LOGS"/*.log
TIMES=$LOGS/times.txt
: >"$TIMES"

# 0. The minimal root: debootstrap once, then a fresh copy for every run.
if [ ! -x "$BASE/bin/bash" ]; then
  echo "== debootstrap --variant=minbase bookworm $BASE ($MIRROR)"
  s=$SECONDS
  nice -n "$NICE" debootstrap --variant=minbase bookworm "$BASE" "$MIRROR" >"$LOGS/debootstrap.log" 2>&1 ||
    die "debootstrap failed; see $LOGS/debootstrap.log"
  echo "debootstrap: $((SECONDS - s)) s wall" | tee -a "$TIMES"
fi
remove_root
cp -a "$BASE" "$ROOT"
for c in make cmake git g++ gcc c++ cc verilator python3; do
  [ ! -e "$ROOT/usr/bin/$c" ] || die "the minimal root already has /usr/bin/$c; not a bare machine"
done
cp /etc/resolv.conf "$ROOT/etc/resolv.conf"
echo "deb $MIRROR bookworm main" >"$ROOT/etc/apt/sources.list"

echo "== cloning $REPO ($(git -C "$REPO" rev-parse --short HEAD)) into $ROOT/opt/specvla"
git clone -q --no-hardlinks "$REPO" "$ROOT/opt/specvla"

mount -t proc proc "$ROOT/proc"
mount --rbind /sys "$ROOT/sys" && mount --make-rslave "$ROOT/sys"
mount --rbind /dev "$ROOT/dev" && mount --make-rslave "$ROOT/dev"
mount -t tmpfs tmpfs "$ROOT/dev/shm" 2>/dev/null || true

# run NAME EXPECT(0|fail) [unshare args --] [chroot --userspec=U] COMMAND: one timed step inside the root.
ENVV=(env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 TERM=dumb)
run() {
  local name=$1 expect=$2; shift 2
  local log=$LOGS/$name.log rc=0 t
  echo "== $name: $*" | tee "$log"
  local s=$SECONDS
  t=$( { TIMEFORMAT='%R %U %S'; time nice -n "$NICE" "$@" >>"$log" 2>&1; } 2>&1 ) || rc=$?
  # `time` prints nothing when the command fails under set -e inside the group; fall back to SECONDS.
  [ -n "$t" ] || t="$((SECONDS - s)) - -"
  read -r wall user sys <<<"$t"
  printf '%-14s exit %-3s %8s s wall  %8s s user  %8s s sys\n' "$name" "$rc" "$wall" "$user" "$sys" | tee -a "$TIMES"
  tail -n 12 "$log" | sed 's/^/    | /'
  if [ "$expect" = 0 ] && [ $rc -ne 0 ]; then echo "FAIL: $name exited $rc (log: $log)"; return 1; fi
  if [ "$expect" = fail ] && [ $rc -eq 0 ]; then echo "FAIL: $name should have failed (log: $log)"; return 1; fi
  return 0
}
fails=0

# 1. Not root: the exact apt-get line.
run not_root fail chroot --userspec=nobody:nogroup "$ROOT" "${ENVV[@]}" bash -c 'cd /opt/specvla && bash kit demo' ||
  fails=$((fails + 1))
grep -q "apt-get install -y --no-install-recommends .*make" "$LOGS/not_root.log" ||
  { echo "FAIL: not_root: no apt-get line naming make"; fails=$((fails + 1)); }

# 2. No network: a clear message naming the packages, no wall of apt errors.
run no_network fail unshare -n chroot "$ROOT" "${ENVV[@]}" bash -c 'cd /opt/specvla && bash kit demo' ||
  fails=$((fails + 1))
grep -q "cannot reach a Debian mirror" "$LOGS/no_network.log" && [ "$(wc -l <"$LOGS/no_network.log")" -le 12 ] ||
  { echo "FAIL: no_network: expected a short 'cannot reach a Debian mirror' message"; fails=$((fails + 1)); }

# 3. and 4. The README's two commands.
if run demo 0 chroot "$ROOT" "${ENVV[@]}" bash -c 'cd /opt/specvla && bash kit demo'; then
  [ -s "$ROOT/opt/specvla/results/report.html" ] ||
    { echo "FAIL: demo: no results/report.html"; fails=$((fails + 1)); }
  grep -E "^demo: |^kit: |^setup: " "$LOGS/demo.log" | sed 's/^/    /'
else
  fails=$((fails + 1))
fi
if run test 0 chroot "$ROOT" "${ENVV[@]}" bash -c 'cd /opt/specvla && bash kit test'; then
  grep -E "tests passed|tests failed" "$LOGS/test.log" | sed 's/^/    /'
else
  fails=$((fails + 1))
fi

echo
echo "== times ($TIMES)"
cat "$TIMES"
if [ $fails -ne 0 ]; then
  echo "bare_machine_check: $fails step(s) failed; the root is kept at $ROOT, logs in $LOGS"
  exit 1
fi
cp "$ROOT/opt/specvla/results/report.html" "$LOGS/" 2>/dev/null || true
if [ $KEEP = 0 ]; then remove_root; fi
echo "bare_machine_check: both README commands passed on a minimal Debian 12 (logs in $LOGS)"
