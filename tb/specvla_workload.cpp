// specvla_workload: runs a named workload (workloads/<name>.json) through the
// golden model and the performance model and, with --rtl, the Verilated
// accelerator top (2 lanes x 4 PEs; small workloads only), and prints a
// per-layer table with the physical bounds (compute, DRAM) beside every
// figure. Perf-only workloads ("chain": false, fixed "mixes", or shapes
// beyond --max-macs) take their block statistics from the fixed mixes (one
// table per mix, the first is the headline) or from the frame generator at
// each layer's width. --dse prints what it takes to reach a target latency
// (docs/perf_model.md, "Design space").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "Vtop_l2p4.h"
#include "specvla/top_plan.hpp"
#include "specvla/workload.hpp"
#include "top_configs.hpp"
#include "top_engine.hpp"

using namespace specvla;

namespace {

struct Row {
  std::string name;
  int64_t k = 0, m = 0;
  int count = 1;                       // identical layers folded into this row ("repeat")
  int64_t passes = 1;                  // host plan (top::plan_layer): K-split passes,
  bool tile_outer = false, overlap = false, condensed = false;  // and every pass's CTRL bits
  double zero = 0, low = 0, high = 0;  // block counts (summed over the frames averaged)
  double cycles = 0, util = 0, bytes = 0, flops_full = 0, flops_svla = 0, rtl = 0;
  perf::Bounds bounds;                 // summed over the frames averaged
  // where the cycles and bytes go: phase cycles, read bytes per stream
  double pre = 0, wload = 0, comp = 0, feat = 0, weight = 0, yprev = 0;
  int n = 0;
  bool mixed = false;                  // golden runs: the plan changed between frames (shown: the last)
  void set_plan(const perf::LayerTiming& t) {
    mixed = mixed || (n > 0 && (passes != t.k_parts || tile_outer != t.tile_outer || overlap != t.overlap ||
                                condensed != t.condensed));
    passes = t.k_parts;
    tile_outer = t.tile_outer;
    overlap = t.overlap;
    condensed = t.condensed;
  }
  std::string plan() const {
    return fmt::format("{}{}{}{}", tile_outer ? "T" : "G", overlap ? "O" : "-", condensed ? "C" : "W", mixed ? "*" : "");
  }
  void add_split(const perf::LayerTiming& t) {
    pre += static_cast<double>(t.pre_cycles);
    wload += static_cast<double>(t.wload_cycles);
    comp += static_cast<double>(t.comp_cycles);
    feat += static_cast<double>(t.feat_read_bytes);
    weight += static_cast<double>(t.weight_read_bytes);
    yprev += static_cast<double>(t.yprev_read_bytes);
  }
};

// Totals of one table, per frame.
struct Totals {
  double cycles = 0, bytes = 0, util = 0;
  double pre = 0, wload = 0, comp = 0, feat = 0, weight = 0, yprev = 0;
  perf::Bounds b;
  double seconds(const perf::HwConfig& hw) const { return cycles / hw.freq_hz; }
};

std::string base_name(const std::string& s) {
  const size_t dot = s.find('.');
  return dot != std::string::npos && dot > 0 && std::all_of(s.begin(), s.begin() + static_cast<long>(dot), ::isdigit)
             ? s.substr(dot + 1) : s;
}

// Folds rows with the same base name (after "repeat"'s "<i>." prefix), K and
// M into one row of count instances, in first-seen order.
std::vector<Row> fold(const std::vector<Row>& rows) {
  std::vector<Row> out;
  std::map<std::tuple<std::string, int64_t, int64_t>, size_t> at;
  for (const Row& r : rows) {
    const auto key = std::make_tuple(base_name(r.name), r.k, r.m);
    auto it = at.find(key);
    if (it == at.end()) {
      at.emplace(key, out.size());
      out.push_back(r);
      out.back().name = std::get<0>(key);
      continue;
    }
    Row& o = out[it->second];
    o.count += r.count;
    o.zero += r.zero; o.low += r.low; o.high += r.high;
    o.cycles += r.cycles; o.util += r.util; o.bytes += r.bytes;
    o.flops_full += r.flops_full; o.flops_svla += r.flops_svla; o.rtl += r.rtl;
    o.bounds += r.bounds;
    o.pre += r.pre; o.wload += r.wload; o.comp += r.comp;
    o.feat += r.feat; o.weight += r.weight; o.yprev += r.yprev;
  }
  return out;
}

std::string bound_line(const perf::Bounds& b, double seconds, const perf::HwConfig& hw, double bytes) {
  const double mx = b.bound_s();
  bool clipped = false;
  const perf::DramConfig e = hw.effective_dram(&clipped);
  const std::string mem = clipped ? fmt::format("{} CLIPPED to the {:.1f} GB/s port", hw.dram.name,
                                                e.bytes_per_cycle * hw.freq_hz / 1e9)
                                  : hw.dram.name;
  return fmt::format("compute bound {:.4g} ms, DRAM bound {:.4g} ms ({}), time / max(bounds) = {:.2f}; DRAM {:.4g} GB = "
                     "{:.2f} x the once-traffic {:.4g} GB (weights + features + Y once, Y in the RTL's 64-bit slots)",
                     b.compute_s * 1e3, b.dram_s * 1e3, mem, seconds / mx, bytes / 1e9, bytes / b.once_bytes(),
                     b.once_bytes() / 1e9);
}

// Where the time and the bytes go (the phase counters add up to the total: a
// weight prefetch overlapped with COMP (CTRL.OVERLAP) counts as COMP, only
// its wait after the outputs as WLOAD): each phase beside the compute bound,
// each read stream beside its once-traffic.
void print_split(const Totals& t, const perf::HwConfig& hw) {
  const double f = hw.freq_hz, cb = t.b.compute_s;
  auto ph = [&](const char* n, double c) {
    return fmt::format("{} {:.4g} ms ({:.1f} %, {:.2f} x compute bound)", n, c / f * 1e3, 100 * c / t.cycles, c / f / cb);
  };
  fmt::print("  phases: {}, {}, {}\n", ph("PRE", t.pre), ph("WLOAD", t.wload), ph("COMP", t.comp));
  fmt::print("  reads: features {:.4g} GB, weights {:.4g} GB, Y_(t-1) {:.4g} GB; once-traffic read {:.4g} GB: features + "
             "weights + Y_(t-1) read {:.2f} x\n", t.feat / 1e9, t.weight / 1e9, t.yprev / 1e9, t.b.read_once_bytes / 1e9,
             (t.feat + t.weight + t.yprev) / t.b.read_once_bytes);
}

Totals print_table(const std::vector<Row>& in, const perf::HwConfig& hw, bool rtl, const std::string& what, int steps) {
  const std::vector<Row> rows = fold(in);
  fmt::print("{}\n", what);
  fmt::print("  (pass/plan: the host's layer plan, top::plan_layer: K-split passes; G/T group- or tile-outer loop order, "
             "O CTRL.OVERLAP or -, C condensed or W worst-case groups; * the plan differed between frames, shown: the last)\n");
  fmt::print("{:<12} {:>4} {:>6} {:>6} {:>4} {:>4} {:>6} {:>6} {:>6} {:>12} {:>7} {:>10} {:>11} {:>11} {:>7} {:>7}{}\n", "layer",
             "x", "K", "M", "pass", "plan", "zero%", "low%", "high%", "cycles/each", "PEutil", "DRAM MB", "time us", "bound us",
             "xbound", "FLOPs%", rtl ? "   rtl cycles   err%" : "");
  Totals t;
  double fs = 0, ff = 0, rc = 0, mac = 0;
  for (const Row& r : rows) {
    const double nb = r.zero + r.low + r.high;
    const double c = r.cycles / r.n;  // all instances, per frame
    const double bs = r.bounds.bound_s() / r.n;
    fmt::print("{:<12} {:>4} {:>6} {:>6} {:>4} {:>4} {:>6.1f} {:>6.1f} {:>6.1f} {:>12.0f} {:>6.1f}% {:>10.3f} {:>11.2f} {:>11.2f} "
               "{:>7.2f} {:>6.1f}%", r.name, r.count, r.k, r.m, r.passes, r.plan(), 100 * r.zero / nb, 100 * r.low / nb,
               100 * r.high / nb, c / r.count, 100 * r.util / r.n / r.count, r.bytes / r.n / 1e6, c / hw.freq_hz * 1e6,
               bs * 1e6, c / hw.freq_hz / bs, 100 * r.flops_svla / r.flops_full);
    if (rtl) fmt::print(" {:>12.0f} {:>+6.2f}", r.rtl / r.n, 100 * (r.cycles - r.rtl) / r.rtl);
    fmt::print("\n");
    t.cycles += c;
    t.bytes += r.bytes / r.n;
    t.pre += r.pre / r.n; t.wload += r.wload / r.n; t.comp += r.comp / r.n;
    t.feat += r.feat / r.n; t.weight += r.weight / r.n; t.yprev += r.yprev / r.n;
    perf::Bounds b = r.bounds;
    const double inv = 1.0 / r.n;
    b.compute_s *= inv; b.dram_s *= inv; b.read_once_bytes *= inv; b.write_once_bytes *= inv; b.passes_4bit *= inv;
    t.b += b;
    ff += r.flops_full / r.n;
    fs += r.flops_svla / r.n;
    rc += r.rtl / std::max(1, r.n);
    mac += r.util / r.n / r.count * c;  // identical instances: their utilization is the row's
  }
  t.util = mac / t.cycles;
  fmt::print("{:<12} {:>4} {:>6} {:>6} {:>4} {:>4} {:>6} {:>6} {:>6} {:>12.0f} {:>6.1f}% {:>10.3f} {:>11.2f} {:>11.2f} {:>7.2f} {:>6.1f}%",
             "TOTAL", "", "", "", "", "", "", "", "", t.cycles, 100 * t.util, t.bytes / 1e6, t.seconds(hw) * 1e6,
             t.b.bound_s() * 1e6, t.seconds(hw) / t.b.bound_s(), 100 * fs / ff);
  if (rtl) fmt::print(" {:>12.0f} {:>+6.2f}", rc, 100 * (t.cycles - rc) / rc);
  fmt::print("\n  time at {:.0f} MHz: {:.4g} ms per {}; {}\n", hw.freq_hz / 1e6, t.seconds(hw) * 1e3,
             steps > 1 ? "step" : "frame", bound_line(t.b, t.seconds(hw), hw, t.bytes));
  if (steps > 1)
    fmt::print("  {} steps per frame: {:.4g} ms; compute bound {:.4g} ms, DRAM bound {:.4g} ms, time / max(bounds) = {:.2f}\n",
               steps, steps * t.seconds(hw) * 1e3, steps * t.b.compute_s * 1e3, steps * t.b.dram_s * 1e3,
               t.seconds(hw) / t.b.bound_s());
  print_split(t, hw);
  fmt::print("  sVLA {:.3g} GFLOP vs full-precision {:.3g} GFLOP per {}\n", fs / 1e9, ff / 1e9, steps > 1 ? "step" : "frame");
  return t;
}

// The physical limits of the workload, spelled out (the arithmetic of
// docs/perf_model.md, "Bounds").
void print_limits(const wl::Workload& w, const perf::BlockMix& mix, const std::string& mix_name) {
  double macs = 0, weights = 0;
  for (const auto& l : w.layers) {
    macs += static_cast<double>(w.tokens) * l.k * l.m;
    weights += static_cast<double>(l.k) * l.m;
  }
  const double mults = static_cast<double>(w.hw.top.lanes) * w.hw.top.pe_per_line * param::PE_G;
  const double passes = macs * (mix.low + 2 * mix.high);
  const double bw = w.hw.effective_dram().bytes_per_cycle * w.hw.freq_hz;
  fmt::print("physical limits per {} ({} mix {:.1f}/{:.1f}/{:.1f} %): {:.4g} weights, {:.4g} dense MACs, {:.4g} four-bit passes "
             "= dense x (low + 2 high); compute {:.4g} passes / ({:.0f} multipliers x {:.0f} MHz) = {:.4g} s; DRAM, weights "
             "read once at {:.1f} GB/s ({}): {:.4g} s (8-bit) / {:.4g} s (16-bit)\n",
             w.steps > 1 ? "step" : "frame", mix_name, 100 * mix.zero, 100 * mix.low, 100 * mix.high, weights, macs, passes,
             passes, mults, w.hw.freq_hz / 1e6, passes / (mults * w.hw.freq_hz), bw / 1e9, w.hw.dram.name, weights / bw,
             2 * weights / bw);
  // The floor this RTL's memory port sets (docs/arch.md "Memory port"): one
  // request of PortWords 64-byte words per cycle, whatever --ports says, so
  // the 16-bit weights alone take weights x 2 B / (64 W B x f) even if every
  // other cycle overlapped and the DRAM were faster.
  const int rtl_bytes = w.hw.top.port_words * param::MEM_W / 8;
  const double port_bw = static_cast<double>(rtl_bytes) * w.hw.freq_hz;
  const double compute_s = passes / (mults * w.hw.freq_hz);
  const double wport_s = 2 * weights / port_bw;
  const double need = 2 * weights / (1.15 * compute_s) / port_bw;
  fmt::print("port floor of this RTL (one request of PortWords = {} x 64 B per cycle = {:.1f} GB/s): the 16-bit weights alone take "
             "{:.4g} s = {:.2f} x the compute bound; a {} within 1.15 x the compute bound needs the weights streamed at {:.1f} "
             "GB/s = {:.2f} x that, overlapped with compute{}\n",
             w.hw.top.port_words, port_bw / 1e9, wport_s, wport_s / compute_s, w.steps > 1 ? "step" : "frame",
             2 * weights / (1.15 * compute_s) / 1e9, need,
             need > 1 ? ": NOT reachable with this port and DRAM" : "");
}

// --budget-kb: every split of an on-chip budget between the weight buffer
// (WbDepth entries per PE) and the block buffer (the rest, whole 147-bit
// entries per lane), each modelled on the whole workload with the headline
// mix; prints time, bounds and ratio per split and the best one. The Y_{t-1}
// FIFO and the result FIFOs are not counted (a few KB).
void print_budget(const wl::Workload& w, const perf::BlockMix& mix, const std::string& mix_name, double budget_kb) {
  const top::TopConfig base = w.hw.top;
  const double entry_bytes = base.bb_bytes() / base.bb_depth;  // one entry in every lane
  fmt::print("\non-chip budget {:.0f} KB = weight buffer + block buffer (mix '{}', {}):\n", budget_kb, mix_name, w.hw.dram.name);
  fmt::print("{:>8} {:>8} {:>9} {:>9} {:>10} {:>11} {:>9} {:>8} {:>9}\n", "WbDepth", "BbDepth", "WB KiB", "BB KB", "time ms",
             "compute ms", "DRAM ms", "x bound", "DRAM GB");
  double best_s = 0, best_ratio = 0;
  int best_wb = 0, best_bb = 0;
  for (int wb = 1;; ++wb) {
    top::TopConfig c = base;
    c.wb_depth = wb;
    const double left = budget_kb * 1e3 - c.wb_bytes();
    if (left < 2 * entry_bytes) break;
    c.bb_depth = static_cast<int>(left / entry_bytes);
    perf::HwConfig hw = w.hw;
    hw.top = c;
    std::map<std::pair<int64_t, int64_t>, std::pair<perf::LayerTiming, perf::Bounds>> seen;  // by (K, M)
    double cycles = 0, bytes = 0;
    perf::Bounds b;
    for (const auto& l : w.layers) {
      auto it = seen.find({l.k, l.m});
      if (it == seen.end())
        it = seen.emplace(std::make_pair(l.k, l.m), std::make_pair(perf::layer_timing({w.tokens, l.k, l.m}, mix, hw),
                                                                    perf::layer_bounds({w.tokens, l.k, l.m}, mix, hw))).first;
      cycles += static_cast<double>(it->second.first.cycles);
      bytes += static_cast<double>(it->second.first.dram_read_bytes + it->second.first.dram_write_bytes);
      b += it->second.second;
    }
    const double sec = w.steps * cycles / hw.freq_hz, ratio = cycles / hw.freq_hz / b.bound_s();
    fmt::print("{:>8} {:>8} {:>9.0f} {:>9.1f} {:>10.4g} {:>11.4g} {:>9.4g} {:>8.2f} {:>9.4g}\n", wb, c.bb_depth,
               c.wb_bytes() / 1024, c.bb_bytes() / 1e3, sec * 1e3, w.steps * b.compute_s * 1e3, w.steps * b.dram_s * 1e3,
               ratio, w.steps * bytes / 1e9);
    if (best_wb == 0 || sec < best_s) {
      best_s = sec;
      best_ratio = ratio;
      best_wb = wb;
      best_bb = c.bb_depth;
    }
  }
  if (best_wb == 0) throw std::invalid_argument(fmt::format("--budget-kb {}: no split leaves room for both buffers", budget_kb));
  fmt::print("best split within {:.0f} KB: WbDepth {} + BbDepth {}: {:.4g} ms per frame = {:.2f} x max(bounds)\n", budget_kb,
             best_wb, best_bb, best_s * 1e3, best_ratio);
}

// One RTL-timed point: each figure beside its bound and the ratio.
void print_rtl_point(const perf::DsePoint& p) {
  fmt::print("{:>7} {:>9} {:<12}", p.multipliers, p.lanes ? fmt::format("{} x {}", p.lanes, p.pe_per_line) : "-", p.dram);
  if (p.skipped()) {
    fmt::print(" skipped: {}\n", p.skip);
    return;
  }
  fmt::print(" {:>5} {:>3} {:>5}", fmt::format("{}x{}", p.hw.top.port_words, p.hw.top.channels),
             fmt::format("{}K", perf::read_bus_bits(p.hw.top) / 1024), p.hw.top.yf_depth);
  fmt::print(" {:>9.2f} {:>9.2f} {:>6.2f} | {:>7.2f} {:>8.2f} {:>8.2f} {:>8.2f} {:>6.2f} | {:>7.2f} {:>7.2f} {:>6.2f} | {:>6} {}\n",
             p.seconds * 1e3, p.bound_s * 1e3, p.ratio(), p.pre_s * 1e3, p.wload_s * 1e3, p.comp_s * 1e3, p.compute_s * 1e3,
             p.comp_s / p.compute_s, p.dram_bytes / 1e9, p.once_bytes / 1e9, p.dram_bytes / p.once_bytes, p.max_k_parts,
             p.meets ? "yes" : "no");
}

std::string rtl_answer_text(const perf::DsePoint& p, double target_ms) {
  const top::TopConfig& c = p.hw.top;
  return fmt::format("{} multipliers ({} lanes x {} PEs, {:.1f}x the paper's 8192), {} tokens, {:.1f} % zero, {}-bit weights, {} "
                     "({:.0f} GB/s; PortWords {} x {} memory channels = {}-bit read bus): RTL {:.2f} ms = {:.2f}x its {:.2f} ms bound "
                     "({:.2f}x the {:.2f} ms target); block buffer {} bits ({:.0f} KB), weight buffer {} bits ({:.0f} KiB), "
                     "Y_{{t-1}} FIFO {} words = {} bits ({} rows), ResDepth {}",
                     p.multipliers, p.lanes, p.pe_per_line, p.multipliers / 8192.0, p.tokens, 100 * p.zero, p.weight_bits,
                     p.dram, p.dram_gbps, c.port_words, c.channels, perf::read_bus_bits(c), p.seconds * 1e3, p.ratio(),
                     p.bound_s * 1e3, p.seconds * 1e3 / target_ms, target_ms, std::llround(c.bb_bytes() * 8), c.bb_bytes() / 1e3,
                     std::llround(c.wb_bytes() * 8), c.wb_bytes() / 1024, c.yf_depth, int64_t{c.yf_depth} * param::MEM_W,
                     perf::dse_yf_rows(c), c.res_depth);
}

// Every read port the sweep timed for p (perf::dse_port_candidates), each
// beside p's bound; the chosen one marked.
void print_port_sweep(const perf::DsePoint& p) {
  fmt::print("  read ports timed for {} x {} at {} (bound {:.2f} ms):\n", p.lanes, p.pe_per_line, p.dram, p.bound_s * 1e3);
  for (const perf::DsePort& q : p.port_sweep) {
    const bool chosen = q.port_words == p.hw.top.port_words && q.channels == p.hw.top.channels && q.yf_depth == p.hw.top.yf_depth;
    fmt::print("  {} PortWords {:>2} x {} channels = {:>5}-bit read bus, Y_{{t-1}} FIFO {:>4} words ({:>6} bits): ", chosen ? "*" : " ",
               q.port_words, q.channels, q.bus_bits, q.yf_depth, q.yf_bits);
    if (!q.skip.empty()) fmt::print("skipped: {}\n", q.skip);
    else
      fmt::print("{:.2f} ms = {:.2f}x (PRE {:.2f}, WLOAD {:.2f}, COMP {:.2f} ms = {:.2f}x the compute bound)\n", q.seconds * 1e3,
                 q.seconds / p.bound_s, q.pre_s * 1e3, q.wload_s * 1e3, q.comp_s * 1e3, q.comp_s / p.compute_s);
  }
}

// The RTL-timed design space (perf::DseTiming::kRtl, docs/perf_model.md): the
// operating point's grid (every multiplier count at every DRAM), the smallest
// design the RTL reaches there and over the whole table, and what was
// skipped or ruled out by the bound.
void print_dse_rtl(const std::vector<perf::LayerShape>& layers, const wl::Workload& w, const perf::DseAxes& ax0, double target_ms) {
  perf::DseAxes ax = ax0;
  ax.timing = perf::DseTiming::kRtl;
  ax.top = w.hw.top;  // the workload's buffers (default: rtl/specvla_params.vh); lanes x PEs from perf::dse_array
  const double target = target_ms * 1e-3;
  fmt::print("\nRTL-timed design space (perf::DseTiming::kRtl): every candidate timed by perf::layer_timing (the RTL's dataflow, "
             "host plan top::plan_layer) on the array its multipliers map to (perf::dse_array: lanes from 8 doubled until PEs "
             "per line <= 255), buffers at {} entries per lane / {} per PE (block / weight buffer), ResDepth {} and YfDepth {} "
             "at {} PEs per line, ResDepth scaled with the PEs per line above that, the Y_{{t-1}} FIFO sized in rows; the read "
             "port chosen by the same timing (perf::dse_port_candidates: PortWords {} .. lanes, each on the channels that carry "
             "the DRAM, the FIFO at 1x and 2x its rows; 'port' = PortWords x channels, the read bus in Kbit, YfDepth words); "
             "each figure beside its bound and the ratio\n",
             ax.top.bb_depth, ax.top.wb_depth, ax.top.res_depth, ax.top.yf_depth, ax.top.pe_per_line, ax.top.port_words);
  perf::DseAxes here = ax;
  here.tokens = {w.tokens};
  here.zero = {ax.base.zero};
  here.weight_bits = {16};
  fmt::print("at this workload's operating point ({} tokens, {:.1f} % zero, 16-bit weights), target {:.2f} ms:\n", w.tokens,
             100 * ax.base.zero, target_ms);
  fmt::print("{:>7} {:>9} {:<12} {:>5} {:>3} {:>5} {:>9} {:>9} {:>6} | {:>7} {:>8} {:>8} {:>8} {:>6} | {:>7} {:>7} {:>6} | {:>6} {}\n",
             "mult", "array", "DRAM", "port", "bus", "yf", "RTL ms", "bound ms", "x", "PRE ms", "WLOAD ms", "COMP ms", "comp bd", "x", "DRAM GB", "once GB", "x",
             "passes", "meets");
  std::vector<int64_t> mults = ax.multipliers;
  std::sort(mults.begin(), mults.end());
  for (int64_t m : mults)
    for (const auto& d : ax.drams) print_rtl_point(perf::dse_point(layers, m, ax.base.zero, w.tokens, d, 16, target, here));
  const auto at = perf::dse_smallest(layers, target, here);
  if (at) {
    fmt::print("smallest design the RTL reaches {:.2f} ms at the operating point: {}\n", target_ms, rtl_answer_text(*at, target_ms));
    print_port_sweep(*at);
  } else
    fmt::print("no design of the axis reaches {:.2f} ms on the RTL at the operating point\n", target_ms);
  perf::DseAxes here_bound = here;
  here_bound.timing = perf::DseTiming::kBound;
  const auto bound = perf::dse_smallest(layers, target, here_bound);
  if (bound) {
    const perf::DsePoint r = perf::dse_point(layers, bound->multipliers, bound->zero, bound->tokens, bound->dram, 16, target, here);
    fmt::print("the bound mode's answer there: {} multipliers ({} x {}) at {}, bound {:.2f} ms; on the RTL {}\n",
               bound->multipliers, bound->lanes, bound->pe_per_line, bound->dram, bound->bound_s * 1e3,
               r.skipped() ? "skipped: " + r.skip : fmt::format("{:.2f} ms = {:.2f}x it: {}", r.seconds * 1e3, r.ratio(),
                                                               rtl_answer_text(r, target_ms)));
    if (!r.skipped()) print_port_sweep(r);
  }
  perf::DseLog log;
  const auto best = perf::dse_smallest(layers, target, ax, &log);
  if (best)
    fmt::print("smallest design the RTL reaches {:.2f} ms over the table: {}\n", target_ms, rtl_answer_text(*best, target_ms));
  else
    fmt::print("no design of the table reaches {:.2f} ms on the RTL\n", target_ms);
  std::map<std::string, int> why;
  for (const auto& p : log.skipped) ++why[p.skip];
  fmt::print("table search: {} points timed on the RTL, {} ruled out by their bound (the RTL is never faster), {} skipped{}",
             log.timed, log.ruled_out, log.skipped.size(), why.empty() ? "\n" : ":");
  for (const auto& [reason, n] : why) fmt::print(" {} x '{}'", n, reason);
  if (!why.empty()) fmt::print("\n");
}

struct DseOpts {
  bool on = false;
  double target_ms = perf::PAPER_SVLA_CALL_S * 1e3;
};

void print_dse(const wl::Workload& w, const DseOpts& o) {
  std::vector<perf::LayerShape> layers;
  for (const auto& l : w.layers) layers.push_back({w.tokens, l.k, l.m});
  perf::DseAxes ax;
  ax.freq_hz = w.hw.freq_hz;
  ax.steps = w.steps;
  if (w.has_mix) ax.base = w.mix;
  if (w.steps > 1) ax.tokens = {w.tokens};  // decode: one row per step, not a choice
  else if (std::find(ax.tokens.begin(), ax.tokens.end(), w.tokens) == ax.tokens.end()) ax.tokens.insert(ax.tokens.begin(), w.tokens);
  const double target = o.target_ms * 1e-3;
  const auto rows = perf::dse_table(layers, target, ax);
  fmt::print("\ndesign space for '{}' ({} step{}): what reaches {:.2f} ms{} with an ideal dataflow (every multiplier busy, "
             "every byte read once; latency = sum over layers of max(compute bound, DRAM bound)); the current RTL is "
             "the table above\n", w.name, w.steps, w.steps > 1 ? "s" : "", o.target_ms,
             std::abs(target - perf::PAPER_SVLA_CALL_S) < 1e-9 ? " (the paper's ~27 ms per sVLA call: A100 OpenVLA 0.24 s / 8.78)" : "");
  // One line per (tokens, zero share, weight bits), one column per DRAM:
  // the fewest multipliers that reach the target and the latency they give,
  // or "no" and the latency at the most multipliers (the DRAM bound then).
  fmt::print("{:>6} {:>6} {:>5}", "tokens", "zero%", "wbits");
  for (const auto& d : ax.drams) {
    const auto p0 = perf::dse_point(layers, 8192, 0, w.tokens, d, 16, target, ax);
    fmt::print(" | {:<27}", fmt::format("{} {:.0f} GB/s {}p", d, p0.dram_gbps, p0.ports));
  }
  fmt::print("\n");
  for (int64_t t : ax.tokens)
    for (double z : ax.zero)
      for (int wb : ax.weight_bits) {
        fmt::print("{:>6} {:>6.1f} {:>5}", t, 100 * z, wb);
        for (const auto& d : ax.drams)
          for (const auto& p : rows)
            if (p.tokens == t && p.zero == z && p.weight_bits == wb && p.dram == d)
              fmt::print(" | {:<27}", p.meets ? fmt::format("{:>7} mult = {:5.2f} ms", p.multipliers, p.seconds * 1e3)
                                              : fmt::format("    no: {:.4g} ms ({})", p.seconds * 1e3,
                                                            p.dram_s >= p.compute_s ? "DRAM" : "compute"));
        fmt::print("\n");
      }
  int n = 0;
  for (const auto& p : rows) n += p.meets;
  fmt::print("{} of {} combinations reach {:.2f} ms (the fewest multipliers of {{", n, rows.size(), o.target_ms);
  for (size_t i = 0; i < ax.multipliers.size(); ++i) fmt::print("{}{}", i ? ", " : "", ax.multipliers[i]);
  fmt::print("}} that do; 'no': the latency with the most, and which bound sets it)\n");
  const auto best = perf::dse_smallest(layers, target, ax);
  if (best)
    fmt::print("smallest configuration that reaches {:.2f} ms: {} multipliers ({} PEs of 32, {:.1f}x the paper's 8192), {} tokens, "
               "{:.1f} % zero blocks, {}-bit weights, {} ({:.0f} GB/s, {} ports of 64 B): latency {:.2f} ms (compute {:.2f}, DRAM {:.2f})\n",
               o.target_ms, best->multipliers, best->multipliers / param::PE_G, best->multipliers / 8192.0, best->tokens,
               100 * best->zero, best->weight_bits, best->dram, best->dram_gbps, best->ports, best->seconds * 1e3,
               best->compute_s * 1e3, best->dram_s * 1e3);
  else
    fmt::print("no combination of the table reaches {:.2f} ms\n", o.target_ms);
  perf::DseAxes here = ax;  // the paper's operating point: its tokens and block mix, 16-bit weights
  here.tokens = {w.tokens};
  here.zero = {ax.base.zero};
  here.weight_bits = {16};
  const auto at = perf::dse_smallest(layers, target, here);
  if (at)
    fmt::print("at this workload's operating point ({} tokens, {:.1f} % zero, 16-bit weights): {} multipliers ({:.0f}x the paper's) "
               "and {} ({} ports): {:.2f} ms\n", w.tokens, 100 * ax.base.zero, at->multipliers, at->multipliers / 8192.0,
               at->dram, at->ports, at->seconds * 1e3);
  else
    fmt::print("at this workload's operating point ({} tokens, {:.1f} % zero, 16-bit weights) nothing in the table reaches it\n",
               w.tokens, 100 * ax.base.zero);
  const auto paper = perf::dse_point(layers, 8192, ax.base.zero, w.tokens, "hbm2e", 16, target, ax);
  fmt::print("the paper's configuration (8192 multipliers, {} tokens, {:.1f} % zero, 16-bit weights) even at hbm2e: {:.1f} ms "
             "(compute {:.1f}, DRAM {:.1f}) = {:.1f}x the target: {}\n", w.tokens, 100 * ax.base.zero, paper.seconds * 1e3,
             paper.compute_s * 1e3, paper.dram_s * 1e3, paper.seconds / target, paper.meets ? "reachable" : "NOT reachable");
  print_dse_rtl(layers, w, ax, o.target_ms);
}

// The memory system line: the DRAM, the port, and whether the port clips it.
void print_memory(const perf::HwConfig& hw) {
  bool clipped = false;
  const perf::DramConfig e = hw.effective_dram(&clipped);
  const int rtl_bytes = hw.top.port_words * param::MEM_W / 8;
  fmt::print("memory: DRAM {} sustains {:.1f} B/cycle = {:.1f} GB/s (latency {} cycles; {}); port {} x {} B = {:.1f} GB/s "
             "(RTL PortWords = {}: {} B per request){}\n",
             hw.dram.name, hw.dram.bytes_per_cycle, hw.dram.bytes_per_cycle * hw.freq_hz / 1e9, hw.dram.latency,
             hw.dram.source, hw.port.count, hw.port_width(), hw.port_bytes_per_cycle() * hw.freq_hz / 1e9,
             hw.top.port_words, rtl_bytes,
             clipped ? fmt::format(": CLIPPED to the port's {:.1f} GB/s (the default; --no-clip refuses it; {} ports would carry it)",
                                   e.bytes_per_cycle * hw.freq_hz / 1e9, hw.ports_needed())
                     : "");
  if (hw.port_bytes_per_cycle() > rtl_bytes)
    fmt::print("  note: the RTL (rtl/specvla_top.v) issues at most one request of {} x 64 B words ({} B) per cycle; more port "
               "bandwidth only lifts the bound here, not the modelled time\n", hw.top.port_words, rtl_bytes);
}

perf::BlockMix generator_mix(const wl::Workload& w, int64_t k) {
  wl::FrameGen g = w.gen;
  g.count = 2;
  const wl::Frames fr = wl::generate_frames(g, w.tokens, k);
  FeatMat a(w.tokens, k), b(w.tokens, k);
  for (int64_t n = 0; n < w.tokens; ++n)
    for (int64_t i = 0; i < k; ++i) {
      a(n, i) = feature_to_fixed(fr[1](n, i));
      b(n, i) = feature_to_fixed(fr[0](n, i));
    }
  PreprocConfig pp;
  pp.tz = encode_tz(w.t_z);
  pp.th = encode_th(w.t_h);
  const auto qs = choose_quant_step(w.step > 0 ? w.step : w.t_h / 128);
  pp.qm = qs.m;
  pp.qsh = qs.sh;
  const auto qr = quantize_residual(a, b, pp);
  double z = 0, lo = 0, hi = 0;
  for (int n = 0; n < qr.rows; ++n)
    for (int bb = 0; bb < qr.blocks_per_row(); ++bb) {
      const auto cl = static_cast<BlockClass>(qr.cls(n, bb));
      (cl == BlockClass::Zero ? z : cl == BlockClass::Low ? lo : hi) += 1;
    }
  const double tot = z + lo + hi;
  return perf::BlockMix{z / tot, lo / tot, hi / tot};
}

std::vector<Row> empty_rows(const wl::Workload& w) {
  std::vector<Row> rows(w.layers.size());
  for (size_t i = 0; i < w.layers.size(); ++i) {
    rows[i].name = w.layers[i].name;
    rows[i].k = w.layers[i].k;
    rows[i].m = w.layers[i].m;
  }
  return rows;
}

// One perf-only table: every layer with the given mix (or the generator's at
// its width when mix is null).
Totals perf_table(const wl::Workload& w, const perf::BlockMix* mix, const std::string& title) {
  std::vector<Row> rows = empty_rows(w);
  std::map<int64_t, perf::BlockMix> mixes;
  std::map<std::tuple<int64_t, int64_t, double, double, double>, top::PlanChoice> plans;
  for (size_t i = 0; i < w.layers.size(); ++i) {
    const auto& l = w.layers[i];
    perf::BlockMix mx;
    if (mix) {
      mx = *mix;
    } else {
      auto it = mixes.find(l.k);
      if (it == mixes.end()) it = mixes.emplace(l.k, generator_mix(w, l.k)).first;
      mx = it->second;
    }
    // Identical layers ("repeat") are planned and timed once.
    const auto key = std::make_tuple(l.k, l.m, mx.zero, mx.low, mx.high);
    auto pit = plans.find(key);
    if (pit == plans.end()) pit = plans.emplace(key, top::plan_layer({w.tokens, l.k, l.m}, mx, w.hw)).first;
    const perf::LayerTiming& t = pit->second.timing;
    const double nb = static_cast<double>(w.tokens) * ((l.k + param::BLOCK - 1) / param::BLOCK);
    Row& r = rows[i];
    r.zero = mx.zero * nb; r.low = mx.low * nb; r.high = mx.high * nb;
    r.set_plan(t);
    r.cycles = static_cast<double>(t.cycles);
    r.util = t.pe_util;
    r.bytes = static_cast<double>(t.dram_read_bytes + t.dram_write_bytes);
    r.flops_full = t.flops_full;
    r.flops_svla = t.flops_svla;
    r.bounds = perf::layer_bounds({w.tokens, l.k, l.m}, mx, w.hw);
    r.add_split(t);
    r.n = 1;
  }
  return print_table(rows, w.hw, false, title, w.steps);
}

int run_golden(const wl::Workload& w, bool rtl) {
  const top::TopConfig& c = w.hw.top;
  std::vector<Row> rows = empty_rows(w);
  const auto net = wl::make_network(w, w.gen.seed);
  const wl::Frames fr = w.frames_file.empty() ? wl::generate_frames(w.gen, w.tokens, w.layers[0].k)
                                              : wl::load_frames(w.frames_file, w.tokens, w.layers[0].k);
  std::unique_ptr<top::tb::TopEngine<Vtop_l2p4>> rtl_engine;
  wl::Engine eng;
  if (rtl) {
    const top::TopConfig rc = top::tb::l2p4_config();
    if (c.lanes != rc.lanes || c.pe_per_line != rc.pe_per_line || c.bb_depth != rc.bb_depth ||
        c.wb_depth != rc.wb_depth || c.max_out != rc.max_out || c.yf_depth != rc.yf_depth)
      throw std::runtime_error("--rtl: the workload's hw must be lanes 2, pe_per_line 4, bb_depth 16, wb_depth 4, max_out 8, yf_depth 4 (the Verilated configuration)");
    if (w.hw.dram.name != "ideal") throw std::runtime_error("--rtl: use the 'ideal' DRAM (the testbench memory)");
    top::tb::MemTiming mt;
    mt.latency = w.hw.dram.latency;
    rtl_engine = std::make_unique<top::tb::TopEngine<Vtop_l2p4>>("workload_" + w.name, rc, mt, false, false);
    eng = rtl_engine->engine();
  }
  const wl::SequenceReport rep = wl::run_sequence(w, net, fr, rtl ? &eng : nullptr);
  if (!rep.mismatch.empty()) {
    fmt::print(stderr, "RTL MISMATCH: {}\n", rep.mismatch);
    return 3;
  }
  // Steady frames (not refresh) averaged; refresh frames reported apart.
  std::vector<Row> refresh = rows;
  for (const auto& s : rep.steps) {
    Row& r = s.refresh ? refresh[static_cast<size_t>(s.layer)] : rows[static_cast<size_t>(s.layer)];
    r.zero += s.zero; r.low += s.low; r.high += s.high;
    r.set_plan(s.timing);
    r.cycles += static_cast<double>(s.timing.cycles);
    r.util += s.timing.pe_util;
    r.bytes += static_cast<double>(s.timing.dram_read_bytes + s.timing.dram_write_bytes);
    r.flops_full += s.timing.flops_full;
    r.flops_svla += s.timing.flops_svla;
    r.rtl += static_cast<double>(s.rtl_cycles);
    r.add_split(s.timing);
    const double nb = static_cast<double>(s.zero + s.low + s.high);
    const auto& l = w.layers[static_cast<size_t>(s.layer)];
    r.bounds += perf::layer_bounds({w.tokens, l.k, l.m}, perf::BlockMix{s.zero / nb, s.low / nb, s.high / nb}, w.hw, s.refresh);
    ++r.n;
  }
  if (rows[0].n > 0)
    print_table(rows, w.hw, rtl, fmt::format("steady frames (golden model{}; averaged over {} frames):", rtl ? " = RTL, bit-exact" : "", rows[0].n), 1);
  print_table(refresh, w.hw, rtl, fmt::format("refresh frames (X_(t-1) = 0; {} frames):", refresh[0].n), 1);
  fmt::print("drift of the last layer's Y_t from the float network (rms / rms(y)):");
  for (const auto& s : rep.steps)
    if (s.layer + 1 == static_cast<int>(w.layers.size())) fmt::print(" {:.4f}{}", s.drift_rms / s.ref_rms, s.refresh ? "R" : "");
  fmt::print("\n");
  if (rtl) {
    fmt::print("RTL: every Y_t of {} layer steps bit-exact with the golden model\n", rep.steps.size());
    double worst = 0;
    for (const auto& s : rep.steps)
      worst = std::max(worst, std::abs(static_cast<double>(s.timing.cycles) - static_cast<double>(s.rtl_cycles)) /
                                  static_cast<double>(s.rtl_cycles));
    const bool ok = worst == 0;  // the testbench memory is deterministic: the model is exact
    fmt::print("performance model vs RTL cycles: max |error| {:.2f} % over {} layer steps ({})\n", 100 * worst,
               rep.steps.size(), ok ? "exact, to the cycle" : "NOT EXACT");
    if (!ok) return 4;
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"Run a named SpecVLA workload through the golden model, the performance model and (--rtl) the RTL"};
  std::string name, dir = SPECVLA_WORKLOAD_DIR, dram, ports;
  bool rtl = false, perf_only = false, clip = false, no_clip = false;
  int frames = 0, port_bytes = 0, bb_depth = 0, wb_depth = 0, yf_depth = 0, pe_per_line = 0, lanes = 0, port_words = 0;
  int channels = 0;
  double max_macs = 2e9;
  DseOpts dse;
  double budget_kb = 0;
  app.add_option("workload", name, "workload name (workloads/<name>.json) or a path to a .json file")->required();
  app.add_option("--dir", dir, "workload directory");
  app.add_flag("--rtl", rtl, "also run the Verilated top (2 lanes x 4 PEs; small workloads only)");
  app.add_flag("--perf-only", perf_only, "skip the golden model (block mix from the generator)");
  app.add_option("--frames", frames, "override the number of generated frames")->check(CLI::Range(1, 10000));
  app.add_option("--dram", dram, "DRAM preset: ideal, ddr4-3200, lpddr4-4266, lpddr5-6400, hbm2e");
  app.add_option("--port-words", port_words, "override hw.port_words: the RTL's PortWords, 64-byte words per read request "
                 "(power of two, <= lanes; default 8 = 512 B/cycle)")->check(CLI::Range(1, 1 << 20));
  app.add_option("--channels", channels, "override hw.channels: the RTL's memory channels (1 .. pe_per_line; "
                 "docs/arch.md \"Memory channels\"; default 1)")->check(CLI::Range(1, 1 << 20));
  app.add_option("--ports", ports, "memory ports of --port-bytes each, for the bounds and the clip (a number, or 'auto': the "
                 "fewest that carry the DRAM); the modelled time stays that of the RTL's one port");
  app.add_option("--port-bytes", port_bytes, "bytes per port and cycle (a multiple of 64; default PortWords x 64)")
      ->check(CLI::Range(1, 1 << 20));
  app.add_flag("--clip", clip, "run a DRAM faster than the port at the port's bandwidth, shown as CLIPPED (the default)");
  app.add_flag("--no-clip", no_clip, "refuse a DRAM faster than the port (exit 2, naming both bandwidths)")->excludes("--clip");
  app.add_option("--lanes", lanes, "override hw.lanes")->check(CLI::Range(1, 1 << 20));
  app.add_option("--pe-per-line", pe_per_line, "override hw.pe_per_line")->check(CLI::Range(1, 1 << 20));
  app.add_option("--bb-depth", bb_depth, "override hw.bb_depth (block buffer entries per lane)")->check(CLI::Range(1, 1 << 20));
  app.add_option("--wb-depth", wb_depth, "override hw.wb_depth (weight buffer entries per PE)")->check(CLI::Range(1, 1 << 20));
  app.add_option("--yf-depth", yf_depth, "override hw.yf_depth (Y_(t-1) prefetch words)")->check(CLI::Range(1, 1 << 20));
  app.add_flag("--dse", dse.on, "also print the design-space table for a target latency");
  app.add_option("--target-ms", dse.target_ms, "--dse target latency in ms (default: the paper's ~27.3 ms per sVLA call)")
      ->check(CLI::PositiveNumber);
  app.add_option("--budget-kb", budget_kb, "also model every split of this on-chip budget (KB) between the weight and block buffers")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-macs", max_macs, "largest workload (MACs per frame) the golden model runs");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is 0; every usage error exits 2, like a bad workload
  }
  // CLI::PositiveNumber lets NaN through (every comparison with it is false).
  if (!std::isfinite(dse.target_ms) || dse.target_ms <= 0)
    throw std::invalid_argument(fmt::format("--target-ms {} must be a positive number of milliseconds", dse.target_ms));
  if (std::isnan(budget_kb)) throw std::invalid_argument("--budget-kb nan must be a positive number of KB");
  wl::Workload w = wl::load_workload(name, dir);
  if (frames > 0) w.gen.count = frames;
  if (!dram.empty()) w.hw.dram = perf::dram_preset(dram, w.hw.freq_hz);
  if (lanes) w.hw.top.lanes = lanes;
  if (pe_per_line) w.hw.top.pe_per_line = pe_per_line;
  if (bb_depth) w.hw.top.bb_depth = bb_depth;
  if (wb_depth) w.hw.top.wb_depth = wb_depth;
  if (yf_depth) w.hw.top.yf_depth = yf_depth;
  if (port_words) w.hw.top.port_words = port_words;
  if (channels) w.hw.top.channels = channels;
  if (port_bytes) w.hw.port.width_bytes = port_bytes;
  if (ports == "auto") {
    w.hw.port.count = w.hw.ports_needed();
  } else if (!ports.empty()) {
    try {
      size_t pos = 0;
      w.hw.port.count = std::stoi(ports, &pos);
      if (pos != ports.size()) throw std::invalid_argument(ports);
    } catch (const std::exception&) {
      throw std::invalid_argument(fmt::format("--ports '{}' must be a number or 'auto'", ports));
    }
  }
  w.hw.port.clip = !no_clip;  // a DRAM faster than the port runs at the port and says CLIPPED
  w.hw.check();  // a DRAM the port cannot carry, bad sizes: the message names the limit
  double macs = 0;
  for (const auto& l : w.layers) macs += static_cast<double>(w.tokens) * l.k * l.m;
  const bool golden = !perf_only && w.chain && !w.has_mix && w.steps == 1 && macs <= max_macs;
  if (rtl && !golden) throw std::runtime_error("--rtl needs a chained workload small enough for the golden model");
  const top::TopConfig& c = w.hw.top;
  fmt::print("workload '{}': {} layers{}, {} tokens, {:.3g} MACs per {}; hw {} lanes x {} PEs x {} mult, block buffer {:.1f} KB, "
             "weight buffer {:.0f} KiB, {:.0f} MHz\n",
             w.name, w.layers.size(), w.steps > 1 ? fmt::format(" x {} steps", w.steps) : "", w.tokens, macs,
             w.steps > 1 ? "step" : "frame", c.lanes, c.pe_per_line, param::PE_G, c.bb_bytes() / 1e3, c.wb_bytes() / 1024,
             w.hw.freq_hz / 1e6);
  print_memory(w.hw);
  if (golden) return run_golden(w, rtl);
  // Perf only: one table per fixed mix (the first is the headline), or the
  // generator's block statistics at each layer's width.
  struct Summary {
    std::string name;
    Totals t;
  };
  std::vector<Summary> sums;
  if (w.has_mix) {
    for (size_t i = 0; i < w.mixes.size(); ++i) {
      const auto& m = w.mixes[i];
      if (i == 0) print_limits(w, m.mix, m.name);
      sums.push_back({m.name, perf_table(w, &m.mix, fmt::format("{}one {} (performance model of the RTL; block mix '{}': {:.1f}/{:.1f}/{:.1f} % "
                                                                 "zero/low/high{}{}):", i == 0 ? "HEADLINE: " : "\n",
                                                                 w.steps > 1 ? "decode step" : "steady frame", m.name,
                                                                 100 * m.mix.zero, 100 * m.mix.low, 100 * m.mix.high,
                                                                 m.source.empty() ? "" : "; ", m.source))});
    }
  } else {
    sums.push_back({"generator", perf_table(w, nullptr, "one steady frame (performance model; block mix from the frame generator):")});
  }
  const int st = w.steps;
  fmt::print("\nsummary per frame{} ({}):\n", st > 1 ? fmt::format(" ({} steps)", st) : "", w.hw.dram.name);
  fmt::print("{:<12} {:>11} {:>11} {:>11} {:>9} {:>10} {:>10} {:>8} {:>7}\n", "mix", "time ms", "compute ms", "DRAM ms",
             "x bound", "DRAM GB", "once GB", "x once", "PEutil");
  for (const auto& s : sums)
    fmt::print("{:<12} {:>11.4g} {:>11.4g} {:>11.4g} {:>9.2f} {:>10.4g} {:>10.4g} {:>8.2f} {:>6.1f}%\n", s.name,
               st * s.t.seconds(w.hw) * 1e3, st * s.t.b.compute_s * 1e3, st * s.t.b.dram_s * 1e3,
               s.t.seconds(w.hw) / s.t.b.bound_s(), st * s.t.bytes / 1e9, st * s.t.b.once_bytes() / 1e9,
               s.t.bytes / s.t.b.once_bytes(), 100 * s.t.util);
  if (dse.on) print_dse(w, dse);
  if (budget_kb > 0) {
    if (!w.has_mix) throw std::invalid_argument("--budget-kb needs a workload with fixed block mixes");
    print_budget(w, w.mixes[0].mix, w.mixes[0].name, budget_kb);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "specvla_workload: error: {}\n", e.what());
    return 2;
  }
}
