#!/usr/bin/python3
"""Icarus Verilog cross-checks of rtl/preproc.v and rtl/state_predictor.v
against the golden model (a second, 4-state simulator next to Verilator).

    run_icarus.py <preproc|state_predictor> <specvla_icarus_vectors> <work dir> [--frames F]

Compiles tb/icarus/<block>_tb.v with the RTL under Icarus Verilog (4-state:
registers without reset start as X; with SPECVLA_ASSERT, so a failing named
assertion of the RTL, X checks included, fails the run), then per seed writes golden-model vectors
(specvla_icarus_vectors) and simulates them. Seeds: SPECVLA_SEED=<s> runs that
seed only, SPECVLA_SEEDS=<n> (default 3) runs seeds 1..n; each is printed. On a
failure the first mismatch is printed and the seed is rerun with an FST
waveform whose path is printed. Exit 0 all pass, 1 mismatch, 2 tool error.
"""
import argparse
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = {"preproc": ["preproc.v", "preproc_lane.v", "preproc_adder_tree.v", "prim_fifo_sync.v"],
       "state_predictor": ["state_predictor.v"]}


def seeds():
    if os.environ.get("SPECVLA_SEED"):
        return [int(os.environ["SPECVLA_SEED"])]
    return list(range(1, int(os.environ.get("SPECVLA_SEEDS", "3")) + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("block", choices=sorted(RTL))
    ap.add_argument("vectors_bin")
    ap.add_argument("work")
    ap.add_argument("--frames", type=int, default=12)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    tb = f"{a.block}_tb"
    sim = os.path.join(a.work, tb + ".vvp")
    # SPECVLA_ASSERT: the RTL's named assertions (rtl/prim_assert.vh) run in the
    # 4-state simulation too, X checks (PRIM_ASSERT_KNOWN) included.
    cmd = ["iverilog", "-g2012", "-DSPECVLA_ASSERT", "-I", os.path.join(ROOT, "rtl"),
           "-I", os.path.join(ROOT, "tb", "icarus"), "-o", sim,
           os.path.join(ROOT, "tb", "icarus", tb + ".v")] + [os.path.join(ROOT, "rtl", f) for f in RTL[a.block]]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0 or p.stdout.strip() or p.stderr.strip():
        print(f"run_icarus: iverilog failed or warned:\n{p.stdout}{p.stderr}", file=sys.stderr)
        return 2
    for s in seeds():
        vec = os.path.join(a.work, f"{a.block}_seed{s}.txt")
        g = subprocess.run([a.vectors_bin, a.block, "--seed", str(s), "--frames", str(a.frames), "--out", vec],
                           capture_output=True, text=True)
        if g.returncode != 0:
            print(f"run_icarus: vector generation failed:\n{g.stdout}{g.stderr}", file=sys.stderr)
            return 2
        print(f"icarus {a.block}: seed {s} (replay: SPECVLA_SEED={s}): {g.stdout.strip()}", flush=True)
        r = subprocess.run(["vvp", "-n", sim, f"+vectors={vec}", f"+seed={s}"], capture_output=True, text=True,
                           cwd=a.work)
        out = r.stdout + r.stderr
        lines = [ln for ln in out.splitlines() if ln.startswith("ICARUS")]
        failed_asserts = [ln for ln in out.splitlines() if ln.startswith("ERROR:")]  # $error of an assertion
        for ln in lines + failed_asserts[:5]:
            print("  " + ln)
        if any(ln.startswith("ICARUS PASS") for ln in lines) and r.returncode == 0 and not failed_asserts:
            continue
        if not lines:
            print(f"run_icarus: simulation ended abnormally:\n{out}", file=sys.stderr)
            return 2
        subprocess.run(["vvp", "-n", sim, f"+vectors={vec}", f"+seed={s}", "+dump", "-fst"],
                       capture_output=True, text=True, cwd=a.work)
        print(f"  waveform: {os.path.join(a.work, tb + '.fst')}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
