// bench_top: Verilator speed of the accelerator top (rtl/specvla_top.v) in
// simulated cycles per CPU-second, harness included, no trace. A fixed set of
// random layers (tb/top_stim.hpp) runs behind a DDR4-3200-like read bandwidth
// limit (the layers are then DRAM bound), --reps times; the median over the
// repetitions is printed beside the target and the ratio. Every Y_t is
// compared with the golden model (a mismatch is counted and printed, so a
// fast but wrong simulation cannot go unnoticed). Prints figures, asserts
// nothing. The paper-size top is measured only when configured with
// -DSPECVLA_LONG=ON (its Verilator build takes minutes).
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "Vtop_l2p4.h"
#ifdef SPECVLA_BENCH_TOP_FULL
#include "Vtop_full.h"
#endif
#include "bench_common.hpp"
#include "specvla/perf_model.hpp"
#include "top_harness.hpp"
#include "top_stim.hpp"
#include "top_util.hpp"

using namespace specvla;
using namespace specvla::top;
using namespace specvla::top::tb;

namespace {

template <class V>
void speed(const char* name, const TopConfig& c, int layers, int max_rows, int reps, double target) {
  std::mt19937_64 rng(7);
  std::vector<LayerCase> cases;
  std::vector<YMat> want;
  for (int i = 0; i < layers; ++i) {
    cases.push_back(random_case(rng, c, 0.2, max_rows));
    const LayerCase& lc = cases.back();
    want.push_back(layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c).y);
  }
  MemTiming mt;
  mt.latency = 30;
  mt.bytes_per_cycle = perf::dram_preset("ddr4-3200").bytes_per_cycle;
  std::vector<double> cps;
  uint64_t cycles = 0;
  int bad = 0;
  for (int r = 0; r < reps; ++r) {
    TopHarness<V> h(fmt::format("bench_top_{}", name), c, false);
    cycles = 0;
    double sec = 0;
    for (int i = 0; i < layers; ++i) {
      const LayerCase& lc = cases[i];
      Memory mem(mt);
      // Process CPU time, not wall time: the machine is shared.
      const std::clock_t t0 = std::clock();
      const RunResult res = h.run_layer(mem, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs);
      sec += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
      cycles += res.sim_cycles;
      if (res.err || res.y != want[i]) {
        if (!bad) fmt::print("  MISMATCH layer {}: {}\n", i, res.err ? "STATUS.ERR" : first_mismatch(res.y, want[i]));
        ++bad;
      }
    }
    cps.push_back(static_cast<double>(cycles) / sec);
  }
  const double med = bench::median(cps);
  fmt::print("RTL top {:<8} {} layers, {} cycles (ddr4-3200 bandwidth): median {:.0f} cycles per CPU-second over {} runs, "
             "Y_t mismatches {}",
             name, layers, cycles, med, reps, bad);
  if (target > 0) fmt::print(" (target {:.0f}: {:.2f}x)", target, med / target);
  fmt::print("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Verilator speed of the accelerator top (figures only)"};
  int reps = 3, layers = 6;
  app.add_option("--reps", reps, "repetitions (median)")->check(CLI::Range(1, 100));
  app.add_option("--layers", layers, "random layers per repetition")->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  TopConfig small;  // the quick test configuration of tests/test_top.cpp
  small.lanes = 2; small.pe_per_line = 4; small.bb_depth = 16; small.wb_depth = 4; small.max_out = 8;
  small.yf_depth = 4;
  speed<Vtop_l2p4>("2x4", small, 8 * layers, 6, reps, 0);  // no target for the quick configuration
#ifdef SPECVLA_BENCH_TOP_FULL
  const TopConfig full;
  speed<Vtop_full>("8x32x32", full, layers, 4, reps, 20000);  // issue 12 target: >= 20 k
#else
  fmt::print("(paper-size top: configure with -DSPECVLA_LONG=ON)\n");
#endif
  return 0;
}
