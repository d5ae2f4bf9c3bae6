// Long regression: the paper's configuration of the accelerator top (8 lanes x
// 32 PEs x 32 multipliers, 56-entry block buffer lanes = 8 KB, 43-entry weight
// banks = 688 KiB), random layers bit-exact vs the golden model and cycles vs
// the performance model. Built only with -DSPECVLA_LONG=ON (make test-long).
#include <random>

#include <gtest/gtest.h>

#include "Vtop_full.h"
#include "top_check.hpp"

using namespace specvla;
using namespace specvla::top;
using namespace specvla::top::tb;
namespace stb = specvla::tb;

TEST(TopFull, RandomLayers) {
  const TopConfig c;  // defaults = rtl/specvla_params.vh and specvla_top.v defaults
  for (uint64_t seed : stb::seeds(9000, 6)) {
    std::mt19937_64 rng(seed);
    const LayerCase lc = random_case(rng, c, 0.2, 4);
    MemTiming mt;
    mt.seed = seed;
    mt.latency = 30;
    const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
    const std::string name = fmt::format("top_full_{}", seed);
    TopHarness<Vtop_full> h(name, c, false);
    Memory mem(mt);
    const RunResult r = h.run_layer(mem, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs);
    ASSERT_FALSE(r.err) << describe(lc.regs);
    const std::string diff = first_mismatch(r.y, ref.y);
    if (!diff.empty()) FAIL() << fmt::format("seed {} ({}): {} (replay with SPECVLA_SEED={} and a traced build)", seed, describe(lc.regs), diff, seed);
    check_counters(r, ref, lc.regs, c, seed);
    check_perf(r, ref, lc.regs, c, mt, seed, name, lc.cols);
  }
}
