#!/usr/bin/python3
"""scripts/top_spec.py rejects bad specs: each planted defect of rtl/specvla_top_spec.toml
(a copy, in a temporary tree) gives exit status 2 and a message naming it; the unchanged
copy passes --check. Exit 0 when every case behaves, 1 otherwise (each failure printed)."""
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPEC = "rtl/specvla_top_spec.toml"
COPY = [SPEC, "rtl/specvla_params.vh", "docs/arch.md", "docs/cosim.md", "tb/top_regs.hpp", "tb/top_configs.hpp",
        "tb/top_configs.cmake", "tb/top_vtops.hpp", "rtl/specvla_top.v", "rtl/top_regfile.v", "rtl/pe_array.v", "rtl/pe_line.v",
        "rtl/pe_unit.v"]


def sub(old, new, count=1):
    """A spec edit: replace the first `count` occurrences of old (which must be present)."""
    def f(text):
        if old not in text:
            raise AssertionError(f"test setup: {old!r} not in the spec")
        return text.replace(old, new, count)
    return f


# (case, edit of the spec text or of (path, edit) in the tree, regex the message must match)
CASES = [
    ("missing register field", sub('name = "TZ"\naddr = 2\n', 'name = "TZ"\n'),
     r"register 'TZ': missing field 'addr'"),
    ("duplicate offset", sub('name = "TH"\naddr = 3', 'name = "TH"\naddr = 2'),
     r"register 'TH': duplicate offset 2 \(also register 'TZ'\)"),
    ("array overlaps a register", sub('name = "SP_TS_LO"\naddr = 47', 'name = "SP_TS_LO"\naddr = 46'),
     r"register 'SP_TS_LO': duplicate offset 46 \(also register 'SP_COEF'\)"),
    ("offset beyond the address bits", sub('name = "SP_TD_HI"\naddr = 50', 'name = "SP_TD_HI"\naddr = 64'),
     r"register 'SP_TD_HI': offset 64 .. 64 outside 0 .. 63"),
    ("duplicate register name", sub('name = "TH"\n', 'name = "TZ"\n'), r"register 'TZ': duplicate name"),
    ("overlapping fields", sub('{ name = "REFRESH", lsb = 1', '{ name = "REFRESH", lsb = 0'),
     r"register 'CTRL' field 'REFRESH': bits overlap field 'START'"),
    ("field beyond 32 bits", sub('{ name = "ERR_CODE", lsb = 4', '{ name = "ERR_CODE", lsb = 30'),
     r"field 'ERR_CODE': bits 33:30 outside a 32-bit register"),
    ("unknown parameter", sub("params = { Lanes = 2, PePerLine = 4,", "params = { Lanes = 2, PePerLane = 4,"),
     r"config 'l2p4': unknown parameter 'PePerLane' \(known: Lanes, PePerLine,"),
    ("duplicate configuration", sub('name = "l2p10"\n', 'name = "l2p4"\n'), r"config 'l2p4': duplicate name"),
    ("unknown configuration field", sub('doc = "2 lanes x 10 PEs', 'note = "2 lanes x 10 PEs'),
     r"config 'l2p10': unknown field 'note'"),
    ("configuration without params",
     sub("params = { Lanes = 2, PePerLine = 10, BbDepth = 12, WbDepth = 3, MaxOut = 4, YfDepth = 3, ResDepth = 2, "
         "PortWords = 1 }\n", ""), r"config 'l2p10': missing field 'params'"),
    ("configuration without doc", sub('doc = "2 lanes x 10 PEs (two output words per row, partial word), tight buffers"\n', ''),
     r"config 'l2p10': missing field 'doc'"),
    ("parameter value not an integer", sub("MaxOut = 8,", 'MaxOut = "8",'),
     r"config 'l2p4': parameter 'MaxOut': expected int, got str"),
    ("unknown default of a parameter", sub('default = "TOP_MAX_OUT"', 'default = "MAX_OUTS"'),
     r"parameter 'MaxOut': default 'MAX_OUTS' is no SPECVLA_ define"),
    ("missing default value", sub("[defaults.TILE_W]\nvalue = 12\n", "[defaults.TILE_W]\n"),
     r"default 'TILE_W': missing field 'value'"),
    ("default also hand-written", sub("[defaults.MEM_W]", "[defaults.LANES]"),
     r"default 'LANES': also defined by hand in rtl/specvla_params.vh"),
    ("base not listed before", sub('base = "l2p4"', 'base = "l2p20w2"'),
     r"config 'l2p4w2': base 'l2p20w2' is not a configuration listed before it"),
    ("duplicate counter", sub('name = "WR_STALL"', 'name = "RD_STALL"'), r"counter 'RD_STALL': duplicate name"),
    ("malformed TOML", sub("[registers]\naddr_bits = 6", "[registers\naddr_bits = 6"), r"malformed TOML"),
    ("unknown section", lambda t: t + "\n[[registers_extra]]\nname = 1\n", r"spec: unknown field 'registers_extra'"),
    ("RTL default not the spec's", ("rtl/pe_array.v", sub("`SPECVLA_PE_RES_DEPTH", "16")),
     r"rtl/pe_array.v: parameter ResDepth defaults to '16', not `SPECVLA_PE_RES_DEPTH"),
    ("generated block markers gone", ("rtl/specvla_params.vh", lambda t: re.sub(r"// ---- END generated ----", "", t)),
     r"rtl/specvla_params.vh: no generated block"),
]


def run(tree, *args):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "top_spec.py"), "--root", tree, *args],
                       capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def make_tree(tmp):
    tree = tempfile.mkdtemp(dir=tmp)
    for rel in COPY:
        os.makedirs(os.path.join(tree, os.path.dirname(rel)), exist_ok=True)
        shutil.copy(os.path.join(ROOT, rel), os.path.join(tree, rel))
    return tree


# Where a configuration added to the spec must appear with no other edit: the C++ and CMake
# lists every testbench and scripts/regress take (tb/top_vtops.hpp, tb/top_configs.*,
# --list) and both documents' tables.
ADDED_IN = {"tb/top_vtops.hpp": ['#include "Vtop_l2p6.h"', "struct VTop<Vtop_l2p6>", "Vtop_l2p10w2c3, Vtop_l2p6>"],
            "tb/top_configs.hpp": ["inline TopConfig l2p6_config()", '"l2p6"'],
            "tb/top_configs.cmake": ["specvla_verilate(specvla_vtop_l2p6 ", "specvla_vtop_l2p6)"],
            "docs/arch.md": ["| `Vtop_l2p6` | quick |"], "docs/cosim.md": ["| `l2p6` | "]}


def added_config(tree):
    """0 if a configuration appended to the spec reaches every list (1 and a message if not)."""
    with open(os.path.join(tree, SPEC), "a") as f:
        f.write('\n[[config]]\nname = "l2p6"\ndoc = "test"\nbase = "l2p4"\nparams = { PePerLine = 6 }\n')
    rc, out = run(tree)
    rc2, listed = run(tree, "--list")
    missing = [f"{rel}: {w!r}" for rel, ws in ADDED_IN.items() for w in ws if w not in open(os.path.join(tree, rel)).read()]
    if rc2 == 0 and not re.search(r"^l2p6 quick .*-GPePerLine=6", listed, re.M):
        missing.append("--list: l2p6")
    if rc != 0 or rc2 != 0 or missing:
        print(f"FAIL an added configuration: exit {rc}/{rc2}, missing {missing}\n{out}")
        return 1
    print("ok   an added configuration reaches " + ", ".join(ADDED_IN) + " and --list")
    return 0


def main():
    fails = 0
    with tempfile.TemporaryDirectory() as tmp:
        rc, out = run(make_tree(tmp), "--check")
        if rc != 0:
            print(f"FAIL the unchanged spec: --check exit {rc}, expected 0\n{out}")
            fails += 1
        tree = make_tree(tmp)
        stale = os.path.join(tree, "tb/top_configs.hpp")
        with open(stale, "a") as f:
            f.write("// hand edit\n")
        rc, out = run(tree, "--check")
        if rc != 1 or "stale" not in out or "tb/top_configs.hpp" not in out or "+// hand edit" not in out.replace("-// hand", "+// hand"):
            print(f"FAIL a stale output: --check exit {rc} (expected 1, the file named and diffed)\n{out}")
            fails += 1
        fails += added_config(make_tree(tmp))
        for name, edit, want in CASES:
            tree = make_tree(tmp)
            rel, fn = edit if isinstance(edit, tuple) else (SPEC, edit)
            path = os.path.join(tree, rel)
            with open(path) as f:
                text = fn(f.read())
            with open(path, "w") as f:
                f.write(text)
            rc, out = run(tree, "--check")
            if rc != 2 or not re.search(want, out) or "Traceback" in out:
                print(f"FAIL {name}: exit {rc} (expected 2), message must match /{want}/:\n  {out.strip()}")
                fails += 1
            else:
                print(f"ok   {name}: {out.strip().splitlines()[-1]}")
    print(f"test_top_spec: {len(CASES) + 3 - fails} of {len(CASES) + 3} cases pass")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
