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


def summed_logic(row, units, params):
    """("logic_sum": true) the row's logic as the sum of its parts, e.g. the PE array's glue
    (pe_array with pe_unit a black box) + PE_LINES x PE_PER_LINE x pe_unit: pe_unit is mapped
    once, as its own unit. (unit-like record, 1), or None if a part was not synthesized."""
    parts = [(units.get(c["unit"]), evaluate(c["count"], params)) for c in row["logic"]]
    if any(u is None or u.get("status") != "ok" for u, _ in parts):
        return None
    comps = {}
    for u, n in parts:
        for op, widths in u.get("components", {}).items():
            for w, k in widths.items():
                comps.setdefault(op, {})[w] = comps.get(op, {}).get(w, 0) + k * n
    name = " + ".join(f"{n} x {u['name']}" if n != 1 else u["name"] for u, n in parts)
    return ({"name": f"({name})", "area_um2": sum(n * u["area_um2"] for u, n in parts),
             "cells": sum(n * u["cells"] for u, n in parts), "components": comps, "flatten": True}, 1)


def load_cacti(path):
    """cacti_buffers*.json of synth/cacti.py, or None without a path."""
    if not path:
        return None
    try:
        with open(path) as f:
            d = json.load(f)
        return {"path": os.path.abspath(path), "access": d["access"], "buffers": {b["name"]: b for b in d["buffers"]}}
    except (OSError, json.JSONDecodeError, KeyError, TypeError) as e:
        raise ReportError(f"cannot read CACTI buffers {path}: {e}") from e


def cacti_access_note(b, access):
    return (f"performance model: {b['reads_per_frame']:.4g} reads + {b['writes_per_frame']:.4g} writes per frame, "
            f"{b['reads_per_bank_cycle']:.3f} reads per bank per cycle ('{access['workload']}', {access['dram']}, "
            f"frame {access['frame_seconds'] * 1e3:.1f} ms)")


def cacti_sram(spec, old, cacti, banks, width, nbytes):
    """The buffer of a table row from CACTI 7 (synth/cacti.py at 28 nm: area, and power = energy per frame /
    frame time at the performance model's access counts); the fitted model (old) kept as a cross-check."""
    b = cacti["buffers"].get(spec["cacti"])
    if b is None:
        raise ReportError(f"{cacti['path']} has no buffer '{spec['cacti']}' (has {sorted(cacti['buffers'])})")
    if b["banks"] != banks or b["width_bits"] != width or abs(b["bits"] / 8 - nbytes) > 0.5:
        raise ReportError(f"{spec['name']}: CACTI's {spec['cacti']} ({b['banks']} banks x {b['rows']} x "
                          f"{b['width_bits']} bits) is not the synthesized configuration's ({banks} banks, "
                          f"{nbytes:.0f} B, {width}-bit words): {cacti['path']} is of another configuration")
    return {"name": spec["name"], "note": spec.get("note", ""), "source": "CACTI 7", "cacti_buffer": spec["cacti"],
            "bytes": nbytes, "banks": banks, "rows": b["rows"], "width_bits": width,
            "cacti_rows": b["interp28"]["cacti_rows"], "um2_per_bit28": b["interp28"]["um2_per_bit"],
            "read_pj_per_bit28": b["interp28"]["read_pj_per_bit"],
            "area28_um2": b["area28_mm2"] * 1e6, "power28_w": b["power28_mw"] * 1e-3,
            "area_lib_um2": None, "power_lib_w": None,
            "reads_per_bank_cycle": b["reads_per_bank_cycle"], "access": cacti_access_note(b, cacti["access"]),
            "old_model": {k: old[k] for k in ("area28_um2", "power28_w", "access", "bank_bytes")}}


def build_density_row(row, units, params, sf):
    """A row whose logic has no STA (the top glue: OpenSTA cannot read its netlist): its area as mapped, its
    power = the named unit's power density (W per um^2) x that area (assumption, printed with the row)."""
    res = {"module": row["module"], "paper": row["paper"], "variant_of": row.get("variant_of")}
    c = row["logic"][0]
    u, ref = units.get(c["unit"]), units.get(row["power_density_of"])
    if not u or u.get("status") != "ok" or not ref or ref.get("status") != "ok" or "power" not in ref:
        res["status"] = "not synthesized"
        res["reason"] = f"unit {c['unit']} (or {row['power_density_of']}, whose power density it takes) missing"
        return res
    n = evaluate(c["count"], params)
    a45 = n * u["area_um2"]
    dens = ref["power"]["total_w"] / ref["area_um2"]
    prop = ref.get("power_propagated", ref["power"])
    p45, pp45 = dens * a45, prop["total_w"] / ref["area_um2"] * a45
    res.update({
        "status": "ok", "logic_unit": u["name"], "logic_count": n, "buffer_note": "", "hierarchical": False,
        "components_netlist": components_from_netlist(u, n), "cells": u["cells"] * n,
        "logic_area_lib_mm2": a45 * 1e-6, "logic_area28_mm2": a45 * sf["area"] * 1e-6,
        "logic_power_lib_mw": p45 * 1e3, "logic_power28_mw": p45 * sf["energy"] * 1e3,
        "power_method": f"{ref['name']}'s {ref['power'].get('method', 'propagated')} power density x area "
                        f"(assumption: no STA of {u['name']})",
        "power_source": "density", "power_stream": None, "power_sim_unit": None,
        "logic_power_propagated_lib_mw": pp45 * 1e3, "logic_power_propagated28_mw": pp45 * sf["energy"] * 1e3,
        "propagated_activity": prop.get("activity"), "srams": [],
        "area_lib_mm2": a45 * 1e-6, "area28_mm2": a45 * sf["area"] * 1e-6,
        "power_lib_mw": p45 * 1e3, "power28_mw": p45 * sf["energy"] * 1e3,
        "macs": None, "area_per_mac28_um2": None, "logic_area_per_mac28_um2": None, "paper_area_per_mac_um2": None,
        "fmax_lib_mhz": None, "fmax28_mhz": None, "critical_path_ns_lib": None, "hold_slack_ns": None,
        "sram_input_delay_ns": 0.0, "sram_fed_inputs": [], "critical_path": None, "note": row.get("note", "")})
    return res


def build_row(row, units, params, sf, sf_sram, lib_node, freq_hz, sram_duty, data_activity=0.1, cacti=None):
    if "power_density_of" in row:
        return build_density_row(row, units, params, sf)
    res = {"module": row["module"], "paper": row["paper"], "variant_of": row.get("variant_of")}
    logic = summed_logic(row, units, params) if row.get("logic_sum") else None
    for cand in ([] if row.get("logic_sum") else row["logic"]):
        u = units.get(cand["unit"])
        if u and u.get("status") == "ok":
            logic = (u, evaluate(cand["count"], params))
            break
    if logic is None:
        tried = [c["unit"] for c in row["logic"]]
        res["status"] = "not synthesized"
        res["reason"] = (f"not every one of the units {tried} (summed) was synthesized" if row.get("logic_sum")
                         else f"none of the units {tried} was synthesized (RTL missing?)")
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
    def logic_power(key):
        if key in lu:
            return lcount * lu[key]["total_w"]
        # power density of the STA'd leaf applied to the composite's whole area
        return leaf[key]["total_w"] * area_logic45 / leaf["area_um2"]
    p_logic45 = logic_power("power")
    prop_key = "power_propagated" if "power_propagated" in leaf else "power"
    p_prop45 = logic_power(prop_key)
    src = lu if "power" in lu else leaf
    power_method = (f"OpenSTA on {src['name']}" if src is lu else
                    f"OpenSTA on {leaf['name']}, scaled by area ({area_logic45 / leaf['area_um2']:.2f} x)")
    sim = leaf.get("power_sim")
    prop_act = leaf.get(prop_key, {}).get("activity", data_activity)
    fmax45 = leaf["sta"]["fmax_mhz"]
    if "sta" in lu and lu["sta"].get("fmax_mhz"):
        fmax45 = min(fmax45, lu["sta"]["fmax_mhz"])
    srams = []
    for s in row.get("srams", []):
        banks = evaluate(s["banks"], params)
        read_bits = evaluate(s["read_bits_per_cycle"], params) * sram_duty
        access = f"peak: {read_bits / banks:.0f} bits per bank per cycle x duty {sram_duty}"
        if s.get("reads_from_sim") and sim and sim.get("sram_reads_per_cycle") is not None:
            width = evaluate(s["width_bits"], params)
            rate = sim["sram_reads_per_cycle"]
            read_bits = banks * width * rate
            access = (f"simulated: {rate:.3f} reads per bank per cycle ({sim['sram_request_port']} of "
                      f"{leaf['name']}, {sim['sram_reads']} reads in {sim['cycles']} cycles)")
        m = models.sram(evaluate(s["bytes"], params), banks, read_bits,
                        evaluate(s["write_bits_per_cycle"], params) * sram_duty, freq_hz, sf_sram, lib_node,
                        width_bits=evaluate(s["width_bits"], params) if "width_bits" in s else None)
        m["name"] = s["name"]
        m["note"] = s.get("note", "")
        m["access"] = access
        if cacti and s.get("cacti"):
            m = cacti_sram(s, m, cacti, banks, evaluate(s["width_bits"], params), evaluate(s["bytes"], params))
        srams.append(m)
    # with CACTI the buffers exist at 28 nm only: the library-node columns are then the logic's
    a_lib = area_logic45 + sum(m["area_lib_um2"] or 0.0 for m in srams)
    a28 = area_logic45 * sf["area"] + sum(m["area28_um2"] for m in srams)
    p_lib = p_logic45 + sum(m["power_lib_w"] or 0.0 for m in srams)
    p28 = p_logic45 * sf["energy"] + sum(m["power28_w"] for m in srams)
    macs = evaluate(row["macs"], params) if "macs" in row else None
    hold = [u["sta"].get("hold_slack_ns") for u in (leaf, lu) if "sta" in u and u["sta"].get("hold_slack_ns") is not None]
    if row.get("logic_sum"):
        buf_note = ""  # the parts are summed as mapped: the flat leaf's area holds its fan-out buffers
    res.update({
        "status": "ok",
        "logic_unit": lu["name"], "logic_count": lcount, "buffer_note": buf_note,
        "hierarchical": bool(row.get("logic_sum")) or not lu.get("flatten", True),
        "components_netlist": components_from_netlist(lu, lcount),
        "cells": lu["cells"] * lcount,
        "logic_area_lib_mm2": area_logic45 * 1e-6, "logic_area28_mm2": area_logic45 * sf["area"] * 1e-6,
        "logic_power_lib_mw": p_logic45 * 1e3, "logic_power28_mw": p_logic45 * sf["energy"] * 1e3,
        "power_method": power_method,
        "power_source": "simulated" if sim else "propagated",
        "power_stream": sim["stream_desc"] if sim else None,
        "power_sim_unit": leaf["name"] if sim else None,
        "logic_power_propagated_lib_mw": p_prop45 * 1e3, "logic_power_propagated28_mw": p_prop45 * sf["energy"] * 1e3,
        "propagated_activity": prop_act,
        "srams": srams,
        "area_lib_mm2": a_lib * 1e-6, "area28_mm2": a28 * 1e-6,
        "power_lib_mw": p_lib * 1e3, "power28_mw": p28 * 1e3,
        "macs": macs,
        "area_per_mac28_um2": a28 / macs if macs else None,
        "logic_area_per_mac28_um2": area_logic45 * sf["area"] / macs if macs else None,
        "paper_area_per_mac_um2": row["paper"]["area_mm2"] * 1e6 / macs if macs and row["paper"]["area_mm2"] else None,
        "fmax_lib_mhz": fmax45, "fmax28_mhz": fmax45 / sf["delay"] if fmax45 else None,
        "critical_path_ns_lib": leaf["sta"]["critical_path_ns"],
        "hold_slack_ns": min(hold) if hold else None,
        "sram_input_delay_ns": leaf["sta"].get("sram_input_delay_ns", 0.0),
        "sram_fed_inputs": leaf["sta"].get("sram_fed_inputs", []),
        "critical_path": f"{leaf['sta']['startpoint']} -> {leaf['sta']['endpoint']} "
                         f"({leaf['sta']['cells_on_path']} cells) in {leaf['name']}",
    })
    return res


def unused_buffer_lines(rows, cacti):
    """CACTI buffers no table row uses (the Y_{t-1} FIFO: flip-flops inside the top glue in the RTL)."""
    used = {m.get("cacti_buffer") for r in rows if r["status"] == "ok" for m in r["srams"]}
    L = []
    for name, b in cacti["buffers"].items():
        if name not in used:
            L.append(f"  not in the total: CACTI's {name} ({b['banks']} x {b['rows']} x {b['width_bits']} bits) as an "
                     f"SRAM would take {b['area28_mm2']:.4f} mm2, {b['power28_mw']:.1f} mW at 28 nm; the RTL holds "
                     f"it in flip-flops (in the top glue's area)")
    return [""] + L if L else []


def own_area(unit, module):
    """The area of one module's own cells in a hierarchical unit (Yosys `stat` per module), or None."""
    for k, v in unit.get("module_area_um2", {}).items():
        if k == module or k.endswith("\\" + module) or k.endswith("$" + module):
            return v
    return None


def _part(name, area45, power45, sf, count, method, status="ok"):
    if status != "ok":
        return {"name": name, "status": status, "method": method}
    return {"name": name, "status": "ok", "count": count, "method": method,
            "area_lib_mm2": area45 * 1e-6, "power_lib_mw": power45 * 1e3,
            "area28_mm2": area45 * sf["area"] * 1e-6, "power28_mw": power45 * sf["energy"] * 1e3}


def _buffer_part(name, cacti):
    b = cacti["buffers"].get(name) if cacti else None
    if b is None:
        return {"name": name, "status": "not costed", "method": "no CACTI result (cacti_buffers*.json)"}
    return {"name": name, "status": "ok", "count": b["banks"], "method": f"CACTI 7 at 28 nm, {b['banks']} banks x "
            f"{b['rows']} x {b['width_bits']} bits; power at the frame rate ({cacti_access_note(b, cacti['access'])})",
            "area28_mm2": b["area28_mm2"], "power28_mw": b["power28_mw"], "area_lib_mm2": None, "power_lib_mw": None,
            "reads_per_bank_cycle": b["reads_per_bank_cycle"]}


def design_point(label, lanes, ppl, units, dse_units, params, sf, cacti):
    """Area and power of one design (lanes x PEs per line), part by part, from per-unit results: a part that is a
    replication of a synthesized unit is that unit x its instance count; the PE array's cross-line reduction
    (one adder chain and output register per column) is synthesized at the design's line count and fewer columns
    and scaled by the columns; what is not re-synthesized at the design's size says so."""
    pe, lane, sp, glue, arr = (units.get(n) for n in ("pe_unit", "preproc_lane", "state_predictor", "top_glue",
                                                      "pe_array"))
    ok = lambda u: u is not None and u.get("status") == "ok"  # noqa: E731
    dens = pe["power"]["total_w"] / pe["area_um2"] if ok(pe) and "power" in pe else None
    n_pe = lanes * ppl
    default = lanes == params["PE_LINES"] and ppl == params["PE_PER_LINE"]
    parts = []
    if ok(pe) and dens is not None:
        parts.append(_part("PE units", n_pe * pe["area_um2"], n_pe * pe["power"]["total_w"], sf, n_pe,
                           f"pe_unit synthesized once x {n_pe} instances (a replication: every PE is the same "
                           f"module at the same parameters); power {pe['power'].get('method', '')} at the stream's "
                           f"activity"))
    else:
        parts.append(_part("PE units", 0, 0, sf, n_pe, "pe_unit not synthesized", "not synthesized"))
    # the line and array glue: pe_array with pe_unit a black box
    if default and ok(arr) and dens is not None:
        parts.append(_part("PE line/array glue", arr["area_um2"], dens * arr["area_um2"], sf, 1,
                           "unit pe_array (pe_unit a black box) at this size; power: pe_unit's density x area"))
    else:
        d = next((u for u in (dse_units or {}).values() if ok(u) and u["top"] == "pe_array"
                  and u["params"].get("Lines") == lanes), None)
        a_line = own_area(d, "pe_line") if d else None
        a_red = own_area(d, "pe_array") if d else None
        if d is None or a_line is None or a_red is None or dens is None:
            parts.append(_part("PE line/array glue", 0, 0, sf, 1,
                               f"needs pe_array synthesized at Lines {lanes} (run_synth.sh: the 'design point' "
                               f"step, flow.py --unit pe_array --params 'Lines={lanes} PePerLine=8')",
                               "not synthesized"))
        else:
            p0 = d["params"]["PePerLine"]
            area = lanes * a_line + a_red * ppl / p0
            parts.append(_part("PE line/array glue", area, dens * area, sf, 1,
                               f"pe_array synthesized at Lines {lanes} x PePerLine {p0} (pe_unit a black box): "
                               f"{lanes} x pe_line's own cells ({a_line:.1f} um2 each, independent of PePerLine) + "
                               f"the cross-line reduction's {a_red:.1f} um2 x {ppl}/{p0} columns (a replication per "
                               f"column; its shared pop logic is scaled with it); power: pe_unit's density x area"))
    if ok(lane):
        parts.append(_part("Preprocessing lanes", lanes * lane["area_um2"], lanes * lane["power"]["total_w"], sf,
                           lanes, f"preproc_lane synthesized once x {lanes} lanes (a replication; one lane per PE "
                           f"line); power {lane['power'].get('method', '')}"))
    else:
        parts.append(_part("Preprocessing lanes", 0, 0, sf, lanes, "preproc_lane not synthesized", "not synthesized"))
    if ok(sp):
        parts.append(_part("State predictor", sp["area_um2"], sp["power"]["total_w"], sf, 1,
                           "state_predictor, one, as synthesized"))
    else:
        parts.append(_part("State predictor", 0, 0, sf, 1, "not synthesized", "not synthesized"))
    if ok(glue) and dens is not None:
        chans = (cacti["access"]["hw"].get("channels") or 1) if cacti else 1
        how = ("unit top_glue at the defaults" if default else
               "unit top_glue at the defaults' size, NOT re-synthesized at this design's lanes and columns "
               "(its Y FIFO, pair register and accumulator grow with them)"
               + (f" nor at its {chans} memory channels (one weight address generator and buffer write path per "
                  "channel; synthesized with 1)" if chans > 1 else "") + ": a lower bound")
        parts.append(_part("Top glue", glue["area_um2"], dens * glue["area_um2"], sf, 1,
                           f"{how}; power: pe_unit's density x area (no STA of the glue)"))
    else:
        parts.append(_part("Top glue", 0, 0, sf, 1, "top_glue not synthesized", "not synthesized"))
    parts.append(_buffer_part("weight_buffer", cacti))
    parts.append(_buffer_part("block_buffer", cacti))
    good = [x for x in parts if x["status"] == "ok"]
    total = {k: sum(x[k] for x in good) for k in ("area28_mm2", "power28_mw")}
    total["incomplete"] = len(good) != len(parts)
    hw = cacti["access"]["hw"] if cacti else {}
    return {"label": label, "lanes": lanes, "pe_per_line": ppl, "pes": n_pe, "multipliers": n_pe * params["PE_G"],
            "wb_depth": hw.get("wb_depth"), "bb_depth": hw.get("bb_depth"), "port_words": hw.get("port_words"),
            "channels": hw.get("channels", 1), "yf_depth": hw.get("yf_depth"),
            "dse_answer": cacti["access"].get("dse_answer") if cacti else None,
            "frame_ms": cacti["access"]["frame_seconds"] * 1e3 if cacti else None,
            "cacti": cacti["path"] if cacti else None, "components": parts, "total": total,
            "power_note": "logic power at the simulated stream's activity (a PE beat nearly every cycle), not at "
                          "this design's utilization (the buffers' reads_per_bank_cycle); buffers: the average at "
                          "the performance model's frame rate"}


def design_points(units, dse_units, params, sf, cacti, cacti_dse):
    pts = [design_point("defaults", params["PE_LINES"], params["PE_PER_LINE"], units, dse_units, params, sf, cacti)]
    if cacti_dse:
        hw = cacti_dse["access"]["hw"]
        pts.append(design_point("design point", hw["lanes"], hw["pe_per_line"], units, dse_units, params, sf,
                                cacti_dse))
    return pts


def design_point_lines(points, lib):
    L = ["", f"Designs at 28 nm ({lib['name']}; logic from the synthesized units, buffers CACTI 7):"]
    for d in points:
        L.append(f"  {d['label']}: {d['lanes']} lanes x {d['pe_per_line']} PEs = {d['multipliers']} multipliers"
                 + (f", WbDepth {d['wb_depth']}, BbDepth {d['bb_depth']}, PortWords {d['port_words']}, "
                    f"{d.get('channels') or 1} memory channel(s), frame {d['frame_ms']:.1f} ms" if d["frame_ms"] else ""))
        if d.get("dse_answer"):
            a = d["dse_answer"]
            L.append(f"    (the RTL-timed sweep's smallest design for {a['target_ms']:.2f} ms: {a['multipliers']} "
                     f"multipliers on {a['dram']}, RTL-timed {a['rtl_ms']:.2f} ms, bound {a['bound_ms']:.2f} ms; "
                     "specvla_buffer_access --dse = specvla_workload --dse)")
        for x in d["components"]:
            if x["status"] != "ok":
                L.append(f"    {x['name']:<22} {x['status'].upper()}: {x['method']}")
                continue
            L.append(f"    {x['name']:<22} {x['area28_mm2']:>10.3f} mm2 {x['power28_mw']:>10.1f} mW   {x['method']}")
        t = d["total"]
        L.append(f"    {'total':<22} {t['area28_mm2']:>10.3f} mm2 {t['power28_mw']:>10.1f} mW"
                 + ("   (incomplete: a part is missing)" if t["incomplete"] else ""))
    L.append(f"  ({points[0]['power_note']})")
    return L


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


def library_of(data):
    """The library record of a units.json (older files: the shipped generic library)."""
    return data.get("library") or {"name": "specvla_generic45", "node_nm": 45, "vdd": 1.1}


def num(x, spec, width):
    """x formatted to spec and right-aligned in width, or blank for None (a figure a row does not have)."""
    return f"{format(x, spec) if x is not None else '':>{width}}"


def render(rows, totals, sf, data, check, sram_duty, cacti=None, points=None):
    lib = library_of(data)
    n = lib["node_nm"]
    L = []
    L.append("SpecVLA robotic-specific hardware module: area / power / timing (regenerated)")
    where = "shipped, synth/lib/specvla_generic45.lib" if data.get("liberty_is_default") else data["liberty"]
    L.append(f"Library: {lib['name']} ({n} nm, {lib['vdd']} V; {where}); Yosys 0.23 "
             f"abc{' -fast' if data['abc'] == 'fast' else ''} -D {data['period_ns'] * 1000:.0f}"
             f"{', FA/HA cells' if data['fa_mapping'] else ''}; OpenSTA 2.0")
    if data.get("liberty_is_default"):
        L.append("SMOKE TEST ONLY: the shipped generic library's timing and energies are invented "
                 "(docs/synth.md \"Cell library\"); no power figure of this table is a claim. Use LIBERTY= "
                 "(sky130 + ASAP7 give the 28 nm range).")
    simulated = [r for r in rows if r.get("power_source") == "simulated"]
    if simulated:
        L.append(f"Power ({lib['name']}): from simulated activity (gate-level run of a stream, toggles per net applied "
                 f"per cell with the library's energies; each module names its stream), at "
                 f"{1000.0 / data['period_ns']:.0f} MHz; sensitivity lines: OpenSTA propagated from input toggle "
                 f"probability {data['activity']}")
    else:
        L.append(f"Power ({lib['name']}): OpenSTA propagated activity, input toggle probability {data['activity']} "
                 f"(no simulated stream), at {1000.0 / data['period_ns']:.0f} MHz; SRAM duty {sram_duty}")
    L.append(f"{n} nm {lib['vdd']} V -> 28 nm (Stillmaker & Baas 2017, log-interpolated 32..20 nm at 0.9 V): "
             f"area x{sf['area']:.4f}, delay x{sf['delay']:.4f}, energy x{sf['energy']:.4f}; "
             + (f"buffers: CACTI 7 at 28 nm ({cacti['path']}; old model = cross-check)" if cacti else
                "SRAM: published bit cells + Horowitz 2014 energies (45 nm, 0.9 V)"))
    if cacti:
        L.append(f"A{n} / P{n}: the logic only (CACTI has no {n} nm figure); A28 / P28: logic + CACTI buffers")
    L.append("")
    hdr = (f"{'Module':<24}{'Components (netlist | paper)':<44}{f'A{n} mm2':>9}{'A28 mm2':>9}"
           f"{'paper':>7}{f'P{n} mW':>9}{'P28 mW':>9}{'paper':>8}{f'Fmax{n}':>8}{'Fmax28':>8}")
    L.append(hdr)
    L.append("-" * len(hdr))
    for r in rows:
        paper = r["paper"]
        if r["status"] != "ok":
            L.append(f"{r['module']:<24}{'NOT SYNTHESIZED: ' + r['reason']}")
            L.append(f"{'':<24}{'paper: ' + ', '.join(paper['components']):<44}{'':>9}{'':>9}"
                     f"{num(paper['area_mm2'], '.2f', 7)}{'':>9}{'':>9}{num(paper['power_mw'], '.2f', 8)}")
            continue
        comps = r["components_netlist"] + [f"{m['name']} ({m.get('source', 'SRAM model')})" for m in r["srams"]]
        pcomps = paper["components"]
        for i in range(max(len(comps), len(pcomps))):
            c = comps[i] if i < len(comps) else ""
            pc = pcomps[i] if i < len(pcomps) else ""
            cell = f"{c:<26.26} | {pc:<15.15}"
            if i == 0:
                L.append(f"{r['module'][:23]:<24}{cell:<44}{r['area_lib_mm2']:>9.3f}{r['area28_mm2']:>9.3f}"
                         f"{num(paper['area_mm2'], '.2f', 7)}{r['power_lib_mw']:>9.1f}{r['power28_mw']:>9.1f}"
                         f"{num(paper['power_mw'], '.2f', 8)}{num(r['fmax_lib_mhz'], '.0f', 8)}"
                         f"{num(r['fmax28_mhz'], '.0f', 8)}")
            else:
                L.append(f"{'':<24}{cell:<44}")
        if r.get("variant_of"):
            L.append(f"{'':<24}  variant of '{r['variant_of']}' (not in the total above the paper-equivalent one)")
        L.append(f"{'':<24}  logic {r['logic_area_lib_mm2']:.3f} / {r['logic_area28_mm2']:.3f} mm2, "
                 f"{r['logic_power_lib_mw']:.1f} / {r['logic_power28_mw']:.1f} mW "
                 f"({r['logic_count']} x {r['logic_unit']}{', hierarchical' if r['hierarchical'] else ''}"
                 f"{r['buffer_note']}, {r['cells']} cells)")
        if r["power_source"] == "simulated":
            L.append(f"{'':<24}  logic power simulated on {r['power_sim_unit']}: {r['power_stream']}")
        elif r["power_source"] == "density":
            L.append(f"{'':<24}  logic power: {r['power_method']}")
        else:
            L.append(f"{'':<24}  logic power: OpenSTA propagated, input toggle probability "
                     f"{r['propagated_activity']} (no simulated stream)")
        L.append(f"{'':<24}  sensitivity, propagated (input toggle probability {r['propagated_activity']}): logic "
                 f"{r['logic_power_propagated_lib_mw']:.1f} / {r['logic_power_propagated28_mw']:.1f} mW")
        for m in r["srams"]:
            if m.get("source") == "CACTI 7":
                o = m["old_model"]
                L.append(f"{'':<24}  {m['name']}: CACTI 7 {m['area28_um2'] * 1e-6:.3f} mm2, "
                         f"{m['power28_w'] * 1e3:.1f} mW at 28 nm ({m['banks']:.0f} banks x {m['rows']} x "
                         f"{m['width_bits']:.0f} bits, CACTI macro {m['cacti_rows']} rows, {m['um2_per_bit28']:.3f} "
                         f"um2/bit, {m['read_pj_per_bit28']:.4f} pJ/bit read; {m['access']})")
                L.append(f"{'':<24}    cross-check, old model (synth/models.py): {o['area28_um2'] * 1e-6:.3f} mm2, "
                         f"{o['power28_w'] * 1e3:.1f} mW ({o['access']})")
                continue
            geo = f"{m['rows']:.0f} rows x {m['width_bits']:.0f} bits, " if m.get("rows") else ""
            L.append(f"{'':<24}  {m['name']}: {m['area_lib_um2'] * 1e-6:.3f} / {m['area28_um2'] * 1e-6:.3f} mm2, "
                     f"{m['power_lib_w'] * 1e3:.1f} / {m['power28_w'] * 1e3:.1f} mW "
                     f"({m['banks']:.0f} banks x {m['bank_bytes']:.0f} B, {geo}"
                     f"{m['read_bits_per_cycle'] + m['write_bits_per_cycle']:.0f} bits/cycle; {m['access']})")
        if r.get("macs"):
            pp = r["paper_area_per_mac_um2"]
            L.append(f"{'':<24}  per MAC at 28 nm ({r['macs']} MACs): {r['area_per_mac28_um2']:.1f} um2 with buffer, "
                     f"{r['logic_area_per_mac28_um2']:.1f} um2 logic"
                     + (f"; paper {pp:.1f} um2 with buffer, ratio {r['area_per_mac28_um2'] / pp:.2f}" if pp else ""))
    L.append("-" * len(hdr))
    for key, label in ((None, "Total"), ("paper_equivalent", "Total, paper-eq. PE")):
        t = totals.get(key) if key else totals
        if not t:
            continue
        L.append(f"{label:<24}{'':<44}{t['area_lib_mm2']:>9.3f}{t['area28_mm2']:>9.3f}"
                 f"{PAPER_TOTAL['area_mm2']:>7.2f}{t['power_lib_mw']:>9.1f}{t['power28_mw']:>9.1f}"
                 f"{PAPER_TOTAL['power_mw']:>8.2f}")
        L.append(f"{'':<24}  ratio to the paper at 28 nm: area {t['area28_mm2'] / PAPER_TOTAL['area_mm2']:.2f}, "
                 f"power {t['power28_mw'] / PAPER_TOTAL['power_mw']:.2f}")
    if totals.get("incomplete"):
        L.append("  (total covers only the synthesized modules)")
    L += gap_lines(rows, lib)
    L.append("")
    L.append(f"Timing ({lib['name']}, OpenSTA, critical path of the STA'd unit; paper: {PAPER_FREQ_MHZ:.0f} MHz "
             f"at 28 nm):")
    for r in rows:
        if r["status"] != "ok" or r["fmax28_mhz"] is None:
            continue
        ok = "meets" if r["fmax28_mhz"] >= PAPER_FREQ_MHZ else "misses"
        sram_in = (f"; {', '.join(r['sram_fed_inputs'])} arrive {r['sram_input_delay_ns']:.3f} ns after the edge "
                   f"(SRAM access)") if r["sram_fed_inputs"] else ""
        hold = f"; hold slack {r['hold_slack_ns']:+.3f} ns" if r["hold_slack_ns"] is not None else ""
        L.append(f"  {r['module'][:23]:<24} {r['critical_path_ns_lib']:.3f} ns at {n} nm -> Fmax "
                 f"{r['fmax_lib_mhz']:.0f} MHz; {r['fmax28_mhz']:.0f} MHz at 28 nm ({ok} 500 MHz, "
                 f"ratio {r['fmax28_mhz'] / PAPER_FREQ_MHZ:.2f}){hold}{sram_in}; path {r['critical_path']}")
    if cacti:
        L += unused_buffer_lines(rows, cacti)
    if points:
        L += design_point_lines(points, lib)
    if check:
        L.append("")
        L.append(f"Hierarchical scaling check ({lib['name']}, small configurations, hierarchical vs flat synthesis, "
                 "areas before fan-out buffering):")
        for c in check:
            L.append(f"  {c['design']:<24} {c['params']}: hier {c['hier_area_um2']:.1f} um2 "
                     f"({c['hier_cells']} cells), flat {c['flat_area_um2']:.1f} um2 "
                     f"({c['flat_cells']} cells): error {100 * c['area_error']:+.2f} %")
    return "\n".join(L) + "\n"


def gap_lines(rows, lib):
    """The 28 nm total split into its parts, each beside the paper's row it belongs to."""
    ok = {r["module"]: r for r in rows if r["status"] == "ok"}
    built = [r for r in ok.values() if not r.get("variant_of")]
    if not built:
        return []
    eq = {r["variant_of"]: r for r in ok.values() if r.get("variant_of")}
    L = ["", f"Gap to the paper at 28 nm, part by part ({lib['name']}; paper: its module rows):",
         f"  {'part':<58}{'mm2':>8}{'mW':>9}   paper row (mm2 / mW)"]
    tot_a = tot_p = 0.0
    for r in built:
        paper = (f"{r['module']} {r['paper']['area_mm2']:.2f} / {r['paper']['power_mw']:.2f}"
                 if r["paper"].get("area_mm2") is not None else "(no paper row)")
        parts = []
        v = eq.get(r["module"])
        if v:
            parts.append((f"{r['module']}: result FIFO + line/array glue (built - paper-eq.)",
                          r["logic_area28_mm2"] - v["logic_area28_mm2"], r["logic_power28_mw"] - v["logic_power28_mw"]))
            parts.append((f"{r['module']}: paper-equivalent logic ({v['logic_count']} x {v['logic_unit']})",
                          v["logic_area28_mm2"], v["logic_power28_mw"]))
        else:
            parts.append((f"{r['module']}: logic ({r['logic_count']} x {r['logic_unit']})",
                          r["logic_area28_mm2"], r["logic_power28_mw"]))
        for m in r["srams"]:
            parts.append((f"{r['module']}: {m['name']} ({m.get('source', 'SRAM model')})", m["area28_um2"] * 1e-6,
                          m["power28_w"] * 1e3))
        for k, (name, a, pw) in enumerate(parts):
            L.append(f"  {name[:58]:<58}{a:>8.3f}{pw:>9.1f}   {paper if k == 0 else ''}")
            tot_a += a
            tot_p += pw
    L.append(f"  {'sum (= Total)':<58}{tot_a:>8.3f}{tot_p:>9.1f}   "
             f"paper {PAPER_TOTAL['area_mm2']:.2f} / {PAPER_TOTAL['power_mw']:.2f}: ratio "
             f"{tot_a / PAPER_TOTAL['area_mm2']:.2f} / {tot_p / PAPER_TOTAL['power_mw']:.2f}")
    return L


def totals_of(rows):
    keys = ("area_lib_mm2", "area28_mm2", "power_lib_mw", "power28_mw")
    ok = [r for r in rows if r["status"] == "ok"]
    built = [r for r in ok if not r.get("variant_of")]
    out = {k: sum(r[k] for r in built) for k in keys}
    out["incomplete"] = len(built) != len([r for r in rows if not r.get("variant_of")])
    variants = {r["variant_of"]: r for r in ok if r.get("variant_of")}
    if variants:
        eq = [variants.get(r["module"], r) for r in built]
        out["paper_equivalent"] = {k: sum(r[k] for r in eq) for k in keys}
    return out


def compare(paths):
    """One column per library: the reports (synth_report.json) of several runs side by side."""
    reps = []
    for p in paths:
        try:
            with open(p) as f:
                reps.append(json.load(f))
        except (OSError, json.JSONDecodeError) as e:
            raise ReportError(f"cannot read report {p}: {e}") from e
    for p, r in zip(paths, reps):
        if "library" not in r or "rows" not in r:
            raise ReportError(f"{p} is not a report of this version of synth/report.py (no library)")
    names = [f"{r['library']['name'][:22]}" for r in reps]
    w = max(12, max(len(n) for n in names) + 1)
    L = ["Per-library comparison (one column per library; '@node' at the library's own node and supply, "
         "'28' scaled by Stillmaker & Baas from that node and supply)"]
    L.append(f"{'':<56}" + "".join(f"{n:>{w}}" for n in names) + f"{'paper':>9}")
    L.append(f"{'node, supply':<56}" + "".join(
        f"{str(r['library']['node_nm']) + ' nm ' + str(r['library']['vdd']) + ' V':>{w}}" for r in reps))
    metrics = (("area_lib_mm2", "area @node mm2", None, "{:.3f}"),
               ("area28_mm2", "area 28 nm mm2", "area_mm2", "{:.3f}"),
               ("power_lib_mw", "power @node mW", None, "{:.1f}"),
               ("power28_mw", "power 28 nm mW", "power_mw", "{:.1f}"),
               ("fmax_lib_mhz", "Fmax @node MHz", None, "{:.0f}"),
               ("fmax28_mhz", "Fmax 28 nm MHz", None, "{:.0f}"),
               ("area_per_mac28_um2", "area/MAC 28 nm um2 (with buffer)", "per_mac", "{:.1f}"))
    src = []
    for r in reps:
        kinds = {x.get("power_source", "propagated") for x in r["rows"] if x.get("status") == "ok"}
        src.append("simulated" if kinds == {"simulated"} else "propagated" if kinds == {"propagated"} else "mixed")
    L.append(f"{'logic power from (streams: each report)':<56}" + "".join(f"{v:>{w}}" for v in src))
    modules = [row["module"] for row in reps[0]["rows"]]
    for m in modules:
        rows = [next((x for x in r["rows"] if x["module"] == m), None) for r in reps]
        for key, label, pkey, fmt in metrics:
            vals = [fmt.format(x[key]) if x and x.get("status") == "ok" and x.get(key) is not None else "-"
                    for x in rows]
            if all(v == "-" for v in vals):
                continue
            ref = rows[0]["paper"] if rows[0] else {}
            if pkey == "per_mac":
                pv = next((x.get("paper_area_per_mac_um2") for x in rows if x and x.get("paper_area_per_mac_um2")), None)
                paper = f"{pv:.1f}" if pv else ""
            else:
                paper = fmt.format(ref[pkey]) if pkey and ref.get(pkey) else ""
            L.append(f"{(m[:22] + ': ' + label)[:56]:<56}" + "".join(f"{v:>{w}}" for v in vals) + f"{paper:>9}")
    for key, label in ((None, "Total"), ("paper_equivalent", "Total, paper-eq. PE")):
        for k, lab, pk in (("area28_mm2", "area 28 nm mm2", "area_mm2"), ("power28_mw", "power 28 nm mW", "power_mw")):
            tots = [(r["total"].get(key) if key else r["total"]) for r in reps]
            vals = [f"{t[k]:.3f}" if t and k in t else "-" for t in tots]
            L.append(f"{(label + ': ' + lab):<56}" + "".join(f"{v:>{w}}" for v in vals)
                     + f"{PAPER_TOTAL[pk]:>9}")
    return "\n".join(L) + "\n\n" + range_table(reps)


def bracketing(reps):
    """(coarse, fine): the real libraries nearest above and below 28 nm, or None. The shipped
    generic library is a smoke test only (invented energies): never part of a range."""
    real = [r for r in reps if not r.get("liberty_is_default") and
            not r["library"]["name"].startswith("specvla_generic")]
    above = sorted((r for r in real if r["library"]["node_nm"] > 28), key=lambda r: r["library"]["node_nm"])
    below = sorted((r for r in real if r["library"]["node_nm"] < 28), key=lambda r: -r["library"]["node_nm"])
    return (above[0], below[0]) if above and below else None


def range_table(reps):
    """Every 28 nm figure as the range between two real libraries that bracket 28 nm."""
    pair = bracketing(reps)
    smoke = [r["library"]["name"] for r in reps if r.get("liberty_is_default")
             or r["library"]["name"].startswith("specvla_generic")]
    note = (f"; {', '.join(smoke)}: smoke test only (invented timing and energies), never part of a power claim"
            if smoke else "")
    if pair is None:
        have = ", ".join(f"{r['library']['name']} {r['library']['node_nm']} nm" for r in reps)
        return (f"28 nm range: needs a real library above and one below 28 nm (have: {have}){note}\n")
    a, b = pair
    na, nb = (f"{r['library']['name'][:18]} {r['library']['node_nm']} nm" for r in pair)
    L = [f"28 nm range between two real libraries: {na} (scaled down) and {nb} (scaled up), each scaled by "
         f"Stillmaker & Baas from its own node and supply{note}",
         f"{'':<46} {'low':>9} {'high':>9}   {na[:24]:>24} {nb[:24]:>24} {'paper':>8}"]
    metrics = (("area28_mm2", "area mm2", "area_mm2", "{:.3f}"), ("power28_mw", "power mW", "power_mw", "{:.1f}"),
               ("fmax28_mhz", "Fmax MHz", None, "{:.0f}"))

    def line(label, va, vb, fmt, paper):
        if va is None or vb is None:
            return f"{label[:46]:<46} {'-':>9} {'-':>9}   {fmt.format(va) if va is not None else '-':>24} " \
                   f"{fmt.format(vb) if vb is not None else '-':>24} {paper:>8}"
        return (f"{label[:46]:<46} {fmt.format(min(va, vb)):>9} {fmt.format(max(va, vb)):>9}   "
                f"{fmt.format(va):>24} {fmt.format(vb):>24} {paper:>8}")

    for row in a["rows"]:
        m = row["module"]
        other = next((x for x in b["rows"] if x["module"] == m), None)
        for key, lab, pk, fmt in metrics:
            va = row.get(key) if row.get("status") == "ok" else None
            vb = other.get(key) if other and other.get("status") == "ok" else None
            if va is None and vb is None:
                continue
            paper = fmt.format(row["paper"][pk]) if pk and row.get("paper", {}).get(pk) else ""
            L.append(line(f"{m[:30]}: {lab}", va, vb, fmt, paper))
    for key, lab in ((None, "Total"), ("paper_equivalent", "Total, paper-eq. PE")):
        # an incomplete total (a row not synthesized) is no figure
        ta = None if a["total"].get("incomplete") else (a["total"].get(key) if key else a["total"])
        tb = None if b["total"].get("incomplete") else (b["total"].get(key) if key else b["total"])
        for k, ml, pk, fmt in metrics[:2]:
            L.append(line(f"{lab}: {ml}", ta.get(k) if ta else None, tb.get(k) if tb else None, fmt,
                          fmt.format(PAPER_TOTAL[pk])))
    for d in point_ranges(a, b):
        L.append(f"{d['label']}, {d['lanes']} lanes x {d['pe_per_line']} PEs ({d['multipliers']} multipliers; "
                 f"logic synthesized per unit, buffers CACTI 7):")
        for x in d["components"] + [dict(d["total"], name="total")]:
            for k, ml, fmt in (("area28_mm2", "area mm2", "{:.3f}"), ("power28_mw", "power mW", "{:.1f}")):
                r = x.get(k)
                L.append(line(f"  {x['name']}: {ml}", r[a_key(pair)] if r else None, r[b_key(pair)] if r else None,
                              fmt, ""))
    return "\n".join(L) + "\n"


def a_key(pair):
    return "from_" + pair[0]["library"]["name"]


def b_key(pair):
    return "from_" + pair[1]["library"]["name"]


def point_ranges(a, b):
    """The design points of two reports (the same designs) as ranges: per part and total, area28_mm2 and
    power28_mw as {low, high, from_<library a>, from_<library b>}; None where either library lacks the figure."""
    out = []
    pa, pb = a.get("design_points") or [], b.get("design_points") or []
    ka, kb = "from_" + a["library"]["name"], "from_" + b["library"]["name"]
    for da in pa:
        db = next((d for d in pb if d["lanes"] == da["lanes"] and d["pe_per_line"] == da["pe_per_line"]), None)
        if db is None:
            continue

        def rng(xa, xb, k):
            va = xa.get(k) if xa and xa.get("status", "ok") == "ok" else None
            vb = xb.get(k) if xb and xb.get("status", "ok") == "ok" else None
            if va is None or vb is None:
                return None
            return {"low": min(va, vb), "high": max(va, vb), ka: va, kb: vb}
        comps = []
        for xa in da["components"]:
            xb = next((x for x in db["components"] if x["name"] == xa["name"]), None)
            comps.append({"name": xa["name"], "method": xa["method"],
                          "area28_mm2": rng(xa, xb, "area28_mm2"), "power28_mw": rng(xa, xb, "power28_mw")})
        ta = None if da["total"]["incomplete"] else da["total"]
        tb = None if db["total"]["incomplete"] else db["total"]
        out.append({k: da.get(k) for k in ("label", "lanes", "pe_per_line", "pes", "multipliers", "wb_depth", "bb_depth",
                                           "port_words", "channels", "yf_depth", "dse_answer", "frame_ms", "power_note")}
                   | {"components": comps, "total": {"area28_mm2": rng(ta, tb, "area28_mm2"),
                                                    "power28_mw": rng(ta, tb, "power28_mw")}})
    return out


def range_report(paths):
    """synth_range.json: the 28 nm range of the bracketing pair, totals and design points."""
    reps = [json.load(open(p)) for p in paths]
    pair = bracketing(reps)
    if pair is None:
        return {"range": False, "reason": "needs a real library above and one below 28 nm",
                "libraries": [r["library"]["name"] for r in reps]}
    a, b = pair
    return {"range": True, "libraries": [{"name": r["library"]["name"], "node_nm": r["library"]["node_nm"],
                                          "vdd": r["library"]["vdd"], "report": p}
                                         for r, p in zip(reps, paths) if r is a or r is b],
            "method": "each library scaled to 28 nm by Stillmaker & Baas from its own node and supply; low/high = "
                      "min/max of the two (docs/synth.md 'A library in several files (ASAP7), and the 28 nm range')",
            "design_points": point_ranges(a, b)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--units", help="units.json of the default configuration")
    ap.add_argument("--compare", nargs="+", help="print the synth_report.json of several libraries side by side")
    ap.add_argument("--check", help="units.json of the small configuration (scaling check)")
    ap.add_argument("--json", help="write the table as JSON here")
    ap.add_argument("--text", help="write the table as text here")
    ap.add_argument("--cacti", help="cacti_buffers.json (synth/cacti.py) at the defaults: the table's buffers")
    ap.add_argument("--cacti-dse", help="cacti_buffers_dse.json: the buffers of the design point")
    ap.add_argument("--dse-units", help="units.json of pe_array synthesized at the design point's line count")
    ap.add_argument("--range-json", help="with --compare: write the 28 nm range (totals, design points) here")
    ap.add_argument("--sram-duty", type=float, default=1.0,
                    help="fraction of cycles the SRAM ports are used (default 1: peak)")
    args = ap.parse_args(argv)
    try:
        if args.compare:
            sys.stdout.write(compare(args.compare))
            if args.range_json:
                with open(args.range_json, "w") as f:
                    json.dump(range_report(args.compare), f, indent=1)
            return 0
        if not args.units:
            raise ReportError("--units or --compare is required")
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
        lib = library_of(data)
        sf = models.scale_factors(28, lib["node_nm"], lib["vdd"])
        sf_sram = models.scale_factors(28, 45, models.HOROWITZ_VDD)
        freq_hz = 1e9 / data["period_ns"]
        units = units_by_name(data)
        cacti, cacti_dse = load_cacti(args.cacti), load_cacti(args.cacti_dse)
        dse_units = None
        if args.dse_units:
            try:
                with open(args.dse_units) as f:
                    dse_units = units_by_name(json.load(f))
            except (OSError, json.JSONDecodeError, KeyError) as e:
                raise ReportError(f"cannot read {args.dse_units}: {e}") from e
        rows = [build_row(r, units, params, sf, sf_sram, (lib["node_nm"], lib["vdd"]), freq_hz, args.sram_duty,
                          data.get("activity", 0.1), cacti)
                for r in cfg["table"]]
        points = design_points(units, dse_units, params, sf, cacti, cacti_dse) if cacti else None
        totals = totals_of(rows)
        check = None
        if args.check:
            try:
                with open(args.check) as f:
                    check = scaling_check(json.load(f))
            except (OSError, json.JSONDecodeError) as e:
                raise ReportError(f"cannot read {args.check}: {e}") from e
        text = render(rows, totals, sf, data, check, args.sram_duty, cacti, points)
        sys.stdout.write(text)
        out = {"rows": rows, "total": totals, "units": os.path.abspath(args.units), "paper_total": PAPER_TOTAL, "scale_factors": sf, "sram_scale_factors": sf_sram, "library": lib,
               "sram_duty": args.sram_duty, "scaling_check": check, "liberty": data["liberty"],
               "liberty_files": data.get("liberty_files", [data["liberty"]]),
               "liberty_is_default": bool(data.get("liberty_is_default")),
               "period_ns": data["period_ns"], "activity": data["activity"],
               "buffers": "CACTI 7 (" + cacti["path"] + ")" if cacti else "old SRAM model (synth/models.py)",
               "design_points": points or []}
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
