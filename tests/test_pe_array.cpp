// PE array RTL cross-checks on small configurations (quick suite):
//   Vpe_array_l2p4    2 lines x 4 PEs, ResDepth 16
//   Vpe_array_l3p8    3 lines x 8 PEs, ResDepth 2 (frequent admission stalls)
//   Vpe_array_l2p3a32 2 lines x 3 PEs, 32-bit accumulator (rows at / past the bound)
//   Vpe_array_l3p8r4  3 lines x 8 PEs, 4 row accumulators per PE, ResDepth 8
//                     (two groups: admission stalls), grouped block-major feed
//   Vpe_array_l2p3r2  2 lines x 3 PEs, 2 row accumulators, ResDepth 2 (one group)
// Each result is compared with the golden model and the plain int64 product.
#include <random>

#include <gtest/gtest.h>

#include "Vpe_array_l2p3a32.h"
#include "Vpe_array_l2p4.h"
#include "Vpe_array_l3p8.h"
#include "Vpe_array_l2p3r2.h"
#include "Vpe_array_l3p8r4.h"
#include "pe_check.hpp"

using namespace specvla::pe;
using namespace specvla::pe::tb;
namespace stb = specvla::tb;

namespace {

ArrayConfig cfg_of(int lines, int pes, int depth, int acc_w = specvla::param::ACC_W, int row_accs = 1) {
  ArrayConfig c;
  c.lines = lines;
  c.pe_per_line = pes;
  c.res_depth = depth;
  c.acc_w = acc_w;
  c.row_accs = row_accs;
  return c;
}

template <class V>
struct Cfg;
template <>
struct Cfg<Vpe_array_l2p4> {
  static ArrayConfig get() { return cfg_of(2, 4, 16); }
  static constexpr const char* name = "pe_l2p4";
};
template <>
struct Cfg<Vpe_array_l3p8> {
  static ArrayConfig get() { return cfg_of(3, 8, 2); }
  static constexpr const char* name = "pe_l3p8";
};
template <>
struct Cfg<Vpe_array_l2p3a32> {
  static ArrayConfig get() { return cfg_of(2, 3, 16, 32); }
  static constexpr const char* name = "pe_l2p3a32";
};

template <>
struct Cfg<Vpe_array_l3p8r4> {
  static ArrayConfig get() { return cfg_of(3, 8, 8, specvla::param::ACC_W, 4); }
  static constexpr const char* name = "pe_l3p8r4";
};
template <>
struct Cfg<Vpe_array_l2p3r2> {
  static ArrayConfig get() { return cfg_of(2, 3, 2, specvla::param::ACC_W, 2); }
  static constexpr const char* name = "pe_l2p3r2";
};

template <class V>
class PeArray : public ::testing::Test {};
using Configs = ::testing::Types<Vpe_array_l2p4, Vpe_array_l3p8, Vpe_array_l2p3a32, Vpe_array_l3p8r4,
                                 Vpe_array_l2p3r2>;
TYPED_TEST_SUITE(PeArray, Configs);

// Random shapes and mixes. Without noise: output bit-exact and the cycle count
// equal to the analytic model. With noise: random input bubbles and output
// backpressure.
template <class V>
void random_layers(const char* tag, uint64_t base, bool noisy) {
  for (uint64_t seed : stb::seeds(base, 80)) {
    ArrayConfig cfg = Cfg<V>::get();
    const RowEnd re = feed_of(seed, &cfg);
    std::mt19937_64 rng(seed);
    const Layer ly = random_layer(rng, random_gen(rng, cfg, 10));
    RunOptions o;
    o.seed = seed;
    if (noisy) {
      o.bubble = std::uniform_real_distribution<double>(0, 0.6)(rng);
      o.backpressure = std::uniform_real_distribution<double>(0, 0.8)(rng);
    }
    check_layer<V>(fmt::format("{}_{}_{}", Cfg<V>::name, tag, seed), cfg, ly, o, !noisy, re);
  }
}

TYPED_TEST(PeArray, RandomLayersExactCycles) { random_layers<TypeParam>("exact", 1000, false); }
TYPED_TEST(PeArray, RandomLayersBubblesBackpressure) { random_layers<TypeParam>("bp", 2000, true); }

// Reset in the middle of a layer, then the whole layer again.
TYPED_TEST(PeArray, ResetMidLayer) {
  for (uint64_t seed : stb::seeds(3000, 40)) {
    ArrayConfig cfg = Cfg<TypeParam>::get();
    const RowEnd re = feed_of(seed, &cfg);
    std::mt19937_64 rng(seed);
    const Layer ly = random_layer(rng, random_gen(rng, cfg, 8));
    const int64_t full = cycles(feed_streams(streams_of(ly, cfg.lines, re), cfg), ly.shape, cfg).cycles;
    RunOptions o;
    o.seed = seed;
    o.reset_after = std::uniform_int_distribution<int64_t>(1, std::max<int64_t>(1, full - 1))(rng);
    o.bubble = 0.2;
    o.backpressure = 0.3;
    check_layer<TypeParam>(fmt::format("{}_reset_{}", Cfg<TypeParam>::name, seed), cfg, ly, o, false, re);
  }
}

// Directed: all-zero rows only (row markers), all-high rows, one row, one block;
// each with §6 markers on fixed lanes and with ridden row ends on rotating lanes.
TYPED_TEST(PeArray, DirectedEdgeCases) {
  const ArrayConfig cfg = Cfg<TypeParam>::get();
  std::mt19937_64 rng(77);
  struct Case {
    const char* what;
    LayerGen g;
  };
  std::vector<Case> cases;
  LayerGen g;
  g.rows = 5; g.k_blocks = 2 * cfg.lines + 1; g.cols = cfg.pe_per_line + 1;
  g.zero_row = 1.0; g.high_row = 0;
  cases.push_back({"all_zero_rows", g});
  g.zero_row = 0; g.high_row = 1.0;
  cases.push_back({"all_high_rows", g});
  g.high_row = 0; g.rows = 1; g.k_blocks = 1; g.cols = 1;
  cases.push_back({"one_block", g});
  g.rows = 6; g.k_blocks = cfg.lines; g.cols = 2 * cfg.pe_per_line; g.zero = 0; g.low = 0;
  g.w_extreme = 1.0; g.q_extreme = 1.0;
  cases.push_back({"extremes", g});
  for (const Case& c : cases) {
    const Layer ly = random_layer(rng, c.g);
    for (const RowEnd re : {RowEnd::Marker, RowEnd::Ride}) {
      ArrayConfig fc = cfg;
      fc.rotate = re == RowEnd::Ride;
      RunOptions o;
      o.seed = 77;
      check_layer<TypeParam>(fmt::format("{}_{}_{}", Cfg<TypeParam>::name, c.what, fc.rotate ? "ride" : "marker"), fc,
                             ly, o, true, re);
    }
  }
}

// End to end with the preprocessing model: random frames -> quantize_residual()
// -> condense() -> RTL, against the plain product of the model's codes.
TYPED_TEST(PeArray, StreamsFromPreprocModel) {
  for (uint64_t seed : stb::seeds(4000, 20)) {
    ArrayConfig cfg = Cfg<TypeParam>::get();
    const bool ride = feed_of(seed, &cfg) == RowEnd::Ride;
    std::mt19937_64 rng(seed);
    const int rows = 1 + static_cast<int>(rng() % 8), nb = 1 + static_cast<int>(rng() % (3 * cfg.lines));
    const int cols = 1 + static_cast<int>(rng() % (2 * cfg.pe_per_line + 2));
    specvla::FeatMat prev(rows, nb * specvla::param::BLOCK), cur(rows, nb * specvla::param::BLOCK);
    std::uniform_int_distribution<int> base(-20000, 20000);
    const int scale[] = {4, 28, 500};  // mostly zero / low / high blocks at the thresholds below
    for (int n = 0; n < rows; ++n)
      for (int b = 0; b < nb; ++b) {
        const int s = scale[rng() % 3];
        for (int e = 0; e < specvla::param::BLOCK; ++e) {
          const int c = b * specvla::param::BLOCK + e;
          prev(n, c) = static_cast<int16_t>(base(rng));
          cur(n, c) = static_cast<int16_t>(prev(n, c) + std::uniform_int_distribution<int>(-s, s)(rng));
        }
      }
    const specvla::PreprocConfig pc{200, 4000, 64, 8};
    const specvla::QuantizedResidual qr = specvla::quantize_residual(cur, prev, pc);
    LayerGen g;
    g.rows = rows; g.k_blocks = nb; g.cols = cols;
    Layer ly = random_layer(rng, g);  // for the weights
    ly.q = qr.q;
    ly.cls = qr.cls;
    RunOptions o;
    o.seed = seed;
    o.bubble = 0.1;
    o.backpressure = 0.2;
    check_layer_streams<TypeParam>(fmt::format("{}_preproc_{}", Cfg<TypeParam>::name, seed), cfg, ly,
                                   feed_streams(ride ? ride_row_ends(specvla::condense(qr, cfg.lines))
                                                     : specvla::condense(qr, cfg.lines),
                                                cfg),
                                   o, false);
  }
}

// Largest magnitude per element (q8 = -128, w = -32768: +2^22 each). On the
// 32-bit accumulator 15 blocks sum to 15 * 2^27 < 2^31 (at the bound, no
// wrap), 17 blocks wrap: the RTL must wrap exactly as the model does.
TEST(PeArrayA32, AccumulatorAtAndPastBound) {
  const ArrayConfig cfg = Cfg<Vpe_array_l2p3a32>::get();
  std::mt19937_64 rng(5);
  for (int nb : {15, 16, 17}) {
    LayerGen g;
    g.rows = 3; g.k_blocks = nb; g.cols = 4; g.max_magnitude = true;
    const Layer ly = random_layer(rng, g);
    const OutMat plain = plain_product(ly);
    EXPECT_EQ(plain(0, 0), int64_t{nb} << 27);
    EXPECT_EQ(within_bound(plain, 32), nb <= 15);
    RunOptions o;
    o.seed = 5;
    check_layer<Vpe_array_l2p3a32>(fmt::format("pe_l2p3a32_bound_{}", nb), cfg, ly, o, true);
  }
}

}  // namespace
