#!/usr/bin/python3
"""Constant cleanup of a flat mapped netlist before OpenSTA (docs/synth.md "Timing").

    /usr/bin/python3 synth/const_simplify.py IN.v OUT.v --liberty L [--check]

Why: OpenSTA 2.0 (Debian's 0~20191111gitc018cb2) propagates power activities
with a breadth-first search (Power::ensureActivities) that follows timing edges
the levelizer skipped: edges that constants disable (Sim sets their timing sense
to none in every instance with a constant pin) and pins that are constant
themselves (never levelized: they keep level 0). BfsIterator::visit walks the
vector of one level by reference while the visitor appends to the queue; a
vertex appended to the level being walked (a constant output reached from a
live input, then its constant loads, all at level 0; or ASAP7's FAx1 CON -> SN
arc, both outputs at one level) can reallocate that vector under the loop:
valgrind reports the read of freed memory, and whether it segfaults depends on
the heap (upstream fixed the loop in 2023, commit 4f870fca).

Constants reach mapped cells when ABC or Yosys's later passes find a signal
constant that feeds a cell they do not map (the full adders of
synth/scripts/arith.py). A synthesis tool would simplify such cells; this pass
does: constants are propagated from the tie cells and literal constants through
the cells' liberty functions; every combinational cell with a constant input
is replaced by cells that compute its outputs from its live inputs only (a
constant output's loads move to a tie cell, an output equal to one input
becomes a wire, an inverter or a buffer, any other by the smallest usable cell
with that truth table, or one with the complement and an inverter); cells whose
outputs no longer drive anything are removed. The result has no combinational
cell with a constant input except where no cell matches ("kept", printed).
Flip-flops keep their tied pins (their arcs are safe: the reset is not
buffered, see the docs).

Prints one line: const_simplify {json} (constant nets, cells removed and added
by type, area change, cells kept).
"""
import argparse
import itertools
import json
import os
import re
import sys

sys.dont_write_bytecode = True  # keep synth/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lib_models  # noqa: E402
import liberty  # noqa: E402

CELL_START = re.compile(r"^\s*(\w+)\s+(\\\S+|\w+)\s*\(\s*$")
CONN = re.compile(r"^\s*\.(\w+)\((.*)\),?\s*$")
LITERAL = re.compile(r"^1'[bh]([01])$")
KEYWORDS = ("module", "input", "output", "wire", "assign", "reg", "inout")
MAX_LIVE = 10  # inputs enumerated per cell (2^10 rows); a wider cell is left alone


class Cells:
    """The combinational cells of a liberty summary as truth-table functions."""

    def __init__(self, summary, picks, excluded=()):
        self.summary, self.picks = summary, picks
        self.usable = liberty.usable(summary["cells"], excluded)
        self._fn, self._lib = {}, None

    def io(self, name):
        c = self.summary["cells"].get(name)
        if c is None:
            return None
        ins = sorted(p for p, d in c["pins"].items() if d["direction"] == "input")
        outs = sorted(p for p, d in c["pins"].items() if d["direction"] == "output")
        return c, ins, outs

    def func(self, name, out):
        """Python code of an output's function over the cell's inputs, or None (sequential,
        no function, or one that names internal state)."""
        key = (name, out)
        if key not in self._fn:
            c, ins, _ = self.io(name)
            fn = c["pins"][out].get("function")
            code = None
            if c["seq"] is None and fn:
                try:
                    expr = lib_models.to_verilog(fn, set(ins)).replace("1'b", "")
                    code = compile(f"({expr}) & 1", f"<{name}.{out}>", "eval")
                    eval(code, {}, {p: 0 for p in ins})
                except (lib_models.ExprError, SyntaxError, NameError):
                    code = None
            self._fn[key] = code
        return self._fn[key]

    def table(self, name, out, values):
        """Values of the output over every assignment of the inputs missing from values
        (dict pin -> 0/1), in the order of itertools.product over sorted(missing)."""
        _, ins, _ = self.io(name)
        code = self.func(name, out)
        free = [p for p in ins if p not in values]
        env = dict(values)
        rows = []
        for bits in itertools.product((0, 1), repeat=len(free)):
            env.update(zip(free, bits))
            rows.append(eval(code, {}, env))
        return free, tuple(rows)

    def library(self):
        """{(n inputs, truth table): (area, cell, [inputs in table order], output)} of the usable
        single-output combinational cells, every input order (the smallest cell per table)."""
        if self._lib is None:
            self._lib = {}
            for name in self.usable:
                c, ins, outs = self.io(name)
                if c["seq"] is not None or len(outs) != 1 or not ins or len(ins) > 4:
                    continue
                if self.func(name, outs[0]) is None:
                    continue
                for perm in itertools.permutations(ins):
                    rows = []
                    for bits in itertools.product((0, 1), repeat=len(perm)):
                        rows.append(eval(self.func(name, outs[0]), {}, dict(zip(perm, bits))))
                    key = (len(perm), tuple(rows))
                    best = self._lib.get(key)
                    if best is None or (c["area"], name) < best[:2]:
                        self._lib[key] = (c["area"], name, list(perm), outs[0])
        return self._lib


class Netlist:
    """A flat Yosys netlist (write_verilog -noattr after splitnets): instances as
    (type, name, [(pin, net)]) and the other lines kept as they are."""

    def __init__(self, text):
        self.lines = text.split("\n")
        self.insts = []      # [type, name, [[pin, net]], first line, last line] (None: removed)
        self.observed = set()  # nets the module's ports or assigns see
        outputs = set()
        cur = None
        for i, ln in enumerate(self.lines):
            if cur is not None:
                m = CONN.match(ln)
                if m:
                    cur[2].append([m.group(1), m.group(2).strip()])
                elif ln.strip() == ");":
                    cur[4] = i
                    self.insts.append(cur)
                    cur = None
                continue
            m = CELL_START.match(ln)
            if m and m.group(1) not in KEYWORDS:
                cur = [m.group(1), m.group(2), [], i, None]
                continue
            s = ln.strip()
            if s.startswith("output"):
                outputs.add(s.rstrip(";").split()[-1])
            elif s.startswith("assign"):
                for tok in re.findall(r"\\\S+|[A-Za-z_][\w$]*(?:\s*\[\d+\])?", s[len("assign"):]):
                    self.observed.add(tok.replace(" ", ""))
        self.outputs = outputs
        self.new_wires, self.assigns = [], []
        self.count = 0

    def is_observed(self, net):
        return net in self.observed or net.split("[")[0] in self.outputs

    def fresh(self, stem):
        self.count += 1
        w = f"_csimp_{stem}{self.count}_"
        self.new_wires.append(f"  wire {w};")
        return w

    def add_cell(self, typ, conns):
        self.count += 1
        inst = [typ, f"_csimp_cell_{self.count}_", [list(c) for c in conns], None, None]
        self.insts.append(inst)
        return inst

    def text(self):
        out = list(self.lines)
        drop = set()
        for inst in self.insts:
            if inst[3] is None:
                continue
            if inst[0] is None:
                drop.update(range(inst[3], inst[4] + 1))
                continue
            # rewrite the connections of a kept instance in place
            conn_lines = [k for k in range(inst[3] + 1, inst[4]) if CONN.match(out[k])]
            for k, (pin, net) in zip(conn_lines, inst[2]):
                comma = "," if out[k].rstrip().endswith(",") else ""
                out[k] = f"    .{pin}({_emit(net)}){comma}"
        body = [ln for k, ln in enumerate(out) if k not in drop]
        cells = []
        for inst in self.insts:
            if inst[3] is None and inst[0] is not None:
                conns = ",\n".join(f"    .{p}({_emit(n)})" for p, n in inst[2])
                cells.append(f"  {inst[0]} {inst[1]} (\n{conns}\n  );")
        end = max(i for i, ln in enumerate(body) if ln.strip() == "endmodule")
        body[end:end] = self.new_wires + cells + self.assigns
        return "\n".join(body)


def _emit(net):
    return net + " " if net.startswith("\\") else net


def _const_of(net, const):
    m = LITERAL.match(net)
    return int(m.group(1)) if m else const.get(net)


def propagate(nl, cells):
    """{net: 0/1} of the constant nets: tie cells and literals through the cells' functions."""
    const, loads = {}, {}
    for k, inst in enumerate(nl.insts):
        io = cells.io(inst[0])
        if io is None:
            continue
        for pin, net in inst[2]:
            if pin in io[1]:
                loads.setdefault(net, []).append(k)
    work = []
    for k, inst in enumerate(nl.insts):
        io = cells.io(inst[0])
        if io is None:
            continue
        if not io[1] or any(LITERAL.match(n) for p, n in inst[2] if p in io[1]):
            work.append(k)
    while work:
        k = work.pop()
        inst = nl.insts[k]
        c, ins, outs = cells.io(inst[0])
        conn = dict(inst[2])
        vals = {p: _const_of(conn[p], const) for p in ins if p in conn}
        vals = {p: v for p, v in vals.items() if v is not None}
        if len(ins) - len(vals) > MAX_LIVE:
            continue
        for o in outs:
            net = conn.get(o)
            if net is None or net in const or cells.func(inst[0], o) is None:
                continue
            _, rows = cells.table(inst[0], o, vals)
            if len(set(rows)) == 1:
                const[net] = rows[0]
                work.extend(loads.get(net, []))
    return const


def _support(free, rows):
    """The inputs a truth table depends on, and the table over them."""
    dep = []
    for i, p in enumerate(free):
        step = 1 << (len(free) - 1 - i)
        if any(rows[r] != rows[r ^ step] for r in range(len(rows))):
            dep.append(p)
    idx = [free.index(p) for p in dep]
    sub = []
    for bits in itertools.product((0, 1), repeat=len(dep)):
        r = 0
        for i, b in zip(idx, bits):
            r |= b << (len(free) - 1 - i)
        sub.append(rows[r])
    return dep, tuple(sub)


def simplify(text, cells, ties):
    """(new text, stats). ties = {'tie_high': (cell, pin), 'tie_low': (cell, pin)} or None (then
    literal constants are connected)."""
    nl = Netlist(text)
    before = _counts(nl)
    const = propagate(nl, cells)
    loads = {}
    for inst in nl.insts:
        io = cells.io(inst[0])
        for c in inst[2]:
            if io and c[0] in io[1]:
                loads.setdefault(c[1], []).append(c)
    tie_net = {}

    def tie(v):
        if v not in tie_net:
            if ties is None:
                tie_net[v] = f"1'h{v}"
            else:
                cell, pin = ties["tie_high" if v else "tie_low"]
                w = nl.fresh(f"tie{v}_")
                nl.add_cell(cell, [(pin, w)])
                tie_net[v] = w
                const[w] = v  # later cells see their rewired input as the constant it is
        return tie_net[v]

    inv, buf = cells.picks.get("inverter"), cells.picks.get("buffer")
    pin_io = lambda name: (cells.io(name)[1], cells.io(name)[2])  # noqa: E731
    replaced, kept = 0, {}
    lib = cells.library()

    def new_cell(typ, conns):
        inst = nl.add_cell(typ, conns)
        for c in inst[2]:
            if c[0] in cells.io(typ)[1]:
                loads.setdefault(c[1], []).append(c)
        return inst

    for inst in list(nl.insts):
        typ = inst[0]
        io = cells.io(typ) if typ else None
        if io is None or io[0]["seq"] is not None or not io[1]:
            continue
        c, ins, outs = io
        conn = dict(inst[2])
        vals = {p: _const_of(conn[p], const) for p in ins if p in conn}
        vals = {p: v for p, v in vals.items() if v is not None}
        if not vals or len(ins) - len(vals) > MAX_LIVE or any(cells.func(typ, o) is None for o in outs):
            continue
        plan = []
        for o in outs:
            net = conn.get(o)
            if net is None or (not loads.get(net) and not nl.is_observed(net)):
                continue
            free, rows = cells.table(typ, o, vals)
            dep, sub = _support(free, rows)
            srcs = [conn[p] for p in dep]
            if not dep:
                plan.append(("const", net, sub[0]))
            elif len(dep) == 1 and sub == (0, 1):
                plan.append(("wire", net, srcs[0]))
            elif len(dep) == 1 and inv:
                plan.append(("cell", net, inv, pin_io(inv)[0], srcs, False))
            elif (len(dep), sub) in lib:
                _, name, order, _ = lib[(len(dep), sub)]
                plan.append(("cell", net, name, order, srcs, False))
            elif (len(dep), tuple(1 - x for x in sub)) in lib and inv:
                _, name, order, _ = lib[(len(dep), tuple(1 - x for x in sub))]
                plan.append(("cell", net, name, order, srcs, True))
            else:
                plan = None
                break
        if plan is None:
            kept[typ] = kept.get(typ, 0) + 1
            continue
        # the old cell goes: its input connections are no loads any more
        for cc in inst[2]:
            if cc[0] in ins and cc[1] in loads:
                loads[cc[1]] = [x for x in loads[cc[1]] if x is not cc]
        replaced += 1
        inst[0] = None
        for step in plan:
            kind, net = step[0], step[1]
            if kind in ("const", "wire"):
                src = tie(step[2]) if kind == "const" else step[2]
                if nl.is_observed(net):  # a port's net must stay driven
                    if kind == "const" and ties is not None:
                        cell, pin = ties["tie_high" if step[2] else "tie_low"]
                        new_cell(cell, [(pin, net)])
                    elif kind == "const":
                        nl.assigns.append(f"  assign {_emit(net)}= 1'h{step[2]};")
                    else:
                        bi, bo = pin_io(buf)
                        new_cell(buf, [(bi[0], src), (bo[0], net)])
                for ld in loads.get(net, []):
                    ld[1] = src
                loads.setdefault(src, []).extend(loads.pop(net, []))
                continue
            name, order, srcs, invert = step[2], step[3], step[4], step[5]
            co = pin_io(name)[1]
            out_net = nl.fresh("n") if invert else net
            new_cell(name, [(p, s) for p, s in zip(order, srcs)] + [(co[0], out_net)])
            if invert:
                ii, io_ = pin_io(inv)
                new_cell(inv, [(ii[0], out_net), (io_[0], net)])
    dead = _sweep(nl, cells)
    after = _counts(nl)
    removed = {t: n - after.get(t, 0) for t, n in before.items() if n > after.get(t, 0)}
    added = {t: n - before.get(t, 0) for t, n in after.items() if n > before.get(t, 0)}
    area = lambda d: sum(cells.summary["cells"][t]["area"] * n for t, n in d.items())  # noqa: E731
    stats = {"constant_nets": len(const), "cells_replaced": replaced, "removed": removed, "added": added,
             "area_delta_um2": round(area(added) - area(removed), 4), "kept": kept, "dead_removed": dead}
    return nl.text(), stats


def _counts(nl):
    out = {}
    for inst in nl.insts:
        if inst[0] is not None:
            out[inst[0]] = out.get(inst[0], 0) + 1
    return out


def _sweep(nl, cells):
    """Removes combinational cells none of whose outputs drives a load or a port, until none is left."""
    dead = 0
    while True:
        used = {}
        for inst in nl.insts:
            if inst[0] is None:
                continue
            io = cells.io(inst[0])
            for p, n in inst[2]:
                if io is None or p in io[1]:
                    used[n] = used.get(n, 0) + 1
        gone = 0
        for inst in nl.insts:
            if inst[0] is None:
                continue
            io = cells.io(inst[0])
            if io is None or io[0]["seq"] is not None:
                continue
            outs = [n for p, n in inst[2] if p in io[2]]
            if all(not used.get(n) and not nl.is_observed(n) for n in outs):
                inst[0] = None
                gone += 1
        dead += gone
        if not gone:
            return dead


def violations(text, cells):
    """Combinational cells (not tie cells) with a constant input pin: the condition OpenSTA 2.0's
    activity search trips over (module docstring). [(cell type, instance, constant pins)]."""
    nl = Netlist(text)
    const = propagate(nl, cells)
    out = []
    for inst in nl.insts:
        io = cells.io(inst[0])
        if io is None or io[0]["seq"] is not None or not io[1]:
            continue
        pins = [p for p, n in inst[2] if p in io[1] and _const_of(n, const) is not None]
        if pins:
            out.append((inst[0], inst[1], pins))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input")
    ap.add_argument("output", nargs="?")
    ap.add_argument("--liberty", required=True)
    ap.add_argument("--dont-use", nargs="*", default=[])
    ap.add_argument("--check", action="store_true",
                    help="only list the combinational cells with a constant input (exit 1 if any)")
    args = ap.parse_args(argv)
    try:
        text = open(args.input).read()
        summary = liberty.summarize(args.liberty)
        picks = liberty.find_cells(summary, args.dont_use)
    except (OSError, liberty.LibertyError) as e:
        print(f"const_simplify: {e}", file=sys.stderr)
        return 2
    cells = Cells(summary, picks, liberty.excluded(summary, args.dont_use))
    if args.check:
        v = violations(text, cells)
        for typ, name, pins in v:
            print(f"{typ} {name}: constant {' '.join(pins)}")
        print(f"cells_with_constant_inputs {len(v)}")
        return 1 if v else 0
    if not args.output:
        print("const_simplify: give OUT.v (or --check)", file=sys.stderr)
        return 2
    ties = None
    if "tie_high" in picks and "tie_low" in picks:
        ties = {}
        for fn, v in (("tie_high", "1"), ("tie_low", "0")):
            pins = summary["cells"][picks[fn]]["pins"]
            ties[fn] = (picks[fn], next(p for p, d in pins.items()
                                        if d["direction"] == "output" and liberty.norm_fn(d["function"]) == v))
    out, stats = simplify(text, cells, ties)
    with open(args.output, "w") as f:
        f.write(out)
    print("const_simplify " + json.dumps(stats, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
