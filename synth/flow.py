#!/usr/bin/python3
"""SpecVLA synthesis driver: Yosys 0.23 mapping + OpenSTA timing/power per unit.

    /usr/bin/python3 synth/flow.py --config synth/config/default.json --out BUILD/synth
        [--liberty L] [--abc fast|full] [--fa] [--only UNIT ...] [--activity 0.1]

For every unit of the config whose RTL files exist it writes, under --out:
  <unit>.ys            the filled-in Yosys script (template synth/scripts/synth.ys.in)
  <unit>.v             mapped netlist (top renamed <top>_gl)
  <unit>.stat.txt/json Yosys cell statistics with liberty areas
  <unit>.words.json    word-level operator statistics (before mapping)
  <unit>.timing.txt    OpenSTA critical path, <unit>.power.txt OpenSTA power
                       (propagated from a fixed input activity: the sensitivity figure)
  <unit>.power_sim/    for a unit with a "stream": the simulated stream, its
                       toggle counts and the power from them (synth/power_sim.py)
  units.json           everything above, parsed (read by synth/report.py)
A unit whose RTL is missing is recorded as {"status": "missing", ...}; a tool
failure stops the flow with the tool's log path and a non-zero exit.
"""
import argparse
import glob
import hashlib
import json
import os
import re
import resource
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

sys.dont_write_bytecode = True  # keep synth/ free of __pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import liberty  # noqa: E402
import models  # noqa: E402
import gls  # noqa: E402
import power_sim  # noqa: E402
import steps as steps_mod  # noqa: E402
import energy  # noqa: E402
import const_simplify  # noqa: E402
from scripts import arith  # noqa: E402

SYNTH_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(SYNTH_DIR)
DEFAULT_LIB = os.path.join(SYNTH_DIR, "lib", "specvla_generic45.lib")


class FlowError(RuntimeError):
    pass


def read_params_vh(path=None):
    """Parses `define SPECVLA_<NAME> <int> lines of rtl/specvla_params.vh."""
    path = path or os.path.join(ROOT, "rtl", "specvla_params.vh")
    params = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^`define\s+SPECVLA_([A-Z0-9_]+)\s+([0-9]+)", line)
            if m:
                params[m.group(1)] = int(m.group(2))
    if not params:
        raise FlowError(f"no SPECVLA_ parameters in {path}")
    return params


def one_unit_config(cfg, unit, params):
    """make synth-unit: the config's unit of that name, or else the module rtl/<unit>.v, with
    --params "K=V ..." set on top of its parameters (named <unit>_K_V... then)."""
    base = next((u for u in cfg["units"] if u["name"] == unit), None)
    if base is None:
        if not re.fullmatch(r"\w+", unit) or not os.path.isfile(os.path.join(ROOT, "rtl", unit + ".v")):
            known = ", ".join(u["name"] for u in cfg["units"])
            raise FlowError(f"unknown unit {unit!r}: neither a unit of the config ({known}) nor rtl/{unit}.v")
        base = {"name": unit, "top": unit, "files": [f"rtl/{unit}.v"]}
    extra = {}
    for item in (params or "").split():
        k, sep, v = item.partition("=")
        if not sep or not re.fullmatch(r"\w+", k) or not re.fullmatch(r"-?\d+", v):
            raise FlowError(f"--params: {item!r} is not NAME=<integer>")
        extra[k] = int(v)
    u = dict(base, params={**base.get("params", {}), **extra})
    if extra:
        u["name"] = base["name"] + "".join(f"_{k}_{v}" for k, v in extra.items())
    u.pop("optional", None)
    return dict(cfg, units=[u], table=[])


def load_config(path):
    try:
        with open(path) as f:
            cfg = json.load(f)
    except OSError as e:
        raise FlowError(f"cannot read config {path}: {e}") from e
    except json.JSONDecodeError as e:
        raise FlowError(f"config {path} is not valid JSON: {e}") from e
    if not isinstance(cfg.get("units"), list) or not cfg["units"]:
        raise FlowError(f"config {path}: 'units' must be a non-empty list")
    names = set()
    for u in cfg["units"]:
        for key in ("name", "top", "files"):
            if key not in u:
                raise FlowError(f"config {path}: a unit lacks '{key}': {u}")
        if u["name"] in names:
            raise FlowError(f"config {path}: duplicate unit name {u['name']}")
        names.add(u["name"])
    return cfg


def clean_yosys_json(text):
    """Yosys 0.23 `stat -json` prints hierarchy lines inside the JSON; drop them."""
    keep = [ln for ln in text.splitlines() if re.match(r'^\s*([{}\[\]"]|$)', ln)]
    return json.loads("\n".join(keep))


def resolve(path):
    return path if os.path.isabs(path) else os.path.join(ROOT, path)


def expand_files(patterns):
    """Expands glob patterns (relative to the repo root); returns (files, missing)."""
    files, missing = [], []
    for p in patterns:
        hits = sorted(glob.glob(resolve(p)))
        if not hits:
            missing.append(p)
        files.extend(os.path.relpath(h, ROOT) for h in hits if os.path.relpath(h, ROOT) not in files)
    return files, missing


def _strip_comments(text):
    return re.sub(r"//[^\n]*|/\*.*?\*/", " ", text, flags=re.S)


def add_instantiated(files):
    """Appends the RTL files of modules the listed files instantiate (one module
    per file: module m lives in m.v beside its user), recursively, so a unit
    picks up a new primitive without a config change. Listed files keep their order."""
    out = list(files)
    k = 0
    while k < len(out):
        path = resolve(out[k])
        k += 1
        folder = os.path.dirname(path)
        try:
            text = _strip_comments(open(path, errors="replace").read())
        except OSError:
            continue
        for cand in sorted(glob.glob(os.path.join(folder, "*.v"))):
            name = os.path.basename(cand)[:-2]
            rel = os.path.relpath(cand, ROOT)
            if rel in out or cand == path:
                continue
            if re.search(r"(?<![\w$`.])" + re.escape(name) + r"\s*(#\s*\(|[A-Za-z_]\w*\s*\()", text):
                out.append(rel)
    return out


def merged_models(texts):
    """Verilog cell models of several files as one (the library folder's *.v / *.v.gz, ASAP7's
    five): a module or primitive defined twice is kept once, and the `delayed_<pin>` nets that
    the models take from $setuphold timing checks (which Icarus 11 does not support and leaves
    undriven) are driven by their pins, i.e. zero-delay simulation."""
    out, seen = [], set()
    for text in texts:
        for m in re.finditer(r"(?ms)^\s*(module|primitive)\s+(\w+).*?^\s*end\1\b[^\n]*\n?", text):
            if m.group(2) in seen:
                continue
            seen.add(m.group(2))
            body = re.sub(r"(?m)^(\s*)wire\s+(delayed_\w+(?:\s*,\s*delayed_\w+)*)\s*;",
                          lambda w: w.group(0) + "".join(f"\n{w.group(1)}assign {d.strip()} = {d.strip()[8:]};"
                                                         for d in w.group(2).split(",")), m.group(0))
            out.append(body)
    return "`timescale 1ns/10ps\n" + "\n".join(out)


def library_files(spec, out_dir):
    """(files, the one liberty the tools read): --liberty names one file, several (':' or
    blanks between them) or a folder; several are merged into <out>/merged.lib (synth/liberty.py
    merge), rewritten only when the inputs' contents change (SHA-256 in merged.lib.sources).
    The Verilog models (*.v, *.v.gz) in the liberty files' folders become <out>/merged.v."""
    try:
        files = liberty.expand(spec)
        if len(files) == 1:
            return files, files[0]
        h = hashlib.sha256()
        for f in files:
            h.update(f.encode() + b"\0")
            with open(f, "rb") as fh:
                h.update(hashlib.sha256(fh.read()).digest())
        merged = os.path.abspath(os.path.join(out_dir, "merged.lib"))
        stamp = merged + ".sources"
        key = h.hexdigest() + "\n" + "\n".join(files) + "\n"
        old = None
        if os.path.exists(stamp) and os.path.exists(merged):
            with open(stamp) as f:
                old = f.read()
        models = sorted({os.path.join(os.path.dirname(f), m) for f in files for m in os.listdir(os.path.dirname(f))
                         if m.endswith(".v") or m.endswith(".v.gz")})
        if old != key:
            text = liberty.merge(files)
            with open(merged + ".tmp", "w") as f:
                f.write(text)
            os.replace(merged + ".tmp", merged)
            mv = merged[:-4] + ".v"   # beside merged.lib: gls.shipped_models finds it
            if models:
                with open(mv, "w") as f:
                    f.write(merged_models(liberty.read_text(m) for m in models))
            elif os.path.exists(mv):
                os.remove(mv)
            with open(stamp, "w") as f:
                f.write(key)
        return files, merged
    except (liberty.LibertyError, OSError) as e:
        raise FlowError(str(e)) from e


def read_library(path, dont_use, out_dir):
    """Parses the liberty (synth/liberty.py), picks the cells the flow needs by
    function and, if --dont-use patterns exclude cells, writes the library
    without them for Yosys/ABC/OpenSTA (Yosys 0.23 has no dont-use option); flops that store
    their inverted input are rewritten in that copy (liberty.uninvert_ff: Yosys 0.23 maps
    them with the wrong polarity).
    Returns (summary, picks, path of the library the tools read)."""
    try:
        text = liberty.read_text(path)
        summary = liberty.summarize(path, text)
        picks = liberty.find_cells(summary, dont_use)
    except liberty.LibertyError as e:
        raise FlowError(str(e)) from e
    dropped = liberty.excluded(summary, dont_use)
    tool_lib = path
    _, inverted = liberty.uninvert_ff(text)
    if dropped or path.endswith(".gz") or inverted:
        tool_lib = os.path.join(out_dir, "mapping.lib")
        new, _ = liberty.uninvert_ff(liberty.filtered_text(text, summary, dropped))
        old = None
        if os.path.exists(tool_lib):
            with open(tool_lib, errors="replace") as f:
                old = f.read()
        if old != new:  # keep the mtime (and --reuse) when nothing changed
            with open(tool_lib, "w") as f:
                f.write(new)
    summary["excluded_cells"] = sorted(dropped)
    summary["uninverted_ffs"] = inverted
    return summary, picks, tool_lib


def tie_cells(summary, picks):
    """(cell, pin) of the tie-high and tie-low outputs, or None if the library has none."""
    out = {}
    for fn, const in (("tie_high", "1"), ("tie_low", "0")):
        if fn not in picks:
            return None
        pins = summary["cells"][picks[fn]]["pins"]
        out[fn] = (picks[fn], next(p for p, d in pins.items()
                                   if d["direction"] == "output" and liberty.norm_fn(d["function"]) == const))
    return out


def yosys_script(unit, lib, out_prefix, abc, use_fa, delay_ps, ties, arith_cmds=""):
    with open(os.path.join(SYNTH_DIR, "scripts", "synth.ys.in")) as f:
        tmpl = f.read()
    incdirs = unit.get("include_dirs", ["rtl"])
    inc = " ".join(f"-I{resolve(d)}" for d in incdirs)
    defines = " ".join(f"-D{d}" for d in unit.get("defines", []))
    read = "\n".join(f"read_verilog -sv {inc} {defines} {resolve(f)}" for f in unit["files"])
    read += "".join(f"\nblackbox {m}" for m in unit.get("blackbox", []))
    chparam = " ".join(f"-chparam {k} {int(v)}" for k, v in unit.get("params", {}).items())
    fa = ""
    if use_fa:
        fa = f"extract_fa\ntechmap -map {os.path.join(SYNTH_DIR, 'techmap', 'fa_map.v')}\nopt_clean"
    subst = {
        "@LIB@": lib, "@READ@": read, "@TOP@": unit["top"], "@CHPARAM@": chparam,
        "@FLATTEN@": "-flatten" if unit.get("flatten", True) else "",
        "@ARITH@": arith_cmds, "@FA@": fa, "@ABC@": ("abc -fast" if abc == "fast" else "abc") + f" -D {delay_ps:.0f}",
        "@OUT@": out_prefix,
        "@TIE@": (f"hilomap -singleton -hicell {ties['tie_high'][0]} {ties['tie_high'][1]} "
                  f"-locell {ties['tie_low'][0]} {ties['tie_low'][1]}") if ties else
                 "# no tie cells in the library: constants stay netlist constants",
    }
    for k, v in subst.items():
        tmpl = tmpl.replace(k, v)
    return tmpl


def children_cpu():
    """User + system CPU seconds of the finished child processes (the tools) so far."""
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def run(cmd, log_path, timeout, steps=None, name=None):
    """Runs a tool into log_path; its wall and CPU go to steps[name] (synth/steps.py)."""
    try:
        code, wall, _cpu = steps_mod.run(cmd, timeout, log_path, steps=steps, name=name)
    except FileNotFoundError as e:
        raise FlowError(f"tool not found: {cmd[0]} ({e})") from e
    except subprocess.TimeoutExpired as e:
        raise FlowError(f"{cmd[0]} timed out after {timeout} s, log {log_path}") from e
    if code != 0:
        with open(log_path, errors="replace") as f:
            tail = "".join(f.readlines()[-15:])
        raise FlowError(f"{' '.join(cmd)} failed (exit {code}), log {log_path}:\n{tail}")
    return wall


def parse_power(path):
    """Total, internal, switching, leakage power in W from an OpenSTA report."""
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "Total" and len(parts) >= 5:
                try:
                    vals = [float(x) for x in parts[1:5]]
                except ValueError:
                    continue
                return {"internal_w": vals[0], "switching_w": vals[1],
                        "leakage_w": vals[2], "total_w": vals[3]}
    raise FlowError(f"no power total in {path}")


def parse_critical_path(path):
    """Start/end points of the worst path in an OpenSTA report_checks output."""
    text = open(path).read()
    sp = re.search(r"Startpoint:\s*(\S+)", text)
    ep = re.search(r"Endpoint:\s*(\S+)", text)
    cells = re.findall(r"\s[\^v]\s+\S+\s+\((\w+)\)", text)
    return {"startpoint": sp.group(1) if sp else None,
            "endpoint": ep.group(1) if ep else None,
            "cells_on_path": len(cells)}


def word_components(words):
    """Counts word-level $mul/$sub/$add/... cells (with widths) over the hierarchy."""
    design = words.get("design")
    if design is None:  # a single module: its own counts are the design's
        mods = list(words.get("modules", {}).values())
        design = mods[0] if mods else {}
    out = {}
    for typ, n in design.get("num_cells_by_type", {}).items():
        m = re.match(r"^\$(mul|sub|add|neg|lt|le|gt|ge|eq|ne|shl|shr|sshr|sshl|shift|shiftx|mux|pmux)_(\d+)$", typ)
        if m:
            out.setdefault(m.group(1), {})
            out[m.group(1)][m.group(2)] = out[m.group(1)].get(m.group(2), 0) + n
    return out


def mapped_stats(stat, stat_txt):
    """Cell counts from `stat -json`, areas from the text report (Yosys 0.23's
    JSON has no area): the hierarchy total if present, else the single module."""
    design = stat.get("design")
    if design is None:
        mods = list(stat.get("modules", {}).values())
        design = mods[0]
    per_module = {m.group(1): float(m.group(2)) for m in
                  re.finditer(r"Chip area for module '\\?(.+?)': ([0-9.eE+-]+)", stat_txt)}
    top = re.search(r"Chip area for top module '\\?(.+?)': ([0-9.eE+-]+)", stat_txt)
    if top:
        area = float(top.group(2))
    elif len(per_module) == 1:
        area = next(iter(per_module.values()))
    else:
        raise FlowError("cannot find the total area in the Yosys statistics")
    return {"area_um2": area, "cells": int(design.get("num_cells", 0)),
            "cells_by_type": design.get("num_cells_by_type", {}),
            "module_area_um2": {k.split("\\")[-1] if "\\" in k else k: v for k, v in per_module.items()}}


def params_key(files, params):
    """The SPECVLA_<NAME> defines the files use, with their values (part of a unit's inputs)."""
    used = set()
    for path in files:
        with open(path, errors="replace") as f:
            used |= set(re.findall(r"`SPECVLA_(\w+)", f.read()))
    return "".join(f"\n// SPECVLA_{n} = {params.get(n)}" for n in sorted(used))


def inputs_hash(ys_text, inputs):
    """SHA-256 over the Yosys script and the contents of every input file."""
    return steps_mod.digest(ys_text, inputs)


def reusable(ys_path, ys_text, outputs, inputs, hash_path):
    """--reuse: the previous Yosys run had the same script and the same input
    contents (hash_path holds their SHA-256, written after each Yosys run).
    A run of the flow from before the hash existed is adopted once if its
    outputs are newer than its inputs (file times), and gets its hash then."""
    base_v = outputs[0]
    if not (os.path.exists(base_v) or os.path.exists(base_v[:-2] + ".unbuffered.v")):
        return False
    if any(not os.path.exists(o) for o in outputs[1:]):
        return False
    try:
        digest = inputs_hash(ys_text, inputs)
        if os.path.exists(hash_path):
            with open(hash_path) as f:
                return f.read().strip() == digest
        with open(ys_path) as f:
            if f.read() != ys_text:
                return False
        oldest_out = min(os.path.getmtime(o) for o in [ys_path] + outputs
                         if not o.endswith(".v") or os.path.exists(o))
        newest_in = max(os.path.getmtime(i) for i in inputs)
    except (OSError, ValueError):
        return False
    if oldest_out < newest_in:
        return False
    with open(hash_path, "w") as f:
        f.write(digest + "\n")
    return True


def synth_unit(unit, args, libinfo, use_fa, steps):
    summary, picks, lib = libinfo["summary"], libinfo["picks"], libinfo["tool_lib"]
    name = unit["name"]
    files, missing = expand_files(unit["files"])
    if missing:
        return {"name": name, "top": unit["top"], "status": "missing", "missing_files": missing}
    files = add_instantiated(files)
    unit = dict(unit, files=files)
    prefix = os.path.join(args.out, name)
    ys = yosys_script(unit, lib, prefix, args.abc, use_fa, args.period_ns * 1000.0, libinfo["ties"],
                      libinfo["arith"][0])
    outputs = [prefix + ext for ext in (".v", ".stat.json", ".stat.txt", ".words.json", ".yosys.log")]
    deps = [resolve(f) for f in files] + [lib]
    # Of rtl/specvla_params.vh only the defines the unit's files use are its inputs: a default
    # changed for another module does not re-synthesize this one.
    key = ys + params_key(deps[:-1], libinfo["params"])
    hash_path = prefix + ".inputs.sha256"
    if args.reuse and reusable(prefix + ".ys", key, outputs, deps, hash_path):
        t_yosys = 0.0
        reused = True
    else:
        reused = False
        if os.path.exists(hash_path):
            os.remove(hash_path)
        with open(prefix + ".ys", "w") as f:
            f.write(ys)
        t_yosys = run(["yosys", "-q", "-l", prefix + ".yosys.log", "-s", prefix + ".ys"],
                      prefix + ".yosys.out", args.timeout, steps, "yosys")
        with open(hash_path, "w") as f:
            f.write(inputs_hash(key, deps) + "\n")
        if os.path.exists(prefix + ".unbuffered.v"):
            os.remove(prefix + ".unbuffered.v")
    with open(prefix + ".stat.json") as f:
        stat = clean_yosys_json(f.read())
    with open(prefix + ".words.json") as f:
        words = clean_yosys_json(f.read())
    res = {"name": name, "top": unit["top"], "status": "ok", "params": unit.get("params", {}),
           "flatten": unit.get("flatten", True), "files": unit["files"],
           "yosys_seconds": round(t_yosys, 2), "reused_yosys_results": reused}
    with open(prefix + ".stat.txt") as f:
        res.update(mapped_stats(stat, f.read()))
    res["components"] = word_components(words)
    res["fanout_buffers"] = 0
    res["fanout_buffers_area_um2"] = 0.0
    if res["flatten"] and args.max_fanout > 0 and unit.get("sta", True):
        # buffering serves timing; units without STA (the flat half of the
        # scaling check) are compared before buffering anyway
        if not os.path.exists(prefix + ".unbuffered.v"):
            os.replace(prefix + ".v", prefix + ".unbuffered.v")
        # Cells with a constant input simplified first (synth/const_simplify.py: OpenSTA 2.0's
        # activity search crashes on them, docs/synth.md "Timing"); the area follows.
        t0, c0 = time.time(), time.process_time()
        with open(prefix + ".unbuffered.v") as f:
            text, cstats = const_simplify.simplify(f.read(), libinfo["cells"], libinfo["ties"])
        with open(prefix + ".simplified.v", "w") as f:
            f.write(text)
        if steps is not None:
            steps.add("constants", time.time() - t0, time.process_time() - c0)
        res["const_simplify"] = cstats
        res["area_um2"] += cstats["area_delta_um2"]
        for sign, key in ((-1, "removed"), (1, "added")):
            for typ, n in cstats[key].items():
                res["cells"] += sign * n
                res["cells_by_type"][typ] = res["cells_by_type"].get(typ, 0) + sign * n
        res["cells_by_type"] = {t: n for t, n in res["cells_by_type"].items() if n}
        run([sys.executable, os.path.join(SYNTH_DIR, "buffer_fanout.py"), prefix + ".simplified.v", prefix + ".v",
             "--liberty", lib, "--max-fanout", str(args.max_fanout), "--buffer", picks["buffer"],
             "--tie-cells"] + sorted({c for c, _ in (libinfo["ties"] or {}).values()}),
            prefix + ".buffer.log", args.timeout, steps, "fanout buffers")
        with open(prefix + ".buffer.log") as f:
            words = f.read().split()
        nbuf, bcell = int(words[1]), words[3]
        barea = summary["cells"][bcell]["area"]
        res["fanout_buffers"] = nbuf
        res["fanout_buffers_area_um2"] = nbuf * barea
        res["area_um2"] += nbuf * barea
        res["cells"] += nbuf
        if nbuf:
            res["cells_by_type"][bcell] = res["cells_by_type"].get(bcell, 0) + nbuf
    if unit.get("sta", True):
        period = float(args.period_ns)
        stream = unit.get("stream") if not args.no_power_sim else None
        tcl = prefix + ".sta.tcl"
        sram_ports = [p for p in unit.get("sram_fed_inputs", [])]
        with open(tcl, "w") as f:
            f.write(f"set lib {{{lib}}}\nset netlist {{{prefix}.v}}\nset top {unit['top']}_gl\n"
                    f"set clk_port {unit.get('clock', 'clk_i')}\nset period_ns {period}\n"
                    f"set activity {args.activity}\nset out_load_pf {args.out_load_pf}\n"
                    f"set wire_load {{{libinfo['wire_load']}}}\n"
                    f"set sram_ports {{{' '.join(sram_ports)}}}\nset sram_access_ns {libinfo['sram_access_ns']}\n"
                    f"set report_prefix {{{prefix}}}\nset inst_power {1 if stream else 0}\n"
                    f"source {{{os.path.join(SYNTH_DIR, 'scripts', 'sta.tcl')}}}\n")
        t_sta = run(["sta", "-no_init", "-no_splash", "-exit", tcl], prefix + ".sta.log", args.timeout, steps, "sta")
        with open(prefix + ".sta.log", errors="replace") as f:
            errs = [ln.strip() for ln in f if ln.startswith("Error")]
        if errs:
            raise FlowError(f"OpenSTA reported errors for {name} (log {prefix}.sta.log): {errs[:3]}")
        with open(prefix + ".slack.txt") as f:
            sl = dict(ln.split() for ln in f if ln.strip())
        ws_s = float(sl["worst_slack_max"])
        hold = sl.get("worst_slack_min", "INF")
        crit_ns = period - ws_s * 1e9
        res["sta"] = {"period_ns": period, "worst_slack_ns": round(ws_s * 1e9, 4),
                      "critical_path_ns": round(crit_ns, 4),
                      "hold_slack_ns": round(float(hold) * 1e9, 4) if hold not in ("INF", "-INF") else None,
                      "sram_fed_inputs": sram_ports,
                      "sram_input_delay_ns": libinfo["sram_access_ns"] if sram_ports else 0.0,
                      "fmax_mhz": round(1000.0 / crit_ns, 1) if crit_ns > 0 else None,
                      "activity": args.activity, "sta_seconds": round(t_sta, 2)}
        res["sta"].update(parse_critical_path(prefix + ".timing.txt"))
        res["power_propagated"] = dict(parse_power(prefix + ".power.txt"), activity=args.activity)
        res["power"] = dict(res["power_propagated"], method="propagated")
        if stream:
            t0 = time.time()
            try:
                sim = power_sim.simulate(res, unit, libinfo["data"], summary, prefix, args.stream_tool,
                                         args.power_seed, libinfo["params"], args.cell_models, timeout=args.timeout,
                                         steps=steps)
            except (power_sim.PowerSimError, subprocess.TimeoutExpired, OSError) as e:
                raise FlowError(f"simulated-activity power of {name}: {e}") from e
            sim["seconds"] = round(time.time() - t0, 2)
            res["power_sim"] = sim
            res["power"] = {k: sim[k] for k in ("internal_w", "switching_w", "leakage_w", "total_w")}
            res["power"]["method"] = "simulated"
            if unit.get("energy_labels"):  # energy per beat by label (synth/energy.py)
                t0 = time.time()
                lab = steps_mod.Steps()
                try:
                    res["energy_labels"] = energy.label_sims(res, unit, libinfo["data"], summary, prefix,
                                                             args.stream_tool, args.power_seed, libinfo["params"],
                                                             args.cell_models, args.timeout, steps=lab)
                except (energy.EnergyError, power_sim.PowerSimError, subprocess.TimeoutExpired, OSError) as e:
                    raise FlowError(f"label streams of {name}: {e}") from e
                res["energy_labels"]["seconds"] = round(time.time() - t0, 2)
                for k, (w, c) in lab.t.items():
                    steps.add("labels " + k, w, c)
    return res


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--unit", help="one unit only: a unit of the config, or a module rtl/<UNIT>.v (make synth-unit)")
    ap.add_argument("--params", default="", help="with --unit: 'NAME=VALUE ...' Verilog parameters to set")
    ap.add_argument("--liberty", default=os.environ.get("LIBERTY") or DEFAULT_LIB,
                    help="liberty file, several (':' or blanks between them; merged into <out>/merged.lib) or "
                         "a folder of .lib/.lib.gz files (default: the shipped library)")
    ap.add_argument("--abc", choices=["fast", "full"], default="fast")
    ap.add_argument("--fa", action="store_true",
                    help="map adders onto FA_X1/HA_X1 with extract_fa (off by default: extract_fa "
                         "ran > 8 CPU-minutes on preproc_lane without finishing)")
    ap.add_argument("--only", nargs="*", default=None, help="synthesize only these units")
    ap.add_argument("--skip", nargs="*", default=[], help="do not synthesize these units")
    ap.add_argument("--period-ns", type=float, default=None, help="STA clock period (default: config)")
    ap.add_argument("--activity", type=float, default=None, help="input toggle probability per cycle")
    ap.add_argument("--out-load-pf", type=float, default=0.002)
    ap.add_argument("--timeout", type=int, default=3600)
    ap.add_argument("--reuse", action="store_true",
                    help="keep a unit's previous Yosys results if its script and the contents of its RTL "
                         "files, rtl/specvla_params.vh and the liberty are unchanged (SHA-256 in "
                         "<unit>.inputs.sha256; buffering, STA and power are always redone)")
    ap.add_argument("--dont-use", nargs="*", default=(os.environ.get("SYNTH_DONT_USE") or "").split(),
                    help="cell name patterns (fnmatch) the mapping must not use (env SYNTH_DONT_USE)")
    ap.add_argument("--node-nm", type=int, default=None,
                    help="technology node of the liberty (default: known from the library name, synth/models.py)")
    ap.add_argument("--stream-tool", default=os.environ.get("SPECVLA_STREAM_TOOL"),
                    help="specvla_icarus_vectors (BUILD/bin), the stream generator of the simulated-activity "
                         "power of units with a 'stream' (env SPECVLA_STREAM_TOOL)")
    ap.add_argument("--power-seed", type=int, default=int(os.environ.get("SPECVLA_POWER_SEED", "1")),
                    help="seed of the simulated stream (env SPECVLA_POWER_SEED, default 1)")
    ap.add_argument("--no-power-sim", action="store_true",
                    help="no simulated-activity power: every unit gets the propagated estimate only")
    ap.add_argument("--cell-models", default=os.environ.get("SYNTH_CELL_MODELS"),
                    help="Verilog models of the library's cells for the power simulation (as synth/gls.py)")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("SYNTH_JOBS", "1")),
                    help="units synthesized at once (env SYNTH_JOBS, default 1; units are independent)")
    ap.add_argument("--max-fanout", type=int, default=8,
                    help="buffer nets of flat units above this fan-out (synth/buffer_fanout.py); 0: off")
    args = ap.parse_args(argv)
    try:
        cfg = load_config(args.config)
        if args.unit:
            cfg = one_unit_config(cfg, args.unit, args.params)
            args.only = [cfg["units"][0]["name"]]
        if args.period_ns is None:
            args.period_ns = float(cfg.get("clock_period_ns", 2.0))
        if args.activity is None:
            args.activity = float(cfg.get("activity", 0.1))
        if not (0.0 < args.activity <= 1.0):
            raise FlowError(f"--activity must be in (0, 1], got {args.activity}")
        if args.jobs < 1:
            raise FlowError(f"--jobs must be at least 1, got {args.jobs}")
        if not (args.period_ns > 0):
            raise FlowError(f"--period-ns must be positive, got {args.period_ns}")
        os.makedirs(args.out, exist_ok=True)
        lib_files, lib = library_files(args.liberty, args.out)
        summary, picks, tool_lib = read_library(lib, args.dont_use, args.out)
        use_fa = args.fa
        if use_fa and not {"FA_X1", "HA_X1"} <= set(summary["cells"]):
            raise FlowError(f"--fa needs FA_X1 and HA_X1 cells in {lib}")
        try:
            node = models.library_node(summary["name"], args.node_nm)
        except ValueError as e:
            raise FlowError(str(e)) from e
        vdd = summary["nom_voltage"]
        if vdd is None:
            raise FlowError(f"liberty {lib} states no nominal voltage (nom_voltage or operating_conditions)")
        wl = "specvla_wl" if "specvla_wl" in summary["wire_loads"] else (summary["default_wire_load"] or "")
        if wl and wl not in summary["wire_loads"]:
            raise FlowError(f"liberty {lib}: default_wire_load {wl} is not one of its wire_load groups")
        libinfo = {"summary": summary, "picks": picks, "tool_lib": tool_lib, "ties": tie_cells(summary, picks),
                   "wire_load": wl, "sram_access_ns": round(models.sram_access_ns(node, vdd), 4),
                   "params": read_params_vh(),
                   "arith": arith.arith_script(summary["cells"], summary["excluded_cells"], args.out),
                   "cells": const_simplify.Cells(summary, picks, summary["excluded_cells"]),
                   "data": {"liberty": lib, "liberty_files": lib_files,
                            "liberty_is_default": os.path.samefile(lib, DEFAULT_LIB)}}
        print(f"synth: library {summary['name']} ({node} nm, {vdd} V): buffer {picks['buffer']}, "
              f"flops {picks['dff']} / {picks['dff_async_reset_low']}, "
              f"tie {picks.get('tie_high', 'none')} / {picks.get('tie_low', 'none')}, "
              f"wire load {wl or 'none'}, {libinfo['arith'][1]}, {len(summary['excluded_cells'])} cells excluded"
              f"{f', {inverted} inverted-state flops rewritten' if (inverted := summary['uninverted_ffs']) else ''}; "
              f"SRAM access time {libinfo['sram_access_ns']} ns", flush=True)
        if not args.no_power_sim:
            own = args.cell_models or (None if libinfo["data"]["liberty_is_default"] else gls.shipped_models(lib))
            print("synth: power simulation over cell models "
                  + (own or ("synth/cells.v" if libinfo["data"]["liberty_is_default"] else
                             "generated from the liberty's functions (synth/lib_models.py; "
                             "the library ships no <liberty stem>.v)")), flush=True)
        known = {u["name"] for u in cfg["units"]}
        if args.only or args.skip:
            unknown = [n for n in (args.only or []) + args.skip if n not in known]
            if unknown:
                raise FlowError(f"unknown unit(s) {unknown}; config has {sorted(known)}")
        todo = [u for u in cfg["units"]
                if not ((args.only and u["name"] not in args.only) or u["name"] in args.skip)]
        lock = threading.Lock()

        def one(unit):
            t0 = time.time()
            c0 = children_cpu()
            st = steps_mod.Steps()
            try:
                r = synth_unit(unit, args, libinfo, use_fa, st)
            except FlowError as e:
                if not unit.get("optional", False):
                    raise
                print(f"synth flow: optional unit {unit['name']} failed: {e}", file=sys.stderr)
                r = {"name": unit["name"], "top": unit["top"], "status": "failed", "error": str(e)}
            r["seconds"] = round(time.time() - t0, 2)
            r["steps"] = st.as_json()  # wall / CPU of each step (synth/steps.py)
            if args.jobs == 1:  # the children's CPU is the unit's only when units run one at a time
                r["cpu_seconds"] = round(children_cpu() - c0, 2)
            msg = r["status"] if r["status"] != "ok" else \
                f"{r['cells']} cells, {r['area_um2']:.1f} um^2" + \
                (f", Fmax {r['sta']['fmax_mhz']} MHz" if "sta" in r else "") + \
                (f", {r['power_sim']['total_w'] * 1e3:.3f} mW simulated ({r['power_sim']['cycles']} cycles), "
                 f"{r['power_propagated']['total_w'] * 1e3:.3f} mW propagated" if "power_sim" in r else "")
            cpu = f", {r['cpu_seconds']} s CPU" if "cpu_seconds" in r else ""
            with lock:
                print(f"synth: {unit['name']:<22} {msg}  ({r['seconds']} s wall{cpu})", flush=True)
                print(f"synth: {'':<22} steps, s wall/CPU: {st.line() or 'none'} "
                      f"(CPU {sum(v[1] for v in st.t.values()):.0f} s)", flush=True)
                if (mac := arith.per_mac_line(unit, r, libinfo["params"], node, vdd, models.scale_factors)):
                    print(mac, flush=True)
            return r

        c_start, t_start = children_cpu(), time.time()
        if args.jobs > 1 and len(todo) > 1:
            # the longest units first (config order otherwise), so that the last to finish is short
            order = sorted(todo, key=lambda u: -u.get("cost", 0))
            with ThreadPoolExecutor(max_workers=args.jobs) as pool:
                futures = {u["name"]: pool.submit(one, u) for u in order}
                results = [futures[u["name"]].result() for u in todo]
        else:
            results = [one(u) for u in todo]
        me = resource.getrusage(resource.RUSAGE_SELF)
        print(f"synth: {len(results)} units in {time.time() - t_start:.0f} s wall, "
              f"{children_cpu() - c_start:.0f} s CPU of the tools ({args.jobs} at once); this flow.py "
              f"{me.ru_utime + me.ru_stime:.0f} s CPU (reading the liberty, parsing, power from toggles)", flush=True)
        out = {"config": os.path.abspath(args.config), "liberty": lib, "liberty_files": lib_files,
               "liberty_is_default": os.path.samefile(lib, DEFAULT_LIB),
               "library": {"name": summary["name"], "node_nm": node, "vdd": vdd, "cells": picks,
                           "wire_load": wl, "excluded_cells": summary["excluded_cells"],
                           "sram_access_ns": libinfo["sram_access_ns"]},
               "abc": args.abc, "fa_mapping": use_fa, "max_fanout": args.max_fanout, "params_vh": read_params_vh(),
               "period_ns": args.period_ns, "activity": args.activity, "units": results}
        with open(os.path.join(args.out, "units.json"), "w") as f:
            json.dump(out, f, indent=1)
    except FlowError as e:
        print(f"synth flow: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
