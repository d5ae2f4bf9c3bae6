// RTL (rtl/state_predictor.v) against the bit-accurate model, bit-exact on every
// result field, plus terminate_o timing. Directed edge cases carry independent
// hand-computed expectations as well.
//   SPECVLA_SEED=<n> replays one seed; SPECVLA_SEEDS=<k> sets the seed count.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <random>

#include <fmt/format.h>

#include "specvla/state_predictor.hpp"
#include "state_predictor_harness.hpp"
#include "state_predictor_configs.hpp"
#include "tb_common.hpp"

namespace m = specvla::sp;
namespace h = specvla::tb::sp;

namespace {

std::string test_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fmt::format("state_predictor_{}_{}", info->test_suite_name(), info->name());
}

// Runs the transactions on the RTL (compared with the model inside the harness).
h::RunReport run_on_rtl(const m::Config& cfg, const std::vector<h::Txn>& txns, const h::RunOpts& o = {},
                        const std::string& suffix = "") {
  h::Harness hw(test_name() + suffix);
  hw.set_config(cfg);
  auto rep = hw.run(txns, o);
  EXPECT_TRUE(rep.ok) << rep.message;
  EXPECT_EQ(rep.results, txns.size());
  return rep;
}

h::Txn verify_txn(const m::ActionRaw& a, const m::ActionRaw& b) {
  h::Txn t;
  t.a = a;
  t.b = b;
  return t;
}

h::Txn state_txn(bool closed, const m::CoordRaw& g, std::vector<m::CoordRaw> objs) {
  h::Txn t;
  t.state = true;
  t.closed = closed;
  t.g = g;
  t.objs = std::move(objs);
  return t;
}

uint64_t plain_l1(const m::Config& cfg, const m::ActionRaw& a, const m::ActionRaw& b) {
  uint64_t s = 0;
  for (int k = 0; k < m::DIMS; ++k) s += static_cast<uint64_t>(std::abs(a[k] - b[k])) * cfg.coef[k];
  return s;
}

}  // namespace

TEST(StatePredictorDirected, VerifyDistanceExactlyAtThreshold) {
  m::Config cfg = m::Config::from_real(h::example_config());
  const m::ActionRaw a{100, -200, 300, 0, 5, -5, 16384}, b{90, -150, 300, 1, -5, 5, 16000};
  const uint64_t d = plain_l1(cfg, a, b);
  ASSERT_GT(d, 0u);
  cfg.ts = d;  // dist == T_s: not below the threshold -> reject, no termination
  EXPECT_FALSE(h::expected(cfg, verify_txn(a, b)).accept);
  auto rep = run_on_rtl(cfg, {verify_txn(a, b)}, {}, "_eq");
  EXPECT_EQ(rep.terminate_pulses, 0u);
  cfg.ts = d + 1;  // dist == T_s - 1: accept, one termination pulse
  EXPECT_TRUE(h::expected(cfg, verify_txn(a, b)).accept);
  rep = run_on_rtl(cfg, {verify_txn(a, b)}, {}, "_eq1");
  EXPECT_EQ(rep.terminate_pulses, 1u);
}

TEST(StatePredictorDirected, GripperOpenOneObjectExactlyAtThreshold) {
  m::RealConfig rc = h::example_config();
  rc.t_d = 0.25;  // 2048 LSB: (2048)^2 = 4194304 is exactly T_d^2
  const m::Config cfg = m::Config::from_real(rc);
  ASSERT_EQ(cfg.td, 4194305u);
  // Host path: the object exactly 0.25 m away along x is near (D <= T_d^2).
  const auto env = m::predict_state(cfg, -1, {0.5, -0.3, 0.1}, {{0.75, -0.3, 0.1}});
  EXPECT_TRUE(env.active);
  EXPECT_EQ(env.near_count, 1);
  EXPECT_EQ(env.min_dist_raw, 4194304u);
  EXPECT_TRUE(m::predict_state_float(rc, -1, {0.5, -0.3, 0.1}, {{0.75, -0.3, 0.1}}));
  const m::CoordRaw g = m::coords_to_fixed({0.5, -0.3, 0.1});
  auto at = [&](int dx) { return m::CoordRaw{static_cast<int16_t>(g[0] + dx), g[1], g[2]}; };
  const auto t_at = state_txn(false, g, {at(2048)});
  const auto t_out = state_txn(false, g, {at(2049)});
  const auto t_in3 = state_txn(false, g, {at(-2048)});
  EXPECT_TRUE(h::expected(cfg, t_at).active);
  EXPECT_FALSE(h::expected(cfg, t_out).active);
  EXPECT_EQ(h::expected(cfg, t_out).dist, 2049u * 2049u);
  EXPECT_TRUE(h::expected(cfg, t_in3).active);
  run_on_rtl(cfg, {t_at, t_out, t_in3});
}

TEST(StatePredictorDirected, ZeroObjects) {
  const m::Config cfg = m::Config::from_real(h::example_config());
  const auto open = state_txn(false, {1, 2, 3}, {});
  const auto closed = state_txn(true, {1, 2, 3}, {});
  EXPECT_FALSE(h::expected(cfg, open).active);  // G_s = -1 and n = 0: inactive
  EXPECT_TRUE(h::expected(cfg, closed).active);
  EXPECT_EQ(h::expected(cfg, open).dist, m::DIST_MAX);
  run_on_rtl(cfg, {open, closed, open, open, closed});
}

TEST(StatePredictorDirected, GripperClosedNothingNear) {
  const m::Config cfg = m::Config::from_real(h::example_config());
  const m::CoordRaw g = m::coords_to_fixed({0.0, 0.0, 0.3});
  const auto t = state_txn(true, g, {m::coords_to_fixed({1.0, 0.0, 0.3}), m::coords_to_fixed({0.0, -1.5, 0.0})});
  const auto e = h::expected(cfg, t);
  EXPECT_TRUE(e.active);
  EXPECT_EQ(e.count, 0);
  run_on_rtl(cfg, {t, state_txn(false, g, t.objs)});
}

TEST(StatePredictorDirected, ActionsAtBoundsAndBeyond) {
  const m::RealConfig rc = h::example_config();
  const m::Config cfg = m::Config::from_real(rc);
  std::array<double, 7> lo{}, hi{}, below{}, above{}, huge{};
  for (int k = 0; k < 7; ++k) {
    lo[k] = rc.a_low[k];
    hi[k] = rc.a_high[k];
    below[k] = rc.a_low[k] - 0.5;
    above[k] = rc.a_high[k] + 0.5;
    huge[k] = 1e6;  // beyond the Q1.14 range too
  }
  const auto raw_lo = m::actions_to_fixed(cfg, lo), raw_hi = m::actions_to_fixed(cfg, hi);
  EXPECT_EQ(m::actions_to_fixed(cfg, below), raw_lo);  // clamped to A_low
  EXPECT_EQ(m::actions_to_fixed(cfg, above), raw_hi);
  EXPECT_EQ(m::actions_to_fixed(cfg, huge), raw_hi);
  // Full-range difference on every dimension: sum of 1/sigma, within epsilon.
  double want = 0.0;
  for (double s : rc.sigma) want += 1.0 / s;
  const auto v = m::verify(cfg, below, above);
  EXPECT_NEAR(v.dist, want, m::verify_epsilon(rc));
  EXPECT_NEAR(m::verify_distance_float(rc, below, above), want, 1e-9);
  EXPECT_FALSE(v.accept);
  run_on_rtl(cfg, {verify_txn(raw_lo, raw_hi), verify_txn(m::actions_to_fixed(cfg, below), m::actions_to_fixed(cfg, huge)),
                   verify_txn(raw_hi, raw_lo), verify_txn(raw_lo, raw_lo)});
}

TEST(StatePredictorDirected, IdenticalActions) {
  m::Config cfg = m::Config::from_real(h::example_config());
  const m::ActionRaw a{1, -2, 3, -4, 5, -6, 16384};
  cfg.ts = 0;  // T_s = 0: nothing is below it
  EXPECT_EQ(h::expected(cfg, verify_txn(a, a)).dist, 0u);
  EXPECT_FALSE(h::expected(cfg, verify_txn(a, a)).accept);
  run_on_rtl(cfg, {verify_txn(a, a)}, {}, "_ts0");
  cfg.ts = 1;
  EXPECT_TRUE(h::expected(cfg, verify_txn(a, a)).accept);
  const auto rep = run_on_rtl(cfg, {verify_txn(a, a), verify_txn(a, a)}, {}, "_ts1");
  EXPECT_EQ(rep.terminate_pulses, 2u);
}

TEST(StatePredictorDirected, ExtremeValuesDoNotOverflow) {
  m::Config cfg;
  cfg.coef.fill(m::COEF_MAX);
  cfg.ts = m::THR_MAX;
  cfg.td = m::THR_MAX;
  m::ActionRaw a{}, b{};
  a.fill(m::IN_MAX);
  b.fill(m::IN_MIN);
  const uint64_t dmax = 7ull * 65535ull * m::COEF_MAX;  // < 2^43 (numerics.md §9.5)
  EXPECT_EQ(h::expected(cfg, verify_txn(a, b)).dist, dmax);
  EXPECT_LE(dmax, m::DIST_MAX);
  const m::CoordRaw gmin{m::IN_MIN, m::IN_MIN, m::IN_MIN}, gmax{m::IN_MAX, m::IN_MAX, m::IN_MAX};
  EXPECT_EQ(h::expected(cfg, state_txn(false, gmin, {gmax})).dist, 3ull * 65535ull * 65535ull);
  EXPECT_TRUE(h::expected(cfg, verify_txn(a, b)).accept);
  run_on_rtl(cfg, {verify_txn(a, b), verify_txn(b, a), state_txn(false, gmin, {gmax, gmin}),
                   state_txn(false, gmax, {gmin})});
}

TEST(StatePredictorDirected, NearCountSaturates) {
  m::Config cfg;
  cfg.td = 1;  // near iff D == 0
  std::vector<m::CoordRaw> objs(m::CNT_MAX + 5, m::CoordRaw{7, 8, 9});
  objs[100] = {0, 0, 0};  // one far object in the middle
  const auto t = state_txn(false, {7, 8, 9}, objs);
  const auto e = h::expected(cfg, t);
  EXPECT_EQ(e.count, m::CNT_MAX);
  EXPECT_EQ(e.dist, 0u);
  run_on_rtl(cfg, {t, state_txn(false, {7, 8, 9}, {{0, 0, 0}})});
}

// Mode switches with no idle cycle: alternate verification and state transactions
// with every beat valid and the output always ready. The input must never stall
// and all results must come back in order.
TEST(StatePredictorDirected, BackToBackModeSwitches) {
  std::mt19937_64 rng(42);
  m::Config cfg = m::Config::from_real(h::example_config());
  std::vector<h::Txn> txns;
  size_t beats = 0;
  for (int i = 0; i < 200; ++i) {
    auto r = h::random_txns(rng, 2);
    r[0].state = false;  // verification, then a state transaction of 0..n objects
    r[1].state = true;
    if (i % 3 == 0) r[1].objs.clear();
    for (auto& t : r) {
      beats += t.state ? 1 + t.objs.size() : 1;
      txns.push_back(t);
    }
  }
  h::thresholds_on_data(rng, cfg, txns);
  uint64_t accepts = 0;
  for (const auto& t : txns) accepts += !t.state && h::expected(cfg, t).accept;
  const auto rep = run_on_rtl(cfg, txns);
  EXPECT_EQ(rep.in_stall_cycles, 0u);
  EXPECT_EQ(rep.terminate_pulses, accepts);
  EXPECT_LE(rep.cycles, beats + 4);  // one beat per cycle plus the pipeline latency
  fmt::print("back-to-back: {} transactions, {} beats in {} cycles, {} accepts\n", txns.size(), beats, rep.cycles,
             accepts);
}

TEST(StatePredictorDirected, ConfigChangeBetweenTransactions) {
  std::mt19937_64 rng(5);
  const auto txns = h::random_txns(rng, 50);
  h::Harness hw(test_name());
  for (int i = 0; i < 4; ++i) {
    m::Config cfg = h::random_config(rng);
    h::thresholds_on_data(rng, cfg, txns);
    hw.set_config(cfg);  // the predictor is idle between runs
    const auto rep = hw.run(txns, {});
    ASSERT_TRUE(rep.ok) << rep.message;
    EXPECT_EQ(rep.results, txns.size());
  }
}

// One seed of constrained random: random coefficients, thresholds placed on the
// data (ties and ties + 1), the given bubbles, backpressure and reset rate.
namespace {
struct SeedRun {
  h::RunReport rep;
  uint64_t txns = 0, accepts = 0;
};
SeedRun run_seed(uint64_t seed, int n, h::RunOpts o) {
  std::mt19937_64 rng(seed);
  m::Config cfg = h::random_config(rng);
  const auto txns = h::random_txns(rng, n);
  h::thresholds_on_data(rng, cfg, txns);
  SeedRun r;
  r.txns = txns.size();
  for (const auto& t : txns) r.accepts += !t.state && h::expected(cfg, t).accept;
  o.seed = seed;
  h::Harness hw(fmt::format("{}_seed{}", test_name(), seed));
  hw.set_config(cfg);
  r.rep = hw.run(txns, o);
  EXPECT_TRUE(r.rep.ok) << "seed " << seed << " (replay: SPECVLA_SEED=" << seed << "): " << r.rep.message;
  return r;
}
}  // namespace

TEST(StatePredictorRandom, CrossCheckManySeeds) {
  uint64_t total = 0;
  for (uint64_t seed : specvla::tb::seeds(100, 24)) {
    h::RunOpts o;
    o.bubble = (seed % 3 == 0) ? 0.0 : 0.3;
    o.stall = (seed % 4 == 0) ? 0.0 : 0.5;
    const auto r = run_seed(seed, 300, o);
    if (!r.rep.ok) return;
    ASSERT_EQ(r.rep.results, r.txns) << "seed " << seed;
    ASSERT_EQ(r.rep.terminate_pulses, r.accepts) << "seed " << seed;
    fmt::print("seed {}: {} results, {} accepts, {} cycles, bubble {} stall {}\n", seed, r.rep.results, r.accepts,
               r.rep.cycles, o.bubble, o.stall);
    total += r.rep.results;
  }
  EXPECT_GT(total, 0u);
}

TEST(StatePredictorRandom, ResetMidStream) {
  uint64_t resets = 0;
  for (uint64_t seed : specvla::tb::seeds(500, 20)) {
    h::RunOpts o;
    o.bubble = 0.2;
    o.stall = 0.3;
    o.reset_rate = 0.005;
    const auto r = run_seed(seed, 200, o);
    if (!r.rep.ok) return;
    EXPECT_EQ(r.rep.results + r.rep.dropped, r.txns) << "seed " << seed;
    fmt::print("seed {}: {} resets, {} results compared, {} transactions lost to resets\n", seed, r.rep.resets,
               r.rep.results, r.rep.dropped);
    resets += r.rep.resets;
  }
  EXPECT_GT(resets, 0u);
}

// The SPECVLA_ASSERT protocol checks stop the simulation on an illegal sequence
// (the legal sequences of the tests above never trigger them).
TEST(StatePredictorProtocolDeathTest, AssertionsCatchIllegalSequences) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  h::Beat hdr;
  hdr.mode = hdr.hdr = true;  // header, more beats to follow
  h::Beat ver;                // a verification beat
  h::Beat obj;
  obj.mode = true;  // object beat
  obj.last = true;
  auto run = [&](std::vector<h::Beat> seq) {
    h::Harness hw(test_name() + "_death", false);
    for (const auto& b : seq) hw.send_raw(b);
    for (int i = 0; i < 4; ++i) hw.send_raw(h::Beat{});  // verification beats: flush
  };
  // Verilator prints $error to stdout; the death test matches stderr.
  auto die = [&](std::vector<h::Beat> seq) {
    std::fflush(stdout);
    dup2(2, 1);
    run(std::move(seq));
  };
  EXPECT_DEATH(die({hdr, ver}), "verification beat inside an open state transaction");
  EXPECT_DEATH(die({hdr, hdr}), "header before the previous transaction");
  EXPECT_DEATH(die({obj}), "object beat without a header");
  run({hdr, obj, ver, hdr, obj});  // legal: must not die
}

// The host path end to end: real configurations and real inputs go through
// Config::from_real and the host conversions; the RTL gets the converted raw
// values, and every decision of sp::verify / sp::predict_state (what sw/ calls)
// equals the RTL's.
TEST(StatePredictorRandom, HostPathDecisionsMatchRtl) {
  for (uint64_t seed : specvla::tb::seeds(900, 4)) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    m::RealConfig rc = h::example_config();
    for (int k = 0; k < m::DIMS; ++k) rc.sigma[k] = 0.05 + 0.5 * u(rng);
    rc.t_s = 1.0 + 9.0 * u(rng);
    rc.t_d = 0.05 + 0.35 * u(rng);  // the paper's sweep range
    const m::Config cfg = m::Config::from_real(rc);
    std::vector<h::Txn> txns;
    std::vector<h::Result> host;
    for (int i = 0; i < 200; ++i) {
      h::Txn t;
      h::Result r;
      t.state = i % 2;
      r.state = t.state;
      if (!t.state) {
        std::array<double, 7> p{}, e{};
        for (int k = 0; k < 7; ++k) {
          const double w = rc.a_high[k] - rc.a_low[k];
          p[k] = rc.a_low[k] - 0.1 * w + 1.2 * w * u(rng);
          e[k] = p[k] + 0.3 * w * (u(rng) - 0.5);
        }
        t.a = m::actions_to_fixed(cfg, p);
        t.b = m::actions_to_fixed(cfg, e);
        const auto v = m::verify(cfg, p, e);
        r.accept = v.accept;
        r.dist = v.dist_raw;
      } else {
        const int gs = u(rng) < 0.3 ? 1 : -1;
        const std::array<double, 3> g{2 * u(rng) - 1, 2 * u(rng) - 1, u(rng)};
        std::vector<std::array<double, 3>> objs(static_cast<size_t>(u(rng) * 6));
        for (auto& o : objs) o = {g[0] + 0.6 * (u(rng) - 0.5), g[1] + 0.6 * (u(rng) - 0.5), g[2]};
        t.closed = gs == 1;
        t.g = m::coords_to_fixed(g);
        for (const auto& o : objs) t.objs.push_back(m::coords_to_fixed(o));
        const auto env = m::predict_state(cfg, gs, g, objs);
        r.active = env.active;
        r.count = env.near_count;
        r.dist = env.min_dist_raw;
      }
      ASSERT_EQ(h::expected(cfg, t), r) << "seed " << seed << " transaction " << i;
      txns.push_back(t);
      host.push_back(r);
    }
    h::RunOpts o;
    o.seed = seed;
    o.bubble = 0.2;
    o.stall = 0.2;
    h::Harness hw(fmt::format("{}_seed{}", test_name(), seed));
    hw.set_config(cfg);
    const auto rep = hw.run(txns, o);  // RTL == model raw == host decisions
    ASSERT_TRUE(rep.ok) << "seed " << seed << ": " << rep.message;
    ASSERT_EQ(rep.results, txns.size());
  }
}
