// Performance model (specvla::perf) on its own: hand-derived DRAM stream
// timings, invariants (traffic = the RTL's address streams, monotonicity in
// the block mix and the bandwidth), the analytic (block-mix) model against the
// exact (beat-count) model, full OpenVLA-7B / RDT-1B shapes, bad input. The
// RTL comparisons are in test_top*.cpp.
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "specvla/perf_model.hpp"
#include "specvla/workload.hpp"

using namespace specvla;
using namespace specvla::perf;

namespace {

top::TopConfig small() {
  top::TopConfig c;
  c.lanes = 2; c.pe_per_line = 4; c.bb_depth = 16; c.wb_depth = 4; c.max_out = 8; c.yf_depth = 4; c.port_words = 1;
  return c;
}

// The plan that runs exactly the registers r (one pass).
top::LayerPlan plan_of(const top::LayerRegs& r) { return top::LayerPlan{1, r.tile_outer, r.overlap, r.condensed}; }

// One random layer step (two drifting frames of rows x k features) through
// the golden preprocessing at the paper's thresholds, and its beat counts.
struct RandomLayer {
  PreprocConfig pp;
  BeatCounts bc;
};

RandomLayer random_layer(uint64_t seed, int rows, int k, int lanes) {
  wl::FrameGen g;
  g.count = 2;
  g.seed = seed;
  g.drift = 0.004 + 0.002 * (seed % 5);
  const wl::Frames f = wl::generate_frames(g, rows, k);
  FeatMat a(rows, k), b(rows, k);
  for (int n = 0; n < rows; ++n)
    for (int i = 0; i < k; ++i) {
      a(n, i) = feature_to_fixed(f[1](n, i));
      b(n, i) = feature_to_fixed(f[0](n, i));
    }
  RandomLayer l;
  l.pp.tz = encode_tz(0.2);
  l.pp.th = encode_th(2.0);
  const auto qs = choose_quant_step(2.0 / 128);
  l.pp.qm = qs.m;
  l.pp.qsh = qs.sh;
  const QuantizedResidual qr = quantize_residual(a, b, l.pp);
  l.bc = beat_counts(condense(qr, lanes), qr, lanes);
  return l;
}

TEST(PerfModel, StreamEndHandDerived) {
  DramConfig d;  // 64 B/cycle, latency 4
  EXPECT_EQ(stream_end(0, d, 16), 0);
  EXPECT_EQ(stream_end(1, d, 16), 1 + 4);            // issued in cycle 1, answered 4 later
  EXPECT_EQ(stream_end(10, d, 16), 10 + 4);          // one per cycle
  // 2 outstanding, latency 4: a slot recycles every 5 cycles: requests at
  // 1,2, 6,7, 11 -> the 5th answer at 11 + 4.
  EXPECT_EQ(stream_end(5, d, 2), 15);
  // Half the bandwidth: 2 cycles per word.
  d.bytes_per_cycle = 32;
  EXPECT_EQ(stream_end(10, d, 16), 1 + 18 + 4);
}

// The bandwidth rule shared with the testbench memory: back-to-back word i
// at start + ceil(i 64 / B), and no word early after an idle gap, for integer
// and fractional intervals.
TEST(PerfModel, BandwidthGate) {
  auto back_to_back = [](BandwidthGate g, int n, int64_t start) {
    std::vector<int64_t> t;
    for (int64_t c = start; static_cast<int>(t.size()) < n; ++c)
      if (g.open(c)) {
        g.take(c);
        t.push_back(c);
      }
    return t;
  };
  EXPECT_EQ(back_to_back(BandwidthGate(32.0), 5, 1), (std::vector<int64_t>{1, 3, 5, 7, 9}));
  EXPECT_EQ(back_to_back(BandwidthGate(64.0), 4, 7), (std::vector<int64_t>{7, 8, 9, 10}));
  EXPECT_EQ(back_to_back(BandwidthGate(1000.0), 3, 1), (std::vector<int64_t>{1, 2, 3}));  // never more than one per cycle
  // 64 / 42.6667 = 1.5 cycles per word: 1 + ceil(1.5 i).
  EXPECT_EQ(back_to_back(BandwidthGate(64.0 / 1.5), 6, 1), (std::vector<int64_t>{1, 3, 4, 6, 7, 9}));
  const auto f = back_to_back(BandwidthGate(64.0 / 1.5), 1001, 1);
  EXPECT_EQ(f.back() - f.front(), 1500);
  // ddr4-3200 at 500 MHz: 64 / 35.84 = 1.7857 cycles per word.
  const double ddr = dram_preset("ddr4-3200").bytes_per_cycle;
  const auto g4 = back_to_back(BandwidthGate(ddr), 11, 1);
  EXPECT_EQ(g4.back() - g4.front(), static_cast<int64_t>(std::ceil(10 * 64.0 / ddr)));
  // Idle gap: after a word at 1 nothing is requested until 20; the word at 20
  // goes at once, the next one a full interval later, not earlier.
  for (double bpc : {32.0, 64.0 / 1.5, ddr}) {
    BandwidthGate g(bpc);
    g.take(1);
    EXPECT_TRUE(g.open(20));
    g.take(20);
    const int64_t next = 20 + static_cast<int64_t>(std::ceil(64.0 / bpc - 1e-9));
    EXPECT_FALSE(g.open(next - 1)) << bpc;
    EXPECT_TRUE(g.open(next)) << bpc;
  }
  EXPECT_THROW(BandwidthGate(0.0), std::invalid_argument);
  EXPECT_THROW(BandwidthGate(std::nan("")), std::invalid_argument);
  EXPECT_THROW(stream_end(4, DramConfig{}, 0), std::invalid_argument);
  // The closed forms of docs/perf_model.md at a fractional interval.
  DramConfig d = dram_preset("ddr4-3200");
  EXPECT_EQ(stream_end(10, d, 64), 1 + static_cast<int64_t>(std::ceil(9 * 64.0 / d.bytes_per_cycle)) + d.latency);
}

// With wait states the model is the mean of seeded draws: zero probabilities
// give the deterministic figure, more stalls never make a layer faster, and
// the same seed gives the same answer.
TEST(PerfModel, WaitStatesMonteCarlo) {
  HwConfig hw;
  hw.top = small();
  const LayerShape s{5, 192, 9};
  const BlockMix mix{0.2, 0.6, 0.2};
  const LayerTiming det = layer_timing(s, mix, hw);
  // The explicit per-occurrence loop (used with wait states) gives the
  // counted shortcut's figure when the waits are (almost surely) zero, in both
  // loop orders.
  for (const LayerShape& sh : {s, LayerShape{3, 64, 40}, LayerShape{9, 256, 4}, LayerShape{7, 128, 17}}) {
    for (bool refresh : {false, true}) {
      HwConfig z = hw;
      z.dram.req_stall = 1e-15;
      z.dram.trials = 1;
      const LayerTiming a = layer_timing(sh, mix, hw, refresh), b = layer_timing(sh, mix, z, refresh);
      EXPECT_EQ(a.cycles, b.cycles) << sh.rows << "x" << sh.k << "x" << sh.m << " tile_outer " << a.tile_outer;
      EXPECT_EQ(a.pre_cycles, b.pre_cycles);
      EXPECT_EQ(a.wload_cycles, b.wload_cycles);
    }
  }
  double prev = static_cast<double>(det.cycles);
  for (double p : {0.1, 0.3, 0.5}) {
    HwConfig n = hw;
    n.dram.req_stall = n.dram.rsp_gap = n.dram.wr_stall = p;
    n.dram.trials = 200;
    const LayerTiming t = layer_timing(s, mix, n);
    EXPECT_GT(static_cast<double>(t.cycles), prev) << "p " << p;
    EXPECT_GT(t.cycles_sd, 0.0);
    EXPECT_EQ(layer_timing(s, mix, n).cycles, t.cycles) << "seeded: reproducible";
    prev = static_cast<double>(t.cycles);
  }
  HwConfig bad = hw;
  bad.dram.rsp_gap = 1.0;  // a channel that is never ready
  EXPECT_THROW(layer_timing(s, mix, bad), std::invalid_argument);
  bad.dram.rsp_gap = 0.1;
  bad.dram.trials = 0;
  EXPECT_THROW(layer_timing(s, mix, bad), std::invalid_argument);
}

TEST(PerfModel, KSlices) {
  top::TopConfig c = small();  // 2 lanes, bb 16 (8 blocks per lane), wb 4: 8 blocks per row
  EXPECT_EQ(top::max_row_blocks(c), 8);
  auto v = top::k_slices(300, c);  // 10 blocks -> 5 + 5
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].k0, 0);
  EXPECT_EQ(v[0].k, 160);
  EXPECT_EQ(v[1].k0, 160);
  EXPECT_EQ(v[1].k, 140);
  EXPECT_EQ(v[1].k_blocks, 5);
  EXPECT_EQ(top::k_slices(256, c).size(), 1u);
  EXPECT_EQ(top::k_slices(257, c).size(), 2u);
  const top::TopConfig paper;  // OpenVLA down_proj: 344 blocks, 176 fit (8 x 22) -> 172 + 172
  v = top::k_slices(11008, paper);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].k_blocks, 172);
  EXPECT_THROW(top::k_slices(0, c), std::invalid_argument);
  EXPECT_THROW(top::k_slices(top::K_MAX + 1, paper), std::invalid_argument);
  HwConfig hw;
  EXPECT_EQ(top::min_k_parts(11008, paper), 2);
  EXPECT_GE(layer_timing({4, 11008, 64}, BlockMix{}, hw).k_parts, 2);  // the planner's choice, at least the fewest
  EXPECT_EQ(layer_timing({4, 11008, 64}, BlockMix{}, hw, false, top::LayerPlan{2, false, false, true}).k_parts, 2);
  // An explicit count: slices as equal as possible (344 blocks in 3: 115 + 115 + 114).
  v = top::k_slices(11008, 3, paper);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].k_blocks, 115);
  EXPECT_EQ(v[2].k_blocks, 114);
  EXPECT_EQ(v[2].k0 + v[2].k, 11008);
}

// A K-split layer is the sum of its passes, each an ordinary one-pass layer of
// its slice (pass 0 a refresh if the frame is): the model times equal slices
// once, and this recomputes every pass on its own, field by field.
TEST(PerfModel, KSplitIsTheSumOfItsSlices) {
  struct Case {
    HwConfig hw;
    LayerShape s;
    BlockMix mix;
  };
  HwConfig sm;
  sm.top = small();
  sm.dram = dram_preset("ddr4-3200", sm.freq_hz);
  const HwConfig paper;  // the paper-size top on the default memory
  const std::vector<Case> cases = {{sm, {5, 300, 9}, {0.3, 0.6, 0.1}},
                                   {sm, {7, 520, 5}, {0.0, 0.2, 0.8}},
                                   {paper, {32, 11008, 4096}, {0.358, 0.593, 0.049}},
                                   {paper, {16, 4096, 300}, {0.5, 0.5, 0.0}}};
  int passes = 0;
  for (const Case& c : cases)
    for (bool refresh : {false, true})
      for (const top::LayerPlan& pl : top::plan_candidates(c.s.rows, c.s.k, c.s.m, c.hw.top)) {
        if (pl.k_parts < 2) continue;
        const LayerTiming t = layer_timing(c.s, c.mix, c.hw, refresh, pl);
        LayerTiming sum;
        const auto sl = top::k_slices(c.s.k, pl.k_parts, c.hw.top);
        for (size_t i = 0; i < sl.size(); ++i) {
          const top::LayerPlan one{1, pl.tile_outer, pl.overlap, pl.condensed};
          add_pass(sum, layer_timing({c.s.rows, sl[i].k, c.s.m}, c.mix, c.hw, refresh && i == 0, one), i == 0);
          ++passes;
        }
        SCOPED_TRACE(fmt::format("{} x {} -> {}, {}, refresh {}", c.s.rows, c.s.k, c.s.m, top::plan_text(pl), refresh));
        EXPECT_EQ(t.k_parts, static_cast<int64_t>(sl.size()));
        EXPECT_EQ(t.cycles, sum.cycles);
        EXPECT_EQ(t.pre_cycles, sum.pre_cycles);
        EXPECT_EQ(t.wload_cycles, sum.wload_cycles);
        EXPECT_EQ(t.comp_cycles, sum.comp_cycles);
        EXPECT_EQ(t.dram_read_bytes, sum.dram_read_bytes);
        EXPECT_EQ(t.dram_write_bytes, sum.dram_write_bytes);
        EXPECT_EQ(t.pe_beats, sum.pe_beats);
        EXPECT_EQ(t.useful_macs, sum.useful_macs);
      }
  EXPECT_GT(passes, 20);  // the cases reach multi-pass candidates
}

TEST(PerfModel, TrafficIsTheRtlAddressStreams) {
  const top::TopConfig c = small();
  // 5 rows, 6 blocks (3 per lane: 2 rows per group -> 3 groups), 9 columns (3 tiles).
  top::LayerRegs r = top::make_regs(5, 6, 9, PreprocConfig{}, 0, false, c, false);
  ASSERT_EQ(r.grp_rows, 2);
  ASSERT_EQ(r.tiles, 3);
  r.tile_outer = false;
  top::Traffic t = top::traffic(r, c);
  EXPECT_EQ(t.feat_words, 5 * 6 * 2);
  EXPECT_EQ(t.weight_words, 3 * 3 * 6 * 4);  // groups x tiles x (KBLK x P)
  EXPECT_EQ(t.y_words, 5 * 3 * 1);
  EXPECT_EQ(t.yprev_words, 5 * 3 * 1);
  r.tile_outer = true;
  t = top::traffic(r, c);
  EXPECT_EQ(t.feat_words, 3 * 5 * 6 * 2);    // features again for every tile
  EXPECT_EQ(t.weight_words, 3 * 6 * 4);
  r.refresh = true;
  t = top::traffic(r, c);
  EXPECT_EQ(t.yprev_words, 0);
  EXPECT_EQ(t.feat_words, 3 * 5 * 6);
}

TEST(PerfModel, MonotoneInMixAndBandwidth) {
  HwConfig hw;  // paper configuration
  hw.dram = dram_preset("ddr4-3200");
  const LayerShape s{64, 2048, 2048};
  // More zero blocks never cost cycles with worst-case groups; with condensed
  // groups (more rows per group as the beats shrink) the packing of the rows
  // into groups can cost a little (observed: +0.09 % from 0 to 25 % zero).
  for (bool cond : {false, true}) {
    HwConfig h = hw;
    h.top.condensed_groups = cond;
    double prev = 1e30;
    for (double z = 0.0; z <= 1.0001; z += 0.25) {
      const LayerTiming t = layer_timing(s, BlockMix{z, 1 - z, 0}, h);
      EXPECT_LE(t.cycles, prev * (cond ? 1.002 : 1.0)) << "zero fraction " << z << " condensed " << cond;
      prev = static_cast<double>(t.cycles);
    }
  }
  const LayerTiming lo = layer_timing(s, BlockMix{0, 1, 0}, hw);
  const LayerTiming hi = layer_timing(s, BlockMix{0, 0, 1}, hw);
  EXPECT_GE(hi.comp_cycles, lo.comp_cycles) << "high blocks are two beats";
  EXPECT_DOUBLE_EQ(hi.flops_svla, hi.flops_full);
  HwConfig fast = hw;  // same latency, twice the bandwidth (71.7 B/cycle: two 64-byte ports)
  fast.dram.bytes_per_cycle *= 2;
  fast.port.count = 2;
  EXPECT_LT(layer_timing(s, BlockMix{0.3, 0.6, 0.1}, fast).cycles, layer_timing(s, BlockMix{0.3, 0.6, 0.1}, hw).cycles);
  // Too few outstanding requests for the latency: the stream is latency bound.
  HwConfig few = hw;
  few.top.max_out = 4;
  EXPECT_GT(layer_timing(s, BlockMix{0.3, 0.6, 0.1}, few).cycles, layer_timing(s, BlockMix{0.3, 0.6, 0.1}, hw).cycles);
}

// The analytic model (expected beats from the mix) against the exact model
// (beat counts of real condensed streams) on random frames.
// Worst-case groups: the same groups on both sides. Condensed groups: the
// analytic model packs rows of the mean beats, the exact one the real rows,
// so with this 16-entry buffer (2-4 rows per group) the group counts can
// differ; only the worst-case case is asserted (within 2.5 %: the largest
// error of these 20 fixed layers is 1.94 %), the condensed error printed
// (58.72 %: the group counts differ).
TEST(PerfModel, AnalyticVsExact) {
  for (bool cond : {false, true}) {
    HwConfig hw;
    hw.top = small();
    hw.top.condensed_groups = cond;
    double worst = 0;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const int rows = 2 + static_cast<int>(seed % 7), k = 256, m = 4 + static_cast<int>(seed % 9);
      const RandomLayer l = random_layer(seed, rows, k, hw.top.lanes);
      const PreprocConfig& pp = l.pp;
      const BeatCounts& bc = l.bc;
      const double nb = static_cast<double>(bc.zero + bc.low + bc.high);
      const top::LayerRegs r = top::make_regs(rows, k / 32, m, pp, 0, false, hw.top);
      const LayerTiming ex = layer_timing(r, m, bc, hw);
      const LayerTiming an = layer_timing({rows, k, m}, BlockMix{bc.zero / nb, bc.low / nb, bc.high / nb}, hw, false, plan_of(r));
      const double err = (static_cast<double>(an.cycles) - ex.cycles) / ex.cycles;
      worst = std::max(worst, std::abs(err));
      if (cond) continue;
      EXPECT_EQ(an.dram_read_bytes, ex.dram_read_bytes);
      EXPECT_LE(std::abs(err), 0.025) << "seed " << seed;
    }
    fmt::print("[perf] analytic vs exact beat counts, 20 random layers, {} groups: max |error| {:.2f}%\n",
               cond ? "condensed" : "worst-case", 100 * worst);
  }
}

// Condensed groups with many rows per group (a 512-entry block buffer, 48-66
// rows of K 256): the packing of real rows and of mean rows agree to within
// a group, and the cycles to within 1.5 % (observed: 1.15 % at most over these
// 20 fixed layers).
TEST(PerfModel, AnalyticVsExactCondensed) {
  HwConfig hw;
  hw.top = small();
  hw.top.bb_depth = 512;
  double worst = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const int rows = 48 + static_cast<int>(seed % 19), k = 256, m = 4 + static_cast<int>(seed % 9);
    const RandomLayer l = random_layer(seed, rows, k, hw.top.lanes);
    const PreprocConfig& pp = l.pp;
    const BeatCounts& bc = l.bc;
    const double nb = static_cast<double>(bc.zero + bc.low + bc.high);
    const top::LayerRegs r = top::make_regs(rows, k / 32, m, pp, 0, false, hw.top);
    ASSERT_TRUE(r.condensed);
    const LayerTiming ex = layer_timing(r, m, bc, hw);
    const LayerTiming an = layer_timing({rows, k, m}, BlockMix{bc.zero / nb, bc.low / nb, bc.high / nb}, hw, false, plan_of(r));
    const double err = (static_cast<double>(an.cycles) - ex.cycles) / ex.cycles;
    worst = std::max(worst, std::abs(err));
    EXPECT_LE(std::abs(an.groups - ex.groups), 1) << "seed " << seed;
    EXPECT_LE(std::abs(err), 0.015) << "seed " << seed << ": groups analytic " << an.groups << " exact " << ex.groups;
  }
  fmt::print("[perf] analytic vs exact, condensed groups in a 512-entry buffer, 20 random layers: max |error| {:.2f}%\n",
             100 * worst);
}

TEST(PerfModel, FullModelShapes) {
  const std::string dir = std::string(SPECVLA_SOURCE_DIR) + "/workloads";
  for (const char* name : {"openvla7b", "rdt1b"}) {
    const wl::Workload w = wl::load_workload(name, dir);
    const auto t0 = std::chrono::steady_clock::now();
    double cyc = 0, bytes = 0;
    std::map<std::pair<int64_t, int64_t>, LayerTiming> seen;  // identical layers are planned and timed once
    for (const auto& l : w.layers) {
      auto it = seen.find({l.k, l.m});
      if (it == seen.end())
        it = seen.emplace(std::make_pair(l.k, l.m), layer_timing({w.tokens, l.k, l.m}, BlockMix{0.3, 0.6, 0.1}, w.hw)).first;
      const LayerTiming& t = it->second;
      ASSERT_GT(t.cycles, 0);
      ASSERT_TRUE(std::isfinite(t.pe_util) && t.pe_util > 0 && t.pe_util <= 1) << l.name;
      cyc += static_cast<double>(t.cycles);
      bytes += static_cast<double>(t.dram_read_bytes + t.dram_write_bytes);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    fmt::print("[perf] {}: {} layers, {:.3g} cycles = {:.1f} ms at 500 MHz, {:.3g} GB DRAM (model evaluated in {:.1f} ms)\n",
               name, w.layers.size(), cyc, cyc / 500e3, bytes / 1e9, ms);
  }
}

// The DRAM presets come from one table: channels x per-channel peak is the
// aggregate the source quotes, and the aggregate is what the model times (the
// values the presets had as an if-chain, to the bit).
TEST(PerfModel, DramPresetsTable) {
  EXPECT_EQ(dram_presets(), (std::vector<std::string>{"ideal", "ddr4-3200", "lpddr4-4266", "lpddr5-6400", "hbm2e"}));
  struct Want {
    const char* name;
    int channels;
    double peak_bps;
    int latency;  // cycles at 500 MHz
  };
  for (const Want& w : {Want{"ddr4-3200", 1, 25.6e9, 30}, Want{"lpddr4-4266", 4, 34.1e9, 40},
                        Want{"lpddr5-6400", 8, 102.4e9, 45}, Want{"hbm2e", 80, 1935e9, 60}}) {
    const DramConfig d = dram_preset(w.name);
    EXPECT_EQ(d.channels, w.channels) << w.name;
    EXPECT_EQ(d.bytes_per_cycle, w.peak_bps * 0.70 / 500e6) << w.name;  // bit-exact
    EXPECT_EQ(d.latency, w.latency) << w.name;
    EXPECT_DOUBLE_EQ(d.channel_bytes_per_cycle() * d.channels, d.bytes_per_cycle) << w.name;
  }
  EXPECT_DOUBLE_EQ(dram_preset("hbm2e").channel_bytes_per_cycle() * 500e6 / 0.70, 24.1875e9);  // per pseudo-channel
  EXPECT_DOUBLE_EQ(dram_preset("lpddr5-6400").channel_bytes_per_cycle() * 500e6 / 0.70, 12.8e9);  // per x16 channel
  const DramConfig ideal = dram_preset("ideal");
  EXPECT_EQ(ideal.bytes_per_cycle, 64.0);
  EXPECT_EQ(ideal.latency, 4);
  EXPECT_EQ(ideal.channels, 1);
  try {
    dram_preset("ddr9");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: ideal, ddr4-3200, lpddr4-4266, lpddr5-6400, hbm2e"), std::string::npos) << e.what();
  }
  DramConfig bad = dram_preset("hbm2e");
  bad.channels = 0;
  EXPECT_THROW(bad.check(), std::invalid_argument);
}

TEST(PerfModel, BadInput) {
  HwConfig hw;
  EXPECT_THROW(layer_timing({1, 64, 64}, BlockMix{0.5, 0.6, 0}, hw), std::invalid_argument);
  EXPECT_THROW(layer_timing({1, 64, 64}, BlockMix{-0.1, 1.1, 0}, hw), std::invalid_argument);
  EXPECT_THROW(layer_timing({0, 64, 64}, BlockMix{}, hw), std::invalid_argument);
  EXPECT_THROW(layer_timing({1, 200000, 64}, BlockMix{}, hw), std::invalid_argument);  // beyond the weight buffer
  EXPECT_THROW(dram_preset("ddr9"), std::invalid_argument);
  hw.dram.bytes_per_cycle = 0;
  EXPECT_THROW(layer_timing({1, 64, 64}, BlockMix{}, hw), std::invalid_argument);
}

// The memory port: a DRAM faster than count x width is an error naming both
// bandwidths and the ports needed, or, with clip, runs at the port's rate.
// The default port is the RTL's: PortWords = 8 words of 64 B = 512 B/cycle.
TEST(PerfModel, PortCarriesTheDram) {
  HwConfig hw;
  ASSERT_EQ(hw.top.port_words, 8);
  EXPECT_EQ(hw.port_width(), 512);
  hw.dram = dram_preset("hbm2e");
  EXPECT_NEAR(hw.dram.bytes_per_cycle * 500e6, 1935e9 * 0.70, 1e6);  // A100 80GB PCIe x 0.70
  EXPECT_EQ(hw.ports_needed(), 6);  // 2709 / 512
  try {
    hw.check();
    ADD_FAILURE() << "hbm2e on one 512-byte port accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2709.0 B/cycle"), std::string::npos) << m;
    EXPECT_NE(m.find("512 B/cycle"), std::string::npos) << m;
    EXPECT_NE(m.find("PortWords = 8"), std::string::npos) << m;
    EXPECT_NE(m.find("6 ports"), std::string::npos) << m;
  }
  EXPECT_THROW(layer_timing({4, 64, 64}, BlockMix{}, hw), std::invalid_argument);
  EXPECT_THROW(layer_bounds({4, 64, 64}, BlockMix{}, hw), std::invalid_argument);
  hw.port.count = 6;
  EXPECT_NO_THROW(hw.check());
  bool clipped = true;
  EXPECT_DOUBLE_EQ(hw.effective_dram(&clipped).bytes_per_cycle, hw.dram.bytes_per_cycle);
  EXPECT_FALSE(clipped);
  HwConfig c = hw;
  c.port.count = 1;
  c.port.clip = true;
  EXPECT_DOUBLE_EQ(c.effective_dram(&clipped).bytes_per_cycle, 512.0);
  EXPECT_TRUE(clipped);
  // Clipped to 512 B/cycle the model equals a DRAM of exactly 512 B/cycle.
  HwConfig d512;
  d512.dram.latency = c.dram.latency;
  d512.dram.bytes_per_cycle = 512.0;
  EXPECT_EQ(layer_timing({8, 256, 64}, BlockMix{0.3, 0.6, 0.1}, c).cycles,
            layer_timing({8, 256, 64}, BlockMix{0.3, 0.6, 0.1}, d512).cycles);
  // A one-word port (PortWords = 1) carries 64 B/cycle: hbm2e needs 43 of them.
  HwConfig one = hw;
  one.top.port_words = 1;
  one.port.count = 1;
  EXPECT_EQ(one.ports_needed(), 43);
  EXPECT_THROW(one.check(), std::invalid_argument);
  EXPECT_NEAR(dram_preset("lpddr5-6400").bytes_per_cycle, 143.36, 0.01);
  HwConfig l5;
  l5.dram = dram_preset("lpddr5-6400");
  EXPECT_NO_THROW(l5.check());  // 143.4 B/cycle fits the 256-byte port
  l5.top.port_words = 1;
  EXPECT_THROW(l5.check(), std::invalid_argument);
  l5.port.count = 3;
  EXPECT_NO_THROW(l5.check());
  l5.port.width_bytes = 96;  // not whole blocks
  EXPECT_THROW(l5.check(), std::invalid_argument);
  l5.port.width_bytes = 64;
  l5.port.count = 0;
  EXPECT_THROW(l5.check(), std::invalid_argument);
  // PortWords the RTL cannot have: not a power of two, more than the lanes.
  for (int pw : {0, 3, 16}) {
    HwConfig b;
    b.top.port_words = pw;
    try {
      b.check();
      ADD_FAILURE() << "port_words " << pw << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("power of two and at most lanes = 8"), std::string::npos) << e.what();
    }
  }
}

// The physical limits of the OpenVLA-7B prefill (docs/perf_model.md,
// "Bounds"), by hand: 6.476e9 weights, 1.658e12 dense MACs; with the paper's
// mix 1.146e12 four-bit passes on 8192 multipliers at 500 MHz = 0.280 s.
TEST(PerfModel, BoundsOpenVla7bByHand) {
  const wl::Workload w = wl::load_workload("openvla7b", std::string(SPECVLA_SOURCE_DIR) + "/workloads");
  ASSERT_EQ(w.layers.size(), 224u);
  ASSERT_EQ(w.mixes.size(), 2u);
  EXPECT_EQ(w.mixes[0].name, "paper");
  EXPECT_DOUBLE_EQ(w.mixes[0].mix.zero, 0.358);
  Bounds b;
  double weights = 0, macs = 0;
  for (const auto& l : w.layers) {
    b += layer_bounds({w.tokens, l.k, l.m}, w.mix, w.hw);
    weights += static_cast<double>(l.k) * l.m;
    macs += 256.0 * l.k * l.m;
  }
  EXPECT_NEAR(weights, 6.476e9, 1e6);
  EXPECT_NEAR(macs, 1.658e12, 1e9);
  EXPECT_NEAR(b.passes_4bit, macs * (0.593 + 2 * 0.049), 1.0);
  EXPECT_NEAR(b.compute_s, 0.2797, 5e-4);
  // DRAM at ddr4-3200 (17.92 GB/s): 16-bit weights once dominate.
  const double bw = 25.6e9 * 0.70;
  double ybytes = 0, feat = 0;  // Y_{t-1} as 64-bit slots; X_t and X_{t-1} as s16
  for (const auto& l : w.layers) {
    ybytes += 256.0 * l.m * 8;
    feat += 256.0 * l.k * 4;
  }
  EXPECT_NEAR(b.read_once_bytes, 2 * weights + feat + ybytes, 1.0);
  EXPECT_NEAR(b.write_once_bytes, ybytes, 1.0);
  EXPECT_NEAR(b.dram_s, (2 * weights + feat + ybytes) / bw, 1e-9);
  EXPECT_GT(b.dram_s, 0.72);  // weights alone: 0.7228 s
  // 8-bit weights halve the weight bytes.
  Bounds b8;
  for (const auto& l : w.layers) b8 += layer_bounds({w.tokens, l.k, l.m}, w.mix, w.hw, false, 8);
  EXPECT_NEAR(b.read_once_bytes - b8.read_once_bytes, weights, 1.0);
  EXPECT_THROW(layer_bounds({1, 64, 64}, BlockMix{}, HwConfig{}, false, 4), std::invalid_argument);
}

// The design space: the paper's configuration does not reach the paper's
// ~27 ms per sVLA call at any DRAM; the smallest configuration that does is a
// row of the table, meets it, and nothing with fewer multipliers does.
// The OpenVLA-7B prefill's layers (7 shapes x 32 decoder layers).
std::vector<LayerShape> openvla_layers() {
  const wl::Workload w = wl::load_workload("openvla7b", std::string(SPECVLA_SOURCE_DIR) + "/workloads");
  std::vector<LayerShape> layers;
  for (const auto& l : w.layers) layers.push_back({w.tokens, l.k, l.m});
  return layers;
}
// The design-space axes restricted to the paper's operating point: 256
// tokens, the paper's zero share, 16-bit weights.
DseAxes paper_point_axes() {
  DseAxes a;
  a.tokens = {256};
  a.zero = {0.358};
  a.weight_bits = {16};
  return a;
}

TEST(PerfModel, DesignSpace) {
  const std::vector<LayerShape> layers = openvla_layers();
  const double target = PAPER_SVLA_CALL_S;
  EXPECT_NEAR(target, 0.02733, 1e-4);
  for (const char* d : {"ddr4-3200", "lpddr5-6400", "hbm2e"}) {
    const DsePoint p = dse_point(layers, 8192, 0.358, 256, d, 16, target);
    EXPECT_FALSE(p.meets) << d;
    EXPECT_GE(p.seconds, 0.2797 - 1e-3) << d;  // compute bound
  }
  const auto rows = dse_table(layers, target);
  EXPECT_EQ(rows.size(), 3u * 4 * 3 * 2);
  const auto best = dse_smallest(layers, target);
  ASSERT_TRUE(best.has_value());
  EXPECT_TRUE(best->meets);
  EXPECT_LE(best->seconds, target);
  for (const auto& r : rows)
    if (r.meets) {
      EXPECT_GE(r.multipliers, best->multipliers);
    }
  // At the paper's operating point (256 tokens, paper mix, 16-bit weights):
  // 1.146e12 / 0.0273 s / 500 MHz = 84 k multipliers at least, and only an
  // HBM-class memory carries 12.96 GB of weights in time.
  const auto at = dse_smallest(layers, target, paper_point_axes());
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->multipliers, 98304);
  EXPECT_EQ(at->dram, "hbm2e");
  EXPECT_THROW(dse_point({}, 8192, 0.3, 256, "hbm2e", 16, target), std::invalid_argument);
  EXPECT_THROW(dse_point(layers, 8192, 1.3, 256, "hbm2e", 16, target), std::invalid_argument);
  EXPECT_THROW(dse_point(layers, 8192, 0.3, 256, "ddr9", 16, target), std::invalid_argument);
}

// The array a multiplier count maps to (one rule for the design space and
// the host's scenarios): lanes doubled from 8 until pe_per_line <= 255.
TEST(PerfModel, DesignSpaceArray) {
  const std::vector<std::array<int64_t, 3>> want = {{8192, 8, 32},    {16384, 8, 64},   {65536, 16, 128},
                                                    {98304, 16, 192}, {131072, 32, 128}, {196608, 32, 192},
                                                    {262144, 64, 128}, {256, 8, 1}};
  for (const auto& [m, lanes, pes] : want) {
    const top::TopConfig c = dse_array(m);
    EXPECT_EQ(c.lanes, lanes) << m;
    EXPECT_EQ(c.pe_per_line, pes) << m;
    EXPECT_EQ(c.wb_depth, param::WB_DEPTH) << m;  // the depths stay rtl/specvla_params.vh's
    EXPECT_EQ(c.bb_depth, param::BB_DEPTH) << m;
    // the result and Y_{t-1} FIFOs grow with the PEs per line above the base's 32, never shrink
    const top::TopConfig base;
    const int64_t f = std::max<int64_t>(pes, base.pe_per_line);
    EXPECT_EQ(c.res_depth, (base.res_depth * f + base.pe_per_line - 1) / base.pe_per_line) << m;
    // the Y_{t-1} FIFO keeps the base's 16 rows: a row is ceil(WPT / Cw) entries of Cw = min(PortWords, WPT) words
    const int wpt = (pes + 7) / 8, cw = std::min(c.port_words, wpt);
    EXPECT_EQ(dse_yf_rows(base), 16);
    EXPECT_EQ(c.yf_depth, pes > base.pe_per_line ? 16 * ((wpt + cw - 1) / cw) * cw : base.yf_depth) << m;
    if (pes >= base.pe_per_line) {
      EXPECT_EQ(dse_yf_rows(c), 16) << m;  // (8 x 1: 64 one-word rows)
    }
  }
  EXPECT_EQ(dse_array(98304).res_depth, 96);
  EXPECT_EQ(dse_array(98304).yf_depth, 384);  // 16 rows of 3 x 8 words
  top::TopConfig w16;
  w16.port_words = 16;
  EXPECT_EQ(dse_array(196608, w16).yf_depth, 512);  // 16 rows of 2 x 16 words (24 used): 384 words held only 12
  EXPECT_EQ(dse_yf_depth(dse_array(196608, w16), 32), 1024);
  EXPECT_EQ(read_bus_bits(dse_array(196608, w16)), 16 * 512);
  // The read ports the RTL-timed sweep tries: PortWords 8 .. lanes, each on
  // the channels that carry hbm2e's 2709 B/cycle, the FIFO at 16 and 32 rows.
  const DramConfig hbm = dram_preset("hbm2e");
  const std::vector<top::TopConfig> pc = dse_port_candidates(hbm, 196608, top::TopConfig{});
  ASSERT_EQ(pc.size(), 6u);
  const std::vector<std::array<int, 3>> want_pc = {{8, 8, 384}, {8, 8, 768}, {16, 4, 512}, {16, 4, 1024}, {32, 2, 384}, {32, 2, 768}};
  for (size_t i = 0; i < pc.size(); ++i) {
    EXPECT_EQ(pc[i].port_words, want_pc[i][0]) << i;
    EXPECT_EQ(pc[i].channels, want_pc[i][1]) << i;
    EXPECT_EQ(pc[i].yf_depth, want_pc[i][2]) << i;
    EXPECT_EQ(read_bus_bits(pc[i]), 32768) << i;
    EXPECT_EQ(pc[i].lanes, 32);
  }
  EXPECT_EQ(dse_port_candidates(hbm, 196608, top::TopConfig{}, false).size(), 1u);
  EXPECT_EQ(dse_port_candidates(dram_preset("ddr4-3200"), 8192, top::TopConfig{}).size(), 2u);  // 8 lanes: PortWords 8 only
  EXPECT_EQ(dse_array(8192).res_depth, top::TopConfig{}.res_depth);
  EXPECT_THROW(dse_array(0), std::invalid_argument);
  EXPECT_THROW(dse_array(100), std::invalid_argument);         // not whole PEs
  EXPECT_THROW(dse_array(8192 + 32), std::invalid_argument);   // 257 PEs: not 8 equal lanes
  EXPECT_THROW(dse_array(128), std::invalid_argument);         // 4 PEs: fewer than 8 lanes
  top::TopConfig bad;
  bad.wb_depth = 0;
  EXPECT_THROW(dse_array(8192, bad), std::invalid_argument);
}

// The RTL-timed design space: every timed point is at or above its bound and
// is exactly the layer_timing sum on the configuration it reports, the
// fastest of the read ports it tried. For the paper's ~27 ms the bound
// answers 98304 multipliers at hbm2e, which the RTL runs at 1.34x its bound
// with PortWords 16 on 4 memory channels (31.22 ms; PortWords 8 on 8
// channels, the same 32-Kbit bus: 33.53 ms = 1.44x; 70.35 ms = 3.0x on one
// port before issue 24 part 1), and the smallest count the RTL reaches it
// with is 196608 (32 x 192, PortWords 32 on 2 channels, 20.61 ms).
// Directed: at 300 ms the bound picks 8192 at lpddr5-6400 (279.7 ms bound;
// the RTL runs it in 322.4 ms), the RTL 16384 at lpddr5-6400 (287.2 ms;
// 160.8 ms at hbm2e, the faster DRAM loses the tie-break).
TEST(PerfModel, DesignSpaceRtlTimed) {
  const std::vector<LayerShape> layers = openvla_layers();
  ASSERT_EQ(layers.size(), 7u * 32);  // 7 shapes, 32 decoder layers
  const double target = PAPER_SVLA_CALL_S;
  DseAxes ax = paper_point_axes();
  const auto bound = dse_smallest(layers, target, ax);
  ASSERT_TRUE(bound.has_value());
  EXPECT_EQ(bound->multipliers, 98304);
  EXPECT_EQ(bound->timing, DseTiming::kBound);
  EXPECT_EQ(bound->seconds, bound->bound_s);
  EXPECT_EQ(bound->lanes, 16);
  EXPECT_EQ(bound->pe_per_line, 192);
  ax.timing = DseTiming::kRtl;
  // The bound's point on the RTL: its time is the host's layer_timing sum
  // (the 7 shapes, 32 times each).
  const DsePoint p = dse_point(layers, 98304, 0.358, 256, "hbm2e", 16, target, ax);
  ASSERT_FALSE(p.skipped()) << p.skip;
  EXPECT_EQ(p.bound_s, bound->bound_s);
  EXPECT_FALSE(p.meets);
  double sum = 0;
  for (size_t i = 0; i < 7; ++i) sum += 32 * layer_timing(layers[i], p.mix, p.hw).seconds;
  EXPECT_NEAR(p.seconds, sum, 1e-9);
  EXPECT_NEAR(p.seconds, p.pre_s + p.wload_s + p.comp_s, 1e-9);
  EXPECT_EQ(p.hw.top.port_words, 16);
  EXPECT_EQ(p.hw.top.channels, 4);  // 2709 B/cycle over 1024-byte channels: 3, rounded up to a power of two
  EXPECT_EQ(p.hw.top.yf_depth, 512);
  EXPECT_NEAR(p.ratio(), 1.28, 0.01);  // 29.78 ms against 23.31 ms (31.22 ms before issue 24 part 3's ridden row ends, ResDepth 16)
  // Every candidate timed, none faster than the chosen, none below the bound.
  ASSERT_EQ(p.port_sweep.size(), 4u);  // PortWords 8 and 16, FIFO 16 and 32 rows
  for (const DsePort& q : p.port_sweep) {
    EXPECT_TRUE(q.skip.empty()) << q.skip;
    EXPECT_GE(q.seconds, p.seconds);
    EXPECT_GE(q.seconds, p.bound_s);
    EXPECT_EQ(q.bus_bits, 32768);
    EXPECT_EQ(q.yf_bits, int64_t{q.yf_depth} * 512);
  }
  EXPECT_NEAR(p.port_sweep[0].seconds / p.bound_s, 1.38, 0.01);  // PortWords 8 x 8 channels: 32.09 ms (33.53 before part 3)
  EXPECT_GT(p.port_sweep[0].pre_s, 1.9 * p.pre_s);               // PRE halves with 16-word requests
  DseAxes fixed = ax;
  fixed.sweep_port = false;
  const DsePoint p8 = dse_point(layers, 98304, 0.358, 256, "hbm2e", 16, target, fixed);
  EXPECT_EQ(p8.hw.top.port_words, 8);
  EXPECT_EQ(p8.hw.top.channels, 8);
  EXPECT_EQ(p8.seconds, p.port_sweep[0].seconds);
  EXPECT_GE(p.dram_bytes, p.once_bytes);
  EXPECT_EQ(p.hw.effective_dram().bytes_per_cycle, p.hw.dram.bytes_per_cycle);  // not clipped
  for (int64_t m : ax.multipliers)
    for (const char* d : {"lpddr5-6400", "hbm2e"}) {
      const DsePoint q = dse_point(layers, m, 0.358, 256, d, 16, target, ax);
      ASSERT_FALSE(q.skipped()) << m << " " << d << ": " << q.skip;
      EXPECT_GE(q.seconds, q.bound_s) << m << " " << d;
      EXPECT_GE(q.comp_s, q.compute_s * (1 - 1e-12)) << m << " " << d;
      EXPECT_GT(q.seconds, 0.016) << m << " " << d;  // the fastest: 196608 at hbm2e, 16.40 ms
      EXPECT_EQ(q.meets, q.seconds <= target) << m << " " << d;
      EXPECT_EQ(q.meets, m >= 131072 && std::string(d) == "hbm2e") << m << " " << d;  // 131072: 21.88 ms
    }
  DseLog log;
  const auto rtl = dse_smallest(layers, target, ax, &log);
  ASSERT_TRUE(rtl.has_value());
  EXPECT_EQ(rtl->multipliers, 131072);
  EXPECT_EQ(rtl->dram, "hbm2e");
  EXPECT_EQ(rtl->hw.top.port_words, 32);
  EXPECT_EQ(rtl->hw.top.channels, 2);
  EXPECT_NEAR(rtl->ratio(), 1.25, 0.01);  // 32 x 128: 21.88 ms against 17.48 ms (before issue 24 part 3: 196608, 20.61 ms)
  EXPECT_EQ(log.timed, 2);  // the bound meets 27.3 ms only at hbm2e from 98304 up; 131072 is the second
  EXPECT_TRUE(log.skipped.empty());
  // Directed: the two modes pick different designs.
  ax.timing = DseTiming::kBound;
  const auto b300 = dse_smallest(layers, 0.300, ax);
  ax.timing = DseTiming::kRtl;
  const auto r300 = dse_smallest(layers, 0.300, ax);
  ASSERT_TRUE(b300.has_value());
  ASSERT_TRUE(r300.has_value());
  EXPECT_EQ(b300->multipliers, 8192);
  EXPECT_EQ(b300->dram, "lpddr5-6400");
  EXPECT_EQ(r300->multipliers, 8192);  // the paper's array at hbm2e, 292.75 ms (16384 at lpddr5-6400 before issue 24 part 3)
  EXPECT_EQ(r300->dram, "hbm2e");
  EXPECT_TRUE(r300->meets);
  EXPECT_LE(r300->seconds, 0.300);
  EXPECT_GE(r300->seconds, r300->bound_s);
  EXPECT_EQ(r300->lanes * r300->pe_per_line * 32, r300->multipliers);
}

// What the RTL cannot run is skipped with its reason, never timed or dropped
// silently; bad axes throw.
TEST(PerfModel, DesignSpaceRtlSkipsAndBadInput) {
  const std::vector<LayerShape> layers = {{0, 4096, 4096}};
  DseAxes ax;
  ax.timing = DseTiming::kRtl;
  const double target = 1.0;  // every bound meets it
  const DsePoint odd = dse_point(layers, 8192 + 32, 0.358, 256, "hbm2e", 16, target, ax);
  EXPECT_TRUE(odd.skipped());
  EXPECT_FALSE(odd.meets);
  EXPECT_NE(odd.skip.find("lanes"), std::string::npos) << odd.skip;
  const DsePoint w8 = dse_point(layers, 8192, 0.358, 256, "hbm2e", 8, target, ax);
  EXPECT_NE(w8.skip.find("W_W = 16"), std::string::npos) << w8.skip;
  const DsePoint rows = dse_point(layers, 8192, 0.358, 1 << param::BIDX_W, "hbm2e", 16, 1e9, ax);
  EXPECT_NE(rows.skip.find("rows 65536"), std::string::npos) << rows.skip;  // the host plan's own message
  DseAxes only8 = ax;
  only8.weight_bits = {8};
  only8.multipliers = {8192, 8192 + 32};
  DseLog log;
  EXPECT_FALSE(dse_smallest(layers, target, only8, &log).has_value());
  ASSERT_EQ(log.skipped.size(), 2u * 4 * 3 * 3);  // every (multipliers, zero, DRAM, tokens) point
  for (const DsePoint& q : log.skipped) EXPECT_TRUE(q.skipped());
  // A target no bound meets: nothing is timed, every point is ruled out.
  DseLog none;
  EXPECT_FALSE(dse_smallest(layers, 1e-9, ax, &none).has_value());
  EXPECT_EQ(none.timed, 0);
  EXPECT_EQ(none.ruled_out, int64_t(ax.multipliers.size() * 4 * 3 * 3 * 2));
  DseAxes bad = ax;
  bad.top.lanes = 3;
  EXPECT_THROW(dse_smallest(layers, target, bad), std::invalid_argument);
  EXPECT_THROW(dse_point(layers, 8192, 0.3, 256, "hbm2e", 16, target, bad), std::invalid_argument);
  bad = ax;
  bad.drams.clear();
  EXPECT_THROW(dse_smallest(layers, target, bad), std::invalid_argument);
  EXPECT_THROW(dse_point(layers, 8192, 0.3, 256, "ddr9", 16, target, ax), std::invalid_argument);
  EXPECT_THROW(dse_point(layers, 8192, -0.1, 256, "hbm2e", 16, target, ax), std::invalid_argument);
  EXPECT_THROW(dse_point(layers, 8192, 0.3, 256, "hbm2e", 4, target, ax), std::invalid_argument);
  EXPECT_THROW(dse_point({}, 8192, 0.3, 256, "hbm2e", 16, target, ax), std::invalid_argument);
}

TEST(Workload, StepsAndMixes) {
  const wl::Workload d = wl::load_workload("openvla7b_decode", std::string(SPECVLA_SOURCE_DIR) + "/workloads");
  EXPECT_EQ(d.steps, 7);
  EXPECT_EQ(d.tokens, 1);
  EXPECT_TRUE(d.has_mix);
  EXPECT_THROW(wl::run_sequence(d, {}, {}, nullptr), std::invalid_argument);  // perf only
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"steps":0})", "t"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"mixes":[]})", "t"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"mix":{"low":1},"mixes":[{"low":1}]})", "t"),
               std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"hw":{"dram":"hbm2e"}})", "t"),
               std::runtime_error);  // the port cannot carry it
  const wl::Workload ok = wl::parse_workload(
      R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"hw":{"dram":"hbm2e","ports":43},"mixes":[{"name":"a","low":1},{"zero":0.5,"low":0.5}]})", "t");
  EXPECT_EQ(ok.mixes.size(), 2u);
  EXPECT_EQ(ok.mixes[1].name, "mix1");
  EXPECT_EQ(ok.hw.port.count, 43);
}

TEST(Workload, BadFiles) {
  EXPECT_THROW(wl::load_workload("no_such_workload", "/nonexistent"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload("{ not json", "t"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2})", "t"), std::runtime_error);  // no layers
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":0}]})", "t"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"bogus":1})", "t"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4},{"k":8,"m":4}]})", "t"),
               std::runtime_error);  // chain k != previous m
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":"a","m":4}]})", "t"), std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"thresholds":{"t_z":3,"t_h":2}})", "t"),
               std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"mix":{"zero":0.5}})", "t"),
               std::runtime_error);
  EXPECT_THROW(wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}],"hw":{"dram":"x"}})", "t"),
               std::runtime_error);
  EXPECT_THROW(wl::load_frames("/nonexistent.json", 1, 1), std::runtime_error);
  const wl::Workload ok = wl::parse_workload(R"({"name":"x","tokens":2,"layers":[{"k":32,"m":4}]})", "t");
  EXPECT_EQ(ok.layers.size(), 1u);
}

}  // namespace
