#!/usr/bin/env python3
"""Markdown tables of docs/sw.md "Evaluation at 20 episodes" from specvla_eval results.

    scripts/eval_tables.py RUN_DIR [--doc docs/sw.md] [--check docs/sw.md]

RUN_DIR holds one sub-directory per specvla_eval run with its results.json (as
scripts/eval_tables.sh makes them, `make eval-tables`): one per suite (the
headline tables), policy_timing (--svla-timing policy) and sweep_<p>_<suite>.
A <run>.time file beside a run ("user_s sys_s wall_s") adds its cost to the
runs table.

Without --doc the tables are printed. With --doc the blocks between
  <!-- eval_tables:begin NAME -->  and  <!-- eval_tables:end NAME -->
of that file are replaced (the rest is left alone; a block whose table has no
data, e.g. a run that was not made, is left as it was and reported). --check
compares the structure only (block names, table headers, row labels) of the
file's blocks with freshly generated ones and exits 1 on a difference: the
documented tables are this generator's output.

Paper figures in [brackets] come from the results' "paper" section
(sw/src/report.cpp paper_reference()); they are references, never targets.
"""
import argparse
import glob
import json
import os
import re
import sys

SUITES = ["libero_spatial", "libero_object", "libero_goal", "libero_10", "maniskill_pickcube",
          "maniskill_pushcube", "maniskill_plugcharger"]
MODES = ["v1", "v2", "v3", "v4", "v5", "corki"]
SWEEPS = ["ts", "td", "tz", "th", "L"]
BEGIN = "<!-- eval_tables:begin {} -->"
END = "<!-- eval_tables:end {} -->"


def load_runs(d):
    runs = {}
    for p in sorted(glob.glob(os.path.join(d, "*", "results.json"))):
        name = os.path.basename(os.path.dirname(p))
        with open(p) as f:
            j = json.load(f)
        if j.get("format") != "specvla_eval results":
            raise SystemExit("%s: not a specvla_eval results.json" % p)
        t = os.path.join(d, name + ".time")
        if os.path.exists(t):
            j["_cost"] = read_cost(t)
        runs[name] = j
    if not runs:
        raise SystemExit("%s: no */results.json (run scripts/eval_tables.sh first)" % d)
    return runs


def read_cost(path):
    """[user_s, sys_s, wall_s] of a run: "U S R" (eval_tables.sh) or bash's default `time` lines."""
    with open(path) as f:
        text = f.read()
    try:
        u, s, r = (float(x) for x in text.split()[:3])
        return [u, s, r]
    except ValueError:
        t = {k: int(m) * 60 + float(sec) for k, m, sec in re.findall(r"(real|user|sys)\s+(\d+)m([\d.]+)s", text)}
        return [t["user"], t["sys"], t["real"]] if len(t) == 3 else None


def command(name, j):
    """The specvla_eval command line of a run, from its recorded configuration."""
    c = j["config"]
    a = ["build/bin/specvla_eval"]
    sweeps = list(j.get("sweeps", {}))
    a += ["--suite", ",".join(c["suites"])]
    if sweeps:
        a += ["--sweep", sweeps[0]]
    elif c["modes"] != MODES:
        a += ["--modes", ",".join(c["modes"])]
    if c["svla_timing"] != "openvla":
        a += ["--svla-timing", c["svla_timing"]]
    for k, dflt in [("ts", 5.0), ("td", 0.2), ("tz", 0.2), ("th", 2.0), ("L", 8), ("perturb", 2)]:
        if c[k] != dflt and not (sweeps and sweeps[0] == k):
            a += ["--" + k, "%g" % c[k]]
    for k, dflt in [("env", "kinematic"), ("noise", "none"), ("vla_model", "learned"),
                    ("hw_scenarios", "paper_array,dse_27ms"), ("device", "a100_pcie_80gb")]:
        if c[k] != dflt:
            a += ["--" + k.replace("_", "-"), str(c[k])]
    if not c["host_term"]:
        a.append("--no-host-term")
    rg = c.get("regime") or ("paper" if c.get("decoding") == "autoregressive" else "parallel")
    a += ["--regime", rg]
    if c.get("svla_ms"):
        a += ["--svla-ms", "%g" % c["svla_ms"]]
    a += ["--episodes", str(c["episodes"]), "--seed", str(c["seed"]), "--out", "DIR/" + name, "--no-plots"]
    return " ".join(a)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    out += ["| " + " | ".join(str(x) for x in r) + " |" for r in rows]
    return "\n".join(out)


def ratio(v):
    if v["reject_good_pct"] > 0:
        return "%.1fx" % (v["reject_bad_pct"] / v["reject_good_pct"])
    return "inf" if v["reject_bad_pct"] > 0 else "-"


def succ(x):
    lo, hi = x["success_ci95_pct"]
    return "%.0f [%.0f, %.0f]" % (x["success_rate_pct"], lo, hi)


def chg(a, b):
    return 100.0 * (b["per_action_ms"] - a["per_action_ms"]) / a["per_action_ms"]


def overlap(a, b):
    """Whether the two success intervals (95 % Wilson) overlap: latencies are compared only then."""
    (alo, ahi), (blo, bhi) = a["success_ci95_pct"], b["success_ci95_pct"]
    return alo <= bhi and blo <= ahi


def cmpd(a, b, text):
    """text, or 'disjoint' when a's and b's success intervals do not overlap (latency not comparable)."""
    return text if overlap(a, b) else "disjoint"


class Tables:
    def __init__(self, runs):
        self.runs = runs
        self.paper = next(iter(runs.values()))["paper"]
        # Headline runs: every mode of one suite at the default timing.
        self.suite = {}
        for name, j in runs.items():
            if j.get("sweeps") or j["config"]["svla_timing"] != "openvla":
                continue
            for s in j["suites"]:
                self.suite[s["suite"]] = {x["mode"]: x for x in s["summaries"]}
        self.order = [s for s in SUITES if s in self.suite]
        self.complete = [s for s in self.order if all(m in self.suite[s] for m in MODES)]

    def pi(self, s):
        return self.paper["suites"].index(s)

    def scenario_keys(self, modes):
        """v5 keys of the hardware scenarios: 'v5' (first) and 'v5@<key>'."""
        return ["v5"] + sorted(m for m in modes if m.startswith("v5@"))

    def scenario_name(self, summary):
        return summary.get("hw_scenario") or "-"

    # ---- headline tables -------------------------------------------------------------
    def runs_table(self):
        rows = []
        for name, j in sorted(self.runs.items(), key=lambda kv: self.run_key(kv[0])):
            cost = j.get("_cost")
            rows.append([name, "`%s`" % command(name, j), j["config"]["episodes"],
                         "%d-%d" % (j["config"]["seed"], j["config"]["seed"] + j["config"]["episodes"] - 1),
                         "%.1f / %.1f" % (cost[0] + cost[1], cost[2] / 60) if cost else "-"])
        return table(["run", "command", "episodes", "seeds", "CPU s / wall min"], rows)

    def run_key(self, name):
        if name in SUITES:
            return (0, SUITES.index(name), "")
        if name == "policy_timing":
            return (1, 0, "")
        return (2, 0, name)

    def success(self):
        rows = []
        for s in self.complete:
            r = self.suite[s]
            rows.append([s] + [succ(r[m]) for m in MODES] + ["%.0f" % r["v5"]["success_uncounted_pct"]])
        return table(["suite"] + MODES + ["v5, rollbacks not counted"], rows)

    def latency(self):
        if not self.complete:
            return ""
        keys = self.scenario_keys(self.suite[self.complete[0]])
        head = ["suite", "v1", "v2", "v3", "v4"] + ["v5 " + self.scenario_name(self.suite[self.complete[0]][k])
                                                   for k in keys] + ["corki"]
        rows = []
        for s in self.complete:
            r = self.suite[s]
            ms = ["v1", "v2", "v3", "v4"] + keys + ["corki"]
            off = [m for m in ["v1", "v3", "v4", "v5", "corki"] if not overlap(r[m], r["v2"])]
            rows.append([s] + ["%.1f" % r[m]["per_action_ms"] for m in ms] + [", ".join(off) or "-"])
        return table(head + ["not comparable: success interval disjoint from v2's"], rows)

    def speculation(self):
        P = self.paper["speculation_table"]
        rows = []
        for s in self.complete:
            i, r = self.pi(s), self.suite[s]
            v5, v1, ck = r["v5"], r["v1"], r["corki"]
            rows.append([s, "%.1f [%s]" % (v5["active_pct"], P["active_pct"][i]),
                         "%.1f [%s]" % (v5["rollback_pct"], P["rollback_all_pct"][i]),
                         "%.1f [%s]" % (v5["rollback_complex_pct"], P["rollback_complex_pct"][i]),
                         "%.2f [%s]" % (v5["eff_action_len"], P["eff_len_specvla"][i]),
                         "%.2f [%s]" % (ck["eff_action_len"], P["eff_len_dadu_corki_adap"][i]),
                         "%.0f [%s]" % (v1["steps"], P["path_nonspeculative"][i]),
                         "%.0f [%s]" % (v5["steps"], P["path_specvla"][i])])
        return table(["suite", "active %", "rollback all %", "rollback complex %", "effL SpecVLA (v5)", "effL corki",
                      "steps v1", "steps v5"], rows)

    def ablation(self):
        if not self.complete:
            return ""
        A = self.paper["ablation"]
        keys = self.scenario_keys(self.suite[self.complete[0]])
        names = [self.scenario_name(self.suite[self.complete[0]][k]) for k in keys]
        last = names[-1]
        head = ["suite", "v2 vs v1", "v3 - v2 success pts [%+g]" % A["v3_vs_v2_success_pts"],
                "v4 vs v3 [%g]" % A["v4_vs_v3_latency_pct"]]
        head += ["v5 vs v4 %s%s" % (n, " [%g]" % A["v5_vs_v4_latency_pct"] if k == "v5" else "")
                 for k, n in zip(keys, names)]
        head += ["v5 speedup over v1 %s [%gx]" % (" / ".join(names), A["specvla_speedup_vs_gpu"]),
                 "corki / v5 latency, %s [%gx]" % (last, A["specvla_speedup_vs_dadu_corki"])]
        rows = []
        for s in self.complete:
            r = self.suite[s]
            row = [s, cmpd(r["v1"], r["v2"], "%+.1f %%" % chg(r["v1"], r["v2"])),
                   "%+.0f" % (r["v3"]["success_rate_pct"] - r["v2"]["success_rate_pct"]),
                   cmpd(r["v3"], r["v4"], "%+.1f %%" % chg(r["v3"], r["v4"]))]
            row += [cmpd(r["v4"], r[k], "%+.0f %%" % chg(r["v4"], r[k])) for k in keys]
            row.append(cmpd(r["v1"], r["v5"], " / ".join("%.3fx" % (r["v1"]["per_action_ms"] / r[k]["per_action_ms"])
                                                           for k in keys)))
            row.append(cmpd(r["corki"], r["v5"], "%.3fx" % (r["corki"]["per_action_ms"] / r[keys[-1]]["per_action_ms"])))
            rows.append(row)
        return table(head, rows)

    def discrimination(self):
        rows = []
        for s in self.complete:
            for m in ["v3", "v5"]:
                v = self.suite[s][m]["verification"]
                rows.append([s, m, v["bad"] + v["good"], v["bad"], "%.1f" % v["reject_bad_pct"],
                             "%.1f" % v["reject_good_pct"], ratio(v), "%.2f" % v["mean_staleness"],
                             "%.2f" % v["mean_quant_error"]])
        return table(["suite", "mode", "verified", "truly bad", "reject bad %", "reject good %", "ratio", "staleness",
                      "quant err"], rows)

    def blocks(self):
        bm = self.paper["block_mix_pct"]
        rows = []
        for s in self.complete:
            v5 = self.suite[s]["v5"]
            b = v5["blocks"]
            rows.append([s, "%.1f / %.1f / %.1f" % (100 * b["zero"], 100 * b["low"], 100 * b["high"]),
                         "%.1f" % v5["vla_calls"], "%.1f" % v5["reject_pct"]])
        return table(["suite", "v5 zero / low / high %% of blocks [paper %s / %s / %s]" % (bm["zero"], bm["low"],
                                                                                            bm["high"]),
                      "v5 VLA calls / episode", "v5 reject %"], rows)

    def training(self):
        pol = next((j["policy"] for j in self.runs.values() if "policy" in j), None)
        if not pol:
            return ""
        rows = []
        for s in [x for x in SUITES if x in pol["suites"]]:
            i = pol["suites"][s]
            rows.append([s, i.get("samples", "-"), "%.3f" % i["final_loss"] if "final_loss" in i else "-",
                         "%.0f %%" % i["closed_loop_success_pct"], "%.0f %%" % i["closed_loop_success_chunk8_pct"],
                         i.get("eval_cap", "-"), "%.0f" % i["train_seconds"] if "train_seconds" in i else "-"])
        return table(["suite", "samples", "final loss", "success, 1 action / inference", "success, chunks of 8",
                      "cap", "train s (wall)"], rows)

    # ---- --svla-timing policy ----------------------------------------------------------
    def policy_timing(self):
        j = self.runs.get("policy_timing")
        if not j:
            return ""
        A = self.paper["ablation"]
        rows, keys, names = [], None, None
        for s in [x for x in SUITES if any(y["suite"] == x for y in j["suites"])]:
            r = {x["mode"]: x for x in next(y for y in j["suites"] if y["suite"] == s)["summaries"]}
            keys = self.scenario_keys(r)
            names = [self.scenario_name(r[k]) for k in keys]
            v1 = self.suite.get(s, {}).get("v1")
            row = [s, "%.1f" % r["v3"]["per_action_ms"], "%.1f" % r["v4"]["per_action_ms"]]
            row += ["%.1f" % r[k]["per_action_ms"] for k in keys]
            row += ["%+.1f %%" % chg(r["v3"], r["v4"])] + ["%+.1f %%" % chg(r["v4"], r[k]) for k in keys]
            row.append(" / ".join("%.2fx" % (v1["per_action_ms"] / r[k]["per_action_ms"]) for k in keys) +
                       " (v1 %.1f ms)" % v1["per_action_ms"] if v1 else "-")
            rows.append(row)
        if not rows:
            return ""
        head = ["suite", "v3 ms/action", "v4"] + ["v5 " + n for n in names]
        head += ["v4 vs v3 [%g %%]" % A["v4_vs_v3_latency_pct"]]
        head += ["v5 %s vs v4%s" % (n, " [%g %%]" % A["v5_vs_v4_latency_pct"] if i == 0 else "")
                 for i, n in enumerate(names)]
        head += ["v1 / v5 %s [%gx]" % (" / ".join(names), A["specvla_speedup_vs_gpu"])]
        return table(head, rows)

    # ---- sweeps ------------------------------------------------------------------------
    def sweep_points(self, p):
        pts = []
        for name, j in sorted(self.runs.items()):
            pts += j.get("sweeps", {}).get(p, [])
        return pts

    def sweep(self, p):
        pts = self.sweep_points(p)
        if not pts:
            return ""
        scen = []
        for x in pts:
            if x["hw_scenario"] not in scen:
                scen.append(x["hw_scenario"])
        first = scen[0]
        rows = []
        for s in [x for x in SUITES if any(y["suite"] == x for y in pts)]:
            by_val = {}
            for x in pts:
                if x["suite"] == s:
                    by_val.setdefault(x["value"], {})[x["hw_scenario"]] = x
            for v in sorted(by_val):
                x = by_val[v][first]
                ver = x["verification"]
                ms = " / ".join("%.0f" % by_val[v][k]["per_action_ms"] if k in by_val[v] else "-" for k in scen)
                rows.append([s, "%g" % v, succ(x), ms, "%.2f" % x["eff_action_len"], "%.1f" % x["rollback_pct"],
                             "%.1f" % x["active_pct"], "%.1f" % (100 * x["blocks"]["zero"]),
                             "%.1f / %.1f (%s)" % (ver["reject_bad_pct"], ver["reject_good_pct"], ratio(ver)),
                             "%.2f" % ver["mean_quant_error"]])
        return table(["suite", p, "success % [95 % CI]", "ms/action, " + " / ".join(scen), "effL", "rollback %",
                      "active %", "zero blocks %", "reject bad / good % (ratio)", "quant err"], rows)

    def blocks_by_name(self):
        b = {"runs": self.runs_table(), "training": self.training(), "success": self.success(),
             "latency": self.latency(), "speculation": self.speculation(), "ablation": self.ablation(),
             "discrimination": self.discrimination(), "blocks": self.blocks(), "policy_timing": self.policy_timing()}
        for p in SWEEPS:
            b["sweep_" + p] = self.sweep(p)
        # A table with a header but no rows has no data.
        return {k: v for k, v in b.items() if v and len(v.splitlines()) > 2}


BLOCK_RE = re.compile(r"<!-- eval_tables:begin (\S+) -->\n(.*?)<!-- eval_tables:end \1 -->", re.S)


def structure(md):
    """Headers and first-column labels of a block's table: what --check compares."""
    lines = [l for l in md.splitlines() if l.startswith("|")]
    if not lines:
        return ()
    head = lines[0]
    labels = tuple(l.split("|")[1].strip() for l in lines[2:])
    return (re.sub(r"\[[^\]]*\]", "[]", head), labels)


def splice(doc, blocks):
    with open(doc) as f:
        text = f.read()
    found = set()

    def repl(m):
        name = m.group(1)
        found.add(name)
        if name not in blocks:
            print("eval_tables: block '%s' kept (no data in this run directory)" % name, file=sys.stderr)
            return m.group(0)
        return BEGIN.format(name) + "\n" + blocks[name] + "\n" + END.format(name)

    new = BLOCK_RE.sub(repl, text)
    for name in sorted(set(blocks) - found):
        print("eval_tables: no block '%s' in %s (not written)" % (name, doc), file=sys.stderr)
    tmp = doc + ".tmp"
    with open(tmp, "w") as f:
        f.write(new)
    os.replace(tmp, doc)
    print("eval_tables: %d blocks of %s replaced" % (len(found & set(blocks)), doc))


def check(doc, blocks):
    with open(doc) as f:
        have = {m.group(1): m.group(2) for m in BLOCK_RE.finditer(f.read())}
    bad = 0
    for name in sorted(set(have) | set(blocks)):
        if name not in have:
            print("check: %s has no block '%s'" % (doc, name))
            bad += 1
        elif name in blocks and structure(have[name])[:1] != structure(blocks[name])[:1]:
            print("check: block '%s' header differs:\n  doc:       %s\n  generator: %s" %
                  (name, structure(have[name])[0] if structure(have[name]) else "(no table)",
                   structure(blocks[name])[0]))
            bad += 1
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--doc", help="replace the eval_tables blocks of this markdown file")
    ap.add_argument("--check", help="compare the structure of this file's blocks with the generated ones")
    a = ap.parse_args()
    blocks = Tables(load_runs(a.run_dir)).blocks_by_name()
    if a.check:
        n = check(a.check, blocks)
        print("check: %d difference(s) between %s and the generator" % (n, a.check))
        sys.exit(1 if n else 0)
    if a.doc:
        splice(a.doc, blocks)
    else:
        for k, v in blocks.items():
            print("%s\n%s\n" % (BEGIN.format(k), v))


if __name__ == "__main__":
    main()
