#!/usr/bin/python3
"""The demo's report: one HTML page a person can read, with PNG plots beside it.

Usage: /usr/bin/python3 scripts/report.py RESULTS_DIR [--preproc FILE] [--synth FILE] [--out FILE]

Reads (schema: docs/sw.md "Demo report"; unknown fields are ignored):
  RESULTS_DIR/results.json     specvla_eval --out (required)
  RESULTS_DIR/timeline.csv     specvla_eval --out (optional: absent after a --sweep-only run)
  --preproc FILE               preproc_demo --json (default RESULTS_DIR/preproc_demo.json; optional)
  --synth FILE                 build/synth/synth_report.json from `make synth` (optional)
  --parallel DIR               specvla_eval --regime parallel --out DIR (default RESULTS_DIR/parallel; optional):
                               the parallel-regime section and its control-period floor
  --breakeven DIR              specvla_eval --sweep svla_ms --out DIR (default RESULTS_DIR/breakeven; optional):
                               the "What it takes" section and svla_sweep.png
  --breakeven-parallel DIR     the same sweep in the parallel regime (default RESULTS_DIR/breakeven_parallel; optional)
RESULTS_DIR is the paper comparison: its regime (config.regime) is named in every heading.
Writes RESULTS_DIR/report.html (default) and timeline.png, ablation.png,
blocks.png next to it (drawn by scripts/plot_eval.py). Nothing is fetched from
the network: no scripts, fonts or style sheets outside the page.
Exit 2 with a message naming the file when results.json is missing or malformed.
"""
import argparse
import html
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_eval  # noqa: E402


class ReportError(Exception):
    pass


def esc(x):
    return html.escape(str(x))


def num(x, f="%.2f"):
    if x is None:
        return "-"
    try:
        return f % float(x)
    except (TypeError, ValueError):
        return esc(x)


def load_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise ReportError("cannot read %s (%s): %s" % (what, path, e.strerror)) from e
    except ValueError as e:
        raise ReportError("%s (%s) is not valid JSON: %s" % (what, path, e)) from e


def table(head, rows, cls=""):
    h = "".join("<th>%s</th>" % esc(x) for x in head)
    b = "".join("<tr>%s</tr>" % "".join("<td>%s</td>" % c for c in r) for r in rows)
    return '<table class="%s"><tr>%s</tr>%s</table>' % (cls, h, b)


def by_mode(suite):
    return {x.get("mode"): x for x in suite.get("summaries", [])}


def settings_line(res):
    c = res.get("config", {})
    keys = [("regime", "regime"), ("suites", "suites"), ("episodes", "episodes per configuration"), ("seed", "first seed"), ("L", "L"),
            ("ts", "T_s"), ("td", "T_d"), ("tz", "T_z"), ("th", "T_h"), ("device", "GPU"), ("hw_model", "HW timing"),
            ("noise", "noise")]
    parts = []
    for k, name in keys:
        if k in c:
            v = ", ".join(map(str, c[k])) if isinstance(c[k], list) else c[k]
            parts.append("%s: %s" % (name, esc(v)))
    return "; ".join(parts)


def section_timeline(res, out_dir):
    rows = plot_eval.read_timeline(out_dir)
    if not rows:
        return ("<p>No timeline: timeline.csv is missing or empty (it holds the first v5 episode of a table run: "
                "specvla_eval --out DIR with v5 among --modes, without --sweep).</p>")
    suite = (res.get("suites") or [{}])[0].get("suite", "?")
    png = plot_eval.plot_timeline(out_dir, "Timeline of the first v5 episode of %s" % suite)
    acc, rej, rb = plot_eval.timeline_events(rows)
    end = max(r["t1"] for r in rows)
    acts = sum(1 for r in rows if r["lane"] == "robot" and r["what"].startswith("act"))
    vla = sum(1 for r in rows if r["lane"] == "VLA")
    return ('<img src="%s" alt="timeline">'
            "<p>%s, %.2f s modeled: %d robot actions, %d rollbacks, %d VLA runs (terminated ones hatched), "
            "%d verifications: %d accepted, %d rejected. The state predictor runs before every action and the "
            "sVLA before every verification, each in microseconds on the HW module (ticks).</p>"
            % (os.path.basename(png), esc(suite), end, acts, len(rb), vla, len(acc) + len(rej), len(acc), len(rej)))


def section_ablation(res, out_dir):
    png = plot_eval.plot_ablation(res, out_dir)
    if not png:
        return "<p>No summaries in results.json.</p>"
    a = res.get("paper", {}).get("ablation", {})
    head = ["suite", "mode", "ms / action", "speedup vs v1", "success %", "effective L", "rollback %", "reject %"]
    rows = []
    for s in res.get("suites", []):
        for x in s.get("summaries", []):
            rows.append([esc(s.get("suite", "?")), esc(plot_eval.MODE_LABELS.get(x.get("mode"), x.get("mode"))
                                                       .replace("\n", " ")),
                         num(x.get("per_action_ms"), "%.1f"), num(x.get("speedup_vs_v1")),
                         num(x.get("success_rate_pct"), "%.0f"), num(x.get("eff_action_len")),
                         num(x.get("rollback_pct"), "%.1f"), num(x.get("reject_pct"), "%.1f")])
    claims = ", ".join("%s %s" % (esc(k), esc(v)) for k, v in a.items())
    return ('<img src="%s" alt="ablation">%s<p class="ref">Paper\'s ablation claims (references, not targets): '
            "%s.</p>" % (os.path.basename(png), table(head, rows), claims))


def regime(res):
    return res.get("config", {}).get("regime") or (
        "paper" if res.get("config", {}).get("decoding") == "autoregressive" else "parallel")


def floor_rows(res):
    """Per suite: the VLA chunk against the robot's L control periods, the per-action floor
    (one control period) and the most any configuration could save against v2."""
    c = res.get("config", {})
    L, period = c.get("L", 8), c.get("period_s", 0.05)
    rows = []
    for s in res.get("suites", []):
        chunk = 1e3 * s.get("vla_chunk_s", 0)
        robot, floor = 1e3 * L * period, 1e3 * period
        v2 = by_mode(s).get("v2", {}).get("per_action_ms")
        ratio = chunk / robot if robot else 0
        verdict = ("robot-bound: speculation cannot help much" if ratio < 0.5 else
                   "mostly robot-bound" if ratio < 1 else "VLA-bound: speculation can hide the chunk")
        rows.append([esc(s.get("suite", "?")), esc(s.get("workload", "?")), num(chunk, "%.1f"),
                     "%.0f (L = %s)" % (robot, esc(L)), num(ratio), num(floor, "%.0f"), num(v2, "%.1f"),
                     num(v2 / floor, "%.2fx") if v2 else "-",
                     num(100 * (v2 - floor) / v2, "%.0f") if v2 else "-", verdict])
    return rows


def section_floor(res):
    head = ["suite", "VLA", "VLA chunk ms", "robot ms per chunk", "chunk / robot", "floor ms / action",
            "v2 ms / action", "v2 / floor", "most any speculation saves vs v2, %", "verdict"]
    return (table(head, floor_rows(res)) +
            "<p>Regime %s. The robot executes one action per control period, so no configuration goes below one "
            "period per committed action (the floor); v2 spends the chunk's inference plus L periods per chunk. "
            "Speculation can hide at most the inference, i.e. v2 - floor.</p>" % esc(regime(res)))


def section_parallel(pres, pdir):
    if pres is None:
        return ("<p>No parallel-regime run: <code>specvla_eval --regime parallel --out %s</code> writes it "
                "(make demo runs it).</p>" % esc(pdir))
    head = ["suite", "mode", "ms / action", "success % [95 %]", "effective L", "rollback %"]
    rows = []
    for s in pres.get("suites", []):
        for x in s.get("summaries", []):
            ci = x.get("success_ci95_pct") or [None, None]
            rows.append([esc(s.get("suite", "?")), esc(x.get("mode")), num(x.get("per_action_ms"), "%.1f"),
                         "%s [%s, %s]" % (num(x.get("success_rate_pct"), "%.0f"), num(ci[0], "%.0f"),
                                          num(ci[1], "%.0f")),
                         num(x.get("eff_action_len")), num(x.get("rollback_pct"), "%.1f")])
    return ("<p><b>Why speculation cannot help here:</b> with OFT-style parallel decoding the VLA chunk takes "
            "about one control period, so the robot, not the VLA, sets the latency (floor table).</p>" +
            section_floor(pres) + table(head, rows) +
            "<p>Settings: %s.</p>" % settings_line(pres))


def section_blocks(res, out_dir, preproc):
    png = plot_eval.plot_block_mix(res, out_dir, preproc)
    if not png:
        return "<p>No block statistics (no configuration ran the sVLA).</p>"
    return ('<img src="%s" alt="block mix"><p>Our noise-free scenes are far more static than camera images, so '
            "zero blocks dominate; docs/sw.md \"VLA and sVLA\" explains the difference to the paper's mix.</p>"
            % os.path.basename(png))


SPEC_COLS = [  # (heading, mode, summary field, paper key, format)
    ("active %", "v5", "active_pct", "active_pct", "%.1f"),
    ("rollback all %", "v5", "rollback_pct", "rollback_all_pct", "%.2f"),
    ("rollback complex %", "v5", "rollback_complex_pct", "rollback_complex_pct", "%.2f"),
    ("effective L, SpecVLA", "v5", "eff_action_len", "eff_len_specvla", "%.2f"),
    ("effective L, Dadu-Corki", "corki", "eff_action_len", "eff_len_dadu_corki_adap", "%.2f"),
    ("steps, non-speculative", "v1", "steps", "path_nonspeculative", "%.0f"),
    ("steps, SpecVLA", "v5", "steps", "path_specvla", "%.0f"),
]


def section_speculation(res):
    paper = res.get("paper", {})
    ps = paper.get("suites", [])
    pt = paper.get("speculation_table", {})
    rows = []
    for s in res.get("suites", []):
        m = by_mode(s)
        i = ps.index(s.get("suite")) if s.get("suite") in ps else -1
        row = [esc(s.get("suite", "?"))]
        for _, mode, field, key, f in SPEC_COLS:
            ours = num(m.get(mode, {}).get(field), f) if mode in m else "-"
            ref = pt.get(key, [])
            theirs = num(ref[i], f) if 0 <= i < len(ref) and ref[i] is not None else "-"
            row.append('%s <span class="ref">[%s]</span>' % (ours, theirs))
        rows.append(row)
    return (table(["suite"] + [c[0] for c in SPEC_COLS], rows) +
            '<p class="ref">[bracketed]: the paper\'s figure for the suite, a reference, never a target. '
            "Ours: simulated kinematic stand-ins of the suites (docs/sw.md \"Why our figures differ\").</p>")


def section_preproc(preproc, path):
    if preproc is None:
        return "<p>No preprocessing result: run <code>build/bin/preproc_demo --json %s</code>.</p>" % esc(path)
    n = float(preproc.get("blocks") or 0)
    frac = lambda k: "%.1f" % (100 * preproc.get(k, 0) / n) if n else "-"  # noqa: E731
    mm = preproc.get("mismatches")
    verdict = ('<b class="ok">RTL matches the golden model bit for bit</b>' if mm == 0
               else '<b class="bad">%s RTL-vs-model mismatches</b>' % esc(mm))
    rows = [[esc(preproc.get("frames", "-")), "%s x %s" % (esc(preproc.get("rows", "-")), esc(preproc.get("cols", "-"))),
             esc(preproc.get("lanes", "-")), esc(int(n)), frac("zero"), frac("low"), frac("high"),
             esc(preproc.get("beats", "-")), esc(preproc.get("cycles", "-")),
             num(preproc.get("max_abs_err"), "%.5f"), num(preproc.get("rms_err"), "%.5f"), esc(mm)]]
    return (table(["frames", "rows x cols", "lanes", "blocks", "zero %", "low %", "high %", "beats", "RTL cycles",
                   "max |err|", "rms err", "mismatches"], rows) +
            "<p>%s: a generated feature sequence through the Verilated preprocessing module and the C++ model "
            "(every output beat compared); errors are the reconstruction error against the double-precision "
            "residual, in feature units.</p>" % verdict)


def section_synth(synth, path):
    if synth is None:
        return ("<p>No area / power table: <code>make synth</code> writes %s (about 12 min on 2 cores); "
                "rerun <code>make demo</code> or <code>scripts/report.py</code> afterwards.</p>" % esc(path))
    rows = []
    for r in synth.get("rows", []):
        p = r.get("paper", {})
        if r.get("status", "ok") != "ok":
            rows.append([esc(r.get("module", "?")), "not synthesized: " + esc(r.get("reason", "")), "-",
                         num(p.get("area_mm2")), "-", num(p.get("power_mw")), "-"])
            continue
        rows.append([esc(r.get("module", "?")), "", num(r.get("area28_mm2"), "%.3f"), num(p.get("area_mm2")),
                     num(r.get("power28_mw"), "%.1f"), num(p.get("power_mw")), num(r.get("fmax28_mhz"), "%.0f")])
    t, pt = synth.get("total", {}), synth.get("paper_total", {})
    rows.append(["<b>total</b>", "", num(t.get("area28_mm2"), "%.3f"), num(pt.get("area_mm2")),
                 num(t.get("power28_mw"), "%.1f"), num(pt.get("power_mw")), ""])
    return (table(["module", "", "area 28 nm [mm²]", "paper", "power 28 nm [mW]", "paper", "Fmax 28 nm [MHz]"], rows) +
            "<p>From %s: synthesized with %s, scaled to 28 nm; docs/synth.md explains each difference to the "
            "paper.</p>" % (esc(path), esc(lib_name(synth))))


def lib_name(synth):
    lib = synth.get("library", synth.get("liberty", "the shipped generic 45 nm library"))
    if isinstance(lib, dict):
        lib = lib.get("name", lib.get("path", lib))
    return lib


def section_sweeps(res, out_dir):
    """Only when the run had sweeps (--sweep P or --full)."""
    pngs = plot_eval.plot_sweeps(res, out_dir) if res.get("sweeps") else []
    if not pngs:
        return ""
    return "<h2>7. Threshold and L sweeps (v5)</h2>" + "".join(
        '<img src="%s" alt="sweep" style="max-width:49%%">' % os.path.basename(p) for p in pngs)


def design_area_power(d):
    """Area and power of a break-even design only from the synthesis report's design_points:
    specvla_eval's own line (figures or range, the libraries, a smoke-test label, or
    'not synthesized: run make synth')."""
    return esc(d.get("area_power") or "not synthesized: run make synth")


def section_what_it_takes(bres, bdir):
    """The break-even chain (specvla_eval --sweep svla_ms, a what-if): how fast the sVLA
    must be for v5 to match v4, the Dadu-Corki-ADAP baseline and 1.9x it, and the
    smallest RTL-timed design reaching each latency."""
    if bres is None:
        return ("<p>No break-even run: <code>specvla_eval --sweep svla_ms --out %s</code> writes it "
                "(make demo runs it).</p>" % esc(bdir))
    sweeps = bres.get("svla_sweep") or []
    if not sweeps:
        return "<p>%s has no svla_sweep (not a --sweep svla_ms run).</p>" % esc(bdir)
    png = plot_eval.plot_svla_sweep(bres, bdir)
    parts = ['<p><b>What-if:</b> every v5 sVLA call is timed at the swept latency, not by the hardware model; '
             "v2, v4 and the Dadu-Corki-ADAP baseline are run once, as modelled. Break-even latencies are "
             "interpolated linearly between sweep points. Settings: %s.</p>" % settings_line(bres)]
    if png:
        parts.append('<img src="%s/%s" alt="v5 speedup against the sVLA latency">'
                     % (esc(os.path.basename(os.path.normpath(bdir))), os.path.basename(png)))
    for s in sweeps:
        refs = s.get("refs", {})
        rows = [[num(r.get("svla_ms"), "%.1f"), num(r.get("v5_ms"), "%.1f"), num(r.get("v5_success_pct"), "%.0f")] +
                [num(refs[m]["per_action_ms"] / r["v5_ms"], "%.2fx") if m in refs and r.get("v5_ms") else "-"
                 for m in ("v4", "v2", "corki")] for r in s.get("rows", [])]
        parts.append("<h3>%s, regime %s</h3>" % (esc(s.get("suite", "?")), esc(s.get("regime", "?"))))
        parts.append(table(["sVLA ms (what-if)", "v5 ms / action", "v5 success %", "v4 / v5", "v2 / v5",
                            "corki / v5"], rows))
        brows = []
        for b in s.get("break_even", []):
            d = b.get("design")
            design = "-"
            ap = "-"
            if d:
                design = ("%s%d multipliers (%d lanes x %d PEs) + %s%s: bound %.1f ms, RTL-timed %.1f ms = %.2fx its "
                          "bound%s" % ("" if d.get("met") else "none meets it; the largest: ", d["multipliers"],
                                       d["lanes"], d["pe_per_line"], esc(d["dram"]),
                                       ", %d memory channels of %d words" % (d["channels"], d.get("port_words", 8))
                                       if d.get("channels", 1) > 1 else "",
                                       d["bound_ms"], d["rtl_ms"],
                                       d["rtl_ms"] / d["bound_ms"] if d.get("bound_ms") else 0,
                                       "" if d.get("met") else " (misses the target)"))
                ap = design_area_power(d)
            brows.append([esc(b.get("name")), num(b.get("target_ms"), "%.1f"),
                          num(b.get("svla_ms"), "%.1f") if b.get("reachable") else "not reachable",
                          esc(b.get("how", "")), design, ap])
        parts.append(table(["break-even", "v5 target ms / action", "sVLA ms", "how", "smallest design (RTL-timed "
                            "perf::dse_smallest)", "area / power (synthesis report)"], brows))
    return "".join(parts)


STYLE = """body{font-family:sans-serif;max-width:1250px;margin:1em auto;color:#222}
img{max-width:100%;border:1px solid #ddd}table{border-collapse:collapse;margin:0.5em 0;font-size:90%}
td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#f0f0f0}
td:first-child{text-align:left}.ref{color:#777}.ok{color:#080}.bad{color:#c00}code{background:#f4f4f4}"""


def render(res, out_dir, preproc, preproc_path, synth, synth_path, bres=None, bdir="", pres=None, pdir="",
           bpres=None, bpdir=""):
    rg = regime(res)
    parts = ["<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>SpecVLA demo report</title>"
             "<style>%s</style></head><body>" % STYLE,
             "<h1>SpecVLA reference kit: demo report</h1>",
             "<p>Modeled GPU, the HW module's timing model and kinematic task stand-ins; the paper's figures are "
             "shown as references. Settings: %s.</p>" % settings_line(res),
             "<h2>1. One v5 episode (regime %s)</h2>" % esc(rg), section_timeline(res, out_dir),
             "<h2>2. Ablation: v1-v5 and the Dadu-Corki-ADAP baseline (regime %s, the paper comparison)</h2>"
             % esc(rg), section_ablation(res, out_dir), section_floor(res),
             "<h2>2b. Regime parallel: where speculation cannot help</h2>", section_parallel(pres, pdir),
             "<h2>3. Block mix (regime %s)</h2>" % esc(rg), section_blocks(res, out_dir, preproc),
             "<h2>4. Speculation metrics beside the paper's (regime %s)</h2>" % esc(rg), section_speculation(res),
             "<h2>5. Preprocessing: RTL vs golden model</h2>", section_preproc(preproc, preproc_path),
             "<h2>6. Area and power</h2>", section_synth(synth, synth_path),
             section_sweeps(res, out_dir),
             "<h2>8. What it takes: the break-even sVLA latency and the hardware behind it</h2>",
             section_what_it_takes(bres, bdir),
             "<h3>The same sweep in the other regime</h3>" if bpres is not None else "",
             section_what_it_takes(bpres, bpdir) if bpres is not None else "",
             "<p class=\"ref\">Inputs: results.json, timeline.csv (specvla_eval --out), preproc_demo.json, "
             "synth_report.json; schema in docs/sw.md \"Demo report\".</p></body></html>\n"]
    return "\n".join(parts)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results_dir")
    ap.add_argument("--preproc", help="preproc_demo --json output (default RESULTS_DIR/preproc_demo.json)")
    ap.add_argument("--synth", default="build/synth/synth_report.json", help="make synth's synth_report.json")
    ap.add_argument("--out", help="report file (default RESULTS_DIR/report.html)")
    ap.add_argument("--breakeven", help="specvla_eval --sweep svla_ms --out directory (default RESULTS_DIR/breakeven)")
    ap.add_argument("--parallel", help="specvla_eval --regime parallel --out directory (default RESULTS_DIR/parallel)")
    ap.add_argument("--breakeven-parallel", help="the svla_ms sweep in the parallel regime "
                    "(default RESULTS_DIR/breakeven_parallel)")
    a = ap.parse_args(argv)
    out_dir = a.results_dir
    preproc_path = a.preproc or os.path.join(out_dir, "preproc_demo.json")
    out = a.out or os.path.join(out_dir, "report.html")
    try:
        res = load_json(os.path.join(out_dir, "results.json"), "specvla_eval results")
        if res.get("format") != "specvla_eval results" or res.get("version") != 1:
            raise ReportError("%s is not a version-1 specvla_eval results file"
                              % os.path.join(out_dir, "results.json"))
        preproc = load_json(preproc_path, "preproc_demo output") if os.path.exists(preproc_path) else None
        synth = load_json(a.synth, "synthesis report") if os.path.exists(a.synth) else None
        bdir = a.breakeven or os.path.join(out_dir, "breakeven")
        bpath = os.path.join(bdir, "results.json")
        bres = load_json(bpath, "break-even results") if os.path.exists(bpath) else None
        pdir = a.parallel or os.path.join(out_dir, "parallel")
        ppath = os.path.join(pdir, "results.json")
        pres = load_json(ppath, "parallel-regime results") if os.path.exists(ppath) else None
        bpdir = a.breakeven_parallel or os.path.join(out_dir, "breakeven_parallel")
        bppath = os.path.join(bpdir, "results.json")
        bpres = load_json(bppath, "break-even results (parallel)") if os.path.exists(bppath) else None
        try:
            page = render(res, out_dir, preproc, preproc_path, synth, a.synth, bres, bdir, pres, pdir, bpres, bpdir)
        except (KeyError, ValueError, TypeError) as e:
            raise ReportError("malformed input in %s: %r" % (out_dir, e)) from e
        tmp = out + ".tmp"
        with open(tmp, "w") as f:
            f.write(page)
        os.replace(tmp, out)
    except (ReportError, OSError) as e:
        print("report.py: error: %s" % e, file=sys.stderr)
        return 2
    print("wrote", out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
