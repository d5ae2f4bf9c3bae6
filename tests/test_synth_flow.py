#!/usr/bin/python3
"""Tests of the synthesis flow (synth/). One check per invocation:

    test_synth_flow.py <check> <work_dir>

checks (tests/cmake/synth.cmake registers each as a ctest):
  run_flow      runs synth/flow.py on the self-test and small configurations
                into <work_dir> (the fixture every other check uses)
  hand_count    the tiny known block maps onto exactly the hand-counted cells
  gls_tiny      gate-level netlist == RTL for the self-test blocks, and a
                mutated netlist is caught (the check can fail)
  gls_real      gate-level netlist == RTL for real modules in small configurations
                (2 seeds x 300 cycles; gls_real_long: 5 seeds x 2000 cycles, label long)
  liberty_sync  the shipped liberty equals its generator's output and parses in
                Yosys and OpenSTA; a broken liberty is rejected by the flow
  models        scaling and SRAM models reproduce their published anchor points
  report        the table generator runs on the small results; bad inputs fail
  scaling       the hierarchical-vs-flat area error of the small configurations
  power_sim     the simulated-activity power of the small units: SRAM reads equal
                the stream's payload beats, the power is rebuilt from the kept
                toggle counts, lies between no activity and one transition per
                cycle, and names its stream; the VCD toggle counter and the
                per-cell combination on hand-made inputs
  reuse         flow.py --reuse decides by the inputs' contents, not their file times,
                and of rtl/specvla_params.vh only by the defines the unit's files use
  liberty_reader  synth/liberty.py on hand-written liberty snippets (quoted names,
                attributes after nested groups, cells without function, missing
                functions and malformed files reported)
  sky130        the per-module flow (synth/config/reallib_quick.json) on the real
                SkyWater sky130 hd liberty found in ../shared beside the source
                tree (skipped, exit 77, if absent), gate-level equivalence of its
                netlists over cell models generated from the liberty (sky130 ships
                no Verilog models beside it)
  osu018        the same on the OSU 0.18 um cells of `scripts/setup.sh osu018`
                (skipped if they were not fetched), simulated with the library's
                own Verilog models, which the flow finds beside the liberty
  full          synth/run_synth.sh, the whole paper-size table (label long)
  asap7         the flow on a library given as a folder of several liberty files (ASAP7's
                five, copied from ../shared beside the source tree; skipped, exit 77, if
                absent): merged, inverted-state flops rewritten, only ASAP7 cells, area =
                the liberty areas of the cells, gate-level equivalence over ASAP7's own
                models; a merge of files with different units is refused
  range         report.py --compare prints every 28 nm figure as the range between the
                two real libraries that bracket 28 nm (hand-made reports), never with
                the shipped generic library, which it names as a smoke test
  cacti         the vendored CACTI 7 (SPECVLA_CACTI) reproduces its own output on
                its sample cache.cfg (synth/tests/cacti_cache_cfg.golden, exactly),
                and synth/cacti.py: its input lines, the output parser, the 28 nm
                interpolation, the power-of-two row rule, the energy per frame,
                bad inputs
  const_simplify  synth/const_simplify.py on the netlist that crashed OpenSTA 2.0 (the
                shipped FA_X1 pair): no cell with a constant input left, the same
                outputs, report_power runs
  energy        synth/energy.py on hand-made inputs: the energy per frame of every
                component and clock-gating case equals the hand arithmetic; the
                trained layer's weights read from sw/data/policy.bin (hash checked);
                a missing file, a NaN count, an unknown DRAM preset exit 2 with a message
"""
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SYNTH = os.path.join(ROOT, "synth")
PY = "/usr/bin/python3"
sys.dont_write_bytecode = True  # keep synth/ free of __pycache__
sys.path.insert(0, SYNTH)

# Public NanGate FreePDK45 X1 areas (um^2), typed in here independently of the liberty.
NANGATE_AREA = {"INV_X1": 0.532, "BUF_X1": 0.798, "NAND2_X1": 0.798, "NOR2_X1": 0.798,
                "AND2_X1": 1.064, "OR2_X1": 1.064, "AOI21_X1": 1.064, "OAI21_X1": 1.064,
                "XOR2_X1": 1.596, "XNOR2_X1": 1.596, "MUX2_X1": 1.862, "HA_X1": 2.660,
                "FA_X1": 4.256, "DFF_X1": 4.522, "DFFR_X1": 5.320}

failures = []


def check(cond, msg):
    if cond:
        print(f"  ok: {msg}")
    else:
        print(f"  FAIL: {msg}")
        failures.append(msg)


def run(cmd, **kw):
    print("$ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def units(work, cfg):
    with open(os.path.join(work, cfg, "units.json")) as f:
        return {u["name"]: u for u in json.load(f)["units"]}


def t_run_flow(work):
    # the quick suite skips the preprocessing hierarchical/flat pair (minutes on
    # a loaded 2-core machine); make synth runs the whole small configuration.
    # --reuse: a rerun in the same build keeps netlists whose inputs' contents
    # are unchanged (buffering, STA and power are redone); a fresh build synthesizes.
    quick_small = ["pe_unit_g4", "pe_line_small", "pe_line_small_flat", "preproc_lane_b8", "state_predictor"]
    for cfg in ("selftest", "small"):
        p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", cfg + ".json"),
                 "--out", os.path.join(work, cfg), "--reuse"] + (["--only"] + quick_small if cfg == "small" else []))
        print(p.stdout + p.stderr)
        check(p.returncode == 0, f"flow on the {cfg} configuration exits 0")


def netlist_outputs(text, cells, inputs):
    """The output ports of a flat netlist for one input assignment (combinational cells only;
    a small evaluator for the constant-cleanup checks)."""
    import const_simplify
    nl = const_simplify.Netlist(text)
    val = dict(inputs)
    for ln in nl.lines + nl.assigns:
        m = __import__("re").match(r"^\s*assign\s+(\S+)\s*=\s*1'h([01]);", ln)
        if m:
            val[m.group(1)] = int(m.group(2))
    for _ in range(len(nl.insts) + 1):
        for inst in nl.insts:
            c, ins, outs = cells.io(inst[0])
            conn = dict(inst[2])
            env = {}
            for p in ins:
                n = conn.get(p)
                lit = const_simplify.LITERAL.match(n or "")
                env[p] = int(lit.group(1)) if lit else val.get(n)
            if any(v is None for v in env.values()):
                continue
            for o in outs:
                if o in conn and cells.func(inst[0], o) is not None:
                    val[conn[o]] = eval(cells.func(inst[0], o), {}, env)
    return {n: val.get(n) for n in sorted(nl.outputs)}


def sta_power(work, lib, netlist, top):
    """OpenSTA 2.0's first report_power (propagated activity, as synth/scripts/sta.tcl) on a netlist."""
    tcl = os.path.join(work, top + ".power.tcl")
    with open(tcl, "w") as f:
        f.write(f"read_liberty {{{lib}}}\nread_verilog {{{netlist}}}\nlink_design {top}\n"
                "create_clock -name clk -period 2.0\nset_power_activity -input -activity 0.1 -duty 0.5\n"
                "report_power -digits 8\n")
    return run(["sta", "-no_init", "-no_splash", "-exit", tcl])


def const_case(work, fixture, lib, summary, top, n_bad):
    """synth/const_simplify.py on a netlist OpenSTA 2.0 crashes on: the cells with a constant
    input are gone, the outputs are unchanged for every input, and report_power runs."""
    import const_simplify
    import liberty
    picks = liberty.find_cells(summary)
    cells = const_simplify.Cells(summary, picks)
    with open(os.path.join(SYNTH, "tests", fixture)) as f:
        raw = f.read()
    bad = const_simplify.violations(raw, cells)
    check(len(bad) == n_bad, f"{fixture}: {len(bad)} combinational cells with a constant input ({n_bad} expected)")
    ties = None
    if "tie_high" in picks and "tie_low" in picks:
        ties = {fn: (picks[fn], next(p for p, d in summary["cells"][picks[fn]]["pins"].items()
                                     if d["direction"] == "output"))
                for fn in ("tie_high", "tie_low")}
    out, stats = const_simplify.simplify(raw, cells, ties)
    print(f"  const_simplify {stats}")
    check(const_simplify.violations(out, cells) == [], f"{fixture}: none left after the cleanup")
    rows = [(netlist_outputs(raw, cells, {"a_i": a, "b_i": b}), netlist_outputs(out, cells, {"a_i": a, "b_i": b}))
            for a in (0, 1) for b in (0, 1)]
    known = all(v in (0, 1) for r, _ in rows for v in r.values())
    check(known and all(r == o for r, o in rows), f"{fixture}: the outputs are unchanged for every input ({rows})")
    path = os.path.join(work, "simplified_" + fixture)
    with open(path, "w") as f:
        f.write(out)
    before = sta_power(work, lib, os.path.join(SYNTH, "tests", fixture), top)
    print(f"  (as synthesized, OpenSTA's report_power exits {before.returncode}; -11 / 139: the crash)")
    after = sta_power(work, lib, path, top)
    check(after.returncode == 0 and "Total" in after.stdout,
          f"{fixture}: OpenSTA's report_power runs after the cleanup (exit {after.returncode})")


def t_const_simplify(work):
    """The shipped library's FA_X1 pair (synth/tests/sta_const_fa45.v) through synth/const_simplify.py."""
    import liberty
    lib = os.path.join(SYNTH, "lib", "specvla_generic45.lib")
    const_case(work, "sta_const_fa45.v", lib, liberty.summarize(lib), "sta_const_fa45_gl", 2)


def t_hand_count(work):
    u = units(work, "selftest")["synth_tiny_known"]
    # hand count (synth/tests/rtl/synth_tiny_known.v): 4 registered XORs with
    # asynchronous reset, 1 NAND, a 4-bit 2:1 mux
    expect = {"DFFR_X1": 4, "XOR2_X1": 4, "NAND2_X1": 1, "MUX2_X1": 4}
    check(u["cells_by_type"] == expect, f"cells {u['cells_by_type']} == hand count {expect}")
    area = sum(NANGATE_AREA[c] * n for c, n in expect.items())
    check(abs(u["area_um2"] - area) < 1e-6, f"area {u['area_um2']} == hand area {area:.3f} um^2")
    check(u["cells"] == 13, "13 cells")


def gls(work, cfg, unit, extra=None, env=None):
    e = dict(os.environ)
    e.update(env or {})
    p = run([PY, os.path.join(SYNTH, "gls.py"), "--units", os.path.join(work, cfg, "units.json"),
             "--unit", unit] + (extra or []), env=e)
    print(p.stdout + p.stderr)
    return p


def t_gls_tiny(work):
    for unit in ("synth_tiny_known", "synth_tiny_counter"):
        p = gls(work, "selftest", unit)
        check(p.returncode == 0 and "GLS PASS" in p.stdout, f"{unit}: netlist equals RTL")
    # mutation: one NAND2 turned into an AND2 must be caught
    src = os.path.join(work, "selftest", "synth_tiny_counter.v")
    text = open(src).read()
    check("NAND2_X1" in text, "the counter netlist has a NAND2 to mutate")
    mut = os.path.join(work, "selftest", "mutant_counter.v")
    with open(mut, "w") as f:
        f.write(text.replace("NAND2_X1", "AND2_X1", 1))
    p = gls(work, "selftest", "synth_tiny_counter",
            ["--netlist", mut, "--work", os.path.join(work, "selftest", "gls_mutant")], {"SPECVLA_SEED": "1"})
    check(p.returncode == 1 and "GLS MISMATCH" in p.stdout, "a mutated netlist is reported as a mismatch")
    check("waveform:" in p.stdout and os.path.exists(os.path.join(work, "selftest", "gls_mutant", "gls.fst")),
          "the mismatch leaves an FST waveform")


def gls_real(work, seeds, cycles):
    u = units(work, "small")
    for unit in ("preproc_lane_b8", "state_predictor", "pe_unit_g4"):
        if u.get(unit, {}).get("status") != "ok":
            check(False, f"{unit} was synthesized")
            continue
        p = gls(work, "small", unit, ["--cycles", str(cycles)],
                {"SPECVLA_SEEDS": os.environ.get("SPECVLA_SEEDS", str(seeds))})
        check(p.returncode == 0 and "GLS PASS" in p.stdout, f"{unit}: netlist equals RTL on random vectors")


def t_gls_real(work):
    # quick: 2 seeds x 300 cycles (reset at the start and at cycle 150). The former 3 x 600
    # took 53 s of CPU on state_predictor alone (22k cells in Icarus, 2026-12-15)
    gls_real(work, 2, 300)


def t_gls_real_long(work):
    gls_real(work, 5, 2000)


VCD_TINY = """$timescale 1ps $end
$scope module pwr_tb $end
$scope module u_gl $end
$var wire 1 ! a $end
$var wire 3 " v [2:0] $end
$var wire 1 # \\n[4] $end
$upscope $end
$upscope $end
$enddefinitions $end
#0
x!
b000 "
0#
#10
0!
b101 "
1#
#20
1!
b100 "
1#
#30
0!
b1 "
0#
"""


def t_power_sim(work):
    import power_sim
    vcd = os.path.join(work, "tiny.vcd")
    with open(vcd, "w") as f:
        f.write(VCD_TINY)
    t = power_sim.vcd_toggles(vcd)
    expect = {"a": 2, "v[0]": 3, "v[1]": 0, "v[2]": 2, "n[4]": 2}
    check(t == expect, f"VCD toggles {t} == {expect} (x -> 0 not counted, vectors per bit, escaped names)")
    pa = {"i1": (1.0, 2.0, 0.5), "i2": (0.0, 0.0, 0.25)}
    pb = {"i1": (3.0, 6.0, 0.5), "i2": (4.0, 8.0, 0.25)}
    outs = {"i1": ("C", ["a"]), "i2": ("C", ["v[0]", "v[2]"])}
    tot, unknown, _ = power_sim.combine(outs, {"a": 1, "v[0]": 2, "v[2]": 4}, 4, pa, pb)
    # i1: a = 1/4 -> 1 + 2*0.25, 2 + 4*0.25; i2: a = mean(2/4, 4/4) = 0.75 -> 3, 6
    check(abs(tot["internal_w"] - 4.5) < 1e-12 and abs(tot["switching_w"] - 9.0) < 1e-12
          and tot["leakage_w"] == 0.75 and unknown == 0, f"per-cell combination {tot}")
    import liberty
    u = units(work, "small")
    with open(os.path.join(work, "small", "units.json")) as f:
        libp = json.load(f)["liberty"]
    for name in ("pe_unit_g4", "preproc_lane_b8", "state_predictor"):
        x = u.get(name, {})
        sim = x.get("power_sim")
        check(sim is not None and x["power"]["method"] == "simulated", f"{name}: power from the simulated stream")
        if not sim:
            continue
        print(f"  {name}: {sim['total_w'] * 1e3:.4f} mW simulated, {x['power_propagated']['total_w'] * 1e3:.4f} mW "
              f"propagated; {sim['stream_desc']}")
        check(sim["cycles"] >= 100, f"{name}: {sim['cycles']} cycles simulated")
        check(sim["instances_without_activity"] == 0,
              f"{name}: every instance with an output found in the VCD ({sim['instances_without_activity']} not)")
        prefix = os.path.join(work, "small", name)
        pa = power_sim.parse_instance_power(prefix + ".power_a.txt")
        pb = power_sim.parse_instance_power(prefix + ".power_b.txt")
        lo = sum(sum(v) for v in pa.values())
        hi = sum(sum(v) for v in pb.values())
        check(lo < sim["total_w"] < hi, f"{name}: {sim['total_w']:.3e} W between no activity {lo:.3e} and one "
              f"transition per cycle {hi:.3e}")
        tog = {}
        with open(os.path.join(prefix + ".power_sim", "toggles.txt")) as f:
            for line in f:
                n, c = line.split()
                tog[n] = int(c)
        summ = liberty.summarize(libp, liberty.read_text(libp))
        again, _, _ = power_sim.combine(power_sim.instance_outputs(prefix + ".v", summ), tog, sim["cycles"], pa, pb)
        check(abs(again["total_w"] - sim["total_w"]) <= 1e-9 * sim["total_w"],
              f"{name}: power rebuilt from the kept toggle counts")
    pe = u.get("pe_unit_g4", {}).get("power_sim")
    if pe:
        check("paper mix 35.8/59.3/4.9" in pe["stream_desc"] and "seed 1" in pe["stream_desc"],
              "the PE stream names the paper's block mix and its seed")
        with open(os.path.join(work, "small", "pe_unit_g4.power_sim", "stream.txt")) as f:
            beats = [ln.split() for ln in f.read().split("\n")[2:] if ln.strip()]
        payload = sum(1 for b in beats[pe["warmup_cycles"]:] if b[0] != "3")
        check(pe["sram_reads"] == payload, f"weight reads {pe['sram_reads']} == payload beats after the warm-up "
              f"{payload} (markers read nothing)")
        # The same stream through the same netlist again: the kept result, no simulation.
        import flow as flow_mod
        with open(os.path.join(SYNTH, "config", "small.json")) as f:
            ucfg = [x for x in json.load(f)["units"] if x["name"] == "pe_unit_g4"][0]
        res = dict(u["pe_unit_g4"])
        summ = liberty.summarize(libp, liberty.read_text(libp))
        data = {"liberty": libp, "liberty_is_default": True}
        again = power_sim.simulate(res, ucfg, data, summ, os.path.join(work, "small", "pe_unit_g4"),
                                   os.environ.get("SPECVLA_STREAM_TOOL") or os.path.join(
                                       os.path.dirname(os.path.abspath(work)), "bin", "specvla_icarus_vectors"),
                                   pe["seed"], flow_mod.read_params_vh())
        check(again.get("reused") is True and again["total_w"] == pe["total_w"],
              f"an unchanged stream keeps its result (reused {again.get('reused')}, {again['total_w']:.6e} W)")


def t_reuse(work):
    """--reuse keeps a netlist while the inputs' contents are unchanged, whatever their file times."""
    d = os.path.join(work, "reuse")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    rtl = os.path.join(d, "synth_tiny_known.v")
    shutil.copy(os.path.join(SYNTH, "tests", "rtl", "synth_tiny_known.v"), rtl)
    cfg = os.path.join(d, "cfg.json")
    with open(cfg, "w") as f:
        json.dump({"units": [{"name": "k", "top": "synth_tiny_known", "files": [rtl]}]}, f)

    def flow():
        p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", cfg, "--out", os.path.join(d, "out"), "--reuse"])
        check(p.returncode == 0, "flow exits 0")
        return units(d, "out")["k"]["reused_yosys_results"]
    check(not flow(), "first run synthesizes")
    check(flow(), "an unchanged unit is reused")
    os.utime(rtl, None)
    check(flow(), "a newer file time with the same contents is still reused")
    with open(rtl, "a") as f:
        f.write("// changed\n")
    os.utime(rtl, (1, 1))  # an older file time must not hide the change
    check(not flow(), "changed contents are synthesized again, even with an old file time")
    # Of rtl/specvla_params.vh only the defines a unit's files use are its inputs.
    import flow as flow_mod
    v = os.path.join(d, "uses_g.v")
    with open(v, "w") as f:
        f.write("module m #(parameter integer G = `SPECVLA_PE_G) (); endmodule\n")
    params = flow_mod.read_params_vh()
    k = flow_mod.params_key([v], params)
    check(k == f"\n// SPECVLA_PE_G = {params['PE_G']}", f"the key names the one define the file uses: {k!r}")
    check(flow_mod.params_key([v], dict(params, LANES=params["LANES"] + 1)) == k,
          "another define's value does not change the key")
    check(flow_mod.params_key([v], dict(params, PE_G=params["PE_G"] + 1)) != k, "the used define's value does")


def t_liberty_sync(work):
    p = run([PY, os.path.join(SYNTH, "lib", "gen_liberty.py")])
    with open(os.path.join(SYNTH, "lib", "specvla_generic45.lib")) as f:
        shipped = f.read()
    check(p.returncode == 0 and p.stdout == shipped, "shipped liberty == gen_liberty.py output")
    import re
    cells = set(re.findall(r"cell \((\w+)\)", shipped))
    check(cells == set(NANGATE_AREA), f"library has exactly the 15 cells ({sorted(cells)})")
    for c, a in NANGATE_AREA.items():
        m = re.search(r"cell \(" + c + r"\) \{\s*area : ([0-9.]+);", shipped)
        check(m is not None and abs(float(m.group(1)) - a) < 1e-9, f"{c} area {a}")
    check(len(re.findall(r'index_1 \("([^"]*)"\)', shipped)[0].split(",")) >= 3,
          "timing tables have at least 3 index points (ABC -fast asserts on 2)")
    bad = os.path.join(work, "broken.lib")
    with open(bad, "w") as f:
        f.write(shipped[: len(shipped) // 2])
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", "selftest.json"),
             "--out", os.path.join(work, "broken"), "--liberty", bad])
    check(p.returncode != 0 and "error" in p.stderr, "a truncated liberty fails the flow with a message")
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", "selftest.json"),
             "--out", os.path.join(work, "broken"), "--liberty", os.path.join(work, "nonexistent.lib")])
    check(p.returncode == 2 and "not found" in p.stderr, "a missing liberty is reported")


def t_models(_work):
    import models
    sf = models.scale_factors(28)
    check(sf["f20"]["area"] < sf["area"] < sf["f32"]["area"], f"28 nm area factor {sf['area']:.4f} between 20 and 32 nm")
    check(abs(sf["f32"]["area"] - 1 / 2.2) < 1e-12 and abs(sf["f20"]["area"] - 1 / 4.7) < 1e-12,
          "Stillmaker area table entries 45->32 (1/2.2) and 45->20 (1/4.7)")
    check(0.3 < sf["area"] < 0.45, "28 nm area factor near the ideal (28/45)^2 = 0.387")
    lo, hi = sorted((sf["f32"]["energy"], sf["f20"]["energy"]))
    check(lo <= sf["energy"] <= hi, "energy factor interpolated between its 32 and 20 nm values")
    for kb, pj in ((8, 10.0), (32, 20.0), (1024, 100.0)):
        e = models.e64_pj_45(kb * 1024)
        check(abs(e - pj) / pj < 0.15, f"SRAM fit {e:.2f} pJ within 15% of Horowitz {pj} pJ at {kb} KB")
    s = models.sram(8192, 1, 64, 0, 5e8, sf)
    check(abs(s["area45_um2"] - 8192 * 8 * 0.346 / 0.6) < 1e-6, "SRAM area = bits x bit cell / efficiency")
    check(abs(s["dyn45_w"] - models.e64_pj_45(8192) * 1e-12 * 5e8) < 1e-12, "one 64-bit read per cycle")
    try:
        models.sram(0, 1, 1, 1, 1, sf)
        check(False, "a zero-size SRAM is rejected")
    except ValueError:
        check(True, "a zero-size SRAM is rejected")


def t_report(work):
    small = os.path.join(work, "small", "units.json")
    p = run([PY, os.path.join(SYNTH, "report.py"), "--units", small, "--check", small])
    check(p.returncode == 2 and "no 'table'" in p.stderr, "a config without a table is reported")
    # a table over the small units (fixture built here)
    with open(small) as f:
        data = json.load(f)
    cfg = {"units": [], "table": [
        {"module": "PE Array", "paper": {"area_mm2": 1.58, "power_mw": 495.06, "components": ["x"]},
         "logic": [{"unit": "pe_line_small", "count": "1"}], "leaf": {"unit": "pe_unit_g4", "count": "4"},
         "srams": [{"name": "buf", "bytes": "8*1024", "banks": "LANES", "read_bits_per_cycle": "64",
                    "write_bits_per_cycle": "0"}]},
        {"module": "Missing", "paper": {"area_mm2": 1, "power_mw": 1, "components": ["y"]},
         "logic": [{"unit": "no_such_unit", "count": "1"}], "leaf": {"unit": "no_such_unit", "count": "1"}}]}
    cfg_path = os.path.join(work, "report_cfg.json")
    with open(cfg_path, "w") as f:
        json.dump(cfg, f)
    data["config"] = cfg_path
    up = os.path.join(work, "report_units.json")
    with open(up, "w") as f:
        json.dump(data, f)
    js = os.path.join(work, "report.json")
    p = run([PY, os.path.join(SYNTH, "report.py"), "--units", up, "--check", small, "--json", js])
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "report runs")
    r = json.load(open(js))
    row = r["rows"][0]
    u = {x["name"]: x for x in data["units"]}
    expect = u["pe_line_small"]["area_um2"] + 4 * u["pe_unit_g4"]["fanout_buffers_area_um2"]
    check(abs(row["logic_area_lib_mm2"] - expect * 1e-6) < 1e-12,
          "logic area = the hierarchical netlist's area + the leaf's fan-out buffers per instance")
    check(abs(row["logic_area28_mm2"] / row["logic_area_lib_mm2"] - r["scale_factors"]["area"]) < 1e-9,
          "28 nm logic area = 45 nm area x area factor")
    check("Library: specvla_generic45 (45 nm, 1.1 V" in p.stdout, "the table names its library, node and supply")
    check(r["rows"][1]["status"] == "not synthesized" and "NOT SYNTHESIZED" in p.stdout,
          "a module without RTL is shown as not synthesized, not as a number")
    check(r["total"]["incomplete"], "the total says it is incomplete")
    p = run([PY, os.path.join(SYNTH, "report.py"), "--units", up, "--sram-duty", "2"])
    check(p.returncode == 2 and "sram-duty" in p.stderr, "an out-of-range SRAM duty is rejected")
    p = run([PY, os.path.join(SYNTH, "report.py"), "--units", os.path.join(work, "missing.json")])
    check(p.returncode == 2 and "cannot read" in p.stderr, "a missing results file is reported")
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", "small.json"),
             "--out", os.path.join(work, "x"), "--only", "no_such_unit"])
    check(p.returncode == 2 and "unknown unit" in p.stderr, "an unknown unit name is rejected")
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(work, "missing_cfg.json"),
             "--out", os.path.join(work, "x")])
    check(p.returncode == 2 and "cannot read config" in p.stderr, "a missing config is reported")


def t_scaling(work):
    import report
    with open(os.path.join(work, "small", "units.json")) as f:
        c = report.scaling_check(json.load(f))
    check(len(c) >= 1, f"{len(c)} hierarchical/flat pair(s)")
    for x in c:
        print(f"  {x['design']}: hier {x['hier_area_um2']:.1f} flat {x['flat_area_um2']:.1f} "
              f"error {100 * x['area_error']:+.2f} %")
        check(abs(x["area_error"]) < 0.10, f"{x['design']}: hierarchical area within 10% of flat")


def t_full(work):
    p = run(["bash", os.path.join(SYNTH, "run_synth.sh"), work])
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "run_synth.sh exits 0")
    check("Total" in p.stdout and "Fmax" in p.stdout, "the table and Fmax are printed")
    check(os.path.exists(os.path.join(work, "synth", "synth_report.json")), "JSON report written")


LIB_OK = r"""library (test_lib) {
  capacitive_load_unit (1, "ff") ;
  nom_voltage : 1.2 ;
  /* a comment { with a brace */
  cell ("BUFQ") {
    pin ("A") { direction : "input" ; capacitance : 1.5 ; }
    pin ("Y") { direction : "output" ; function : "(A)" ;
      timing () { related_pin : "A" ; cell_rise ("t") { values ("0.1, \
        0.2") ; } } }
    area : 2.5 ;
  }
  cell (FILL1) { area : 0.5 ; }
  cell (TIEHL) { area : 1 ; pin (H) { direction : output ; function : "1" ; }
                 pin (L) { direction : output ; function : "0" ; } }
  cell (DFRN) {
    area : 6 ;
    ff (IQ, IQN) { next_state : "D" ; clocked_on : "CK" ; clear : "!RN" ; }
    pin (D) { direction : input ; } pin (CK) { direction : input ; clock : true ; }
    pin (RN) { direction : input ; } pin (Q) { direction : output ; function : "IQ" ; }
  }
  cell (DF) {
    area : 5 ;
    ff (IQ, IQN) { next_state : "D" ; clocked_on : "CK" ; }
    pin (D) { direction : input ; } pin (CK) { direction : input ; } pin (Q) { direction : output ; function : "IQ" ; }
  }
}
"""


def t_liberty_reader(work):
    import liberty
    import lib_models
    s = liberty.summarize("ok.lib", LIB_OK)
    check(set(s["cells"]) == {"BUFQ", "FILL1", "TIEHL", "DFRN", "DF"}, f"cells {sorted(s['cells'])}")
    check(s["cells"]["BUFQ"]["area"] == 2.5, "area after a nested pin/timing group is read")
    check(s["cap_unit_pf"] == 1e-3 and s["nom_voltage"] == 1.2, "units and supply")
    check(s["cells"]["FILL1"]["pins"] == {}, "a cell without pins or function is kept")
    picks = liberty.find_cells(s)
    check(picks == {"buffer": "BUFQ", "tie_high": "TIEHL", "tie_low": "TIEHL", "dff": "DF",
                    "dff_async_reset_low": "DFRN"}, f"cells picked by function: {picks}")
    try:
        liberty.find_cells(s, dont_use=["DFRN"])
        check(False, "a library without an async-reset flop is rejected")
    except liberty.LibertyError as e:
        check("asynchronous active-low reset" in str(e), f"the missing function is named: {e}")
    text = liberty.filtered_text(LIB_OK, s, ["DF"])
    check("cell (DF)" not in text and "cell (DFRN)" in text and liberty.summarize("f.lib", text),
          "a filtered library drops exactly the excluded cell and still parses")
    for bad, what in ((LIB_OK[: len(LIB_OK) // 2], "truncated"), (LIB_OK + "}", "extra brace"),
                      ("cell (X) { area : 1 ; }", "no library group"), ("library (x) { a : ; }", "empty value")):
        try:
            liberty.summarize("bad.lib", bad)
            check(False, f"{what} liberty is rejected")
        except liberty.LibertyError as e:
            check("bad.lib" in str(e), f"{what} liberty is rejected: {e}")
    check(lib_models.to_verilog("!(A B) + C'^D", {"A", "B", "C", "D"}) == "(~((A & B)) | (~C ^ D))",
          "liberty function syntax (juxtaposition, postfix ', +) translated to Verilog")
    bad = os.path.join(work, "no_reset_flop.lib")
    with open(bad, "w") as f:
        f.write(liberty.filtered_text(LIB_OK, s, ["DFRN"]))
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", "selftest.json"),
             "--out", os.path.join(work, "no_reset"), "--liberty", bad, "--node-nm", "45"])
    check(p.returncode == 2 and "asynchronous active-low reset" in p.stderr,
          f"the flow stops on a library lacking a reset flop, naming the function ({p.stderr.strip()})")
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", "selftest.json"),
             "--out", os.path.join(work, "no_reset"), "--liberty", os.path.join(SYNTH, "flow.py")])
    check(p.returncode == 2 and "error" in p.stderr, f"a file that is no liberty is rejected ({p.stderr.strip()})")


def shared_liberty(name, folder=False):
    """A file (or folder) of the shared liberty folder beside the source tree (CI: ../shared), or None."""
    exists = os.path.isdir if folder else os.path.isfile
    for base in (os.environ.get("SPECVLA_SHARED_DIR"), os.path.join(ROOT, "..", "shared"),
                 os.path.join(ROOT, "..", "..", "shared")):
        if base and exists(os.path.join(base, "liberty", name)):
            return os.path.abspath(os.path.join(base, "liberty", name))
    return None


def leakage_in_library_units(lib, prefix):
    """OpenSTA's leakage per instance == the liberty's cell_leakage_power in its leakage_power_unit
    (the flow reads no leakage itself; this shows the small sky130 figure is the library's own)."""
    import liberty
    import power_sim
    summ = liberty.summarize(lib, liberty.read_text(lib))
    unit = liberty.leakage_unit_w(summ)
    inst = power_sim.instance_outputs(prefix + ".v", summ)
    sta = power_sim.parse_instance_power(prefix + ".power_a.txt")
    want = sum(summ["cells"][c]["leakage"] or 0.0 for c, _ in inst.values()) * unit
    got = sum(v[2] for v in sta.values())
    print(f"  leakage of {len(inst)} instances: liberty cell_leakage_power {want * 1e9:.4f} nW "
          f"({want / len(inst) * 1e12:.2f} pW per cell), OpenSTA {got * 1e9:.4f} nW")
    check(want > 0 and abs(got - want) <= 1e-6 * want,
          "OpenSTA's leakage is the liberty's cell_leakage_power (no unit error in the flow)")


def flow_on_library(work, config, lib, extra, what):
    """flow.py on synth/config/<config> with --liberty lib into <work>/out: (process, units.json or None)."""
    out = os.path.join(work, "out")
    p = run([PY, os.path.join(SYNTH, "flow.py"), "--config", os.path.join(SYNTH, "config", config),
             "--out", out, "--liberty", lib] + extra)
    print(p.stdout + p.stderr)
    check(p.returncode == 0, f"flow on {what} exits 0")
    if p.returncode != 0:
        return p, None
    with open(os.path.join(out, "units.json")) as f:
        return p, json.load(f)


def real_library_flow(work, lib, name_prefix, own_models=None):
    """own_models: the library's own Verilog cell models beside its liberty, which the flow and
    synth/gls.py must find by themselves (no --cell-models); None: models generated from the liberty."""
    out = os.path.join(work, "out")
    _, data = flow_on_library(work, "reallib_quick.json", lib, [], "the real library")
    if data is None:
        return
    check(data["library"]["name"].startswith(name_prefix), f"library {data['library']['name']}")
    u = {x["name"]: x for x in data["units"]}
    for name, x in u.items():
        foreign = [c for c in x["cells_by_type"] if c not in data["library"]["cells"].values()
                   and c.startswith("$")]
        check(not foreign, f"{name}: only library cells ({len(x['cells_by_type'])} types), no Yosys internal cells")
        check(x["sta"]["hold_slack_ns"] is not None, f"{name}: hold slack {x['sta']['hold_slack_ns']} ns reported")
    pe, acc = u["pe_unit_g2"], u["pe_unit_g2_acc"]
    check(pe["sta"]["sram_input_delay_ns"] == data["library"]["sram_access_ns"] > 0,
          f"w_data_i arrives after the SRAM access time {pe['sta']['sram_input_delay_ns']} ns")
    check(acc["area_um2"] < pe["area_um2"], f"the accumulator-only PE ({acc['area_um2']:.0f} um2) is smaller than "
          f"the PE with its result FIFO ({pe['area_um2']:.0f} um2)")
    for name in ("pe_unit_g2", "pe_unit_g2_acc"):
        sim = u[name].get("power_sim")
        check(sim is not None and sim["instances_without_activity"] == 0 and sim["sram_reads"] > 0,
              f"{name}: power from a simulated stream, every instance annotated, weight reads counted")
        if sim is not None:
            used = sim.get("cell_models", "")
            kind = "the library's own" if own_models else "generated"
            check(used == own_models if own_models else used.endswith("lib_models.v"),
                  f"{name}: simulated over {kind} cell models ({used})")
    el = pe.get("energy_labels", {}).get("labels", {})
    check(all(el.get(L, {}).get("beats", {}).get(L, 0) == el.get(L, {}).get("cycles", -1) - 1
              for L in ("low", "high", "marker")) and el.get("low", {}).get("sram_reads") == el["low"]["beats"]["low"]
          if el else False, "pe_unit_g2: label-pure streams (synth/energy.py), one beat per cycle, reads = payload beats")
    leakage_in_library_units(lib, os.path.join(out, "pe_unit_g2"))
    rep = run([PY, os.path.join(SYNTH, "report.py"), "--units", os.path.join(out, "units.json")])
    print(rep.stdout + rep.stderr)
    check(rep.returncode == 0 and f"Library: {data['library']['name']}" in rep.stdout
          and "Total, paper-eq. PE" in rep.stdout, "the table prints with the library's name")
    check("logic power simulated on pe_unit_g2: paper mix 35.8/59.3/4.9" in rep.stdout
          and "sensitivity, propagated" in rep.stdout and "reads per bank per cycle" in rep.stdout,
          "the power lines name their stream, the propagated figure is a sensitivity line, SRAM reads simulated")
    for unit in ("synth_tiny_counter", "pe_unit_g2", "pe_unit_g2_acc"):
        g = gls(work, "out", unit, ["--cycles", "400"], {"SPECVLA_SEEDS": "2"})
        check(g.returncode == 0 and "GLS PASS" in g.stdout, f"{unit}: {name_prefix} netlist equals RTL")
        if own_models:
            check(f"cell models {own_models}" in g.stdout, f"{unit}: simulated over the library's own models")


def t_sky130(work):
    gz = shared_liberty("sky130_fd_sc_hd__tt_025C_1v80.lib.gz")
    if gz is None:
        print(f"SKIPPED: sky130 liberty not found in {os.path.join(ROOT, '..', 'shared', 'liberty')} "
              "(set SPECVLA_SHARED_DIR to the folder holding liberty/)")
        return 77
    import gzip
    lib = os.path.join(work, "sky130_fd_sc_hd__tt_025C_1v80.lib")
    with gzip.open(gz, "rb") as f, open(lib, "wb") as g:
        shutil.copyfileobj(f, g)
    print(f"sky130 liberty {gz} -> {lib}")
    real_library_flow(work, lib, "sky130_fd_sc_hd")


def t_osu018(work):
    cache = os.environ.get("SPECVLA_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "specvla")
    d = os.path.join(cache, "osu018", "usr", "share", "qflow", "tech", "osu018")
    if not os.path.isfile(os.path.join(d, "osu018_stdcells.lib")):
        print(f"SKIPPED: osu018 cells not in {d} (run: bash scripts/setup.sh osu018)")
        return 77
    real_library_flow(work, os.path.join(d, "osu018_stdcells.lib"), "osu018",
                      os.path.join(d, "osu018_stdcells.v"))


def t_asap7(work):
    """A library in several files (ASAP7: AO, OA, SIMPLE, INVBUF, SEQ) given as one folder."""
    import liberty
    src = shared_liberty("asap7", folder=True)
    if src is None:
        print(f"SKIPPED: asap7/ not found in {os.path.join(ROOT, '..', 'shared', 'liberty')} "
              "(set SPECVLA_SHARED_DIR to the folder holding liberty/)")
        return 77
    lib = os.path.join(work, "asap7")   # the product never reads ../shared: a copy, as a user passes it
    shutil.rmtree(lib, ignore_errors=True)
    shutil.copytree(src, lib)
    p, data = flow_on_library(work, "asap7_quick.json", lib, ["--no-power-sim"], "the ASAP7 folder")
    if data is None:
        return
    files = data["liberty_files"]
    check(len(files) == 5 and all(f.endswith(".lib.gz") for f in files), f"the five liberty files are read ({files})")
    check(data["library"]["node_nm"] == 7 and data["library"]["vdd"] == 0.7, "ASAP7 is known as 7 nm, 0.7 V")
    check("7 inverted-state flops rewritten" in p.stdout, "the 7 flops that store their inverted input are rewritten")
    summ = liberty.summarize(data["liberty"])
    check(len(summ["cells"]) == sum(len(liberty.summarize(f)["cells"]) for f in files),
          f"the merged library holds every file's cells once ({len(summ['cells'])})")
    u = data["units"][0]
    cells = u["cells_by_type"]
    check(all(c.endswith("_ASAP7_75t_R") for c in cells), f"only ASAP7 cells ({len(cells)} types)")
    check("DFFASRHQNx1_ASAP7_75t_R" in cells, "the asynchronous-reset flops map onto DFFASRHQNx1 (the only one)")
    area = sum(n * summ["cells"][c]["area"] for c, n in cells.items())
    check(abs(area - u["area_um2"]) <= 1e-6 * area, f"area {u['area_um2']} um^2 = the liberty areas of its cells")
    check(u["sta"]["hold_slack_ns"] is not None and u["sta"]["fmax_mhz"] > 0,
          f"timed by OpenSTA: Fmax {u['sta']['fmax_mhz']} MHz, hold slack {u['sta']['hold_slack_ns']} ns")
    g = gls(work, "out", "synth_tiny_counter", ["--cycles", "400"], {"SPECVLA_SEEDS": "2"})
    check(g.returncode == 0 and "GLS PASS" in g.stdout and "merged.v" in g.stdout,
          "netlist == RTL over ASAP7's own Verilog models (merged.v)")
    # The six cells delta debugging left of the paper-size pe_unit that crashed OpenSTA 2.0
    # (docs/synth.md "Timing"), through the constant cleanup the flow runs before buffering.
    const_case(work, "sta_const_fa_asap7.v", data["liberty"], summ, "sta_const_fa_gl", 3)
    # In the flow: the PE's full adders with a constant input are replaced before STA, the
    # result equals its RTL over ASAP7's models, and OpenSTA times and powers it.
    import const_simplify
    cells7 = const_simplify.Cells(summ, liberty.find_cells(summ))
    pe = next(x for x in data["units"] if x["name"] == "pe_unit_g2")
    cs = pe.get("const_simplify", {})
    with open(os.path.join(work, "out", "pe_unit_g2.unbuffered.v")) as f:
        before = const_simplify.violations(f.read(), cells7)
    with open(os.path.join(work, "out", "pe_unit_g2.v")) as f:
        after = const_simplify.violations(f.read(), cells7)
    check(len(before) > 0 and after == [] and cs.get("cells_replaced", 0) > 0 and not cs.get("kept"),
          f"pe_unit_g2: {len(before)} cells with a constant input as Yosys wrote it, {len(after)} timed ({cs})")
    check(pe["sta"]["fmax_mhz"] > 0 and pe["power"]["total_w"] > 0,
          f"pe_unit_g2 timed and powered by OpenSTA: {pe['sta']['fmax_mhz']} MHz, {pe['power']['total_w']:.3e} W")
    area = sum(n * summ["cells"][c]["area"] for c, n in pe["cells_by_type"].items())
    check(abs(area - pe["area_um2"]) <= 1e-6 * area, f"pe_unit_g2 area {pe['area_um2']} um^2 = its cells' after the cleanup")
    g = gls(work, "out", "pe_unit_g2", ["--cycles", "200"], {"SPECVLA_SEEDS": "2"})
    check(g.returncode == 0 and "GLS PASS" in g.stdout, "pe_unit_g2 netlist (after the cleanup) == RTL over ASAP7's models")
    # Files of different libraries (other units) are not merged.
    a = os.path.join(work, "unit_a.lib")
    b = os.path.join(work, "unit_b.lib")
    base = 'library (x) {{ time_unit : "{}"; capacitive_load_unit (1, ff); nom_voltage : 0.7; ' \
           'cell ({}) {{ area : 1; pin (A) {{ direction : input; }} }} }}\n'
    with open(a, "w") as f:
        f.write(base.format("1ps", "c1"))
    with open(b, "w") as f:
        f.write(base.format("1ns", "c2"))
    try:
        liberty.merge([a, b])
        check(False, "files with different time units are refused")
    except liberty.LibertyError as e:
        check("time_unit" in str(e), f"files with different time units are refused: {e}")
    with open(b, "w") as f:
        f.write(base.format("1ps", "c2"))
    merged = liberty.parse_text(liberty.merge([a, b]))
    check([c.name for c in merged.sub("cell")] == ["c1", "c2"], "two files of one library merge into one")
    check(len(liberty.expand(f"{a}:{b}")) == 2 and len(liberty.expand(f"{a} {b}")) == 2,
          "a list takes ':' or blanks between files")


def t_range(work):
    """The 28 nm range of report.py --compare on hand-made reports."""
    def rep(name, node, area, power, default=False):
        row = {"module": "PE Array", "status": "ok", "paper": {"area_mm2": 1.58, "power_mw": 100.0},
               "area28_mm2": area, "power28_mw": power, "fmax28_mhz": 500.0, "area_lib_mm2": area,
               "power_lib_mw": power, "fmax_lib_mhz": 500.0}
        return {"library": {"name": name, "node_nm": node, "vdd": 1.0}, "liberty_is_default": default,
                "rows": [row], "total": {"area28_mm2": area, "power28_mw": power}}
    paths = []
    for r in (rep("specvla_generic45", 45, 9.0, 900.0, True), rep("sky130_fd_sc_hd", 130, 4.8, 300.0),
              rep("osu018_stdcells", 180, 8.4, 400.0), rep("asap7sc7p5t_AO", 7, 1.2, 120.0)):
        paths.append(os.path.join(work, r["library"]["name"] + ".json"))
        with open(paths[-1], "w") as f:
            json.dump(r, f)
    p = run([PY, os.path.join(SYNTH, "report.py"), "--compare"] + paths)
    print(p.stdout + p.stderr)
    rng = p.stdout[p.stdout.find("28 nm range"):]
    check(p.returncode == 0 and "sky130_fd_sc_hd 130 nm" in rng and "asap7sc7p5t_AO 7 nm" in rng,
          "the range is between sky130 (nearest above 28 nm) and ASAP7 (below)")
    line = next((x for x in rng.splitlines() if x.startswith("PE Array: area mm2")), "")
    check(line.split()[4:6] == ["1.200", "4.800"], f"area range low 1.200, high 4.800: {line!r}")
    check("specvla_generic45: smoke test only" in rng and "9.000" not in rng,
          "the shipped library is named a smoke test and its figures are not in the range")
    p = run([PY, os.path.join(SYNTH, "report.py"), "--compare"] + paths[:3])
    check("28 nm range: needs a real library above and one below 28 nm" in p.stdout,
          "without a library below 28 nm no range is printed, and the message says why")
    # "logic_sum": the PE array row is its glue (pe_unit a black box) + N x pe_unit, mapped once.
    import report
    sta = {"fmax_mhz": 400.0, "critical_path_ns": 2.5, "hold_slack_ns": 0.1, "startpoint": "a", "endpoint": "b",
           "cells_on_path": 3}
    units_ = {"glue": {"name": "glue", "status": "ok", "area_um2": 100.0, "cells": 10, "flatten": False,
                       "components": {"add": {"40": 2}}},
              "leaf": {"name": "leaf", "status": "ok", "area_um2": 50.0, "cells": 5, "sta": sta,
                       "power": {"total_w": 1e-3}, "components": {"mul": {"16": 4}}}}
    row = {"module": "M", "paper": {"area_mm2": 1.0, "power_mw": 1.0}, "logic_sum": True,
           "logic": [{"unit": "glue", "count": "1"}, {"unit": "leaf", "count": "LANES"}],
           "leaf": {"unit": "leaf", "count": "LANES"}, "srams": []}
    params = {"LANES": 8}
    sf = {"area": 0.5, "energy": 0.25, "delay": 0.5}
    r = report.build_row(row, units_, params, sf, sf, None, 5e8, 1.0)
    check(r["status"] == "ok" and abs(r["logic_area_lib_mm2"] - (100.0 + 8 * 50.0) * 1e-6) < 1e-15,
          f"summed logic: glue + 8 x leaf = 500 um^2 ({r.get('logic_area_lib_mm2')})")
    check(r["cells"] == 50 and "32 multipliers (16-bit)" in r["components_netlist"]
          and "2 adders (40-bit)" in r["components_netlist"], f"cells and components summed: {r['components_netlist']}")
    check(abs(r["logic_power_lib_mw"] - 1.0 * 500.0 / 50.0) < 1e-9, "power: the leaf's density over the summed area")
    del units_["glue"]
    check(report.build_row(row, units_, params, sf, sf, None, 5e8, 1.0)["status"] == "not synthesized",
          "a missing part leaves the row not synthesized")
    # Design points: replications x instance counts, the reduction scaled by the columns, CACTI buffers.
    def u(name, top, area, power=None, params=None, mods=None):
        x = {"name": name, "top": top, "status": "ok", "area_um2": area, "cells": 1, "params": params or {},
             "module_area_um2": mods or {}}
        if power is not None:
            x["power"] = {"total_w": power, "method": "simulated"}
        return x
    units_ = {"pe_unit": u("pe_unit", "pe_unit", 10.0, 1e-3), "pe_array": u("pe_array", "pe_array", 300.0),
              "preproc_lane": u("preproc_lane", "preproc_lane", 40.0, 2e-3),
              "state_predictor": u("state_predictor", "state_predictor", 5.0, 1e-4),
              "top_glue": u("top_glue", "specvla_top", 100.0)}
    dse = {"d": u("d", "pe_array", 0.0, params={"Lines": 4, "PePerLine": 2}, mods={"pe_line": 3.0, "pe_array": 20.0})}
    buf = {"banks": 6, "rows": 22, "width_bits": 512, "area28_mm2": 2.0, "power28_mw": 30.0,
           "reads_per_bank_cycle": 0.5, "reads_per_frame": 1.0, "writes_per_frame": 1.0}
    cac = {"path": "c.json", "access": {"workload": "w", "dram": "d", "frame_seconds": 0.1,
                                        "hw": {"lanes": 4, "pe_per_line": 6}},
           "buffers": {"weight_buffer": buf, "block_buffer": dict(buf, banks=4, area28_mm2=1.0, power28_mw=3.0)}}
    params = {"PE_LINES": 2, "PE_PER_LINE": 3, "PE_G": 32}
    pts = report.design_points(units_, dse, params, sf, dict(cac, access=dict(cac["access"], hw={})), cac)
    d0, d1 = pts
    parts = {x["name"]: x for x in d1["components"]}
    check(d0["lanes"] == 2 and d1["lanes"] == 4 and d1["pe_per_line"] == 6 and d1["multipliers"] == 4 * 6 * 32,
          "the defaults and the design point (lanes, PEs per line, multipliers)")
    check(abs(parts["PE units"]["area28_mm2"] - 24 * 10.0 * 0.5e-6) < 1e-15
          and abs(parts["PE units"]["power28_mw"] - 24 * 1.0 * 0.25) < 1e-12, "PE units: pe_unit x 24 instances")
    glue = (4 * 3.0 + 20.0 * 6 / 2) * 0.5e-6
    check(abs(parts["PE line/array glue"]["area28_mm2"] - glue) < 1e-15,
          f"glue = 4 lines x pe_line + reduction x 6/2 columns ({parts['PE line/array glue']['area28_mm2']})")
    check(abs(parts["Preprocessing lanes"]["area28_mm2"] - 4 * 40.0 * 0.5e-6) < 1e-15, "preproc_lane x 4 lanes")
    check(parts["weight_buffer"]["area28_mm2"] == 2.0 and parts["block_buffer"]["power28_mw"] == 3.0,
          "buffers from CACTI as given")
    check("lower bound" in parts["Top glue"]["method"] and not d1["total"]["incomplete"],
          "the top glue at the design point is named a lower bound; the total is complete")
    tot = sum(x["area28_mm2"] for x in d1["components"])
    check(abs(d1["total"]["area28_mm2"] - tot) < 1e-12, "the total is the sum of the parts")
    d0p = {x["name"]: x for x in d0["components"]}
    check(abs(d0p["PE line/array glue"]["area28_mm2"] - 300.0 * 0.5e-6) < 1e-15,
          "at the defaults the glue is the pe_array unit itself")
    pts2 = report.design_points({k: v for k, v in units_.items() if k != "top_glue"}, None, params, sf, cac, cac)
    check(pts2[1]["total"]["incomplete"], "a missing part (top_glue, and the design point's reduction) is named")
    ra = {"library": {"name": "A", "node_nm": 130}, "design_points": pts}
    sf2 = dict(sf, area=0.25)
    rb = {"library": {"name": "B", "node_nm": 7},
          "design_points": report.design_points(units_, dse, params, sf2, dict(cac, access=dict(cac["access"], hw={})),
                                                cac)}
    rr = report.point_ranges(ra, rb)[1]["total"]["area28_mm2"]
    check(rr["low"] == rr["from_B"] and rr["high"] == rr["from_A"] and rr["low"] < rr["high"],
          f"design-point range: low/high of the two libraries ({rr})")


def cacti_bin():
    b = os.environ.get("SPECVLA_CACTI", "")
    if not (b and os.access(b, os.X_OK)):
        print(f"SPECVLA_CACTI={b!r} is not an executable (the fixture synth_cacti_build builds it)")
        return None
    return b


def t_cacti(work):
    """CACTI reproduces the golden output of its sample configuration; synth/cacti.py's rules."""
    import cacti
    binary = cacti_bin()
    check(binary is not None, "the CACTI binary exists")
    if binary is None:
        return
    # The design point: specvla_buffer_access --dse counts at the RTL-timed sweep's answer.
    acc = os.path.join(os.path.dirname(binary), "specvla_buffer_access")
    p = run([acc, "openvla7b", "--dir", os.path.join(ROOT, "workloads"), "--dse"])
    d = json.loads(p.stdout) if p.returncode == 0 else {}
    a, hw = d.get("dse_answer", {}), d.get("hw", {})
    check(a and a["lanes"] * a["pe_per_line"] * 32 == a["multipliers"] and a["rtl_ms"] <= a["target_ms"]
          and a["bound_ms"] <= a["rtl_ms"] and all(hw[k] == a[k] for k in ("lanes", "pe_per_line", "channels")),
          f"--dse: the sweep's smallest design meeting the paper's call, counted at its hardware ({a})")
    p = run([acc, "openvla7b", "--dir", os.path.join(ROOT, "workloads"), "--dse", "--target-ms", "nan"])
    check(p.returncode == 2 and "--target-ms" in p.stderr, f"--dse --target-ms nan exits 2: {p.stderr.strip()}")
    # 1. The sample cache.cfg (90 nm, 128 KB 2-way cache), run as CACTI expects (tech_params/ in the
    # working directory). Golden: `cd W && ln -s third_party/cacti/tech_params && cp
    # third_party/cacti/cache.cfg . && cacti -infile cache.cfg > synth/tests/cacti_cache_cfg.golden`
    # (the build's CACTI at 1ffd8df, identical to a g++ -O0 build of the same sources).
    g = os.path.join(work, "cacti_golden")
    shutil.rmtree(g, ignore_errors=True)
    os.makedirs(g)
    os.symlink(os.path.join(cacti.CACTI_DIR, "tech_params"), os.path.join(g, "tech_params"))
    shutil.copy(cacti.SAMPLE_CFG, g)
    p = run([binary, "-infile", "cache.cfg"], cwd=g)
    with open(os.path.join(SYNTH, "tests", "cacti_cache_cfg.golden")) as f:
        golden = f.read()
    got = p.stdout + p.stderr
    first = next((i for i, (a, b) in enumerate(zip(got.splitlines(), golden.splitlines())) if a != b), None)
    if first is not None:
        print(f"  first differing line {first + 1}: got {got.splitlines()[first]!r}, "
              f"golden {golden.splitlines()[first]!r}")
    check(p.returncode == 0 and got == golden,
          f"CACTI on its sample cache.cfg prints exactly the golden output ({len(golden.splitlines())} lines)")
    r = cacti.parse_output(golden)
    check(r is not None and (r["access_ns"], r["read_nj"], r["write_nj"], r["leak_mw"], r["height_mm"],
                             r["width_mm"]) == (1.47098, 0.303592, 0.615022, 59.1454, 1.57965, 1.42405),
          "the parser reads the sample's access time, energies, leakage and size as printed")
    check(cacti.parse_output(golden.replace("Access time", "Access tim")) is None,
          "an output without an access time is no result")
    # 2. The input: the sample with exactly the documented lines replaced.
    cfg = cacti.cfg_text(2048, 64, 512, 32, cacti.PORTS["1r1w"])
    with open(cacti.SAMPLE_CFG) as f:
        sample = f.read().split("\n")
    diff = [(a, b) for a, b in zip(sample, cfg.split("\n")) if a != b]
    # (block 64 B, bus 512 bits, 1 bank and the itrs-hp cells are the sample's own values)
    check(len(cfg.split("\n")) == len(sample) and len(diff) == 10,
          f"cfg_text changes 10 lines of the sample for a 2 KB 1r1w RAM at 32 nm (changed: {len(diff)})")
    check("-technology (u) 0.032" in cfg and '-cache type "ram"' in cfg and "-exclusive write port 1" in cfg,
          "node, RAM type and the write port are set")
    # 3. Geometric interpolation: a quantity proportional to the node gives 28 at 28 nm.
    i28 = cacti.interp28({"a": 32.0, "cacti_rows": 32}, {"a": 22.0, "cacti_rows": 32})
    check(abs(i28["a"] - 28.0) < 1e-12, f"interp28 of y = node is 28 ({i28['a']:.15g})")
    # 4. CACTI finds no organisation for 22 rows x 512 bits: the bank is run with 32 rows.
    runs = os.path.join(work, "cacti_runs")
    b22 = cacti.bank_at(binary, runs, 22, 512, "1r1w", 32)
    b32 = cacti.bank_at(binary, runs, 32, 512, "1r1w", 32)
    check(b22["cacti_rows"] == 32 and b22["area_mm2"] == b32["area_mm2"] and b22["read_nj"] == b32["read_nj"],
          "22 x 512 bits is charged the 32-row macro")
    b64 = cacti.bank_at(binary, runs, 64, 512, "1r1w", 32)
    check(b64["cacti_rows"] == 64 and b64["area_mm2"] > b32["area_mm2"], "64 rows run as 64 and are larger")
    # 5. The driver on a hand-made access file: energy = reads x E_read + writes x E_write per bank access.
    acc = {"workload": "hand", "mix": "m", "dram": "d", "freq_hz": 5e8, "cycles_per_frame": 1e6,
           "frame_seconds": 2e-3, "hw": {"lanes": 1, "pe_per_line": 1, "wb_depth": 32, "bb_depth": 1,
                                         "yf_depth": 1, "port_words": 1},
           "buffers": [{"name": "b", "banks": 4, "rows": 32, "width_bits": 512, "ports": "1r1w",
                        "reads_per_frame": 1000.0, "writes_per_frame": 10.0}]}
    af = os.path.join(work, "cacti_access.json")
    with open(af, "w") as f:
        json.dump(acc, f)
    out = os.path.join(work, "cacti_out.json")
    p = run([PY, os.path.join(SYNTH, "cacti.py"), "--cacti", binary, "--access-json", af, "--out", runs,
             "--json", out])
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "cacti.py exits 0 on a hand-made access file")
    if p.returncode == 0:
        with open(out) as f:
            row = json.load(f)["buffers"][0]
        f28 = row["interp28"]
        want = (1000 * f28["read_pj"] + 10 * f28["write_pj"]) * 1e-9
        check(abs(row["dyn_mj_per_frame"] - want) <= 1e-12 * want, "dynamic energy per frame = reads x E_rd + "
              "writes x E_wr")
        check(abs(row["area28_mm2"] - 4 * f28["area_mm2_per_bank"]) < 1e-15, "area = banks x one bank's")
        n32, n22 = row["nodes"]["32"]["read_pj"], row["nodes"]["22"]["read_pj"]
        check(min(n22, n32) < f28["read_pj"] < max(n22, n32), "28 nm lies between the 22 and 32 nm runs")
    bad = dict(acc)
    del bad["frame_seconds"]
    with open(af, "w") as f:
        json.dump(bad, f)
    p = run([PY, os.path.join(SYNTH, "cacti.py"), "--cacti", binary, "--access-json", af, "--out", runs])
    check(p.returncode == 2 and "frame_seconds" in p.stderr, f"a missing field exits 2 naming it: {p.stderr.strip()}")
    p = run([PY, os.path.join(SYNTH, "cacti.py"), "--cacti", os.path.join(work, "no_cacti"), "--access-json", af,
             "--out", runs])
    check(p.returncode == 2 and "not found" in p.stderr, "a missing CACTI binary exits 2")


def t_energy(work):
    """synth/energy.py: the arithmetic on a small known input, the policy reader, bad inputs."""
    import energy
    lab = {"weights": "hand", "weight_stats": {"sd": 1.0, "max_abs": 3, "bit_toggle_prob": 0.25},
           "idle_w": 1e-3, "leakage_w": 1e-4, "period_ns": 2.0, "g": 2, "pes_synth": 4,
           "labels": {"low": {"total_w": 3e-3, "cycles": 100, "beats": {"low": 90, "high": 0, "marker": 0}},
                      "high": {"total_w": 2.5e-3, "cycles": 100, "beats": {"low": 0, "high": 100, "marker": 0}},
                      "marker": {"total_w": 1.5e-3, "cycles": 50, "beats": {"low": 0, "high": 0, "marker": 50}}}}
    units_j = {"library": {"name": "hand", "node_nm": 28, "vdd": 0.9}, "period_ns": 2.0, "liberty_is_default": False,
               "units": [{"name": "pe_x", "status": "ok", "area_um2": 100.0, "params": {"G": 2},
                          "energy_labels": lab},
                         {"name": "pe_array", "status": "ok", "area_um2": 200.0}]}   # glue: 200 / (4 x 100)
    access = {"workload": "hand", "mix": "m", "dram": "hbm2e", "freq_hz": 5e8, "cycles_per_frame": 1000.0,
              "frame_seconds": 2e-6, "hw": {"lanes": 1},
              "pe": {"pes": 2, "g": 2, "pe_beats_low": 900.0, "pe_beats_high": 200.0, "pe_beats_marker": 100.0,
                     "useful_macs_4bit": 1e4, "comp_cycles": 800.0},
              "dram_traffic": {"read_bytes": 1000.0, "write_bytes": 24.0, "feat_read_bytes": 0.0}, "buffers": []}
    cacti_j = {"access": access, "buffers": [
        {"name": "weight_buffer", "banks": 2, "rows": 22, "width_bits": 512, "bits": 22528, "area28_mm2": 0.01,
         "power28_mw": 1.0, "reads_per_bank_cycle": 0.55, "reads_per_frame": 1100.0, "writes_per_frame": 10.0,
         "interp28": {"read_pj": 10.0, "write_pj": 12.0, "leak_mw_per_bank": 0.5, "efficiency_pct": 10.0,
                      "um2_per_bit": 1.0}}]}
    report_j = {"scale_factors": {"energy": 0.5}, "rows": []}

    def write(name, obj):
        path = os.path.join(work, name)
        with open(path, "w") as f:
            json.dump(obj, f)
        return path
    uf, cf, rf = write("e_units.json", units_j), write("e_cacti.json", cacti_j), write("e_report.json", report_j)
    out = os.path.join(work, "e_out.json")
    p = run([PY, os.path.join(SYNTH, "energy.py"), "--units", uf, "--cacti", cf, "--report", rf, "--json", out])
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "energy.py exits 0 on hand-made inputs")
    if p.returncode == 0:
        with open(out) as f:
            en = json.load(f)
        e = en["pe_pj"]
        # pJ: idle 1e-3 W x 2 ns x 0.5 = 1.0; leakage 0.1; gated 0.1 + 0.05 x 0.9 = 0.145;
        # low (300 - 10 x 1.0) / 90, high 250 / 100, marker 75 / 50
        want = {"idle_pj": 1.0, "leak_pj": 0.1, "gated_idle_pj": 0.145, "low_pj": 290 / 90, "high_pj": 2.5,
                "marker_pj": 1.5}
        check(all(abs(e[k] - v) < 1e-9 for k, v in want.items()), f"energies per PE cycle {e} == {want}")
        beats = 900 * 290 / 90 + 200 * 2.5 + 100 * 1.5     # 3550 pJ
        pe = {"ungated": beats + 800 * 1.0, "gated_phase": beats + 400 * 1.0 + 2 * 200 * 0.145,
              "gated_beat": beats + 800 * 0.145}
        buf = 1100 * 10 + 10 * 12 + 2 * 0.5e-3 * 2e-6 * 1e12   # 11120 + 2000 pJ
        dram = 1024 * 8 * 3.9
        for k, v in pe.items():
            got = en["components_j"]
            check(abs(got["pe_array"][k] * 1e12 - v) < 1e-6, f"PE array {k}: {got['pe_array'][k] * 1e12:.3f} pJ "
                  f"== {v:.3f}")
            check(abs(got["weight_buffer"][k] * 1e12 - buf) < 1e-6 and abs(got["dram"][k] * 1e12 - dram) < 1e-6,
                  f"{k}: weight buffer {buf} pJ, DRAM {dram:.1f} pJ")
            check(abs(got["pe_glue"][k] - 0.5 * got["pe_array"][k]) < 1e-18, f"{k}: glue = 0.5 x the PEs' energy "
                  "(its area over the PEs' area)")
            tot = 1.5 * v + buf + dram
            check(abs(en["total_j"][k] * 1e12 - tot) < 1e-6 and abs(en["power_mw"][k] - tot * 1e-12 / 2e-6 * 1e3)
                  < 1e-9, f"{k}: total {tot:.1f} pJ per frame, {tot * 1e-12 / 2e-6 * 1e3:.4f} mW at 2 us per frame")
        check(abs(en["pj_per_mac"]["ungated"]["pe_logic_pj"] - pe["ungated"] / 1e4) < 1e-12, "pJ per MAC pass")
        check(abs(en["comp_cycles"] - 800) < 1e-12 and en["glue_ratio"] == {"pe_glue": 0.5}, "COMP cycles, glue ratio")
        check(abs(en["paper_pj_per_mac"] - 495.06e-3 / (8192 * 500e6) * 1e12) < 1e-12, "the paper's pJ/MAC")
        with open(rf) as f:
            check("energy" in json.load(f), "synth_report.json gets the 'energy' key")
        p = run([PY, os.path.join(SYNTH, "energy.py"), "--units", uf, "--cacti", cf, "--report", rf, "--key",
                 "energy_dse", "--no-gap"])
        with open(rf) as f:
            rep = json.load(f)
        check(p.returncode == 0 and "energy_dse" in rep and "gap" not in rep["energy_dse"] and "gap" in rep["energy"]
              and "The gap" not in p.stdout, "--key energy_dse --no-gap: its own key, no gap table")
    # The trained layer (sw/data/policy.bin): 256 x 16 s16 weights with the largest fraction that fits.
    w, info = energy.policy_weights(os.path.join(ROOT, "sw", "data", "policy.bin"), "libero_spatial", "t1")
    check(len(w) == 256 * 16 == info["k"] * info["m"] and 16384 <= max(abs(x) for x in w) <= 32767,
          f"policy t1: {len(w)} weights, max |w| {max(abs(x) for x in w)}")
    bad_pol = os.path.join(work, "bad_policy.bin")
    with open(os.path.join(ROOT, "sw", "data", "policy.bin"), "rb") as f:
        data = bytearray(f.read())
    data[-1] ^= 1
    with open(bad_pol, "wb") as f:
        f.write(data)
    try:
        energy.policy_weights(bad_pol, "libero_spatial", "t1")
        check(False, "a corrupted policy file is refused")
    except energy.EnergyError as ex:
        check("hash" in str(ex), f"a corrupted policy file is refused: {ex}")
    # Bad inputs exit 2 with a message.
    p = run([PY, os.path.join(SYNTH, "energy.py"), "--units", os.path.join(work, "none.json"), "--cacti", cf])
    check(p.returncode == 2 and "none.json" in p.stderr, f"a missing file exits 2: {p.stderr.strip()}")
    nan = json.loads(json.dumps(cacti_j))
    nan["access"]["pe"]["pe_beats_low"] = float("nan")
    p = run([PY, os.path.join(SYNTH, "energy.py"), "--units", uf, "--cacti", write("e_nan.json", nan), "--report", rf])
    check(p.returncode == 2 and "pe_beats_low" in p.stderr and "finite" in p.stderr,
          f"a NaN count exits 2: {p.stderr.strip()}")
    dr = json.loads(json.dumps(cacti_j))
    dr["access"]["dram"] = "ideal"
    p = run([PY, os.path.join(SYNTH, "energy.py"), "--units", uf, "--cacti", write("e_dram.json", dr), "--report", rf])
    check(p.returncode == 2 and "ideal" in p.stderr, f"an unknown DRAM preset exits 2: {p.stderr.strip()}")
    many = json.loads(json.dumps(cacti_j))
    many["access"]["pe"]["pe_beats_low"] = 1e6
    p = run([PY, os.path.join(SYNTH, "energy.py"), "--units", uf, "--cacti", write("e_many.json", many), "--report", rf])
    check(p.returncode == 2 and "PE cycles" in p.stderr, f"more beats than PE cycles exits 2: {p.stderr.strip()}")


CHECKS = {"run_flow": t_run_flow, "hand_count": t_hand_count, "gls_tiny": t_gls_tiny, "gls_real": t_gls_real,
          "gls_real_long": t_gls_real_long,
          "liberty_sync": t_liberty_sync, "models": t_models, "report": t_report, "scaling": t_scaling,
          "full": t_full, "liberty_reader": t_liberty_reader, "sky130": t_sky130, "osu018": t_osu018,
          "power_sim": t_power_sim, "const_simplify": t_const_simplify, "reuse": t_reuse, "cacti": t_cacti, "asap7": t_asap7, "range": t_range,
          "energy": t_energy}


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in CHECKS:
        print(f"usage: {sys.argv[0]} <{'|'.join(CHECKS)}> <work_dir>", file=sys.stderr)
        return 2
    work = os.path.abspath(sys.argv[2])
    os.makedirs(work, exist_ok=True)
    if shutil.which("yosys") is None or shutil.which("sta") is None or shutil.which("iverilog") is None:
        print("yosys, sta and iverilog are required (scripts/setup.sh)", file=sys.stderr)
        return 2
    print(f"synth check {sys.argv[1]} in {work}")
    if CHECKS[sys.argv[1]](work) == 77:
        return 77
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
