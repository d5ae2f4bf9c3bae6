// Long regression: the paper-size configuration of the accelerator top (8
// lanes x 32 PEs x 32 multipliers; the ~680 KB on-chip budget split as
// rtl/specvla_params.vh says: 2173-entry block buffer lanes = 319 KB, 22-entry
// weight banks = 352 KiB, 64-word Y_{t-1} FIFO): random layers bit-exact vs the golden model and cycles vs
// the performance model under three memories (latency 30; a DDR4-3200-like
// bandwidth limit; random wait states), and a down_proj-shaped layer
// (K = 11008) that the host must split in K. Built only with -DSPECVLA_LONG=ON
// (make test-long).
#include <random>

#include <gtest/gtest.h>

#include "specvla/workload.hpp"
#include "top_check.hpp"
#include "top_engine.hpp"
#include "top_vtops.hpp"

using namespace specvla;
using namespace specvla::top;
using namespace specvla::top::tb;
namespace stb = specvla::tb;

namespace {

enum class Mem { Latency, Ddr4, Noisy };

template <class V>
void random_layers(uint64_t base, int count, Mem kind) {
  const TopConfig c = VTop<V>::config();
  const char* kname = kind == Mem::Latency ? "lat" : (kind == Mem::Ddr4 ? "ddr4" : "noisy");
  for (uint64_t seed : stb::seeds(base, count)) {
    std::mt19937_64 rng(seed);
    const LayerCase lc = random_case(rng, c, 0.2, 4);
    MemTiming mt;
    mt.seed = seed;
    mt.latency = 30;  // 60 ns at 500 MHz (the ddr4-3200 preset's assumed latency)
    if (kind == Mem::Ddr4) mt.bytes_per_cycle = perf::dram_preset("ddr4-3200").bytes_per_cycle;
    if (kind == Mem::Noisy) {
      mt.req_stall = 0.2;
      mt.rsp_gap = 0.2;
      mt.wr_stall = 0.3;
    }
    const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
    const std::string name = fmt::format("top_{}_{}_{}", VTop<V>::name, kname, seed);
    TopHarness<V> h(name, c, false);
    // Layers here are long: one run's spread is about 0.3 % of the mean, so 8
    // runs already give a standard error far below 1 %.
    check_layer_case(h, lc, ref, c, mt, seed, name, 8);
    if (::testing::Test::HasFailure()) return;
  }
}

// A one-layer workload (JSON) through the paper-size RTL, memory latency 30,
// every frame bit-exact against the golden model (run_sequence; checked
// here, with one step per frame); w gets the parsed workload. The directed
// cases below are sized for the paper's configuration (Vtop_full).
// max_k_parts: the host plan's limit on K passes (TopConfig::max_k_parts).
wl::SequenceReport run_full(const char* json, const std::string& name, uint64_t net_seed, wl::Workload& w,
                            int max_k_parts = 8) {
  w = wl::parse_workload(json, name);
  w.hw.top.max_k_parts = max_k_parts;
  MemTiming mt;
  mt.latency = 30;
  w.hw = hw_of(w.hw.top, mt);
  const auto net = wl::make_network(w, net_seed);
  const auto frames = wl::generate_frames(w.gen, w.tokens, w.layers[0].k);
  TopEngine<Vtop_full> rtl(name, w.hw.top, mt, false, false);
  const wl::Engine e = rtl.engine();
  wl::SequenceReport rep = wl::run_sequence(w, net, frames, &e);
  EXPECT_TRUE(rep.mismatch.empty()) << name << ": " << rep.mismatch;
  EXPECT_EQ(rep.steps.size(), frames.size()) << name;
  return rep;
}

}  // namespace

// The random layers run on every long configuration of rtl/specvla_top_spec.toml
// (tb/top_vtops.hpp: Vtop_full, the paper's, and any added there).
template <class V>
class TopFull : public ::testing::Test {};
using LongConfigs = LongTops<::testing::Types>;
TYPED_TEST_SUITE(TopFull, LongConfigs);

TYPED_TEST(TopFull, RandomLayers) { random_layers<TypeParam>(9000, 6, Mem::Latency); }
TYPED_TEST(TopFull, RandomLayersDdr4Bandwidth) { random_layers<TypeParam>(9100, 4, Mem::Ddr4); }
TYPED_TEST(TopFull, RandomLayersNoisyMemory) { random_layers<TypeParam>(9200, 3, Mem::Noisy); }

// OpenVLA's down_proj shape in K (11008 = 344 blocks) on 2 tokens -> 64
// outputs: one row needs more than the weight banks hold (8 x 22 = 176
// blocks), so the host runs at least two K slices (the plan's count).
// Three frames (a refresh, then two steady ones), every pass bit-exact, the
// summed cycles equal to the model's.
TEST(TopFull, DownProjKSplit) {
  wl::Workload w;
  const wl::SequenceReport rep = run_full(
      R"({"name": "downproj_slice", "tokens": 2, "layers": [{"name": "down_proj", "k": 11008, "m": 64}],
          "frames": {"generator": {"count": 3, "seed": 5, "drift": 0.01, "sparse": 0.1, "jump": 0.6}},
          "hw": {"dram": "ideal"}})",
      "top_full_ksplit", 5, w);
  for (const auto& s : rep.steps) {
    EXPECT_GE(s.k_parts, 2);  // the host plan: at least the fewest passes (344 blocks, 176 per row)
    const double err = (static_cast<double>(s.timing.cycles) - s.rtl_cycles) / s.rtl_cycles;
    fmt::print("[perf] down_proj K split frame {}{}: rtl {} model {} err {:+.2f}%; blocks zero {} low {} high {}\n",
               s.frame, s.refresh ? " (refresh)" : "", s.rtl_cycles, s.timing.cycles, 100 * err, s.zero, s.low, s.high);
    EXPECT_EQ(err, 0.0) << "frame " << s.frame;
  }
}

// A paper-size layer with several row groups and several tiles (issue 12):
// 256 tokens x K 5632 (22 blocks per lane, what the banks hold) -> 96 outputs
// (3 tiles) through the 2173-entry block buffer with condensed groups (a
// worst-case group would be 49 rows; the condensed ones hold more), run in
// one pass (max_k_parts 1: a further split would make the groups larger).
// Three frames, every Y_t bit-exact, cycles equal to the model's; the groups
// and tiles the run used are printed and checked.
TEST(TopFull, GroupsAndTiles) {
  wl::Workload w;
  const wl::SequenceReport rep = run_full(
      R"({"name": "groups_tiles", "tokens": 256, "layers": [{"name": "fc", "k": 5632, "m": 96}],
          "frames": {"generator": {"count": 3, "seed": 7, "drift": 0.01, "sparse": 0.3, "jump": 0.1}},
          "hw": {"dram": "ideal"}})",
      "top_full_groups_tiles", 7, w, 1);
  for (const auto& s : rep.steps) {
    fmt::print("[perf] groups_tiles frame {}{}: {} groups of <= {} rows (worst case {}), {} tiles, {}: rtl {} model {}\n",
               s.frame, s.refresh ? " (refresh)" : "", s.timing.groups, s.timing.grp_rows,
               max_group_rows(176, w.hw.top), s.timing.tiles, s.timing.tile_outer ? "tile outer" : "group outer",
               s.rtl_cycles, s.timing.cycles);
    EXPECT_EQ(s.k_parts, 1) << "frame " << s.frame;
    EXPECT_GE(s.timing.groups, 2) << "frame " << s.frame;
    EXPECT_GE(s.timing.tiles, 2) << "frame " << s.frame;
    EXPECT_EQ(s.timing.cycles, static_cast<int64_t>(s.rtl_cycles)) << "frame " << s.frame;
  }
}
