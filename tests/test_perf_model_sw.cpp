// PerfModelHwTiming (sw/, HwTiming on the cycle-level performance model):
// sums of the per-layer model, state predictor latencies from its pipeline,
// bad DRAM preset; prints the comparison with the analytic stand-in.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "specvla/sw/hw_perf_model.hpp"

using namespace specvla;
using namespace specvla::sw;

TEST(PerfModelHwTiming, SumsTheLayerModel) {
  PerfHwParams p;
  p.host_link_us = 0;
  p.reg_write_ns = 0;
  const PerfModelHwTiming t(p);
  const std::vector<LinearShape> layers = {{64, 2048, 2048}, {64, 2048, 8192}, {64, 8192, 2048}};
  const BlockStats st{0.3, 0.6, 0.1};
  double sum = 0;
  for (const auto& l : layers) sum += t.layer(l, st).seconds;
  EXPECT_DOUBLE_EQ(t.svla_seconds(layers, st), sum);
  // Per-layer statistics; missing entries are dense (every block high).
  const double dense = t.layer(layers[2], BlockStats{0, 0, 1}).seconds;
  EXPECT_DOUBLE_EQ(t.svla_seconds(layers, std::vector<BlockStats>{st, st}),
                   t.layer(layers[0], st).seconds + t.layer(layers[1], st).seconds + dense);
  EXPECT_DOUBLE_EQ(t.verify_seconds(), 4 / 500e6);
  EXPECT_DOUBLE_EQ(t.state_predict_seconds(5), 9 / 500e6);
  const AnalyticHwTiming a;
  fmt::print("[hw] 3 RDT-like layers, 64 tokens: perf model {:.3f} ms, analytic stand-in {:.3f} ms\n",
             1e3 * t.svla_seconds(layers, st), 1e3 * a.svla_seconds(layers, st));
}

// The per-(shape, mix) cache returns what the model computes: a fresh
// instance (empty cache) and the per-layer sum agree with repeated calls.
TEST(PerfModelHwTiming, CachedCallsAreTheModel) {
  PerfHwParams p;
  const PerfModelHwTiming t(p);
  const std::vector<LinearShape> layers = {{32, 4096, 4096}, {32, 4096, 11008}, {32, 4096, 4096}};
  const std::vector<BlockStats> mixes = {{0.358, 0.593, 0.049}, {0.1, 0.8, 0.1}, {0.358, 0.593, 0.049}};
  for (const BlockStats& st : mixes) {
    const double a = t.svla_seconds(layers, st);
    EXPECT_EQ(a, t.svla_seconds(layers, st));
    EXPECT_EQ(a, PerfModelHwTiming(p).svla_seconds(layers, st));
    double sum = p.host_link_us * 1e-6;
    for (const auto& l : layers) sum += t.layer(l, st).seconds + p.regs_per_layer * p.reg_write_ns * 1e-9;
    EXPECT_DOUBLE_EQ(a, sum);
  }
  // 2 distinct mixes x 2 distinct shapes timed once each; every other lookup a hit.
  const auto [hits, misses] = t.cache_stats();
  EXPECT_EQ(misses, 4);
  EXPECT_EQ(hits, 3 * 2 * 2 - 4);
}

TEST(PerfModelHwTiming, BadPreset) {
  PerfHwParams p;
  p.dram = "sdram-133";
  EXPECT_THROW(PerfModelHwTiming{p}, std::invalid_argument);
}
