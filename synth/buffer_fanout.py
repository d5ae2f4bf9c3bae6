#!/usr/bin/python3
"""Fan-out buffering of a flat Yosys netlist (ABC does not buffer nets driven
by flip-flops or input ports, and this flow has no sizing/repair tool).

    /usr/bin/python3 synth/buffer_fanout.py IN.v OUT.v --liberty L [--max-fanout 8]
        [--exclude clk_i rst_ni]

Every net with more than --max-fanout cell-input loads gets a tree of buffer
cells (the liberty's smallest single-input identity cell, picked by function in
synth/liberty.py, or --buffer; BUF_X1 in the shipped library): the loads are split into groups of at most max-fanout, each group is
driven by its own buffer, and the buffers are grouped again until the original
net drives at most max-fanout of them. The clock and reset nets are excluded
(ideal clock and a false-path reset, as in a pre-layout Design Compiler run),
and so are nets driven by the --tie-cells (constant: no timing).
The logic function is unchanged (checked by the gate-level simulation tests).
Prints the number of buffers added.
"""
import argparse
import os
import re
import sys

sys.dont_write_bytecode = True  # keep synth/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liberty  # noqa: E402

CELL_START = re.compile(r"^\s*(\w+)\s+(\\\S+|\w+)\s*\(\s*$")
CONN = re.compile(r"^(\s*)\.(\w+)\((.*)\)(,?)\s*$")


def liberty_pins(summary, buffer_cell=None):
    """{cell: set of input pins}, and (name, in pin, out pin) of the buffer cell:
    buffer_cell if given, else the smallest cell whose function is its input
    (synth/liberty.py picks it by function)."""
    inputs = {n: {p for p, d in c["pins"].items() if d["direction"] == "input"}
              for n, c in summary["cells"].items()}
    name = buffer_cell or liberty.find_cells(summary, required=("buffer",))["buffer"]
    cell = summary["cells"].get(name)
    if cell is None or "buffer" not in liberty.classify(cell):
        raise liberty.LibertyError(f"{name} is not a buffer cell of {summary['path']}")
    pins = cell["pins"]
    (bin_,) = [p for p, d in pins.items() if d["direction"] == "input"]
    (bout,) = [p for p, d in pins.items() if d["direction"] == "output"]
    return inputs, (name, bin_, bout)


def buffer_netlist(text, inputs, buf, max_fanout, exclude, tie_cells=()):
    lines = text.split("\n")
    loads = {}  # net expression -> list of line indices (cell input connections)
    tied = set()  # nets driven by a tie cell: constant, not buffered
    cell_type = None
    for i, ln in enumerate(lines):
        m = CELL_START.match(ln)
        if m and m.group(1) not in ("module", "input", "output", "wire", "assign", "reg"):
            cell_type = m.group(1)
            continue
        if cell_type:
            c = CONN.match(ln)
            if c:
                if c.group(2) in inputs.get(cell_type, set()):
                    net = c.group(3).strip()
                    if not re.match(r"^\d+'[bhd]", net):
                        loads.setdefault(net, []).append(i)
                elif cell_type in tie_cells:
                    tied.add(c.group(3).strip())
            elif ln.strip() == ");":
                cell_type = None
    excluded = set(exclude) | tied
    new_wires, new_cells = [], []
    counter = [0]
    bname, bin_, bout = buf

    def add_buffer(src):
        counter[0] += 1
        w = f"_fobuf_{counter[0]}_"
        new_wires.append(f"  wire {w};")
        if src.startswith("\\") and not src.endswith(" ") and "[" not in src.split()[-1][:1]:
            src += " "  # an escaped identifier ends at white space
        new_cells.append(f"  {bname} _fobuf_cell_{counter[0]}_ (\n    .{bin_}({src}),\n    .{bout}({w})\n  );")
        return w

    for net, idx in loads.items():
        if len(idx) <= max_fanout or net in excluded or net.split("[")[0].strip() in excluded:
            continue
        # leaves: groups of load connections, each driven by a new buffer
        leaves = [idx[k:k + max_fanout] for k in range(0, len(idx), max_fanout)]
        # build the tree bottom-up: nodes are lists of children (line groups or buffer nets)
        nodes = [("lines", g) for g in leaves]
        while len(nodes) > max_fanout:
            nodes = [("nodes", nodes[k:k + max_fanout]) for k in range(0, len(nodes), max_fanout)]

        def emit(node, src):
            w = add_buffer(src)
            kind, children = node
            if kind == "lines":
                for li in children:
                    c = CONN.match(lines[li])
                    lines[li] = f"{c.group(1)}.{c.group(2)}({w}){c.group(4)}"
            else:
                for ch in children:
                    emit(ch, w)

        for node in nodes:
            emit(node, net)
    if not new_cells:
        return text, 0
    end = max(i for i, ln in enumerate(lines) if ln.strip() == "endmodule")
    lines[end:end] = new_wires + new_cells
    return "\n".join(lines), counter[0]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--liberty", required=True)
    ap.add_argument("--max-fanout", type=int, default=8)
    ap.add_argument("--exclude", nargs="*", default=["clk_i", "rst_ni"])
    ap.add_argument("--buffer", default=None, help="buffer cell (default: the smallest buffer of the liberty)")
    ap.add_argument("--tie-cells", nargs="*", default=[],
                    help="tie cells: the nets they drive are constant and not buffered (a buffer tree on a tie net "
                         "only adds cells with a constant input, docs/synth.md \"Timing\")")
    args = ap.parse_args(argv)
    if args.max_fanout < 2:
        print("buffer_fanout: --max-fanout must be >= 2", file=sys.stderr)
        return 2
    try:
        text = open(args.input).read()
        inputs, buf = liberty_pins(liberty.summarize(args.liberty), args.buffer)
    except (OSError, liberty.LibertyError) as e:
        print(f"buffer_fanout: {e}", file=sys.stderr)
        return 2
    if text.count("\nmodule ") + text.startswith("module ") > 1:
        print("buffer_fanout: the netlist must be flat (one module)", file=sys.stderr)
        return 2
    out, n = buffer_netlist(text, inputs, buf, args.max_fanout, args.exclude, set(args.tie_cells))
    with open(args.output, "w") as f:
        f.write(out)
    print(f"buffers_added {n} cell {buf[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
