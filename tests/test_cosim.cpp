// RTL co-simulation (docs/cosim.md): a closed-loop episode with the Verilated
// RTL making every hardware decision, its trace replayed without the host
// software (same decisions and cycles), corrupted and forged traces rejected,
// and injected RTL-side faults caught with a report and a waveform.
//
// SPECVLA_SEED selects the episode seed (default 1; printed).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cosim_run.hpp"
#include "specvla/sw/trace.hpp"
#include "tb_common.hpp"

namespace fs = std::filesystem;
using namespace specvla::cosim;
namespace sw = specvla::sw;

namespace {

uint64_t episode_seed() { return specvla::tb::seeds(1, 1).front(); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(SPECVLA_BUILD_DIR) / "cosim-test";
  fs::create_directories(d);
  return d / name;
}

// Small but complete: 16 x 64 frames, hidden 64, the suite's episode cut at 60 steps.
LiveOptions small_options(const std::string& trace) {
  LiveOptions o;
  o.seed = episode_seed();
  o.step_cap = 60;
  o.trace_out = trace;
  o.engine.wave_prefix = "test_cosim";
  return o;
}

std::vector<uint8_t> slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
void spit(const fs::path& p, const std::vector<uint8_t>& b) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

void expect_same_log(const CosimReport& a, const CosimReport& b) {
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    const StepLog &x = a.steps[i], &y = b.steps[i];
    SCOPED_TRACE(testing::Message() << "step " << x.step);
    EXPECT_EQ(x.step, y.step);
    EXPECT_EQ(x.has_state, y.has_state);
    EXPECT_EQ(x.active, y.active);
    EXPECT_EQ(x.objects, y.objects);
    EXPECT_EQ(x.sp_cycles, y.sp_cycles);
    EXPECT_EQ(x.verified, y.verified);
    EXPECT_EQ(x.accept, y.accept);
    EXPECT_EQ(x.terminate, y.terminate);
    EXPECT_EQ(x.dist_raw, y.dist_raw);
    EXPECT_EQ(x.verify_cycles, y.verify_cycles);
    EXPECT_EQ(x.svla, y.svla);
    EXPECT_EQ(x.refresh, y.refresh);
    for (int l = 0; l < 2; ++l) {
      EXPECT_EQ(x.layer[l].cycles, y.layer[l].cycles) << "layer " << l + 1;
      EXPECT_EQ(x.layer[l].pre_cycles, y.layer[l].pre_cycles) << "layer " << l + 1;
      EXPECT_EQ(x.layer[l].wload_cycles, y.layer[l].wload_cycles) << "layer " << l + 1;
      EXPECT_EQ(x.layer[l].comp_cycles, y.layer[l].comp_cycles) << "layer " << l + 1;
      EXPECT_EQ(x.layer[l].k_parts, y.layer[l].k_parts) << "layer " << l + 1;
      EXPECT_EQ(x.layer[l].zero, y.layer[l].zero);
      EXPECT_EQ(x.layer[l].low, y.layer[l].low);
      EXPECT_EQ(x.layer[l].high, y.layer[l].high);
    }
  }
  EXPECT_EQ(a.digest(), b.digest());
}

// Shared by the tests of one process: the live episode and its trace.
struct Live {
  CosimReport rep;
  fs::path trace;
};
const Live& live() {
  static const Live l = [] {
    Live x;
    x.trace = scratch("quick.trace");
    fmt::print("episode seed {} (SPECVLA_SEED to replay)\n", episode_seed());
    x.rep = run_live(small_options(x.trace.string()));
    print_report(stdout, x.rep, 8);
    return x;
  }();
  return l;
}

// The waveform files named in a mismatch ("a.fst and b.fst (note)").
std::vector<std::string> wave_files(const std::string& w) {
  std::string s = w.substr(0, w.find(" ("));
  std::vector<std::string> out;
  for (size_t pos = 0;;) {
    const size_t k = s.find(" and ", pos);
    out.push_back(s.substr(pos, k == std::string::npos ? std::string::npos : k - pos));
    if (k == std::string::npos) break;
    pos = k + 5;
  }
  return out;
}

}  // namespace

TEST(Cosim, LiveEpisodeRunsWithTheRtlInTheLoop) {
  const CosimReport& r = live().rep;
  // The RTL made every state prediction and verification of the episode, and
  // ran both sVLA layers of every verified frame (the engine throws on the
  // first difference from the golden model, so reaching here means zero).
  ASSERT_FALSE(r.steps.empty());
  EXPECT_GT(r.verified, 0);
  EXPECT_GT(r.active + r.inactive, 0);
  EXPECT_EQ(r.svla_frames, r.verified);  // one frame per verification in v5
  for (const StepLog& s : r.steps) {
    SCOPED_TRACE(testing::Message() << "step " << s.step);
    EXPECT_TRUE(s.has_state);  // v5 predicts the state before every forward action
    // docs/arch.md: result 3 cycles after the last beat (header + one beat per object).
    EXPECT_EQ(s.sp_cycles, s.objects + 4);
    if (s.verified) {
      EXPECT_EQ(s.verify_cycles, 4);
      EXPECT_EQ(s.terminate, s.accept);  // the termination pulse follows every accept
      EXPECT_TRUE(s.svla);
    }
    if (s.svla)
      for (int l = 0; l < 2; ++l) {
        EXPECT_TRUE(s.layer[l].ran);
        EXPECT_GT(s.layer[l].comp_cycles, 0);
        // RTL cycle counter = the sum of its phases = the performance model (checked by the engine too)
        EXPECT_EQ(s.layer[l].cycles, s.layer[l].pre_cycles + s.layer[l].wload_cycles + s.layer[l].comp_cycles);
        EXPECT_EQ(static_cast<double>(s.layer[l].cycles), s.layer[l].modeled_cycles);
        EXPECT_EQ(s.layer[l].k_parts, 1);
        EXPECT_EQ(s.layer[l].zero + s.layer[l].low + s.layer[l].high, 16 * 2);  // 16 rows x 2 blocks
      }
  }
  EXPECT_GT(r.wall_episode_s, 0);
  EXPECT_GT(r.hwm_busy_s, 0);
  EXPECT_GT(r.rtl_cycles_simulated, 0u);
}

TEST(Cosim, ReplayOfTheTraceGivesTheSameDecisionsAndCycles) {
  const Live& l = live();
  const CosimReport r = run_replay(l.trace.string(), EngineOptions{});
  print_report(stdout, r, 4);
  expect_same_log(l.rep, r);
}

TEST(Cosim, TheTraceRecordsTheRtlDecisions) {
  // The dataflow wrote what the RTL decided (independently of the engine's log).
  const Live& l = live();
  const sw::Trace t = sw::read_trace(l.trace.string());
  size_t j = 0;
  int verified = 0;
  for (const sw::TraceStep& ts : t.steps) {
    if (ts.state == sw::EnvState::Unknown) continue;  // rollback steps
    while (j < l.rep.steps.size() && l.rep.steps[j].step < ts.step) ++j;
    ASSERT_LT(j, l.rep.steps.size());
    const StepLog& s = l.rep.steps[j];
    ASSERT_EQ(s.step, ts.step);
    EXPECT_EQ(s.active, ts.state == sw::EnvState::Active) << "step " << ts.step;
    EXPECT_EQ(s.verified, ts.verify != sw::Verify::None) << "step " << ts.step;
    if (s.verified) {
      ++verified;
      EXPECT_EQ(s.accept, ts.verify == sw::Verify::Accept) << "step " << ts.step;
      ASSERT_TRUE(ts.l1.has_value());
      EXPECT_EQ(*ts.l1, std::ldexp(static_cast<double>(s.dist_raw), -26)) << "step " << ts.step;
    }
  }
  EXPECT_EQ(verified, l.rep.verified);
}

TEST(Cosim, CorruptedTraceIsRejected) {
  const Live& l = live();
  const auto good = slurp(l.trace);
  ASSERT_GT(good.size(), 1000u);
  const fs::path bad = scratch("corrupt.trace");
  auto b = good;
  b[b.size() / 2] ^= 0x10;  // a bit flip inside a record
  spit(bad, b);
  try {
    run_replay(bad.string(), EngineOptions{});
    ADD_FAILURE() << "bit flip accepted";
  } catch (const sw::TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos) << e.what();
  }
  spit(bad, std::vector<uint8_t>(good.begin(), good.begin() + static_cast<long>(good.size() - 30)));  // cut
  try {
    run_replay(bad.string(), EngineOptions{});
    ADD_FAILURE() << "truncated trace accepted";
  } catch (const sw::TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_replay(scratch("does-not-exist.trace").string(), EngineOptions{}), std::runtime_error);
}

TEST(Cosim, ForgedDecisionInAValidTraceIsRejected) {
  // A trace with a correct checksum whose recorded decision differs from what
  // the RTL (and the golden model) decide: the replay stops at that step.
  const Live& l = live();
  sw::Trace t = sw::read_trace(l.trace.string());
  int64_t forged = -1;
  for (auto& ts : t.steps)
    if (ts.verify != sw::Verify::None && forged < 0) {
      ts.verify = ts.verify == sw::Verify::Accept ? sw::Verify::Reject : sw::Verify::Accept;
      forged = ts.step;
    }
  ASSERT_GE(forged, 0);
  const fs::path p = scratch("forged.trace");
  {
    sw::TraceWriter w(p.string(), t.header);
    for (const auto& tw : t.weights) w.add_weights(tw);
    for (const auto& ts : t.steps) w.add_step(ts);
    w.close();
  }
  try {
    run_replay(p.string(), EngineOptions{});
    ADD_FAILURE() << "forged decision accepted";
  } catch (const Mismatch& m) {
    EXPECT_EQ(m.step, forged);
    EXPECT_EQ(m.unit, "trace decision");
    EXPECT_NE(std::string(m.what()).find("recorded in the trace"), std::string::npos) << m.what();
  }
}

class CosimFault : public testing::TestWithParam<FaultKind> {};

TEST_P(CosimFault, InjectedRtlFaultIsCaughtWithReportAndWaveform) {
  const Live& l = live();
  // Inject from the middle of the episode: the first eligible transaction from there on.
  const int64_t at = l.rep.steps[l.rep.steps.size() / 2].step;
  EngineOptions eo;
  eo.fault = Fault{GetParam(), at};
  eo.wave_prefix = "test_cosim_fault_" + to_string(GetParam());
  try {
    run_replay(l.trace.string(), eo);
    FAIL() << "fault " << to_string(GetParam()) << " not detected";
  } catch (const Mismatch& m) {
    fmt::print("{}\n", m.what());
    EXPECT_GE(m.step, at);
    const std::string msg = m.what();
    for (const char* part : {"co-simulation mismatch at step", "expected:", "got:", "waveform:", "injected fault"})
      EXPECT_NE(msg.find(part), std::string::npos) << part;
    if (GetParam() == FaultKind::SpThreshold) {
      EXPECT_EQ(m.unit, "state predictor (verification)");
    } else {
      EXPECT_EQ(m.layer > 0, true);
      // T_z = T_h = 0 makes every block high: the block counters differ first; a
      // flipped weight bit changes Y_t.
      EXPECT_NE(m.where.find(GetParam() == FaultKind::PreThreshold ? "counter BLK_" : "output Y_t row"),
                std::string::npos)
          << m.where;
    }
    EXPECT_NE(m.wave.find("same result"), std::string::npos) << m.wave;  // reproduced in the waveform run
    for (const std::string& f : wave_files(m.wave)) {
      EXPECT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 100u) << f;
      fs::remove(f);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, CosimFault,
                         testing::Values(FaultKind::SpThreshold, FaultKind::PreThreshold, FaultKind::PeWeight),
                         [](const testing::TestParamInfo<FaultKind>& i) { return to_string(i.param); });

TEST(Cosim, BadOptionsAreRejected) {
  LiveOptions o;
  o.cols = 48;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = LiveOptions{};
  o.t_z = 3, o.t_h = 2;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = LiveOptions{};
  o.t_s = std::nan("");
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_THROW(parse_fault("bogus"), std::invalid_argument);
}

// A frame wider than one pass of the top (320 inputs = 10 blocks; the 2 x 4
// top's weight banks hold 8): layer 1 runs as the host's K split, two passes
// of 5 blocks adding into Y (numerics §10.3), each pass bit-exact and equal
// to the performance model, the layer's Y_t - Y_{t-1} equal to q * W.
TEST(Cosim, KSplitLayerRunsAsTwoPasses) {
  LiveOptions o;
  o.seed = episode_seed();
  o.step_cap = 24;
  o.rows = 4;
  o.cols = 320;
  o.hidden = 32;
  o.engine.wave_prefix = "test_cosim_ksplit";
  const CosimReport r = run_live(o);
  print_report(stdout, r, 4);
  int frames = 0;
  for (const StepLog& s : r.steps) {
    if (!s.svla) continue;
    ++frames;
    EXPECT_EQ(s.layer[0].k_parts, 2) << "step " << s.step;
    EXPECT_EQ(s.layer[1].k_parts, 1) << "step " << s.step;
    EXPECT_EQ(static_cast<double>(s.layer[0].cycles), s.layer[0].modeled_cycles) << "step " << s.step;
  }
  EXPECT_GT(frames, 1);
}

// The header records the hardware of the run; a replay option that
// contradicts the header is an error naming both values, one that agrees
// is accepted; a header the replay cannot honour is refused.
TEST(Cosim, TraceRecordsTheHardwareOfTheRun) {
  const sw::Trace t = sw::read_trace(live().trace.string());
  EXPECT_EQ(t.version_major, sw::TRACE_VERSION_MAJOR);
  EXPECT_EQ(t.header.hardware.dram, DEFAULT_DRAM);
  EXPECT_EQ(t.header.hardware.top, DEFAULT_TOP);
  EXPECT_EQ(t.header.extra["step_cap"], 60);
}

namespace {
void expect_refused(const std::string& path, const ReplayOptions& ro, const std::vector<std::string>& parts) {
  try {
    run_replay(path, ro);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    fmt::print("refused as expected: {}\n", m);
    for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
  }
}
}  // namespace

TEST(Cosim, ReplayOptionContradictingTheHeaderIsAnError) {
  const std::string tr = live().trace.string();
  ReplayOptions ro;
  ro.engine.dram = "hbm2e";
  expect_refused(tr, ro, {"--dram hbm2e", "hardware.dram = ddr4-3200"});
  ro = ReplayOptions{};
  ro.engine.top = "l2p10";
  expect_refused(tr, ro, {"--top l2p10", "hardware.top = l2p4"});
  ro = ReplayOptions{};
  ro.rows = 32;
  expect_refused(tr, ro, {"--rows 32", "features.rows = 16"});
  ro = ReplayOptions{};
  ro.t_s = 4.5;
  expect_refused(tr, ro, {"--ts 4.5", "t_s = 5"});
  ro = ReplayOptions{};
  ro.suite = "libero_goal";
  expect_refused(tr, ro, {"--suite libero_goal", "suite = libero_spatial"});
  ro = ReplayOptions{};
  ro.step_cap = 61;
  expect_refused(tr, ro, {"--step-cap 61", "extra.step_cap = 60"});
  // Options that agree with the header change nothing: the same digest.
  ro = ReplayOptions{};
  ro.engine.dram = DEFAULT_DRAM;
  ro.engine.top = DEFAULT_TOP;
  ro.rows = 16;
  ro.cols = 64;
  ro.seed = episode_seed();
  ro.t_s = 5.0;
  EXPECT_EQ(run_replay(tr, ro).digest(), live().rep.digest());
}

TEST(Cosim, HeaderHardwareTheReplayCannotHonourIsRefused) {
  sw::Trace t = sw::read_trace(live().trace.string());
  auto rewrite = [&](const sw::TraceHardware& hw) {
    const fs::path p = scratch("hardware.trace");
    sw::TraceHeader h = t.header;
    h.hardware = hw;
    sw::TraceWriter w(p.string(), h);
    for (const auto& tw : t.weights) w.add_weights(tw);
    for (const auto& ts : t.steps) w.add_step(ts);
    w.close();
    return p.string();
  };
  expect_refused(rewrite({"ddr5-9999", DEFAULT_TOP}), ReplayOptions{}, {"cannot be co-simulated", "ddr5-9999"});
  std::string built;  // the configurations of rtl/specvla_top_spec.toml this build has, in its order
  for (const auto& n : top_names()) built += (built.empty() ? "" : ", ") + n;
  expect_refused(rewrite({DEFAULT_DRAM, "l8p64"}), ReplayOptions{}, {"cannot be co-simulated", "l8p64", "built here: " + built});
}

// Every Verilated top configuration of this build (the paper-size one only
// under the long label): a live episode and its replay, equal logs; the
// cycles depend on the top (PortWords 2 fetches two blocks per request, 10
// PEs per line need fewer tiles).
class CosimTop : public testing::TestWithParam<std::string> {};

TEST_P(CosimTop, LiveAndReplayOnThisTop) {
  LiveOptions o;
  o.seed = episode_seed();
  o.step_cap = 24;
  o.engine.top = GetParam();
  o.engine.wave_prefix = "test_cosim_top_" + GetParam();
  o.trace_out = scratch("top_" + GetParam() + ".trace").string();
  const CosimReport a = run_live(o);
  print_report(stdout, a, 4);
  EXPECT_GT(a.svla_frames, 0);
  EXPECT_NE(a.top_label.find(GetParam() == "l2p4" ? "Vtop_l2p4)" : "Vtop_" + GetParam()), std::string::npos) << a.top_label;
  EXPECT_EQ(sw::read_trace(o.trace_out).header.hardware.top, GetParam());
  const CosimReport b = run_replay(o.trace_out, EngineOptions{});  // takes the top from the header
  expect_same_log(a, b);
  for (const StepLog& s : a.steps)
    for (const LayerLog& l : s.layer)
      if (l.ran) {
        EXPECT_EQ(static_cast<double>(l.cycles), l.modeled_cycles) << "step " << s.step;
      }
}

INSTANTIATE_TEST_SUITE_P(Quick, CosimTop, testing::Values("l2p4w2", "l2p10"),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

namespace {
// The long episode (libero_goal, no step cap, 32 x 128 frames, hidden 128) on
// `top`, live and replayed: equal logs.
void long_episode_and_replay(const std::string& top, const std::string& trace) {
  LiveOptions o;
  o.seed = episode_seed();
  o.suite = "libero_goal";
  o.rows = 32;
  o.cols = 128;
  o.hidden = 128;
  o.engine.top = top;
  o.engine.wave_prefix = "test_cosim_long_" + top;
  o.trace_out = scratch(trace).string();
  const CosimReport a = run_live(o);
  print_report(stdout, a, 20);
  EXPECT_GT(a.verified, 0);
  const CosimReport b = run_replay(o.trace_out, EngineOptions{});
  expect_same_log(a, b);
}
}  // namespace

// Long (label long): the paper-size top (Vtop_full, a -DSPECVLA_LONG=ON build)
// in the loop of the long episode, and its replay.
TEST(CosimLong, PaperSizeTop) {
  const auto names = top_names();
  if (std::find(names.begin(), names.end(), "full") == names.end())
    GTEST_SKIP() << "the paper-size top needs a -DSPECVLA_LONG=ON build";
  long_episode_and_replay("full", "full.trace");
}

// Long (label long): the suite's full-length episode (no step cap) at a larger frame, live and replayed.
TEST(CosimLong, FullEpisodeAndReplay) { long_episode_and_replay(DEFAULT_TOP, "long.trace"); }
