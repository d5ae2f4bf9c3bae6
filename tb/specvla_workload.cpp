// specvla_workload: runs a named workload (workloads/<name>.json) through the
// golden model and the performance model and, with --rtl, the Verilated
// accelerator top (2 lanes x 4 PEs; small workloads only), and prints a
// per-layer table. Perf-only workloads ("chain": false, a fixed "mix", or
// shapes beyond --max-macs) take their block statistics from the fixed mix or
// from the frame generator at each layer's width.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "Vtop_l2p4.h"
#include "specvla/workload.hpp"
#include "top_engine.hpp"

using namespace specvla;

namespace {

struct Row {
  std::string name;
  int64_t k = 0, m = 0;
  int64_t passes = 1;                  // host K split (top::k_slices)
  double zero = 0, low = 0, high = 0;  // block counts (summed over the frames averaged)
  double cycles = 0, util = 0, bytes = 0, flops_full = 0, flops_svla = 0, rtl = 0;
  int n = 0;
};

void print_table(const std::vector<Row>& rows, const perf::HwConfig& hw, bool rtl, const std::string& what) {
  fmt::print("{}\n", what);
  fmt::print("{:<16} {:>6} {:>6} {:>4} {:>6} {:>6} {:>6} {:>12} {:>7} {:>10} {:>10} {:>7}{}\n", "layer", "K", "M",
             "pass", "zero%", "low%", "high%", "cycles", "PEutil", "DRAM MB", "time us", "FLOPs%",
             rtl ? "   rtl cycles   err%" : "");
  double cyc = 0, bytes = 0, ff = 0, fs = 0, rc = 0, mac_util = 0;
  for (const Row& r : rows) {
    const double nb = r.zero + r.low + r.high;
    const double c = r.cycles / r.n;
    fmt::print("{:<16} {:>6} {:>6} {:>4} {:>6.1f} {:>6.1f} {:>6.1f} {:>12.0f} {:>6.1f}% {:>10.3f} {:>10.2f} {:>6.1f}%", r.name,
               r.k, r.m, r.passes, 100 * r.zero / nb, 100 * r.low / nb, 100 * r.high / nb, c, 100 * r.util / r.n,
               r.bytes / r.n / 1e6, c / hw.freq_hz * 1e6, 100 * r.flops_svla / r.flops_full);
    if (rtl) fmt::print(" {:>12.0f} {:>+6.2f}", r.rtl / r.n, 100 * (r.cycles - r.rtl) / r.rtl);
    fmt::print("\n");
    cyc += c;
    bytes += r.bytes / r.n;
    ff += r.flops_full / r.n;
    fs += r.flops_svla / r.n;
    rc += r.rtl / std::max(1, r.n);
    mac_util += r.util / r.n * c;
  }
  fmt::print("{:<16} {:>6} {:>6} {:>4} {:>6} {:>6} {:>6} {:>12.0f} {:>6.1f}% {:>10.3f} {:>10.2f} {:>6.1f}%", "TOTAL", "", "",
             "", "", "", "", cyc, 100 * mac_util / cyc, bytes / 1e6, cyc / hw.freq_hz * 1e6, 100 * fs / ff);
  if (rtl) fmt::print(" {:>12.0f} {:>+6.2f}", rc, 100 * (cyc - rc) / rc);
  fmt::print("\n  time at {:.0f} MHz: {:.3f} ms per frame; sVLA {:.3g} GFLOP vs full-precision {:.3g} GFLOP\n",
             hw.freq_hz / 1e6, cyc / hw.freq_hz * 1e3, fs / 1e9, ff / 1e9);
}

int run(int argc, char** argv) {
  CLI::App app{"Run a named SpecVLA workload through the golden model, the performance model and (--rtl) the RTL"};
  std::string name, dir = SPECVLA_WORKLOAD_DIR, dram;
  bool rtl = false, perf_only = false;
  int frames = 0;
  double max_macs = 2e9;
  app.add_option("workload", name, "workload name (workloads/<name>.json) or a path to a .json file")->required();
  app.add_option("--dir", dir, "workload directory");
  app.add_flag("--rtl", rtl, "also run the Verilated top (2 lanes x 4 PEs; small workloads only)");
  app.add_flag("--perf-only", perf_only, "skip the golden model (block mix from the generator)");
  app.add_option("--frames", frames, "override the number of generated frames")->check(CLI::Range(1, 10000));
  app.add_option("--dram", dram, "DRAM preset: ideal, ddr4-3200, lpddr4-4266, lpddr5-6400");
  app.add_option("--max-macs", max_macs, "largest workload (MACs per frame) the golden model runs");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  wl::Workload w = wl::load_workload(name, dir);
  if (frames > 0) w.gen.count = frames;
  if (!dram.empty()) w.hw.dram = perf::dram_preset(dram, w.hw.freq_hz);
  double macs = 0;
  for (const auto& l : w.layers) macs += static_cast<double>(w.tokens) * l.k * l.m;
  const bool golden = !perf_only && w.chain && !w.has_mix && macs <= max_macs;
  if (rtl && !golden) throw std::runtime_error("--rtl needs a chained workload small enough for the golden model");
  const top::TopConfig& c = w.hw.top;
  fmt::print("workload '{}': {} layers, {} tokens, {:.3g} MACs per frame; hw {} lanes x {} PEs x {} mult, block buffer {:.1f} KB, "
             "weight buffer {:.0f} KiB; DRAM {} ({:.1f} B/cycle, latency {} cycles; {})\n",
             w.name, w.layers.size(), w.tokens, macs, c.lanes, c.pe_per_line, param::PE_G, c.bb_bytes() / 1e3,
             c.wb_bytes() / 1024, w.hw.dram.name, w.hw.dram.bytes_per_cycle, w.hw.dram.latency, w.hw.dram.source);
  std::vector<Row> rows(w.layers.size());
  for (size_t i = 0; i < w.layers.size(); ++i) {
    rows[i].name = w.layers[i].name;
    rows[i].k = w.layers[i].k;
    rows[i].m = w.layers[i].m;
  }
  if (golden) {
    const auto net = wl::make_network(w, w.gen.seed);
    const wl::Frames fr = w.frames_file.empty() ? wl::generate_frames(w.gen, w.tokens, w.layers[0].k)
                                                : wl::load_frames(w.frames_file, w.tokens, w.layers[0].k);
    std::unique_ptr<top::tb::TopEngine<Vtop_l2p4>> rtl_engine;
    wl::Engine eng;
    if (rtl) {
      top::TopConfig rc;
      rc.lanes = 2; rc.pe_per_line = 4; rc.bb_depth = 16; rc.wb_depth = 4; rc.max_out = 8; rc.yf_depth = 4;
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
      r.passes = s.k_parts;
      r.cycles += static_cast<double>(s.timing.cycles);
      r.util += s.timing.pe_util;
      r.bytes += static_cast<double>(s.timing.dram_read_bytes + s.timing.dram_write_bytes);
      r.flops_full += s.timing.flops_full;
      r.flops_svla += s.timing.flops_svla;
      r.rtl += static_cast<double>(s.rtl_cycles);
      ++r.n;
    }
    if (rows[0].n > 0)
      print_table(rows, w.hw, rtl, fmt::format("steady frames (golden model{}; averaged over {} frames):", rtl ? " = RTL, bit-exact" : "", rows[0].n));
    print_table(refresh, w.hw, rtl, fmt::format("refresh frames (X_(t-1) = 0; {} frames):", refresh[0].n));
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
      const bool ok = worst <= 0.05;
      fmt::print("performance model vs RTL cycles: max |error| {:.2f} % over {} layer steps ({})\n", 100 * worst,
                 rep.steps.size(), ok ? "within 5 %" : "EXCEEDS the 5 % target");
      if (!ok) return 4;
    }
    return 0;
  }
  // Perf only: block statistics from the fixed mix or from the generator (two
  // generated frames at each distinct width, the preprocessing golden model).
  std::map<int64_t, perf::BlockMix> mixes;
  for (size_t i = 0; i < w.layers.size(); ++i) {
    const auto& l = w.layers[i];
    perf::BlockMix mix = w.mix;
    if (!w.has_mix) {
      auto it = mixes.find(l.k);
      if (it == mixes.end()) {
        wl::FrameGen g = w.gen;
        g.count = 2;
        const wl::Frames fr = wl::generate_frames(g, w.tokens, l.k);
        FeatMat a(w.tokens, l.k), b(w.tokens, l.k);
        for (int64_t n = 0; n < w.tokens; ++n)
          for (int64_t k = 0; k < l.k; ++k) {
            a(n, k) = feature_to_fixed(fr[1](n, k));
            b(n, k) = feature_to_fixed(fr[0](n, k));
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
        it = mixes.emplace(l.k, perf::BlockMix{z / tot, lo / tot, hi / tot}).first;
      }
      mix = it->second;
    }
    const perf::LayerTiming t = perf::layer_timing({w.tokens, l.k, l.m}, mix, w.hw);
    const double nb = static_cast<double>(w.tokens) * ((l.k + param::BLOCK - 1) / param::BLOCK);
    Row& r = rows[i];
    r.zero = mix.zero * nb; r.low = mix.low * nb; r.high = mix.high * nb;
    r.passes = t.k_parts;
    r.cycles = static_cast<double>(t.cycles);
    r.util = t.pe_util;
    r.bytes = static_cast<double>(t.dram_read_bytes + t.dram_write_bytes);
    r.flops_full = t.flops_full;
    r.flops_svla = t.flops_svla;
    r.n = 1;
  }
  print_table(rows, w.hw, false, fmt::format("one steady frame (performance model; block mix {}):",
                                             w.has_mix ? "fixed by the workload" : "from the frame generator"));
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
