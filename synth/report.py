#!/usr/bin/python3
"""Regenerates the paper's "Area of the Robotic-specific Hardware Module" table.

    /usr/bin/python3 synth/report.py --units BUILD/synth/default/units.json
        [--check BUILD/synth/small/units.json] [--json out.json] [--text out.txt]
        [--sram-duty 1.0]

Reads the flow's results (synth/flow.py), the table description in the flow's
config ("table"), the SRAM and scaling models (synth/models.py), and prints the
table side by side with the paper's figures, the per-module Fmax and, with
--check, the hierarchical-vs-flat scaling error of a small configuration.
Method and sources: docs/synth.md.
"""
import argparse
import ast
import json
import operator
import os
import sys

sys.dont_write_bytecode = True  # keep synth/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import models  # noqa: E402

PAPER_FREQ_MHZ = 500.0
PAPER_TOTAL = {"area_mm2": 1.93, "power_mw": 567.74}

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
        ast.FloorDiv: operator.floordiv, ast.Div: operator.truediv}


class ReportError(RuntimeError):
    pass


def evaluate(expr, params):
    """Integer arithmetic over the params of specvla_params.vh (no other names)."""
    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return node.value
        if isinstance(node, ast.Name):
            if node.id not in params:
                raise ReportError(f"unknown parameter {node.id} in '{expr}'")
            return params[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        raise ReportError(f"unsupported expression '{expr}'")
    return ev(ast.parse(str(expr), mode="eval"))


def units_by_name(data):
    return {u["name"]: u for u in data["units"]}


def components_from_netlist(unit, count):
    """Word-level operators of the unit (read from the elaborated RTL) x count."""
    out = []
    names = {"mul": "multipliers", "sub": "subtractors", "add": "adders"}
    for op in ("mul", "sub", "add"):
        widths = unit.get("components", {}).get(op, {})
        n = sum(widths.values()) * count
        if n:
            ws = ",".join(sorted(widths, key=int))
            out.append(f"{n} {names[op]} ({ws}-bit)")
    return out


def build_row(row, units, params, sf, freq_hz, sram_duty):
    res = {"module": row["module"], "paper": row["paper"]}
    logic = None
    for cand in row["logic"]:
        u = units.get(cand["unit"])
        if u and u.get("status") == "ok":
            logic = (u, evaluate(cand["count"], params))
            break
    if logic is None:
        tried = [c["unit"] for c in row["logic"]]
        res["status"] = "not synthesized"
        res["reason"] = f"none of the units {tried} was synthesized (RTL missing?)"
        return res
    lu, lcount = logic
    leaf = units.get(row["leaf"]["unit"])
    if not leaf or leaf.get("status") != "ok" or "power" not in leaf:
        res["status"] = "not synthesized"
        res["reason"] = f"leaf unit {row['leaf']['unit']} has no timing/power result"
        return res
    area_logic45 = lcount * lu["area_um2"]
    buf_note = ""
    if not lu.get("flatten", True) and leaf.get("fanout_buffers_area_um2"):
        # hierarchical netlists are not fan-out buffered: add the leaf's buffers per instance
        lc = evaluate(row["leaf"]["count"], params)
        area_logic45 += lc * leaf["fanout_buffers_area_um2"]
        buf_note = f" + {lc} x {leaf['fanout_buffers']} fan-out buffers of {leaf['name']}"
    if "power" in lu:
        p_logic45 = lcount * lu["power"]["total_w"]
        power_method = f"OpenSTA on {lu['name']}"
    else:
        # power density of the STA'd leaf applied to the composite's whole area
        p_logic45 = leaf["power"]["total_w"] * area_logic45 / leaf["area_um2"]
        power_method = f"OpenSTA on {leaf['name']}, scaled by area ({area_logic45 / leaf['area_um2']:.2f} x)"
    fmax45 = leaf["sta"]["fmax_mhz"]
    if "sta" in lu and lu["sta"].get("fmax_mhz"):
        fmax45 = min(fmax45, lu["sta"]["fmax_mhz"])
    srams = []
    for s in row.get("srams", []):
        m = models.sram(evaluate(s["bytes"], params), evaluate(s["banks"], params),
                        evaluate(s["read_bits_per_cycle"], params) * sram_duty,
                        evaluate(s["write_bits_per_cycle"], params) * sram_duty, freq_hz, sf)
        m["name"] = s["name"]
        m["note"] = s.get("note", "")
        srams.append(m)
    a45 = area_logic45 + sum(m["area45_um2"] for m in srams)
    a28 = area_logic45 * sf["area"] + sum(m["area28_um2"] for m in srams)
    p45 = p_logic45 + sum(m["power45_w"] for m in srams)
    p28 = p_logic45 * sf["energy"] + sum(m["power28_w"] for m in srams)
    res.update({
        "status": "ok",
        "logic_unit": lu["name"], "logic_count": lcount, "buffer_note": buf_note, "hierarchical": not lu.get("flatten", True),
        "components_netlist": components_from_netlist(lu, lcount),
        "cells": lu["cells"] * lcount,
        "logic_area45_mm2": area_logic45 * 1e-6, "logic_area28_mm2": area_logic45 * sf["area"] * 1e-6,
        "logic_power45_mw": p_logic45 * 1e3, "logic_power28_mw": p_logic45 * sf["energy"] * 1e3,
        "power_method": power_method,
        "srams": srams,
        "area45_mm2": a45 * 1e-6, "area28_mm2": a28 * 1e-6,
        "power45_mw": p45 * 1e3, "power28_mw": p28 * 1e3,
        "fmax45_mhz": fmax45, "fmax28_mhz": fmax45 / sf["delay"] if fmax45 else None,
        "critical_path_ns_45": leaf["sta"]["critical_path_ns"],
        "critical_path": f"{leaf['sta']['startpoint']} -> {leaf['sta']['endpoint']} "
                         f"({leaf['sta']['cells_on_path']} cells) in {leaf['name']}",
    })
    return res


def scaling_check(small):
    """Hierarchical (unique modules mapped once, instances counted) vs flat."""
    u = units_by_name(small)
    out = []
    for name, h in u.items():
        flat = u.get(name + "_flat")
        if not flat or h.get("status") != "ok" or flat.get("status") != "ok":
            continue
        # compare before fan-out buffering (only flat netlists are buffered)
        ha = h["area_um2"] - h.get("fanout_buffers_area_um2", 0.0)
        fa = flat["area_um2"] - flat.get("fanout_buffers_area_um2", 0.0)
        hc = h["cells"] - h.get("fanout_buffers", 0)
        fc = flat["cells"] - flat.get("fanout_buffers", 0)
        out.append({"design": name, "params": h.get("params", {}),
                    "hier_area_um2": ha, "flat_area_um2": fa, "hier_cells": hc, "flat_cells": fc,
                    "area_error": (ha - fa) / fa,
                    "flat_fanout_buffers_area_um2": flat.get("fanout_buffers_area_um2", 0.0)})
    return out


def fmt_mm2(x):
    return f"{x:.3f}" if x is not None else "-"


def render(rows, totals, sf, data, check, sram_duty):
    L = []
    L.append("SpecVLA robotic-specific hardware module: area / power / timing (regenerated)")
    lib = "shipped generic 45 nm library (synth/lib/specvla_generic45.lib)" if data.get("liberty_is_default") \
        else f"user liberty {data['liberty']}"
    L.append(f"Library: {lib}; Yosys 0.23 abc{' -fast' if data['abc'] == 'fast' else ''}"
             f"{', FA/HA cells' if data['fa_mapping'] else ''}; OpenSTA 2.0; "
             f"power at {1000.0 / data['period_ns']:.0f} MHz, input activity {data['activity']}, "
             f"SRAM duty {sram_duty}")
    L.append(f"45 -> 28 nm (Stillmaker & Baas 2017, log-interpolated 32..20 nm): "
             f"area x{sf['area']:.3f}, delay x{sf['delay']:.3f}, energy x{sf['energy']:.3f}; "
             f"SRAM from published bit cells + Horowitz 2014 energies")
    L.append("")
    hdr = (f"{'Module':<22}{'Components (netlist | paper)':<44}{'A45 mm2':>9}{'A28 mm2':>9}"
           f"{'paper':>7}{'P45 mW':>9}{'P28 mW':>9}{'paper':>8}{'Fmax45':>8}{'Fmax28':>8}")
    L.append(hdr)
    L.append("-" * len(hdr))
    for r in rows:
        paper = r["paper"]
        if r["status"] != "ok":
            L.append(f"{r['module']:<22}{'NOT SYNTHESIZED: ' + r['reason']}")
            L.append(f"{'':<22}{'paper: ' + ', '.join(paper['components']):<44}{'':>9}{'':>9}"
                     f"{paper['area_mm2']:>7.2f}{'':>9}{'':>9}{paper['power_mw']:>8.2f}")
            continue
        comps = r["components_netlist"] + [f"{m['name']} (SRAM model)" for m in r["srams"]]
        pcomps = paper["components"]
        n = max(len(comps), len(pcomps))
        for i in range(n):
            c = comps[i] if i < len(comps) else ""
            pc = pcomps[i] if i < len(pcomps) else ""
            cell = f"{c:<26.26} | {pc:<15.15}"
            if i == 0:
                L.append(f"{r['module']:<22}{cell:<44}{r['area45_mm2']:>9.3f}{r['area28_mm2']:>9.3f}"
                         f"{paper['area_mm2']:>7.2f}{r['power45_mw']:>9.1f}{r['power28_mw']:>9.1f}"
                         f"{paper['power_mw']:>8.2f}{r['fmax45_mhz']:>8.0f}{r['fmax28_mhz']:>8.0f}")
            else:
                L.append(f"{'':<22}{cell:<44}")
        L.append(f"{'':<22}  logic {r['logic_area45_mm2']:.3f} / {r['logic_area28_mm2']:.3f} mm2, "
                 f"{r['logic_power45_mw']:.1f} / {r['logic_power28_mw']:.1f} mW "
                 f"({r['logic_count']} x {r['logic_unit']}{', hierarchical' if r['hierarchical'] else ''}"
                 f"{r['buffer_note']}, {r['cells']} cells)")
        for m in r["srams"]:
            L.append(f"{'':<22}  {m['name']}: {m['area45_um2'] * 1e-6:.3f} / {m['area28_um2'] * 1e-6:.3f} mm2, "
                     f"{m['power45_w'] * 1e3:.1f} / {m['power28_w'] * 1e3:.1f} mW "
                     f"({m['banks']:.0f} banks x {m['bank_bytes']:.0f} B, "
                     f"{m['read_bits_per_cycle'] + m['write_bits_per_cycle']:.0f} bits/cycle)")
    L.append("-" * len(hdr))
    t = totals
    L.append(f"{'Total':<22}{'':<44}{t['area45_mm2']:>9.3f}{t['area28_mm2']:>9.3f}"
             f"{PAPER_TOTAL['area_mm2']:>7.2f}{t['power45_mw']:>9.1f}{t['power28_mw']:>9.1f}"
             f"{PAPER_TOTAL['power_mw']:>8.2f}")
    if t.get("incomplete"):
        L.append("  (total covers only the synthesized modules)")
    L.append("")
    L.append(f"Timing (OpenSTA, critical path of the STA'd unit; paper: {PAPER_FREQ_MHZ:.0f} MHz at 28 nm):")
    for r in rows:
        if r["status"] != "ok":
            continue
        ok = "meets" if r["fmax28_mhz"] >= PAPER_FREQ_MHZ else "misses"
        L.append(f"  {r['module']:<22} {r['critical_path_ns_45']:.3f} ns at 45 nm -> Fmax {r['fmax45_mhz']:.0f} MHz; "
                 f"{r['fmax28_mhz']:.0f} MHz at 28 nm ({ok} 500 MHz); path {r['critical_path']}")
    if check:
        L.append("")
        L.append("Hierarchical scaling check (small configurations, hierarchical vs flat synthesis, "
                 "areas before fan-out buffering):")
        for c in check:
            L.append(f"  {c['design']:<22} {c['params']}: hier {c['hier_area_um2']:.1f} um2 "
                     f"({c['hier_cells']} cells), flat {c['flat_area_um2']:.1f} um2 "
                     f"({c['flat_cells']} cells): error {100 * c['area_error']:+.2f} %")
    return "\n".join(L) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--units", required=True, help="units.json of the default configuration")
    ap.add_argument("--check", help="units.json of the small configuration (scaling check)")
    ap.add_argument("--json", help="write the table as JSON here")
    ap.add_argument("--text", help="write the table as text here")
    ap.add_argument("--sram-duty", type=float, default=1.0,
                    help="fraction of cycles the SRAM ports are used (default 1: peak)")
    args = ap.parse_args(argv)
    try:
        if not (0.0 <= args.sram_duty <= 1.0):
            raise ReportError(f"--sram-duty must be in [0, 1], got {args.sram_duty}")
        try:
            with open(args.units) as f:
                data = json.load(f)
            with open(data["config"]) as f:
                cfg = json.load(f)
        except (OSError, json.JSONDecodeError, KeyError) as e:
            raise ReportError(f"cannot read flow results {args.units}: {e}") from e
        if "table" not in cfg:
            raise ReportError(f"config {data['config']} has no 'table' section")
        params = data["params_vh"]
        sf = models.scale_factors(28)
        freq_hz = 1e9 / data["period_ns"]
        units = units_by_name(data)
        rows = [build_row(r, units, params, sf, freq_hz, args.sram_duty) for r in cfg["table"]]
        ok = [r for r in rows if r["status"] == "ok"]
        totals = {k: sum(r[k] for r in ok) for k in ("area45_mm2", "area28_mm2", "power45_mw", "power28_mw")}
        totals["incomplete"] = len(ok) != len(rows)
        check = None
        if args.check:
            try:
                with open(args.check) as f:
                    check = scaling_check(json.load(f))
            except (OSError, json.JSONDecodeError) as e:
                raise ReportError(f"cannot read {args.check}: {e}") from e
        text = render(rows, totals, sf, data, check, args.sram_duty)
        sys.stdout.write(text)
        out = {"rows": rows, "total": totals, "paper_total": PAPER_TOTAL, "scale_factors": sf,
               "sram_duty": args.sram_duty, "scaling_check": check, "liberty": data["liberty"],
               "period_ns": data["period_ns"], "activity": data["activity"]}
        if args.json:
            with open(args.json, "w") as f:
                json.dump(out, f, indent=1)
        if args.text:
            with open(args.text, "w") as f:
                f.write(text)
    except ReportError as e:
        print(f"synth report: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
