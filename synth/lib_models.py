#!/usr/bin/python3
"""Behavioural Verilog models of liberty cells, generated from their `function`
and `ff` groups (for the gate-level simulation of synth/gls.py when a library
ships no Verilog models of its own, e.g. the sky130 liberty).

    /usr/bin/python3 synth/lib_models.py LIB OUT.v [--cells CELL ...]

The mapping (docs/synth.md "Gate-level simulation"):
  * a combinational output becomes `assign PIN = <function>;` with the Liberty
    operators translated: `!x` and `x'` -> `~x`, `&`, `*` and juxtaposition ->
    `&`, `|` and `+` -> `|`, `^` -> `^`, constants 0/1 -> 1'b0/1'b1;
  * an `ff (IQ, IQN)` group becomes a register IQ updated at the rising edge of
    clocked_on with next_state, cleared / preset asynchronously while clear /
    preset are true (clear wins, as most libraries' clear_preset_var1 : L);
    IQN = ~IQ;
  * a cell with a latch, statetable or bus, or a pin without function (power,
    analog, diode, decap cells) is not modelled: a netlist using such a cell
    fails to elaborate in Icarus, it is not silently simulated.
The models use the same functions Yosys and ABC mapped from, so this checks
the flow (mapping, fan-out buffering, netlist writing, tie cells), not the
library's own characterisation; a library's shipped models (osu018) check more.
"""
import argparse
import os
import re
import sys

sys.dont_write_bytecode = True  # keep synth/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liberty  # noqa: E402

_TOK = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_\[\]\.]*|[01]|[!'&*|+^()])")


class ExprError(ValueError):
    pass


def to_verilog(expr, names):
    """Liberty boolean expression -> Verilog expression over the given pin names."""
    toks, pos = [], 0
    expr = expr.strip()
    while pos < len(expr):
        m = _TOK.match(expr, pos)
        if not m:
            if expr[pos:].strip() == "":
                break
            raise ExprError(f"cannot read function {expr!r} at {expr[pos:]!r}")
        toks.append(m.group(1))
        pos = m.end()
    k = [0]

    def peek():
        return toks[k[0]] if k[0] < len(toks) else None

    def take():
        k[0] += 1
        return toks[k[0] - 1]

    def primary():
        t = peek()
        if t is None:
            raise ExprError(f"function {expr!r} ends early")
        if t == "!":
            take()
            return f"~{primary()}"
        if t == "(":
            take()
            e = orx()
            if take() != ")":
                raise ExprError(f"unbalanced parentheses in {expr!r}")
            v = f"({e})"
        elif t in ("0", "1"):
            take()
            v = f"1'b{t}"
        elif re.match(r"[A-Za-z_]", t):
            take()
            if t not in names:
                raise ExprError(f"function {expr!r} names {t}, not a pin or state variable")
            v = t
        else:
            raise ExprError(f"unexpected {t!r} in {expr!r}")
        while peek() == "'":
            take()
            v = f"~{v}"
        return v

    def andx():
        e = [primary()]
        while peek() is not None and peek() not in ("|", "+", "^", ")"):
            if peek() in ("&", "*"):
                take()
            e.append(primary())
        return " & ".join(e) if len(e) == 1 else "(" + " & ".join(e) + ")"

    def xorx():
        e = [andx()]
        while peek() == "^":
            take()
            e.append(andx())
        return e[0] if len(e) == 1 else "(" + " ^ ".join(e) + ")"

    def orx():
        e = [xorx()]
        while peek() in ("|", "+"):
            take()
            e.append(xorx())
        return e[0] if len(e) == 1 else "(" + " | ".join(e) + ")"

    out = orx()
    if peek() is not None:
        raise ExprError(f"trailing {peek()!r} in {expr!r}")
    return out


def cell_model(name, cell):
    pins = cell["pins"]
    if any(d.get("bus") for d in pins.values()):
        raise ExprError(f"cell {name}: bus pins are not modelled")
    ins = [p for p, d in pins.items() if d["direction"] == "input"]
    outs = [p for p, d in pins.items() if d["direction"] == "output"]
    seq = cell["seq"]
    L = [f"module {name} ({', '.join(ins + outs)});"]
    L += [f"  input {p};" for p in ins] + [f"  output {p};" for p in outs]
    names = set(ins)
    if seq is not None:
        if seq["kind"] != "ff" or len(seq["vars"]) != 2:
            raise ExprError(f"cell {name}: {seq['kind']} groups are not modelled")
        iq, iqn = seq["vars"]
        names |= {iq, iqn}
        L.append(f"  reg {iq};")
        L.append(f"  wire {iqn} = ~{iq};")
        clk = to_verilog(seq["clocked_on"], set(ins))
        nxt = to_verilog(seq["next_state"], set(ins) | {iq})
        L.append(f"  wire clk_w = {clk};")
        L.append(f"  wire next_w = {nxt};")
        ev, body = ["posedge clk_w"], []
        for kind, val in (("clear", "1'b0"), ("preset", "1'b1")):
            if seq.get(kind):
                L.append(f"  wire {kind}_w = {to_verilog(seq[kind], set(ins))};")
                ev.append(f"posedge {kind}_w")
                body.append(f"if ({kind}_w) {iq} <= {val};")
        chain = " else ".join(body + [f"{iq} <= next_w;"])
        L.append(f"  always @({' or '.join(ev)}) {chain}")
    for o in outs:
        f = pins[o]["function"]
        if f is None:
            raise ExprError(f"cell {name}: output {o} has no function")
        L.append(f"  assign {o} = {to_verilog(f, names)};")
    L.append("endmodule")
    return "\n".join(L) + "\n"


def netlist_cells(netlist_paths, known):
    used = set()
    for p in netlist_paths:
        with open(p) as f:
            for m in re.finditer(r"^\s*([A-Za-z_][A-Za-z0-9_$]*)\s+\\?\S+\s*\(\s*$", f.read(), re.M):
                if m.group(1) in known:
                    used.add(m.group(1))
    return sorted(used)


def write_models(lib_path, out_path, cells=None, netlists=()):
    s = liberty.summarize(lib_path)
    names = cells or netlist_cells(netlists, s["cells"])
    text = ["// Generated by synth/lib_models.py from " + lib_path + " (cell functions; see its docstring)",
            "`timescale 1ns / 1ps"]
    for n in names:
        if n not in s["cells"]:
            raise ExprError(f"cell {n} is not in {lib_path}")
        text.append(cell_model(n, s["cells"][n]))
    with open(out_path, "w") as f:
        f.write("\n".join(text))
    return names


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("liberty")
    ap.add_argument("output")
    ap.add_argument("--cells", nargs="*", default=None)
    ap.add_argument("--netlists", nargs="*", default=[], help="model the cells these netlists use")
    args = ap.parse_args(argv)
    try:
        names = write_models(args.liberty, args.output, args.cells, args.netlists)
    except (liberty.LibertyError, ExprError, OSError) as e:
        print(f"lib_models: error: {e}", file=sys.stderr)
        return 2
    print(f"lib_models: {len(names)} cell models in {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
