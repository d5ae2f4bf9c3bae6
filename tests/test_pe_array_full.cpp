// PE array RTL cross-checks on the full paper configuration (8 lines x 32 PEs x
// 32 multipliers, ResDepth 16): label "long". Prints the simulation speed.
#include <random>

#include <gtest/gtest.h>

#include "Vpe_array_full.h"
#include "pe_check.hpp"

using namespace specvla::pe;
using namespace specvla::pe::tb;
namespace stb = specvla::tb;

namespace {

using V = Vpe_array_full;

void report_speed(const char* what, const CheckStats& cs) {
  fmt::print("[speed] {}: {} cycles in {:.3f} s = {:.0f} cycles per CPU-second (no trace)\n", what, cs.rtl_cycles, cs.seconds,
             cs.seconds > 0 ? cs.rtl_cycles / cs.seconds : 0.0);
}

// An OpenVLA-like layer slice: K = 4096 (128 blocks), 3 tiles (the last partial).
TEST(PeArrayFull, PaperMixExactCycles) {
  const ArrayConfig cfg;
  for (uint64_t seed : stb::seeds(10, 3)) {
    std::mt19937_64 rng(seed);
    LayerGen g;
    g.rows = 12; g.k_blocks = 128; g.cols = 2 * cfg.pe_per_line + 7;
    RunOptions o;
    o.seed = seed;
    const CheckStats cs = check_layer<V>(fmt::format("pe_full_mix_{}", seed), cfg, random_layer(rng, g), o, true);
    report_speed("paper mix K=4096", cs);
  }
}

TEST(PeArrayFull, RandomShapesBubblesBackpressureReset) {
  const ArrayConfig cfg;
  for (uint64_t seed : stb::seeds(20, 6)) {
    std::mt19937_64 rng(seed);
    const Layer ly = random_layer(rng, random_gen(rng, cfg, 6));
    RunOptions o;
    o.seed = seed;
    o.bubble = 0.3;
    o.backpressure = 0.5;
    if (seed % 2) o.reset_after = 1 + static_cast<int64_t>(rng() % 60);
    check_layer<V>(fmt::format("pe_full_noisy_{}", seed), cfg, ly, o, false);
  }
}

// Fewer blocks per row than lines: lines 5..7 get nothing and are disabled.
TEST(PeArrayFull, FewerBlocksThanLines) {
  const ArrayConfig cfg;
  std::mt19937_64 rng(3);
  LayerGen g;
  g.rows = 7; g.k_blocks = 5; g.cols = cfg.pe_per_line + 1;
  RunOptions o;
  o.seed = 3;
  check_layer<V>("pe_full_5blocks", cfg, random_layer(rng, g), o, true);
}

// numerics §7 bound on the real accumulator: every element q8 = -128, w = -32768
// (+2^22). 4095 blocks (K = 131040) give 2^39 - 2^27, the largest exact sum;
// 4096 blocks (K = 131072) give 2^39, which wraps to -2^39 in s40 exactly as the
// model says.
TEST(PeArrayFull, AccumulatorBound) {
  const ArrayConfig cfg;
  std::mt19937_64 rng(4);
  for (int nb : {4095, 4096}) {
    LayerGen g;
    g.rows = 2; g.k_blocks = nb; g.cols = 3; g.max_magnitude = true;
    const Layer ly = random_layer(rng, g);
    const OutMat plain = plain_product(ly);
    EXPECT_EQ(plain(0, 0), int64_t{nb} << 27);
    EXPECT_EQ(within_bound(plain, cfg.acc_w), nb == 4095);
    RunOptions o;
    o.seed = 4;
    const CheckStats cs = check_layer<V>(fmt::format("pe_full_bound_{}", nb), cfg, ly, o, true);
    report_speed(nb == 4095 ? "all-high K=131040" : "all-high K=131072", cs);
  }
}

}  // namespace
