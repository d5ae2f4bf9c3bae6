#!/usr/bin/python3
"""Coverage table of the RTL from Verilator coverage data (make coverage).

    coverage_report.py <dir with *.dat> [--waivers FILE] [--min-line PCT] [--merged FILE]

Reads every *.dat file of the directory (Verilator's coverage format, one file
per test process, written by the coverage build's harnesses), sums the counts
of each coverage point, and prints per RTL module:

  line    Verilator line coverage (--coverage-line: statement blocks and both
          arms of every branch), a point counted once per module (hit if any
          instance of that parameterization executed it)
  toggle  Verilator toggle coverage (--coverage-toggle): each bit of each
          signal of the module, hit if it rose and fell in some instance
  cover   the user cover points (PRIM_COVER of rtl/prim_assert.vh), each hit if
          it held at a clock edge in some instance

then every cover point with its count and the uncovered line points. Line
points matched by the waiver list (tests/coverage_waivers.txt: points that no
input can reach in one Verilated configuration, each with its reason) are left
out of the line figures and counted as waived; a waiver that matches no point,
or a waived point that was hit, is an error (the list stays current and true).

"Module" is Verilator's name of one parameterization (pe_unit__AB1c_R8,
top_y_agen__W1, ...): a point is counted once per such module, hit if any of
its instances executed it.

Exit status: 0 when the line coverage of rtl/ is >= --min-line (default 95)
and every cover point is hit, 1 otherwise, 2 on bad input.
"""
import argparse
import collections
import glob
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(ROOT, "rtl")


def parse_key(key):
    """Fields of one coverage point key: \\x01<name>\\x02<value>..."""
    fields = {}
    for part in key.split("\x01"):
        if "\x02" in part:
            k, v = part.split("\x02", 1)
            fields[k] = v
    return fields


def read_counts(paths):
    """Sum of the counts of each full key over all files."""
    counts = collections.Counter()
    for path in paths:
        with open(path, errors="replace") as f:
            for ln in f:
                if not ln.startswith("C '"):
                    continue
                end = ln.rfind("'")
                try:
                    counts[ln[3:end]] += int(ln[end + 1:])
                except ValueError as e:
                    raise ValueError(f"{path}: bad coverage line: {ln.strip()!r}") from e
    return counts


def read_waivers(path):
    """[(file, module, arm, text, reason)] from lines
    "rtl/<file>.v | <module> | <arm> | <text on the line> | <reason>"."""
    out = []
    with open(path) as f:
        for n, ln in enumerate(f, 1):
            ln = ln.strip()
            if not ln or ln.startswith("#"):
                continue
            parts = [p.strip() for p in ln.split("|")]
            if len(parts) != 5 or not all(parts):
                raise ValueError(f"{path}:{n}: expected '<file> | <module> | <arm> | <text on the line> | <reason>'")
            out.append((os.path.basename(parts[0]), parts[1], parts[2], parts[3], parts[4]))
    return out


def waiver_of(waivers, fname, module, arm, text):
    """Index of the first waiver matching a line point, or None."""
    return next((i for i, (wf, wm, wa, wt, _) in enumerate(waivers)
                 if wf == fname and wm == module and wa == arm and wt in text), None)


class Source:
    """Lines of the rtl/ files (for waivers and the uncovered-line list)."""

    def __init__(self):
        self.cache = {}

    def line(self, fname, lineno):
        if fname not in self.cache:
            p = os.path.join(RTL, fname)
            self.cache[fname] = open(p).read().splitlines() if os.path.exists(p) else []
        lines = self.cache[fname]
        return lines[lineno - 1].strip() if 0 < lineno <= len(lines) else ""


def aggregate(counts):
    """Points per (kind, module) with the instance path dropped: {point: count}."""
    per = collections.defaultdict(collections.Counter)
    for key, n in counts.items():
        f = parse_key(key)
        page = f.get("page", "")
        fname = os.path.basename(f.get("f", ""))
        if "/" not in page or not os.path.exists(os.path.join(RTL, fname)):
            continue  # not an rtl/ source (e.g. a testbench)
        kind, module = page.split("/", 1)
        kind = {"v_line": "line", "v_branch": "line", "v_toggle": "toggle", "v_user": "cover"}.get(kind)
        if kind is None:
            continue
        lineno = int(f.get("l", "0"))
        if kind == "cover":
            # the cover point is the named block the instance path ends in
            point = (fname, lineno, f.get("h", "").rsplit(".", 1)[-1])
        elif kind == "toggle":
            point = (fname, f.get("o", ""))
        else:
            point = (fname, lineno, f.get("n", ""), f.get("o", ""))
        per[(kind, module)][point] += n
    return per


def pct(hit, total):
    return f"{100.0 * hit / total:6.2f} %" if total else "     - "


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--waivers", default=os.path.join(ROOT, "tests", "coverage_waivers.txt"))
    ap.add_argument("--min-line", type=float, default=95.0)
    ap.add_argument("--merged", help="also write the summed counts here (for verilator_coverage --annotate)")
    ap.add_argument("--show-uncovered", type=int, default=60, help="uncovered line points listed (default 60)")
    a = ap.parse_args()

    paths = sorted(glob.glob(os.path.join(a.dir, "*.dat")))
    if not paths:
        print(f"coverage_report: no *.dat files in {a.dir}", file=sys.stderr)
        return 2
    try:
        counts = read_counts(paths)
        waivers = read_waivers(a.waivers)
    except (OSError, ValueError) as e:
        print(f"coverage_report: {e}", file=sys.stderr)
        return 2
    if a.merged:
        with open(a.merged, "w") as f:
            f.write("# SystemC::Coverage-3\n")
            for key, n in sorted(counts.items()):
                f.write(f"C '{key}' {n}\n")

    src = Source()
    per = aggregate(counts)
    modules = sorted({m for (_, m) in per})
    used_waivers = set()
    rows, uncovered, covers, waived_hit = [], [], [], []
    tot = collections.Counter()
    for m in modules:
        line_hit = line_tot = waived = 0
        for (fname, lineno, col, comment), n in sorted(per[("line", m)].items()):
            text = src.line(fname, lineno)
            w = waiver_of(waivers, fname, m, comment, text)
            if w is not None:
                used_waivers.add(w)
                waived += 1
                if n > 0:
                    waived_hit.append((m, fname, lineno, comment, text, n))
                continue
            line_tot += 1
            if n > 0:
                line_hit += 1
            else:
                uncovered.append((m, fname, lineno, comment, text))
        tg = per[("toggle", m)]
        tg_hit = sum(1 for n in tg.values() if n > 0)
        cv = per[("cover", m)]
        cv_hit = sum(1 for n in cv.values() if n > 0)
        for (fname, lineno, name), n in sorted(cv.items()):
            covers.append((m, name, fname, lineno, n))
        rows.append((m, line_hit, line_tot, waived, tg_hit, len(tg), cv_hit, len(cv)))
        tot.update(lh=line_hit, lt=line_tot, w=waived, th=tg_hit, tt=len(tg), ch=cv_hit, ct=len(cv))

    print(f"RTL coverage from {len(paths)} coverage files (make coverage; line points counted once per module)")
    hdr = f"{'module':<20} {'line hit/total':>15} {'line %':>9} {'waived':>6} {'toggle hit/total':>17} " \
          f"{'toggle %':>9} {'cover hit/total':>15}"
    print(hdr)
    print("-" * len(hdr))
    for m, lh, lt, w, th, tt, ch, ct in rows:
        print(f"{m:<20} {f'{lh}/{lt}':>15} {pct(lh, lt):>9} {w:>6} {f'{th}/{tt}':>17} {pct(th, tt):>9} "
              f"{f'{ch}/{ct}':>15}")
    print("-" * len(hdr))
    lines, toggles, cpts = f"{tot['lh']}/{tot['lt']}", f"{tot['th']}/{tot['tt']}", f"{tot['ch']}/{tot['ct']}"
    print(f"{'rtl/ total':<20} {lines:>15} {pct(tot['lh'], tot['lt']):>9} {tot['w']:>6} "
          f"{toggles:>17} {pct(tot['th'], tot['tt']):>9} {cpts:>15}")

    print("\ncover points (PRIM_COVER), count over the whole run:")
    for m, name, fname, lineno, n in covers:
        print(f"  {m + '.' + name:<40} {n:>12}  {'HIT' if n else 'NOT HIT'}  rtl/{fname}:{lineno}")
    if uncovered:
        print(f"\nuncovered line points ({len(uncovered)}; first {min(len(uncovered), a.show_uncovered)}):")
        for m, fname, lineno, comment, text in uncovered[:a.show_uncovered]:
            print(f"  rtl/{fname}:{lineno} {m} [{comment}] {text}")
    print(f"\nwaived line points: {tot['w']} (by {len(used_waivers)} of {len(waivers)} entries of "
          f"{os.path.relpath(a.waivers, ROOT)})")

    fail = []
    stale = [waivers[i] for i in range(len(waivers)) if i not in used_waivers]
    for wf, wm, wa, wt, _ in stale:
        fail.append(f"waiver matches no line point: {wf} | {wm} | {wa} | {wt}")
    for m, fname, lineno, comment, text, n in waived_hit:
        fail.append(f"waived line point was hit {n} times (the waiver is wrong): rtl/{fname}:{lineno} {m} [{comment}] {text}")
    line_pct = 100.0 * tot["lh"] / tot["lt"] if tot["lt"] else 0.0
    if line_pct < a.min_line:
        fail.append(f"line coverage {line_pct:.2f} % below the target {a.min_line:.2f} %")
    missed = [f"{m}.{name}" for m, name, _, _, n in covers if n == 0]
    if missed:
        fail.append(f"cover points not hit: {', '.join(missed)}")
    if not covers:
        fail.append("no cover points in the data (was the build made with -DSPECVLA_COVERAGE=ON?)")
    if fail:
        for f in fail:
            print(f"coverage: FAIL: {f}")
        return 1
    print(f"coverage: PASS: line {line_pct:.2f} % >= {a.min_line:.2f} % (target), "
          f"{tot['ch']}/{tot['ct']} cover points hit, toggle {pct(tot['th'], tot['tt']).strip()} (reported, no target)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
