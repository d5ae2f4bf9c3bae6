#!/usr/bin/python3
"""Runs a command and checks both its exit status and its output.

    expect_run.py <status> <regex> <command> [args...]

Passes (exit 0) only if the command exits with exactly <status> AND its combined
stdout+stderr matches the Python regex <regex> (re.S: '.' spans lines). The
command's output is passed through, and the reason for a failure is printed.
CTest's PASS_REGULAR_EXPRESSION alone ignores the exit status, so a command
that prints its summary and then fails (or crashes after printing) would pass.
"""
import re
import subprocess
import sys


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    want, pattern, cmd = int(argv[1]), argv[2], argv[3:]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    sys.stdout.write(p.stdout)
    ok = True
    if p.returncode != want:
        print(f"expect_run: exit status {p.returncode}, expected {want}: {' '.join(cmd)}")
        ok = False
    if not re.search(pattern, p.stdout, re.S):
        print(f"expect_run: output does not match /{pattern}/")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
