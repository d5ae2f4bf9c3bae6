// bench_preproc: throughput of the preprocessing golden model (blocks/s) and of
// the Verilator simulation of rtl/preproc.v (cycles/s, blocks/s) for LANES = 8
// and LANES = 2, on a long generated feature sequence. Every figure is the
// median of --reps (model) or --rtl-reps (Verilator) repetitions. Prints figures; asserts nothing about speed
// (it does report RTL-vs-model mismatches, which must be 0).
#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "Vpreproc_l2.h"
#include "Vpreproc_l8.h"
#include "bench_common.hpp"
#include "preproc_harness.hpp"
#include "preproc_stim.hpp"
#include "specvla/fixed.hpp"
#include "specvla/preproc.hpp"

using namespace specvla;
using Clock = std::chrono::steady_clock;

namespace {
using bench::median;
double secs(Clock::time_point a, Clock::time_point b) { return bench::seconds_between(a, b); }

struct Seq {
  std::vector<FeatMat> cur, prev;
  int64_t blocks = 0;
};

template <class V>
void bench_rtl(const char* name, int lanes, const Seq& seq, const PreprocConfig& cfg, int reps) {
  std::vector<double> cps, bps;
  uint64_t cycles = 0;
  int64_t mism = 0;
  for (int r = 0; r < reps; ++r) {
    tb::PreprocHarness<V> h(fmt::format("bench_{}", name), lanes, false);
    h.set_config(cfg);
    std::mt19937_64 rng(1);
    // Stimulus conversion is outside the timed region; the run includes the
    // harness's per-cycle drive/monitor work, as any co-simulation would.
    std::vector<std::vector<std::vector<tb::LaneIn>>> ins;
    for (size_t f = 0; f < seq.cur.size(); ++f) ins.push_back(tb::lane_inputs(seq.cur[f], seq.prev[f], lanes));
    uint64_t c = 0;
    std::vector<tb::RunResult> res;
    const auto t0 = Clock::now();
    for (size_t f = 0; f < ins.size(); ++f) {
      res.push_back(h.run(ins[f], tb::Traffic{}, rng, uint64_t{1} << 40, std::nullopt, 1));
      c += res.back().cycles;
    }
    const double dt = secs(t0, Clock::now());
    cps.push_back(static_cast<double>(c) / dt);
    bps.push_back(static_cast<double>(seq.blocks) / dt);
    cycles = c;
    if (r == 0)
      for (size_t f = 0; f < ins.size(); ++f)
        if (tb::compare_streams(condense(quantize_residual(seq.cur[f], seq.prev[f], cfg), lanes), res[f].got)) ++mism;
  }
  fmt::print("  verilator {} (LANES={}): {} cycles per pass ({:.3f} blocks/cycle); median {:.0f} cycles/s, {:.0f} blocks/s; "
             "frames mismatching the model: {}\n",
             name, lanes, cycles, static_cast<double>(seq.blocks) / static_cast<double>(cycles), median(cps), median(bps), mism);
}
}  // namespace

int main(int argc, char** argv) {
  int frames = 16, rows = 512, cols = 1024, reps = 5, rtl_reps = 3;
  CLI::App app{"SpecVLA preprocessing module benchmark (golden model and Verilator throughput)"};
  app.add_option("--frames", frames, "frames in the sequence")->check(CLI::Range(2, 1000));
  app.add_option("--rows", rows, "rows per frame")->check(CLI::Range(1, 65536));
  app.add_option("--cols", cols, "columns per frame")->check(CLI::Range(1, 131072));
  app.add_option("--reps", reps, "model repetitions (the median is reported)")->check(CLI::Range(1, 100));
  app.add_option("--rtl-reps", rtl_reps, "Verilator repetitions (the median is reported)")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);

  tb::SceneSpec sc;
  sc.frames = frames;
  sc.rows = rows;
  sc.cols = cols;
  const auto real = tb::moving_patch_scene(sc);
  Seq seq;
  for (int f = 1; f < frames; ++f) {
    seq.cur.push_back(tb::to_fixed(real[f]));
    seq.prev.push_back(tb::to_fixed(real[f - 1]));
    seq.blocks += static_cast<int64_t>(rows) * (padded_cols(cols) / param::BLOCK);
  }
  const QuantStep qs = choose_quant_step(1.0 / 32);
  const PreprocConfig cfg{encode_tz(0.2), encode_th(2.0), qs.m, qs.sh};
  fmt::print("bench_preproc: {} residual frames of {} x {} = {} blocks, median of {} (model) / {} (Verilator) repetitions\n",
             frames - 1, rows, cols, seq.blocks, reps, rtl_reps);

  std::vector<double> q_bps, c_bps;
  int64_t zero = 0, low = 0, high = 0;
  for (int r = 0; r < reps; ++r) {
    double tq = 0, tc = 0;
    for (size_t f = 0; f < seq.cur.size(); ++f) {
      const auto t0 = Clock::now();
      const QuantizedResidual qr = quantize_residual(seq.cur[f], seq.prev[f], cfg);
      const auto t1 = Clock::now();
      const auto beats = condense(qr, param::LANES);
      const auto t2 = Clock::now();
      tq += secs(t0, t1);
      tc += secs(t1, t2);
      if (r == 0) {
        zero += (qr.cls.array() == 0).count();
        low += (qr.cls.array() == 1).count();
        high += (qr.cls.array() == 2).count();
      }
      if (beats.empty()) fmt::print("(no lanes)\n");  // keeps the result observable
    }
    q_bps.push_back(static_cast<double>(seq.blocks) / tq);
    c_bps.push_back(static_cast<double>(seq.blocks) / tc);
  }
  fmt::print("  block mix: zero {:.1f}%, low {:.1f}%, high {:.1f}%\n", 100.0 * zero / seq.blocks,
             100.0 * low / seq.blocks, 100.0 * high / seq.blocks);
  fmt::print("  model quantize_residual: median {:.3g} blocks/s\n", median(q_bps));
  fmt::print("  model condense (LANES={}): median {:.3g} blocks/s\n", param::LANES, median(c_bps));
  bench_rtl<Vpreproc_l8>("l8", 8, seq, cfg, rtl_reps);
  bench_rtl<Vpreproc_l2>("l2", 2, seq, cfg, rtl_reps);
  return 0;
}
