#!/usr/bin/python3
"""Plots of a specvla_eval output directory (results.json, timeline.csv).

Usage: /usr/bin/python3 scripts/plot_eval.py OUT_DIR

Writes into OUT_DIR:
  timeline.png      Gantt chart of GPU1 / GPU2 / HW module / robot for the first
                    episode of the timeline configuration (v5 by default),
                    the first few seconds
  ablation.png      per-action latency and success rate of v1-v5 and corki per suite
  sweep_<p>.png     success rate and speedup (v1 / v5 latency) for each sweep
The paper's figures are drawn as references where it states them, never fitted.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)  # never leave a half-written PNG behind
    print("wrote", path)


def plot_timeline(out, horizon_s=3.0):
    path = os.path.join(out, "timeline.csv")
    if not os.path.exists(path):
        return
    rows = list(csv.DictReader(open(path)))
    if not rows:
        return
    order = ["GPU1", "GPU2", "HW module", "robot"]
    present = [r for r in order if any(x["resource"] == r for x in rows)]
    colors = {"VLA": "tab:blue", "sVLA": "tab:orange", "verify": "tab:red", "state": "tab:purple",
              "act": "tab:green", "rollback": "tab:brown"}
    fig, ax = plt.subplots(figsize=(12, 1.0 + 0.6 * len(present)))
    for i, res in enumerate(present):
        for x in rows:
            if x["resource"] != res:
                continue
            t0, t1 = float(x["t0_s"]), float(x["t1_s"])
            if t0 > horizon_s:
                continue
            what = x["what"]
            key = next((k for k in ["sVLA", "VLA", "verify", "state", "rollback", "act"] if what.startswith(k)), "act")
            wasted = x["wasted"] == "1"
            if t1 - t0 < horizon_s / 800:  # too short to see (the HW module's microseconds): a tick
                ax.vlines(t0, i - 0.4, i + 0.4, colors="grey" if wasted else colors[key], linewidth=0.6)
                continue
            ax.broken_barh([(t0, min(t1, horizon_s) - t0)], (i - 0.4, 0.8),
                           facecolors="lightgrey" if wasted else colors[key],
                           edgecolor="black" if wasted else "none", hatch="//" if wasted else None, linewidth=0.3)
    ax.set_yticks(range(len(present)))
    ax.set_yticklabels(present)
    ax.invert_yaxis()
    ax.set_xlim(0, horizon_s)
    ax.set_xlabel("time [s] (modeled)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for c in colors.values()]
    handles.append(plt.Rectangle((0, 0), 1, 1, facecolor="lightgrey", edgecolor="black", hatch="//"))
    ax.legend(handles, list(colors.keys()) + ["wasted (terminated speculation)"], ncol=7, fontsize=7,
              loc="upper center", bbox_to_anchor=(0.5, -0.35))
    ax.set_title("Timeline of the first episode (first %.0f s; ticks = intervals too short to draw)" % horizon_s)
    save(fig, os.path.join(out, "timeline.png"))


def plot_ablation(res, out):
    suites = res.get("suites", [])
    if not suites:
        return
    modes = ["v1", "v2", "v3", "v4", "v5", "corki"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 4))
    w = 0.8 / max(1, len(suites))
    for si, s in enumerate(suites):
        by = {x["mode"]: x for x in s["summaries"]}
        xs = [i + si * w for i, m in enumerate(modes) if m in by]
        ms = [m for m in modes if m in by]
        a1.bar(xs, [by[m]["per_action_ms"] for m in ms], width=w, label=s["suite"])
        a2.bar(xs, [by[m]["success_rate_pct"] for m in ms], width=w, label=s["suite"])
    for a, lab in ((a1, "per-action latency [ms]"), (a2, "success rate [%]")):
        a.set_xticks([i + 0.4 - w / 2 for i in range(len(modes))])
        a.set_xticklabels(modes)
        a.set_ylabel(lab)
    a1.axhline(res["paper"]["ablation"]["specvla_per_action_ms"], color="grey", ls="--", lw=0.8,
               label="paper: SpecVLA ~61 ms/action (reference)")
    a1.legend(fontsize=7)
    a1.set_title("Ablation: latency (modeled)")
    a2.set_title("Ablation: success (simulated episodes)")
    save(fig, os.path.join(out, "ablation.png"))


def plot_sweeps(res, out):
    chosen = res["paper"]["chosen"]
    for p, pts in res.get("sweeps", {}).items():
        fig, a1 = plt.subplots(figsize=(6, 4))
        a2 = a1.twinx()
        for s in sorted({x["suite"] for x in pts}):
            q = sorted((x for x in pts if x["suite"] == s), key=lambda x: x["value"])
            v = [x["value"] for x in q]
            a1.plot(v, [x["success_rate_pct"] for x in q], "o-", label=s + " success")
            a2.plot(v, [x["speedup_vs_v1"] for x in q], "s--", label=s + " speedup")
        a1.axvline(chosen[p], color="grey", ls=":", lw=1)
        a1.set_xlabel(p + " (dotted: paper's choice %s)" % chosen[p])
        a1.set_ylabel("success rate [%]")
        a1.set_ylim(-2, 102)
        a2.set_ylabel("speedup v1 / v5")
        h1, l1 = a1.get_legend_handles_labels()
        h2, l2 = a2.get_legend_handles_labels()
        a1.legend(h1 + h2, l1 + l2, fontsize=7)
        a1.set_title("Sweep of " + p)
        save(fig, os.path.join(out, "sweep_%s.png" % p))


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
    plot_sweeps(res, out)


if __name__ == "__main__":
    main()
