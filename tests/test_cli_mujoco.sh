#!/usr/bin/env bash
# specvla_eval --env: the backend option's errors (clear message, non-zero exit)
# and, in builds with MuJoCo, one short run on the MuJoCo backend.
# Usage: test_cli_mujoco.sh <path to specvla_eval> <1 if MuJoCo is compiled in, else 0>
set -u
BIN=$1
HAVE=$2
fails=0 n=0

source "$(dirname "$0")/cli_expect.sh"

expect_fail "unknown env 'bullet'" --env bullet
if [ "$HAVE" = 1 ]; then
  expect_fail "suite 'maniskill_plugcharger' is not modelled by this backend" --env mujoco --suite maniskill_plugcharger
  out=$("$BIN" --env mujoco --suite maniskill_pickcube --episodes 1 --modes v1,v5 2>&1); rc=$?
  if [ $rc -eq 0 ] && grep -q "environment: mujoco" <<<"$out" && grep -q "maniskill_pickcube" <<<"$out"; then
    echo "ok: --env mujoco --suite maniskill_pickcube runs"
  else
    echo "FAIL: --env mujoco run exit $rc:"; echo "$out" | tail -20; fails=$((fails + 1))
  fi
else
  expect_fail "not compiled into this build.*libmujoco-dev" --env mujoco
fi
[ $fails -eq 0 ] && echo "test_cli_mujoco: all passed" || echo "test_cli_mujoco: $fails failed"
[ $fails -eq 0 ]
