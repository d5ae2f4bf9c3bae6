#!/usr/bin/python3
"""Fan-out buffering of a flat Yosys netlist (ABC does not buffer nets driven
by flip-flops or input ports, and this flow has no sizing/repair tool).

    /usr/bin/python3 synth/buffer_fanout.py IN.v OUT.v --liberty L [--max-fanout 8]
        [--exclude clk_i rst_ni]

Every net with more than --max-fanout cell-input loads gets a tree of buffer
cells (the liberty's single-input identity cell, BUF_X1 in the shipped
library): the loads are split into groups of at most max-fanout, each group is
driven by its own buffer, and the buffers are grouped again until the original
net drives at most max-fanout of them. The clock and reset nets are excluded
(ideal clock and a false-path reset, as in a pre-layout Design Compiler run).
The logic function is unchanged (checked by the gate-level simulation tests).
Prints the number of buffers added.
"""
import argparse
import re
import sys

CELL_START = re.compile(r"^\s*(\w+)\s+(\\\S+|\w+)\s*\(\s*$")
CONN = re.compile(r"^(\s*)\.(\w+)\((.*)\)(,?)\s*$")


def groups(text, keyword):
    """(name, body) of every `keyword (name) { ... }` group, braces matched."""
    out = []
    for m in re.finditer(keyword + r"\s*\(\s*\"?(\w+)\"?\s*\)\s*\{", text):
        depth, i = 1, m.end()
        while depth and i < len(text):
            depth += (text[i] == "{") - (text[i] == "}")
            i += 1
        out.append((m.group(1), text[m.end():i - 1]))
    return out


def liberty_pins(lib_text):
    """{cell: set of input pins}, and (name, in pin, out pin) of a buffer cell
    (a combinational cell with one input and one output whose function is the input)."""
    inputs, bufs = {}, []
    for name, body in groups(lib_text, r"\bcell"):
        pins = groups(body, r"\bpin")
        ins = [p for p, b in pins if re.search(r"direction\s*:\s*input", b)]
        outs = [(p, b) for p, b in pins if re.search(r"direction\s*:\s*output", b)]
        inputs[name] = set(ins)
        if len(ins) == 1 and len(outs) == 1 and not re.search(r"\b(ff|latch)\s*\(", body):
            f = re.search(r'function\s*:\s*"([^"]*)"', outs[0][1])
            if f and f.group(1).strip("() ") == ins[0]:
                bufs.append((name, ins[0], outs[0][0]))
    return inputs, (min(bufs) if bufs else None)


def buffer_netlist(text, inputs, buf, max_fanout, exclude):
    lines = text.split("\n")
    loads = {}  # net expression -> list of line indices (cell input connections)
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
            elif ln.strip() == ");":
                cell_type = None
    excluded = set(exclude)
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
    args = ap.parse_args(argv)
    if args.max_fanout < 2:
        print("buffer_fanout: --max-fanout must be >= 2", file=sys.stderr)
        return 2
    try:
        text = open(args.input).read()
        lib = open(args.liberty, errors="replace").read()
    except OSError as e:
        print(f"buffer_fanout: {e}", file=sys.stderr)
        return 2
    if text.count("\nmodule ") + text.startswith("module ") > 1:
        print("buffer_fanout: the netlist must be flat (one module)", file=sys.stderr)
        return 2
    inputs, buf = liberty_pins(lib)
    if buf is None:
        print("buffer_fanout: no buffer cell in the liberty", file=sys.stderr)
        return 2
    out, n = buffer_netlist(text, inputs, buf, args.max_fanout, args.exclude)
    with open(args.output, "w") as f:
        f.write(out)
    print(f"buffers_added {n} cell {buf[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
