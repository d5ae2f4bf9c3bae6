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

TEST(PerfModelHwTiming, BadPreset) {
  PerfHwParams p;
  p.dram = "sdram-133";
  EXPECT_THROW(PerfModelHwTiming{p}, std::invalid_argument);
}
