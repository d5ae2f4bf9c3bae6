# Shared by the command-line tests (sourced): expect_fail runs "$BIN" with the
# given arguments and checks a non-zero exit that is not a crash (signal) and a
# stderr message matching a regex; counts checks in n and failures in fails.
n=${n:-0}
fails=${fails:-0}

# expect_fail "<message regex>" args...
expect_fail() {
  local re=$1; shift
  n=$((n + 1))
  local out rc
  out=$("$BIN" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -eq 0 ]; then
    echo "FAIL: '$*' exited 0 (expected an error matching /$re/)"; fails=$((fails + 1)); return
  fi
  if [ $rc -ge 128 ]; then  # killed by a signal (abort, segfault): a crash, not a refusal
    echo "FAIL: '$*' crashed (exit $rc): $(tail -n2 <<<"$out")"; fails=$((fails + 1)); return
  fi
  if ! grep -Eq -- "$re" <<<"$out"; then
    echo "FAIL: '$*' exit $rc, message does not match /$re/: $out"; fails=$((fails + 1)); return
  fi
  echo "ok: '$*' -> exit $rc: $(head -n1 <<<"$out")"
}
