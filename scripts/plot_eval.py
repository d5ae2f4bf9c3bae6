#!/usr/bin/python3
"""Plots of a specvla_eval output directory (results.json, timeline.csv).

Usage: /usr/bin/python3 scripts/plot_eval.py OUT_DIR

Writes into OUT_DIR:
  timeline.png      lanes VLA / sVLA / state predictor / robot of the first
                    episode of the timeline configuration (v5 by default), whole
                    episode and a zoom on the first rollback; accepts, rejects
                    and rollbacks marked
  ablation.png      per-action latency and success rate of v1-v5 and corki per suite
  blocks.png        zero / low / high block mix per suite and configuration
  sweep_<p>.png     success rate and speedup (v1 / v5 latency) for each sweep
  svla_sweep.png    --sweep svla_ms: v5 speedup against the sVLA latency, break-even
                    latencies and the designs that reach them marked
The paper's figures are drawn as references where it states them, never fitted.
"""
import math
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)  # never leave a half-written PNG behind
    print("wrote", path)


# Lanes of the timeline (docs/sw.md "Demo report"): which lane an interval of
# timeline.csv belongs to, from its resource and the leading word of `what`.
LANES = ["VLA", "sVLA", "state predictor", "robot"]


def lane_of(row):
    what = row["what"]
    if row["resource"] == "robot":
        return "robot"
    if what.startswith("sVLA"):
        return "sVLA"
    if what.startswith("state") or what.startswith("verify"):
        return "state predictor"
    if row["resource"] == "GPU1" or what.startswith("VLA"):
        return "VLA"
    return None


def read_timeline(out):
    """Rows of OUT/timeline.csv as dicts with float times, [] if absent or empty."""
    path = os.path.join(out, "timeline.csv")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r["t0"], r["t1"] = float(r["t0_s"]), float(r["t1_s"])
        r["lane"] = lane_of(r)
    return [r for r in rows if r["lane"]]


def timeline_events(rows):
    """Accepts, rejects (from the verify intervals) and rollbacks (robot), as times."""
    acc = [r["t1"] for r in rows if r["what"].startswith("verify") and "accept" in r["what"]]
    rej = [r["t1"] for r in rows if r["what"].startswith("verify") and "reject" in r["what"]]
    rb = [r["t0"] for r in rows if r["lane"] == "robot" and r["what"].startswith("rollback")]
    return acc, rej, rb


COLORS = {"VLA": "tab:blue", "sVLA": "tab:orange", "state": "tab:purple", "verify": "tab:red",
          "act": "tab:green", "rollback": "tab:brown"}


def draw_lanes(ax, rows, t_lo, t_hi):
    span = t_hi - t_lo
    for r in rows:
        if r["t1"] < t_lo or r["t0"] > t_hi:
            continue
        i = LANES.index(r["lane"])
        what = r["what"]
        key = next((k for k in ["sVLA", "VLA", "verify", "state", "rollback", "act"] if what.startswith(k)), "act")
        wasted = r["wasted"] == "1"
        if r["t1"] - r["t0"] < span / 1500:  # too short to see (the HW module's microseconds): a tick
            ax.vlines(r["t0"], i - 0.35, i + 0.35, colors="grey" if wasted else COLORS[key], linewidth=0.7)
            continue
        ax.broken_barh([(max(r["t0"], t_lo), min(r["t1"], t_hi) - max(r["t0"], t_lo))], (i - 0.35, 0.7),
                       facecolors="lightgrey" if wasted else COLORS[key],
                       edgecolor="black" if wasted else "white", hatch="//" if wasted else None, linewidth=0.4)
    acc, rej, rb = timeline_events(rows)
    sp = LANES.index("state predictor")
    rob = LANES.index("robot")
    inwin = lambda ts: [t for t in ts if t_lo <= t <= t_hi]  # noqa: E731
    ax.plot(inwin(acc), [sp - 0.5] * len(inwin(acc)), "^", color="tab:green", ms=5, label="accept")
    ax.plot(inwin(rej), [sp - 0.5] * len(inwin(rej)), "X", color="tab:red", ms=6, label="reject")
    ax.plot(inwin(rb), [rob - 0.5] * len(inwin(rb)), "v", color="tab:brown", ms=6, label="rollback")
    ax.set_yticks(range(len(LANES)))
    ax.set_yticklabels(LANES)
    ax.set_ylim(len(LANES) - 0.4, -0.8)
    ax.set_xlim(t_lo, t_hi)


def zoom_window(rows, width_s=0.6):
    """A window around the first rollback (else the first reject, else the start)."""
    acc, rej, rb = timeline_events(rows)
    t = rb[0] if rb else rej[0] if rej else 0.0
    lo = max(0.0, t - width_s / 3)
    return lo, lo + width_s


def plot_timeline(out, title="Timeline of the first v5 episode"):
    rows = read_timeline(out)
    if not rows:
        return None
    end = max(r["t1"] for r in rows)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(13, 6.2), gridspec_kw={"hspace": 0.55})
    draw_lanes(a1, rows, 0.0, end)
    a1.set_title(title + " (whole episode; ticks = intervals too short to draw)")
    lo, hi = zoom_window(rows)
    draw_lanes(a2, rows, lo, hi)
    a2.set_title("Zoom %.2f-%.2f s around the first rollback" % (lo, hi))
    a2.set_xlabel("time [s] (modeled)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in COLORS.values()]
    handles.append(plt.Rectangle((0, 0), 1, 1, facecolor="lightgrey", edgecolor="black", hatch="//"))
    labels = list(COLORS.keys()) + ["wasted (terminated speculation)"]
    mh, ml = a1.get_legend_handles_labels()
    a2.legend(handles + mh, labels + ml, ncol=10, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.35))
    path = os.path.join(out, "timeline.png")
    save(fig, path)
    return path


def plot_block_mix(res, out, preproc=None):
    """Stacked zero / low / high block fractions: the sVLA's frames per suite and
    configuration, the preprocessing demo's generated scene, and the paper's mix."""
    bars = []  # (label, zero, low, high) in %
    for s in res.get("suites", []):
        for x in s.get("summaries", []):
            b = x.get("blocks") or {}
            z, lo, hi = (100 * float(b.get(k, 0) or 0) for k in ("zero", "low", "high"))
            if z + lo + hi > 0:
                bars.append(("%s %s" % (s.get("suite", "?"), x.get("mode", "?")), z, lo, hi))
    if preproc and preproc.get("blocks"):
        n = float(preproc["blocks"])
        bars.append(("preproc_demo (generated scene)", 100 * preproc.get("zero", 0) / n,
                     100 * preproc.get("low", 0) / n, 100 * preproc.get("high", 0) / n))
    pm = res.get("paper", {}).get("block_mix_pct")
    if pm:
        bars.append(("paper: sVLA from OpenVLA (reference)", pm.get("zero", 0), pm.get("low", 0), pm.get("high", 0)))
    if not bars:
        return None
    fig, ax = plt.subplots(figsize=(10, 0.9 + 0.38 * len(bars)))
    ys = list(range(len(bars)))
    left = [0.0] * len(bars)
    for j, (name, col) in enumerate((("zero", "lightgrey"), ("low (4-bit)", "tab:cyan"), ("high (8-bit)", "tab:red"))):
        vals = [b[1 + j] for b in bars]
        ax.barh(ys, vals, left=left, color=col, label=name, edgecolor="white", linewidth=0.5)
        for y, l, v in zip(ys, left, vals):
            if v >= 6:
                ax.text(l + v / 2, y, "%.1f" % v, ha="center", va="center", fontsize=7)
        left = [l + v for l, v in zip(left, vals)]
    ax.set_yticks(ys)
    ax.set_yticklabels([b[0] for b in bars], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, 100)
    ax.set_xlabel("blocks [%]")
    ax.legend(ncol=3, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12 - 1.0 / len(bars)))
    ax.set_title("Block mix of the sVLA's residuals (both quantized layers, mean over frames)")
    path = os.path.join(out, "blocks.png")
    save(fig, path)
    return path


MODE_LABELS = {"v1": "v1\nGPU, 1 action", "v2": "v2\nchunks", "v3": "v3\n+verify", "v4": "v4\n2 GPUs spec.",
               "v5": "v5\nGPU + HW", "corki": "Dadu-Corki\n-ADAP"}


def plot_ablation(res, out):
    suites = [s for s in res.get("suites", []) if s.get("summaries")]
    if not suites:
        return None
    modes = ["v1", "v2", "v3", "v4", "v5", "corki"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 4.2))
    w = 0.8 / max(1, len(suites))
    for si, s in enumerate(suites):
        by = {x.get("mode"): x for x in s["summaries"]}
        ms = [m for m in modes if m in by]
        xs = [modes.index(m) + si * w for m in ms]
        lat = [by[m].get("per_action_ms", 0) for m in ms]
        bars = a1.bar(xs, lat, width=w, label=s.get("suite", "?"))
        a1.bar_label(bars, fmt="%.0f", fontsize=6)
        a2.bar(xs, [by[m].get("success_rate_pct", 0) for m in ms], width=w, label=s.get("suite", "?"))
    for a, lab in ((a1, "per-action latency [ms]"), (a2, "success rate [%]")):
        a.set_xticks([i + 0.4 - w / 2 for i in range(len(modes))])
        a.set_xticklabels([MODE_LABELS[m] for m in modes], fontsize=7)
        a.set_ylabel(lab)
    ref = res.get("paper", {}).get("ablation", {}).get("specvla_per_action_ms")
    if ref is not None:
        a1.axhline(ref, color="grey", ls="--", lw=0.8, label="paper: SpecVLA ~%.0f ms/action (reference)" % ref)
    a1.legend(fontsize=7)
    a2.set_ylim(0, 105)
    a2.legend(fontsize=7)
    rg = res.get("config", {}).get("regime") or "?"
    a1.set_title("Ablation: latency (modeled), regime %s" % rg)
    a2.set_title("Ablation: success (simulated episodes), regime %s" % rg)
    path = os.path.join(out, "ablation.png")
    save(fig, path)
    return path


def plot_sweeps(res, out):
    chosen = res.get("paper", {}).get("chosen", {})
    paths = []
    for p, pts in res.get("sweeps", {}).items():
        fig, a1 = plt.subplots(figsize=(6, 4))
        a2 = a1.twinx()
        # One entry per value and hardware scenario: success once (v5's decisions do not
        # depend on the scenario), the speedup per scenario.
        scen = []
        for x in pts:
            if x.get("hw_scenario", "") not in scen:
                scen.append(x.get("hw_scenario", ""))
        for s in sorted({x["suite"] for x in pts}):
            for k in scen:
                q = sorted((x for x in pts if x["suite"] == s and x.get("hw_scenario", "") == k),
                           key=lambda x: x["value"])
                v = [x["value"] for x in q]
                tag = s + (" " + k if len(scen) > 1 and k else "")
                if k == scen[0]:
                    a1.plot(v, [x["success_rate_pct"] for x in q], "o-", label=s + " success")
                a2.plot(v, [x["speedup_vs_v1"] for x in q], "s--", label=tag + " speedup")
        if p in chosen:
            a1.axvline(chosen[p], color="grey", ls=":", lw=1)
            a1.set_xlabel(p + " (dotted: paper's choice %s)" % chosen[p])
        a1.set_ylabel("success rate [%]")
        a1.set_ylim(-2, 102)
        a2.set_ylabel("speedup v1 / v5")
        h1, l1 = a1.get_legend_handles_labels()
        h2, l2 = a2.get_legend_handles_labels()
        a1.legend(h1 + h2, l1 + l2, fontsize=7)
        a1.set_title("Sweep of " + p)
        paths.append(os.path.join(out, "sweep_%s.png" % p))
        save(fig, paths[-1])
    return paths


def plot_svla_sweep(res, out):
    """v5 speedup against the sVLA latency (what-if --sweep svla_ms), one panel per
    suite (and regime): reference latency / v5 latency for v4, v2 and corki, the
    break-even latencies as vertical lines with the smallest design that reaches each."""
    sweeps = res.get("svla_sweep") or []
    if not sweeps:
        return None
    fig, axes = plt.subplots(1, len(sweeps), figsize=(6.2 * len(sweeps), 4.2), squeeze=False)
    for ax, s in zip(axes[0], sweeps):
        rows = s.get("rows", [])
        xs = [r["svla_ms"] for r in rows]
        for mode, color in (("v4", "tab:blue"), ("v2", "tab:gray"), ("corki", "tab:red")):
            ref = s.get("refs", {}).get(mode, {}).get("per_action_ms")
            if ref:
                ax.plot(xs, [ref / r["v5_ms"] for r in rows], "o-", color=color, label="%s / v5" % mode)
        ax.axhline(1.0, color="k", lw=0.8)
        ax.axhline(1.9, color="tab:red", lw=0.8, ls=":", label="1.9x (paper vs Dadu-Corki)")
        reach = sorted((b for b in s.get("break_even", []) if b.get("reachable")), key=lambda b: b["svla_ms"])
        for k, b in enumerate(reach):
            x = b["svla_ms"]
            ax.axvline(x, color="tab:green", lw=0.8, ls="--")
            d = b.get("design")
            lab = b["name"] + ("\n%d mult, %s x%d\nRTL %.0f ms (bound %.0f)%s"
                               % (d["multipliers"], d["dram"], d.get("channels", 1), d["rtl_ms"], d["bound_ms"],
                                  "" if d["met"] else " (misses)") if d else "")
            # left of the leftmost line, right of the next: two close lines keep readable labels
            ax.text(x, ax.get_ylim()[1] * 0.97, lab, fontsize=7, rotation=90, va="top",
                    ha="right" if k % 2 == 0 else "left", color="tab:green")
            # The design point: where its RTL-timed call puts v5 on the reference's curve.
            mode = {"v5 = v4": "v4"}.get(b["name"], "corki")
            ref = s.get("refs", {}).get(mode, {}).get("per_action_ms")
            if d and ref and len(xs) > 1:
                lx = [math.log(v) for v in xs]
                ys = [ref / r["v5_ms"] for r in rows]
                ax.plot([d["rtl_ms"]], [float(np.interp(math.log(d["rtl_ms"]), lx, ys))], "*", ms=12,
                        color="tab:green", markeredgecolor="k",
                        label="design point (RTL-timed call)" if k == 0 else None)
        ax.set_xscale("log")
        ax.set_xlabel("sVLA call latency, ms (what-if: every v5 call)")
        ax.set_ylabel("speedup of v5 (reference / v5 per-action latency)")
        ax.set_title("%s, regime %s" % (s.get("suite", "?"), s.get("regime", "?")), fontsize=10)
        ax.legend(fontsize=7, loc="lower left")
    path = os.path.join(out, "svla_sweep.png")
    save(fig, path)
    return path


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_eval.py OUT_DIR")
    out = sys.argv[1]
    path = os.path.join(out, "results.json")
    try:
        res = json.load(open(path))
    except (OSError, ValueError) as e:
        sys.exit("plot_eval.py: cannot read %s: %s" % (path, e))
    if res.get("format") != "specvla_eval results" or res.get("version") != 1:
        sys.exit("plot_eval.py: %s is not a version-1 specvla_eval results file" % path)
    plot_timeline(out)
    plot_ablation(res, out)
    plot_block_mix(res, out)
    plot_sweeps(res, out)
    plot_svla_sweep(res, out)


if __name__ == "__main__":
    main()
