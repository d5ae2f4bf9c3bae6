// PerfModelHwTiming (sw/, HwTiming on the cycle-level performance model):
// sums of the per-layer model, state predictor latencies from its pipeline,
// bad DRAM preset; prints the comparison with the analytic stand-in.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "specvla/sw/dataflow.hpp"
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

// Issue 23 part 8: the what-if timing and the break-even interpolation.
#include <cmath>

#include "specvla/sw/breakeven.hpp"

TEST(FixedSvlaHwTiming, TimesEveryCallAtTheGivenLatency) {
  const PerfModelHwTiming base;
  const FixedSvlaHwTiming t(base, 0.027);
  EXPECT_EQ(t.svla_seconds(openvla_svla_layers(), BlockStats{0.358, 0.593, 0.049}), 0.027);
  EXPECT_EQ(t.svla_seconds({{1, 32, 32}}, std::vector<BlockStats>{}), 0.027);
  EXPECT_EQ(t.verify_seconds(), base.verify_seconds());
  EXPECT_EQ(t.state_predict_seconds(4), base.state_predict_seconds(4));
  EXPECT_EQ(t.busy_power_w(), base.busy_power_w());
  EXPECT_NE(t.name().find("WHAT-IF"), std::string::npos);
  for (double bad : {0.0, -1.0, std::nan(""), double(INFINITY)}) EXPECT_THROW(FixedSvlaHwTiming(base, bad), std::invalid_argument);
}

TEST(BreakEven, InterpolatesBetweenSweepPoints) {
  auto sum = [](const char* mode, double ms) {
    Summary s;
    s.mode = mode;
    s.per_action_ms = ms;
    return s;
  };
  SvlaSweep sw;
  sw.refs = {sum("v2", 57), sum("v4", 100), sum("corki", 60)};
  for (auto [x, v5] : std::vector<std::pair<double, double>>{{5, 58}, {50, 70}, {100, 110}, {400, 380}})
    sw.rows.push_back({x, sum("v5", v5)});
  const auto b = break_evens(sw);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].name, "v5 = v4");
  EXPECT_TRUE(b[0].reachable);
  EXPECT_DOUBLE_EQ(b[0].svla_ms, 50 + (100.0 - 70) / (110 - 70) * 50);  // 87.5 ms
  EXPECT_DOUBLE_EQ(b[1].svla_ms, 5 + (60.0 - 58) / (70 - 58) * 45);     // v5 = corki: 12.5 ms
  EXPECT_FALSE(b[2].reachable);  // 60 / 1.9 = 31.6 ms/action is below v5 at 5 ms
  sw.refs[1].per_action_ms = 500;  // v4 slower than v5 everywhere: beyond the sweep
  const auto c = break_evens(sw);
  EXPECT_TRUE(c[0].beyond_sweep);
  EXPECT_EQ(c[0].svla_ms, 400);
}

// Break-even designs carry the synthesis flow's own area / power (design_points[]),
// never a scaled or made-up figure; a missing file or entry says "not synthesized".
#include <cstdio>
#include <fstream>

TEST(BreakEven, AreaPowerOnlyFromTheSynthesisReport) {
  const std::string path = ::testing::TempDir() + "synth_report_breakeven.json";
  std::remove(path.c_str());
  const SynthDesigns none = read_synth_designs(path);
  EXPECT_FALSE(none.present);
  EXPECT_NE(area_power(none, 16, 192, 1).find("not synthesized: run make synth"), std::string::npos);
  {
    std::ofstream(path) << R"({"library": {"name": "sky130"}, "total": {"area28_mm2": 2.0, "power28_mw": 500},
      "design_points": [{"label": "design point", "lanes": 16, "pe_per_line": 192,
                         "total": {"area28_mm2": 120.5, "power28_mw": 5100, "incomplete": true}},
                        {"label": "dp", "lanes": 32, "pe_per_line": 128, "channels": 2,
                         "total": {"area28_mm2": 80.25, "power28_mw": 4000}},
                        {"label": "x", "lanes": 8, "pe_per_line": 64, "total": {"area28_mm2": null, "power28_mw": null}}]})";
  }
  const SynthDesigns syn = read_synth_designs(path);
  EXPECT_TRUE(syn.present);
  EXPECT_FALSE(syn.range);
  ASSERT_EQ(syn.points.size(), 3u);
  // An incomplete total is listed, never printed as a cost.
  EXPECT_NE(area_power(syn, 16, 192, 1).find("listed, not costed (synthesis flow's design point, INCOMPLETE"),
            std::string::npos);
  EXPECT_EQ(area_power(syn, 16, 192, 1).find("120.50"), std::string::npos);
  EXPECT_NE(area_power(syn, 32, 128, 2).find("80.25 mm^2 / 4000 mW at 28 nm (synthesis flow's dp, sky130"),
            std::string::npos);
  // Keyed by channels too: the same array on one channel is another design.
  EXPECT_NE(area_power(syn, 32, 128, 1).find("not synthesized: run make synth"), std::string::npos);
  EXPECT_NE(area_power(syn, 8, 64, 1).find("listed, not costed"), std::string::npos);
  EXPECT_NE(area_power(syn, 8, 32, 1).find("not synthesized"), std::string::npos);  // the total is not a design point
  // The two-library range (synth_range.json) prints low .. high and both libraries.
  std::ofstream(path) << R"({"range": true, "libraries": [{"name": "asap7"}, {"name": "sky130"}],
      "design_points": [{"label": "design point", "lanes": 32, "pe_per_line": 128, "channels": 2,
                         "total": {"area28_mm2": {"low": 10.5, "high": 11.25}, "power28_mw": {"low": 2384, "high": 9615}}}]})";
  const SynthDesigns rng = read_synth_designs(path);
  EXPECT_TRUE(rng.range);
  EXPECT_NE(area_power(rng, 32, 128, 2).find("10.50 .. 11.25 mm^2 / 2384 .. 9615 mW at 28 nm"), std::string::npos);
  EXPECT_NE(area_power(rng, 32, 128, 2).find("asap7 .. sky130, 28 nm range"), std::string::npos);
  // The shipped generic library is labelled a smoke test.
  std::ofstream(path) << R"({"liberty_is_default": true, "library": {"name": "generic45"},
      "design_points": [{"lanes": 8, "pe_per_line": 32, "total": {"area28_mm2": 1.5, "power28_mw": 400}}]})";
  EXPECT_NE(area_power(read_synth_designs(path), 8, 32, 1).find("SHIPPED GENERIC LIBRARY: a smoke test"),
            std::string::npos);
  std::ofstream(path) << R"({"design_points": [{"lanes": 16, "pe_per_line": 192}]})";
  EXPECT_THROW(read_synth_designs(path), std::runtime_error);
  std::ofstream(path) << R"({"design_points": [{"lanes": 16, "pe_per_line": 192, "total": {"area28_mm2": "big", "power28_mw": 1}}]})";
  EXPECT_THROW(read_synth_designs(path), std::runtime_error);
  std::ofstream(path) << "{not json";
  EXPECT_THROW(read_synth_designs(path), std::runtime_error);
  std::remove(path.c_str());
}

// The break-even design's call is timed on the configuration dse_smallest timed
// (dse_array's depths and dse_channels' memory channels): before, it kept one
// channel and the default depths and printed 205.7 ms = 2.94x the bound for a
// design the search had found meeting 109 ms.
TEST(BreakEven, DesignCallIsTimedOnTheSearchedDesign) {
  const auto layers = openvla_svla_layers();
  const HwScenario d = design_for_target(layers, 0.109);
  ASSERT_TRUE(d.met);
  const perf::DramConfig dram = perf::dram_preset(d.params.dram, d.params.hw.freq_hz);
  EXPECT_EQ(d.params.hw.top.channels, perf::dse_channels(dram, d.params.hw.top));
  EXPECT_GT(d.params.hw.top.channels, 1);
  EXPECT_EQ(d.params.hw.top.lanes, perf::dse_array(d.multipliers).lanes);
  EXPECT_EQ(d.params.hw.top.pe_per_line, perf::dse_array(d.multipliers).pe_per_line);
  // The call adds only the register writes and the host link to the search's figure.
  const PerfHwParams p;
  const double overhead = double(layers.size()) * p.regs_per_layer * p.reg_write_ns * 1e-9 + p.host_link_us * 1e-6;
  fmt::print("design {} x {}, {} channels: dse RTL-timed {:.3f} ms, call {:.3f} ms, overhead {:.3f} ms\n",
             d.params.hw.top.lanes, d.params.hw.top.pe_per_line, d.params.hw.top.channels, 1e3 * d.dse_rtl_s,
             1e3 * d.svla_call_s, 1e3 * overhead);
  EXPECT_LE(d.svla_call_s, d.target_s);
  EXPECT_NEAR(d.svla_call_s, d.dse_rtl_s + overhead, 1e-6);
}
