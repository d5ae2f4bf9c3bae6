// Accelerator top (rtl/specvla_top.v) vs golden model (specvla::top): random
// single layers on every quick configuration with memory backpressure, reset
// in the middle of a layer, register checks, bad configurations; directed
// layers for saturation, a long write stall and writes while busy; the state
// predictor's registers through the top.
#include <random>

#include <gtest/gtest.h>

#include "specvla/perf_model.hpp"
#include "top_check.hpp"
#include "top_configs.hpp"
#include "top_sp_port.hpp"
#include "top_vtops.hpp"

using namespace specvla;
using namespace specvla::top;
using namespace specvla::top::tb;
namespace stb = specvla::tb;

namespace {

// A configuration's TopConfig and the name its runs (and waveforms) carry; the
// typed suites run every quick configuration of rtl/specvla_top_spec.toml
// (tb/top_vtops.hpp, generated).
template <class V>
struct Cfg {
  static TopConfig get() { return VTop<V>::config(); }
  static std::string name() { return std::string("top_") + VTop<V>::name; }
};

template <class V>
class Top : public ::testing::Test {};
using Configs = QuickTops<::testing::Types>;
TYPED_TEST_SUITE(Top, Configs);

// Random layers under three memories: ideal (latency 1..12; 64 bytes per
// cycle per word of the port: never limits), bandwidth limited (8 .. 64 x
// PortWords bytes per cycle, latency 1..40: the performance model's DRAM
// model), noisy (random wait states on every channel). Y_t bit-exact in every
// run; the performance model's cycles equal to the RTL's on the deterministic
// memories. Under the noisy memory a layer's cycles are a random variable:
// the layer runs with different memory seeds until the mean is known to
// 0.5 % (sample_cycles) and that mean is within 2 % of the model's
// Monte-Carlo mean.
enum class Mem { Ideal, Bandwidth, Noisy };

template <class V>
void random_layers(uint64_t base, Mem kind) {
  const TopConfig c = Cfg<V>::get();
  const char* kname = kind == Mem::Ideal ? "ideal" : (kind == Mem::Bandwidth ? "bw" : "noisy");
  for (uint64_t seed : stb::seeds(base, 12)) {
    std::mt19937_64 rng(seed);
    const LayerCase lc = random_case(rng, c);
    MemTiming mt;
    mt.seed = seed;
    mt.latency = std::uniform_int_distribution<int>(1, 12)(rng);
    // the aggregate over the channels (each channel gets bytes_per_cycle / channels)
    mt.bytes_per_cycle = 64.0 * c.port_words * c.channels;
    if (kind == Mem::Bandwidth) {
      mt.latency = std::uniform_int_distribution<int>(1, 40)(rng);
      mt.bytes_per_cycle = std::uniform_real_distribution<double>(8, 64.0 * c.port_words * c.channels)(rng);
    }
    if (kind == Mem::Noisy) {
      mt.req_stall = 0.3;
      mt.rsp_gap = 0.3;
      mt.wr_stall = 0.4;
    }
    const std::string name = fmt::format("{}_{}_{}", Cfg<V>::name(), kname, seed);
    const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
    TopHarness<V> h(name, c);
    check_layer_case(h, lc, ref, c, mt, seed, name);
    if (::testing::Test::HasFailure()) return;
  }
}

// The model predicts the distribution, not only the mean: one small layer
// (the noisiest relative spread seen, top_l2p4 seed 2032) run 200 times under
// the noisy memory; the spread of one run agrees with the model's within
// 25 % (the sampling error of either estimate is about 5 %) and the means
// within 3 %.
TEST(TopDirected, NoisyMemoryDistribution) {
  const TopConfig c = Cfg<Vtop_l2p4>::get();
  const uint64_t seed = 2032;
  std::mt19937_64 rng(seed);
  const LayerCase lc = random_case(rng, c);
  MemTiming mt;
  mt.seed = seed;
  mt.latency = std::uniform_int_distribution<int>(1, 12)(rng);
  mt.req_stall = 0.3;
  mt.rsp_gap = 0.3;
  mt.wr_stall = 0.4;
  const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
  TopHarness<Vtop_l2p4> h("top_l2p4_distribution", c);
  std::vector<double> cyc;
  for (int run = 0; run < 200; ++run) {
    MemTiming m = mt;
    m.seed = 777000 + static_cast<uint64_t>(run);
    Memory mem(m);
    const RunResult r = h.run_layer(mem, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs);
    ASSERT_EQ(first_mismatch(r.y, ref.y), "") << "run " << run;
    cyc.push_back(r.cnt[CYCLES]);
  }
  const CycleStats st = stats_of(cyc);
  perf::HwConfig hw = hw_of(c, mt);
  hw.dram.trials = 2000;
  const perf::LayerTiming lt = perf::layer_timing(lc.regs, lc.cols, perf::beat_counts(ref.streams, ref.qr, c.lanes), hw);
  fmt::print("[perf] distribution over 200 RTL runs: mean {:.1f} sd {:.2f}; model (2000 draws) mean {} sd {:.2f}\n",
             st.mean, st.sd, lt.cycles, lt.cycles_sd);
  EXPECT_NEAR(lt.cycles_sd / st.sd, 1.0, 0.25);
  EXPECT_NEAR(static_cast<double>(lt.cycles) / st.mean, 1.0, 0.03);
}

TYPED_TEST(Top, RandomLayersIdealMemory) { random_layers<TypeParam>(1000, Mem::Ideal); }
TYPED_TEST(Top, RandomLayersBandwidthLimited) { random_layers<TypeParam>(4000, Mem::Bandwidth); }
TYPED_TEST(Top, RandomLayersNoisyMemory) { random_layers<TypeParam>(2000, Mem::Noisy); }

// Reset in the middle of a layer (in every phase), then the same layer again
// from scratch: the second run must be bit-exact.
TYPED_TEST(Top, ResetMidLayer) {
  using V = TypeParam;
  const TopConfig c = Cfg<V>::get();
  for (uint64_t seed : stb::seeds(3000, 6)) {
    std::mt19937_64 rng(seed);
    const LayerCase lc = random_case(rng, c, 0.0);
    MemTiming mt;
    mt.seed = seed;
    mt.req_stall = 0.2;
    mt.rsp_gap = 0.2;
    const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
    const std::string name = fmt::format("{}_reset_{}", Cfg<V>::name(), seed);
    TopHarness<V> h(name, c);
    Memory mem(mt);
    // First a full run to learn the length, then a run cut at a random point
    // in its first three quarters (the cut run draws other wait states, so it
    // can be a little shorter than the first: seeds 3028 / 3030 of 80 were).
    const RunResult full = h.run_layer(mem, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs);
    ASSERT_FALSE(full.err);
    const int64_t cut = std::uniform_int_distribution<int64_t>(1, std::max<int64_t>(1, full.sim_cycles * 3 / 4))(rng);
    h.program(lc.regs, Bases{});
    RunResult tmp;
    ASSERT_FALSE(h.start_and_run(mem, tmp, 10'000'000, cut)) << "seed " << seed;
    ASSERT_TRUE(h.reg_read(reg::STATUS) & 1u) << "busy after " << cut << " cycles, seed " << seed;
    h.reset(mem);
    EXPECT_EQ(h.reg_read(reg::STATUS), 0u) << "seed " << seed;
    EXPECT_EQ(h.reg_read(reg::ROWS), 0u) << "registers not reset, seed " << seed;
    Bases b2;
    b2.y = 0x0e0000;  // fresh output area: nothing left from the cut run can pass for Y_t
    const RunResult r = h.run_layer(mem, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, b2);
    const std::string diff = first_mismatch(r.y, ref.y);
    if (!diff.empty()) FAIL() << fmt::format("seed {} (reset at {}): {}; FST {}", seed, cut, diff, h.dut().keep());
    check_counters(r, ref, lc.regs, c, seed);  // counters restarted: nothing of the cut run is counted
    // Once more on a deterministic memory, so that the cycles after a reset
    // are checked against the model too.
    MemTiming ideal;
    ideal.latency = mt.latency;
    Memory mem2(ideal);
    Bases b3;
    b3.y = 0x100000;
    const RunResult r3 = h.run_layer(mem2, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, b3);
    EXPECT_EQ(first_mismatch(r3.y, ref.y), "") << "seed " << seed;
    check_perf(r3, ref, lc.regs, c, ideal, seed, name, lc.cols);
  }
}

// Registers read back what was written; START with a bad configuration sets
// STATUS.ERR and does not run.
TYPED_TEST(Top, RegistersAndBadConfig) {
  using V = TypeParam;
  const TopConfig c = Cfg<V>::get();
  TopHarness<V> h(Cfg<V>::name() + "_regs", c);
  const int rw[] = {reg::TZ, reg::TH, reg::QM, reg::QSH, reg::DY_SHIFT, reg::ROWS, reg::KBLK, reg::TILES,
                    reg::GRP_ROWS, reg::XCUR, reg::XPREV, reg::WBASE, reg::YPREV, reg::YOUT};
  const uint32_t mask[] = {0x3fffff, 0x3fffff, 0xffff, 0x1f, 0xf, 0xffff, 0xffff, 0xfff, 0xffff,
                           0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 14; ++i) {
    const uint32_t v = static_cast<uint32_t>(rng());
    h.reg_write(rw[i], v);
    EXPECT_EQ(h.reg_read(rw[i]), v & mask[i]) << "register " << rw[i];
  }
  for (int k = 0; k < 7; ++k) {
    h.reg_write(reg::SP_COEF0 + k, 0x123456u + k);
    EXPECT_EQ(h.reg_read(reg::SP_COEF0 + k), 0x123456u + k);
  }
  // T_s, T_d: u44 as a low word and the high 12 bits (docs/arch.md register map)
  for (int lo : {reg::SP_TS_LO, reg::SP_TD_LO}) {
    const uint32_t vlo = static_cast<uint32_t>(rng()), vhi = static_cast<uint32_t>(rng());
    h.reg_write(lo, vlo);
    h.reg_write(lo + 1, vhi);
    EXPECT_EQ(h.reg_read(lo), vlo) << "register " << lo;
    EXPECT_EQ(h.reg_read(lo + 1), vhi & 0xfffu) << "register " << lo + 1;
  }
  EXPECT_EQ(h.reg_read(63), 0u) << "unmapped address reads 0";
  Memory mem(MemTiming{});
  struct Bad {
    const char* what;
    LayerRegs r;
  };
  LayerRegs ok = make_regs(2, 2, 4, PreprocConfig{}, 0, false, c);
  ASSERT_TRUE(regs_valid(ok, c));
  std::vector<Bad> bad;
  auto add = [&](const char* w, auto f) { LayerRegs r = ok; f(r); bad.push_back({w, r}); };
  add("rows 0", [](LayerRegs& r) { r.rows = 0; });
  add("kblk 0", [](LayerRegs& r) { r.k_blocks = 0; });
  add("tiles 0", [](LayerRegs& r) { r.tiles = 0; });
  add("group 0", [](LayerRegs& r) { r.grp_rows = 0; });
  add("K beyond weight buffer", [&](LayerRegs& r) { r.k_blocks = c.max_k_blocks() + 1; });
  add("group beyond block buffer", [&](LayerRegs& r) {
    r.condensed = false;  // with CTRL.CONDENSED GRP_ROWS is only a cap
    r.grp_rows = max_group_rows(r.k_blocks, c) + 1;
  });
  add("two tiles beyond weight buffer", [&](LayerRegs& r) {
    r.overlap = true;
    r.k_blocks = c.lanes * (c.wb_depth / 2 + 1);
    r.grp_rows = 1;
  });
  const RegsError want[] = {RegsError::Shape, RegsError::Shape, RegsError::Shape, RegsError::Shape,
                           RegsError::WeightBuffer, RegsError::BlockBuffer, RegsError::DoubleBuffer};
  for (size_t i = 0; i < bad.size(); ++i) EXPECT_EQ(regs_error(bad[i].r, c), want[i]) << bad[i].what;
  for (const auto& b : bad) {
    EXPECT_FALSE(regs_valid(b.r, c)) << b.what;
    h.program(b.r, Bases{});
    RunResult res;
    ASSERT_TRUE(h.start_and_run(mem, res, 100)) << b.what;
    EXPECT_TRUE(res.err) << b.what;
    EXPECT_EQ(res.err_code, static_cast<uint32_t>(regs_error(b.r, c))) << b.what << ": " << regs_error_text(b.r, c);
    EXPECT_NE(regs_error(b.r, c), RegsError::None) << b.what;
    EXPECT_EQ(res.cnt[CYCLES], 0u) << b.what;
    EXPECT_EQ(mem.writes(), 0u) << b.what;
  }
  // A good configuration after a bad one clears ERR and runs (on the empty
  // memory: all-zero features, weights and Y_{t-1}; cycles checked too).
  h.program(ok, Bases{});
  RunResult res;
  ASSERT_TRUE(h.start_and_run(mem, res, 100000));
  EXPECT_FALSE(res.err);
  EXPECT_EQ(res.err_code, 0u);
  const FeatMat zx = FeatMat::Zero(ok.rows, ok.k_blocks * param::BLOCK);
  const auto zref = layer_step(zx, zx, pe::WeightMat::Zero(ok.k_blocks * param::BLOCK, ok.tiles * c.pe_per_line),
                               YMat::Zero(ok.rows, ok.tiles * c.pe_per_line), ok, c);
  EXPECT_EQ(first_mismatch(mem.read_y(Bases{}.y, ok.rows, ok.tiles, c), zref.y), "");
  check_counters(res, zref, ok, c, 0);
  check_perf(res, zref, ok, c, MemTiming{}, 0, Cfg<V>::name() + "_after_bad");
}

// The small layer of the cycle diagram in docs/arch.md: 2 rows x 2 blocks ->
// 4 columns, latency 4, ideal memory. PRE and WLOAD lengths derived by hand
// from the RTL structure (19 and 14 cycles).
TEST(TopDirected, SmallLayerPhaseCycles) {
  const TopConfig c = Cfg<Vtop_l2p4>::get();
  FeatMat cur = FeatMat::Constant(2, 64, 3), prev = FeatMat::Constant(2, 64, 1);
  pe::WeightMat w = pe::WeightMat::Constant(64, 4, 2);
  PreprocConfig pp;  // tz 0: no zero blocks; th = max: every block low
  pp.th = (1u << 22) - 1;
  pp.qm = 1;  // SH = 0: code = dX = 2
  LayerRegs r = make_regs(2, 2, 4, pp, 0, false, c, false);
  r.tile_outer = false;
  ASSERT_EQ(r.grp_rows, 2);
  const YMat yp = YMat::Zero(2, 4);
  const auto wp = pad_weights(w, 2, 1, c);
  const auto ref = layer_step(cur, prev, wp, yp, r, c);
  TopHarness<Vtop_l2p4> h("top_directed_small", c);
  Memory mem(MemTiming{});
  const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
  EXPECT_EQ(first_mismatch(res.y, ref.y), "");
  EXPECT_EQ(res.y(0, 0), 64 * 2 * 2);  // 64 elements x weight 2 x code 2 (independent of the model)
  EXPECT_EQ(res.cnt[PRE_CYC], 19u);
  EXPECT_EQ(res.cnt[WLOAD_CYC], 14u);
  check_perf(res, ref, r, c, MemTiming{}, 0, "directed_small");
}

// A two-word port (Vtop_l2p4w2): 3 rows x 3 blocks -> 8 columns (2 tiles),
// group outer, without and with OVERLAP. Every stream ends inside a wide
// word (KBLK odd): per row X_t and X_{t-1} runs of 2 + 1 blocks (4 requests,
// 6 words), per tile and column 2 + 1 weight blocks (2 requests, 3 words),
// one word per Y_{t-1} request. The memory counts what it was asked for
// (independent of the model); Y_t bit-exact, cycles and phases equal to the
// model's on a fixed-latency and on a bandwidth-limited memory.
TEST(TopDirected, TwoWordPortRequests) {
  const TopConfig c = Cfg<Vtop_l2p4w2>::get();
  ASSERT_EQ(c.port_words, 2);
  const int rows = 3, kb = 3, cols = 8;
  std::mt19937_64 rng(4242);
  std::uniform_int_distribution<int> x(-300, 300), wv(-7, 7);
  FeatMat cur(rows, kb * param::BLOCK), prev(rows, kb * param::BLOCK);
  for (int n = 0; n < rows; ++n)
    for (int e = 0; e < kb * param::BLOCK; ++e) {
      prev(n, e) = static_cast<int16_t>(x(rng));
      cur(n, e) = static_cast<int16_t>(prev(n, e) + x(rng) / 4);
    }
  pe::WeightMat w(kb * param::BLOCK, cols);
  for (int i = 0; i < w.rows(); ++i)
    for (int m = 0; m < cols; ++m) w(i, m) = static_cast<int16_t>(wv(rng));
  PreprocConfig pp;
  pp.tz = 40;
  pp.th = 400;
  pp.qm = 1;
  pp.qsh = 2;
  for (bool ovl : {false, true}) {
    TopConfig cc = c;
    cc.overlap_tiles = ovl;
    LayerRegs r = make_regs(rows, kb, cols, pp, 0, false, cc);
    r.tile_outer = false;
    ASSERT_EQ(r.tiles, 2);
    ASSERT_EQ(r.overlap, ovl);
    const YMat yp = YMat::Constant(rows, cols, 5);
    const auto wp = pad_weights(w, kb, r.tiles, c);
    const auto ref = layer_step(cur, prev, wp, yp, r, c);
    for (double bpc : {128.0, 45.0}) {
      MemTiming mt;
      mt.latency = 7;
      mt.bytes_per_cycle = bpc;
      const std::string name = fmt::format("top_l2p4w2_requests_ovl{}_{:.0f}", ovl, bpc);
      TopHarness<Vtop_l2p4w2> h(name, c);
      Memory mem(mt);
      const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
      ASSERT_FALSE(res.err);
      EXPECT_EQ(first_mismatch(res.y, ref.y), "") << name;
      const int64_t groups = static_cast<int64_t>(perf::row_groups(r, c, perf::beat_counts(ref.streams, ref.qr, c.lanes)).size());
      ASSERT_EQ(groups, 1) << name;
      // one group: PRE once; weights once per tile; Y_{t-1} one word per row and tile
      const uint64_t want_req = rows * 4 + r.tiles * c.pe_per_line * 2 + rows * r.tiles * c.words_per_tile();
      const uint64_t want_words = rows * 6 + r.tiles * c.pe_per_line * 3 + rows * r.tiles * c.words_per_tile();
      EXPECT_EQ(mem.requests(), want_req) << name;
      EXPECT_EQ(mem.req_words(), want_words) << name;
      check_counters(res, ref, r, c, 0);
      check_perf(res, ref, r, c, mt, 0, name);
    }
  }
}

// Condensed groups (CTRL.CONDENSED): 12 rows x 8 blocks -> 8 columns, every
// block low (4 beats per row and lane against 8 worst case) in a 16-entry
// block buffer: groups of 3 rows (3 x 4 + 8 > 16 stops the 4th), cut short by
// the fit, where worst-case sizing allows 2. Bit-exact, the group count from
// the counters, and the model exact to the cycle, with both loop orders.
TEST(TopDirected, CondensedGroups) {
  const TopConfig c = Cfg<Vtop_l2p4>::get();
  const int rows = 12, kb = 8;
  FeatMat cur = FeatMat::Constant(rows, kb * param::BLOCK, 3), prev = FeatMat::Constant(rows, kb * param::BLOCK, 1);
  pe::WeightMat w = pe::WeightMat::Constant(kb * param::BLOCK, 8, 2);
  PreprocConfig pp;
  pp.th = (1u << 22) - 1;
  pp.qm = 1;
  for (bool tile_outer : {false, true}) {
    LayerRegs r = make_regs(rows, kb, 8, pp, 0, false, c);
    r.tile_outer = tile_outer;
    ASSERT_TRUE(r.condensed);
    ASSERT_EQ(max_group_rows(kb, c), 2);
    const YMat yp = YMat::Zero(rows, 8);
    const auto wp = pad_weights(w, kb, r.tiles, c);
    const auto ref = layer_step(cur, prev, wp, yp, r, c);
    const auto groups = perf::row_groups(r, c, perf::beat_counts(ref.streams, ref.qr, c.lanes));
    ASSERT_EQ(groups.size(), 4u);
    for (const auto& g : groups) EXPECT_EQ(g.rows, 3);
    EXPECT_TRUE(groups[0].cut);
    EXPECT_FALSE(groups[3].cut);
    TopHarness<Vtop_l2p4> h("top_directed_condensed", c);
    Memory mem(MemTiming{});
    const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
    EXPECT_EQ(first_mismatch(res.y, ref.y), "") << "tile_outer " << tile_outer;
    check_counters(res, ref, r, c, 0);
    check_perf(res, ref, r, c, MemTiming{}, 0, tile_outer ? "condensed_tile_outer" : "condensed_group_outer");
  }
}

// Saturation of Y_t (numerics §10, top_out_acc), on both configurations (one
// and two output words per row): Y_{t-1} next to Y_MAX and Y_MIN with
// accumulations of the same sign, shifted by DY_SHIFT 15, clip to the bounds;
// a row with Y_{t-1} = 0 does not clip. Every block low with code dX = 2 (as
// in SmallLayerPhaseCycles), so each accumulation is known without the
// model: 64 elements x 2 x w.
TYPED_TEST(Top, SaturatedAccumulation) {
  using V = TypeParam;
  const TopConfig c = Cfg<V>::get();
  const int cols = c.pe_per_line, shift = 15;
  FeatMat cur = FeatMat::Constant(3, 64, 3), prev = FeatMat::Constant(3, 64, 1);
  pe::WeightMat w(64, cols);
  for (int m = 0; m < cols; ++m) w.col(m).setConstant(static_cast<int16_t>(m % 2 ? -32768 : 32767 - m));
  PreprocConfig pp;
  pp.th = (1u << 22) - 1;
  pp.qm = 1;
  LayerRegs r = make_regs(3, 2, cols, pp, shift, false, c, false);
  YMat yp = YMat::Zero(3, cols);
  for (int m = 0; m < cols; ++m) {
    yp(0, m) = m % 2 ? Y_MIN + 1 + m : Y_MAX - 1 - m;  // clips
    yp(1, m) = m % 2 ? Y_MIN : Y_MAX;                  // already at the bound: stays
  }
  const auto wp = pad_weights(w, 2, 1, c);
  const auto ref = layer_step(cur, prev, wp, yp, r, c);
  TopHarness<V> h(Cfg<V>::name() + "_saturation", c);
  Memory mem(MemTiming{});
  const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
  EXPECT_EQ(first_mismatch(res.y, ref.y), "") << "FST " << h.dut().keep();
  for (int m = 0; m < cols; ++m) {
    const int64_t acc = int64_t{64} * 2 * w(0, m);
    EXPECT_EQ(res.y(0, m), m % 2 ? Y_MIN : Y_MAX) << "column " << m;
    EXPECT_EQ(res.y(1, m), m % 2 ? Y_MIN : Y_MAX) << "column " << m;
    EXPECT_EQ(res.y(2, m), acc * (int64_t{1} << shift)) << "column " << m;
  }
  check_counters(res, ref, r, c, 0);
  check_perf(res, ref, r, c, MemTiming{}, 0, Cfg<V>::name() + "_saturation");
}

// A long write stall: wr_ready low for the first 4000 cycles (the layer takes
// far fewer), so finished rows pile up: one in top_out_acc, one in the PE
// array's reduction register, then ResDepth = 2 in every PE's result FIFO,
// and the line refuses the next row end (admission stall). 10 rows in one
// condensed group of the l2p10 top (every block low: one beat per row and
// lane; 9 + 2 <= 12 entries), two tiles, random data: Y_t bit-exact and the
// counters. (On the l2p4 top until its ResDepth went from 8 to 16, which its
// 16-entry lanes could no longer fill: 19 rows would be needed.)
TEST(TopDirected, LongWriteStall) {
  const TopConfig c = Cfg<Vtop_l2p10>::get();
  ASSERT_EQ(c.res_depth, 2);
  const int rows = 10, kb = 2, cols = 20;
  std::mt19937_64 rng(stb::seeds(6000, 1).front());
  std::uniform_int_distribution<int> xd(-8000, 8000), dd(1, 3), wd(-32768, 32767);
  FeatMat cur(rows, kb * param::BLOCK), prev(rows, kb * param::BLOCK);
  for (int n = 0; n < rows; ++n)
    for (int j = 0; j < kb * param::BLOCK; ++j) {
      prev(n, j) = static_cast<int16_t>(xd(rng));
      cur(n, j) = static_cast<int16_t>(prev(n, j) + dd(rng));
    }
  pe::WeightMat w(kb * param::BLOCK, cols);
  for (int i = 0; i < w.rows(); ++i)
    for (int m = 0; m < cols; ++m) w(i, m) = static_cast<int16_t>(wd(rng));
  PreprocConfig pp;
  pp.th = (1u << 22) - 1;  // every changed block low
  pp.qm = 1;
  LayerRegs r = make_regs(rows, kb, cols, pp, 0, false, c, true);
  r.tile_outer = false;
  YMat yp(rows, cols);
  for (int n = 0; n < rows; ++n)
    for (int m = 0; m < cols; ++m) yp(n, m) = static_cast<int64_t>(rng() % 2000001) - 1000000;
  const auto wp = pad_weights(w, kb, r.tiles, c);
  const auto ref = layer_step(cur, prev, wp, yp, r, c);
  ASSERT_EQ(perf::row_groups(r, c, perf::beat_counts(ref.streams, ref.qr, c.lanes)).size(), 1u);
  TopHarness<Vtop_l2p10> h("top_directed_write_stall", c);
  MemTiming mt;
  mt.wr_hold = 4000;
  Memory mem(mt);
  const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
  EXPECT_EQ(first_mismatch(res.y, ref.y), "") << "FST " << h.dut().keep();
  check_counters(res, ref, r, c, 0);
  EXPECT_GT(res.cnt[CYCLES], mt.wr_hold) << "the layer ended inside the stall";
  EXPECT_GT(res.cnt[WR_STALL], 0u);
}

// Writes while BUSY are ignored (docs/arch.md register map): in the middle of
// a layer every configuration register is written with other values and CTRL
// with START; each still reads its old value, the layer is not restarted, and
// it ends bit-exact with the counters of the programmed configuration.
TEST(TopDirected, WriteWhileBusy) {
  const TopConfig c = Cfg<Vtop_l2p4>::get();
  const uint64_t seed = stb::seeds(6100, 1).front();
  std::mt19937_64 rng(seed);
  const LayerCase lc = random_case(rng, c, 0.0);
  const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
  TopHarness<Vtop_l2p4> h("top_directed_write_busy", c);
  Memory mem(MemTiming{});
  const Bases b;
  mem.load_features(b.xcur, lc.cur, lc.regs.k_blocks);
  mem.load_features(b.xprev, lc.prev, lc.regs.k_blocks);
  mem.load_y(b.yprev, lc.yprev, lc.regs.tiles, c);
  mem.load_weights(b.w, lc.wp, lc.regs.k_blocks);
  h.program(lc.regs, b);
  std::vector<uint32_t> before(64);
  for (int a = 0; a < 64; ++a) before[a] = h.reg_read(a);
  RunResult res;
  ASSERT_FALSE(h.start_and_run(mem, res, 10'000'000, 20)) << "seed " << seed;
  ASSERT_TRUE(h.reg_read(reg::STATUS) & 1u) << "seed " << seed;
  std::vector<int> cfg_regs;
  for (int a = reg::CTRL; a <= reg::YOUT; ++a)
    if (a != reg::STATUS) cfg_regs.push_back(a);
  for (int a = reg::SP_COEF0; a <= reg::SP_TD_HI; ++a) cfg_regs.push_back(a);
  for (int a : cfg_regs) h.reg_write(a, ~before[a]);  // CTRL: START set, the other bits flipped
  for (int a : cfg_regs) EXPECT_EQ(h.reg_read(a), before[a]) << "register " << a << " written while busy";
  ASSERT_TRUE(h.resume(mem, res, 10'000'000)) << "seed " << seed;
  EXPECT_FALSE(res.err);
  const YMat y = mem.read_y(b.y, lc.regs.rows, lc.regs.tiles, c);
  EXPECT_EQ(first_mismatch(y, ref.y), "") << "seed " << seed << "; FST " << h.dut().keep();
  check_counters(res, ref, lc.regs, c, seed);
}

// The state predictor's registers take effect: C[k], T_s and T_d written over
// the register port, read back, and transactions through the top's sp_* ports
// give the model's results. T_s and T_d sit on the largest distance of the
// transactions (at least 2^32, so both words of each matter) and one above,
// which flips that transaction's acceptance and near count.
TEST(TopDirected, StatePredictorRegisters) {
  namespace spm = specvla::sp;
  namespace sptb = specvla::tb::sp;
  const TopConfig c = Cfg<Vtop_l2p4>::get();
  TopHarness<Vtop_l2p4> h("top_directed_sp_regs", c);
  for (uint64_t seed : stb::seeds(6200, 2)) {
    std::mt19937_64 rng(seed);
    spm::Config cfg = sptb::random_config(rng);
    for (auto& k : cfg.coef) k = std::max<uint32_t>(k, spm::COEF_MAX / 2);  // distances above 2^32
    const std::vector<sptb::Txn> txns = sptb::random_txns(rng, 24);
    uint64_t vmax = 0, smax = 0;
    for (const auto& t : txns) {
      if (!t.state) vmax = std::max(vmax, spm::verify_dist_raw(cfg, t.a, t.b));
      for (const auto& o : t.objs) smax = std::max(smax, spm::sq_dist_raw(t.g, o));
    }
    ASSERT_GE(vmax, uint64_t{1} << 32) << "seed " << seed;
    std::vector<sptb::Result> want[2];
    for (int up = 0; up < 2; ++up) {
      cfg.ts = vmax + static_cast<uint64_t>(up);
      cfg.td = smax + static_cast<uint64_t>(up);
      program_sp(h, cfg);
      for (int k = 0; k < spm::DIMS; ++k) EXPECT_EQ(h.reg_read(reg::SP_COEF0 + k), cfg.coef[k]);
      const uint64_t ts = h.reg_read(reg::SP_TS_LO) | (uint64_t{h.reg_read(reg::SP_TS_HI)} << 32);
      const uint64_t td = h.reg_read(reg::SP_TD_LO) | (uint64_t{h.reg_read(reg::SP_TD_HI)} << 32);
      EXPECT_EQ(ts, cfg.ts);
      EXPECT_EQ(td, cfg.td);
      for (size_t i = 0; i < txns.size(); ++i) {
        want[up].push_back(sptb::expected(cfg, txns[i]));
        std::vector<SpBeat> beats;
        sptb::beats_of(txns[i], beats);
        const SpResult r = run_sp(h, beats);
        sptb::Result got;
        got.state = r.state;
        got.accept = r.accept;
        got.active = r.active;
        got.count = r.count;
        got.dist = r.dist;
        EXPECT_EQ(got, want[up][i]) << fmt::format("seed {} T_s {} T_d {} transaction {}: RTL {} model {}", seed,
                                                    cfg.ts, cfg.td, i, sptb::to_string(got),
                                                    sptb::to_string(want[up][i]));
      }
    }
    EXPECT_NE(want[0], want[1]) << "seed " << seed << ": the threshold step changed no result";
  }
}

}  // namespace

namespace {
// Double-buffered weight tiles (CTRL.OVERLAP): 8 rows x 4 blocks -> 12
// columns (3 tiles; two tiles of 2 blocks per lane fill the 4-entry banks) and
// 16 rows x 2 blocks -> 8 columns,
// random residual data in condensed groups of the 16-entry block buffer
// (several groups), both loop orders, with and without overlap, on a
// fixed-latency, two bandwidth-limited and a noisy memory. Y_t bit-exact in
// every run; the model exact to the cycle on the deterministic memories and
// within 2 % of the mean under wait states; overlap never slower there.
TEST(TopDirected, OverlapTiles) {
  const TopConfig c = Cfg<Vtop_l2p4>::get();
  for (uint64_t seed : stb::seeds(5000, 4)) {
    // seeds 5000, 5002: 8 rows x 4 blocks -> 12 columns; 5001, 5003: 16 rows x 2 blocks -> 8 columns (8-word
    // tiles against 1-word Y_{t-1} rows: the two streams interleave at the outstanding limit)
    const bool wide = seed % 2 == 0;
    std::mt19937_64 rng(seed);
    auto ui = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    LayerCase lc;
    const int rows = wide ? 8 : 16, kb = wide ? 4 : 2, k = kb * param::BLOCK;
    lc.cols = wide ? 12 : 8;
    lc.prev = FeatMat(rows, k);
    lc.cur = FeatMat(rows, k);
    for (int n = 0; n < rows; ++n)
      for (int b = 0; b < kb; ++b) {
        const int amp = std::array<int, 3>{0, 24, 3000}[static_cast<size_t>(ui(0, 2))];  // zero, low, high
        for (int e = 0; e < param::BLOCK; ++e) {
          const int j = b * param::BLOCK + e;
          lc.prev(n, j) = static_cast<int16_t>(ui(-8000, 8000));
          lc.cur(n, j) = static_cast<int16_t>(lc.prev(n, j) + ui(-amp, amp));
        }
      }
    lc.w = pe::WeightMat(k, lc.cols);
    for (int i = 0; i < k; ++i)
      for (int m = 0; m < lc.cols; ++m) lc.w(i, m) = static_cast<int16_t>(ui(-32768, 32767));
    PreprocConfig pp;
    pp.tz = 300;
    pp.th = 6000;
    pp.qm = 40000;
    pp.qsh = 16;
    lc.regs = make_regs(rows, kb, lc.cols, pp, 1, false, c);
    lc.wp = pad_weights(lc.w, kb, lc.regs.tiles, c);
    lc.yprev = YMat(rows, lc.regs.tiles * c.pe_per_line);
    for (int n = 0; n < rows; ++n)
      for (int m = 0; m < lc.yprev.cols(); ++m) lc.yprev(n, m) = ui(-1000000, 1000000);
    ASSERT_EQ(lc.regs.tiles, wide ? 3 : 2);
    ASSERT_TRUE(lc.regs.overlap) << "make_regs overlaps when two tiles fit";
    for (bool tile_outer : {false, true}) {
      std::array<uint32_t, 2> cyc{};
      for (bool ovl : {false, true}) {
        lc.regs.tile_outer = tile_outer;
        lc.regs.overlap = ovl;
        const auto ref = layer_step(lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs, c);
        const auto groups = perf::row_groups(lc.regs, c, perf::beat_counts(ref.streams, ref.qr, c.lanes));
        EXPECT_GE(groups.size(), 2u) << "seed " << seed;
        const std::string name = fmt::format("top_l2p4_overlap{}_{}_{}", ovl, tile_outer ? "tile" : "group", seed);
        TopHarness<Vtop_l2p4> h(name, c);
        MemTiming fixed;
        fixed.latency = 6;
        MemTiming bw;
        bw.latency = 20;
        bw.bytes_per_cycle = 24;
        MemTiming ddr4;  // the ddr4-3200 preset: 35.84 B/cycle, 30 cycles
        ddr4.latency = 30;
        ddr4.bytes_per_cycle = 35.84;
        MemTiming noisy;
        noisy.seed = seed;
        noisy.latency = 3;
        noisy.req_stall = 0.3;
        noisy.rsp_gap = 0.3;
        noisy.wr_stall = 0.4;
        for (const MemTiming& mt : {fixed, bw, ddr4, noisy}) check_layer_case(h, lc, ref, c, mt, seed, name, 8);
        Memory mem(fixed);
        cyc[ovl ? 1 : 0] = h.run_layer(mem, lc.cur, lc.prev, lc.wp, lc.yprev, lc.regs).cnt[CYCLES];
      }
      fmt::print("[perf] overlap seed {} {} outer: {} cycles without, {} with\n", seed, tile_outer ? "tile" : "group",
                 cyc[0], cyc[1]);
      EXPECT_LT(cyc[1], cyc[0]) << "seed " << seed;
    }
  }
}
}  // namespace
