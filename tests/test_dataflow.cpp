// Discrete-event simulation of the dataflows against hand-derived timings on a
// reversible fake world, plus invariants (no resource does two things at once,
// busy <= wall, robot busy = steps x period) over many seeds and every mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "specvla/sw/dataflow.hpp"
#include "specvla/sw/metrics.hpp"
#include "test_dataflow_fakes.hpp"

namespace specvla::sw {
namespace {
using testing::FakeEnv;
using testing::FakeSVla;
using testing::FakeVla;

struct Rig {
  GpuModel gpu{device_profile("a100_pcie_80gb")};
  AnalyticHwTiming hw;
  Platform pf;
  DataflowParams dp;
  FakeEnv env;
  FakeVla vla;
  FakeSVla svla;
  Rig() {
    pf.gpu = &gpu;
    pf.hw = &hw;
    pf.vla_chunk = openvla_7b(8, ChunkDecoding::Parallel);
    pf.vla_single = openvla_7b(1, ChunkDecoding::Autoregressive);
    pf.hidden = 32;
  }
  StatePredictorAdapter sp(double t_s, double t_d) {
    std::array<double, ACTION_DIMS> sig;
    sig.fill(0.3);
    return StatePredictorAdapter(SpSettings{env.bounds(), sig, t_s, t_d});
  }
  EpisodeStats run(Mode m, uint64_t seed, double t_s = 5, double t_d = 0.2, Timeline* tl = nullptr) {
    env.reset(seed);
    return run_episode(m, env, vla, svla, sp(t_s, t_d), pf, dp, tl);
  }
  double tv1() const { return gpu.plan(pf.vla_single).total_s; }
  double tv() const { return gpu.plan(pf.vla_chunk).total_s; }
};

// Expert steps to finish from the reset state (ceil(dist / vmax) moves + 1 close).
int expert_steps(FakeEnv& e, uint64_t seed) {
  e.reset(seed);
  int n = 0;
  while (!e.done()) {
    e.step(e.expert_action());
    ++n;
  }
  return n;
}

TEST(Dataflow, V1IsOneInferencePerActionSequential) {
  for (uint64_t seed : testing::test_seeds(1, 8)) {
    SCOPED_TRACE(fmt::format("seed {} (replay: SPECVLA_SEED={})", seed, seed));
    Rig r;
    const int n = expert_steps(r.env, seed);
    const auto st = r.run(Mode::V1, seed);
    EXPECT_TRUE(st.success);
    EXPECT_EQ(st.committed, n);
    EXPECT_EQ(st.vla_calls, n);
    EXPECT_NEAR(st.wall_s, n * (r.tv1() + r.dp.period_s), 1e-9);
    EXPECT_NEAR(st.busy[ROBOT], n * r.dp.period_s, 1e-9);
    EXPECT_NEAR(st.busy[GPU1], n * r.tv1(), 1e-9);
    EXPECT_EQ(st.wasted[GPU1], 0.0);
    EXPECT_EQ(st.rollbacks, 0);
  }
}

TEST(Dataflow, V2ChunksOpenLoop) {
  for (uint64_t seed : testing::test_seeds(1, 8)) {
    SCOPED_TRACE(fmt::format("seed {} (replay: SPECVLA_SEED={})", seed, seed));
    Rig r;
    const int n = expert_steps(r.env, seed);
    const auto st = r.run(Mode::V2, seed);
    const int calls = (n + r.dp.L - 1) / r.dp.L;
    EXPECT_TRUE(st.success);
    EXPECT_EQ(st.vla_calls, calls);
    EXPECT_NEAR(st.wall_s, calls * r.tv() + n * r.dp.period_s, 1e-9);
    EXPECT_EQ(st.committed, n);
  }
}

// A perturbation makes the open-loop chunk stale: v2 runs into it blindly and
// needs more steps than v3, whose verification catches the stale actions.
TEST(Dataflow, VerificationCatchesStaleChunks) {
  Rig r;
  r.env.perturb_at = 3;
  r.env.perturb_by = {0.0, 0.04, 0.0};
  const auto v2 = r.run(Mode::V2, 5, 0.5);
  const auto v3 = r.run(Mode::V3, 5, 0.5);
  EXPECT_GT(v3.rejected, 0);
  EXPECT_EQ(v3.rollbacks, 0);  // sequential: rejected before execution
  EXPECT_TRUE(v3.success);
  EXPECT_LT(v3.path_m, v2.path_m + 1e-12);
}

TEST(Dataflow, AgreeingSVlaAcceptsEverythingAndTerminatesSpeculation) {
  for (Mode m : {Mode::V4, Mode::V5}) {
    Rig r;
    const auto st = r.run(m, 3);
    EXPECT_TRUE(st.success) << mode_name(m);
    EXPECT_GT(st.verified, 0);
    EXPECT_EQ(st.accepted, st.verified);
    EXPECT_EQ(st.rollbacks, 0);
    // Every verified speculation is terminated, but that of a chunk's last action,
    // which completes as the next chunk (streamed; every last action is verified here).
    EXPECT_EQ(st.spec_terminated + st.streamed, st.verified);
    EXPECT_GT(st.streamed, 0);
    // Each terminated run stops at the layer boundary after the decision: wasted
    // time is positive and below one full inference per verification.
    EXPECT_GT(st.wasted[GPU1], 0.0);
    EXPECT_LT(st.wasted[GPU1], st.verified * r.tv() + 1e-12);
    // Robot and verification overlap: every verified action costs one period.
    EXPECT_NEAR(st.busy[ROBOT], st.env_steps * r.dp.period_s, 1e-9);
  }
}

TEST(Dataflow, RejectInSpeculativeModeRollsBackExactly) {
  Rig r;
  r.svla.disagree = true;  // every verified action is rejected
  r.env.cap = 60;
  const auto st = r.run(Mode::V5, 2, 1.0);
  EXPECT_GT(st.rollbacks, 0);
  EXPECT_EQ(st.rollbacks, st.rejected);
  EXPECT_EQ(st.accepted + st.rejected, st.verified);
  // Each rollback is one forward step plus one reverse step of the same length.
  EXPECT_EQ(st.env_steps, st.committed + 2 * st.rollbacks);
  // Fresh chunk heads are committed unverified, so the episode still progresses.
  EXPECT_GT(st.committed, 0);
}

TEST(Dataflow, CompensatingMotionRestoresThePose) {
  FakeEnv e;
  e.reset(9);
  const auto before = e.gripper();
  Action a;
  a.v = {0.004, -0.003, 0.002, 0, 0, 0, 1.0};
  e.step(a);
  e.step(compensating_action(a, -1));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.gripper()[k], before[k], 1e-15);
  EXPECT_EQ(e.observe().gripper_state, -1);
}

// Corki-ADAP's gripper rule (the Corki release's keyframes): a change inside a
// chunk ends the segment before it; a chunk that starts with the change executes it.
TEST(Dataflow, CorkiLeavesAnInChunkGripperChangeToTheNextChunk) {
  for (bool stream : {false, true}) {
    SCOPED_TRACE(fmt::format("corki_stream {}", stream));
    Rig r;
    r.dp.corki_stream = stream;
    r.vla.toggle_at = 3;              // the gripper command flips at index 3 of every chunk
    r.env.target = {1.0, 0.0, 0.1};  // far away: straight motion for the whole episode
    r.env.cap = 40;
    int closes = 0;
    const StepHook hook = [&](const StepEvent& e) { closes += e.executed.v[6] >= 0; };
    r.env.reset(4);
    const auto st = run_episode(Mode::Corki, r.env, r.vla, r.svla, r.sp(5, 0.2), r.pf, r.dp, nullptr, hook);
    // Every chunk [o, o, o, C, ...] has keyframes 2 and 3: a 2-action segment. This
    // fake policy always puts the close 3 steps ahead, so it is never executed (a
    // real policy's close reaches index 0 when the gripper arrives).
    ASSERT_LT(r.tv(), r.dp.period_s);
    EXPECT_EQ(st.committed, 40);
    EXPECT_EQ(closes, 0);
    if (!stream) {
      // The release's rollout: each chunk inferred on the frame after the segment,
      // the robot idle meanwhile: 20 segments of 2.
      EXPECT_EQ(st.vla_calls, 20);
      EXPECT_EQ(st.streamed, 0);
      EXPECT_EQ(st.wasted[GPU1], 0.0);
      EXPECT_NEAR(st.wall_s, 20 * r.tv() + 40 * r.dp.period_s, 1e-9);
    } else {
      // Each next chunk streams from the frame before the segment's last action and
      // drops that action: [o, o, C, ...], keyframes 1 and 2, a 1-action segment.
      // Calls: the first chunk and one streamed per segment (2 + 38 x 1 = 40
      // actions), the last one discarded when the cap ends the episode during it.
      EXPECT_EQ(st.vla_calls, 1 + 38);
      EXPECT_NEAR(st.wasted[GPU1], r.tv(), 1e-12);
      // V < P: each inference hides behind its segment's last action.
      EXPECT_NEAR(st.wall_s, r.tv() + 40 * r.dp.period_s, 1e-9);
    }

    // Every chunk closes from its first action on: the change is executed.
    Rig c;
    c.dp.corki_stream = stream;
    c.vla.toggle_at = 0;
    c.env.target = {1.0, 0.0, 0.1};
    c.env.cap = 20;
    std::vector<int> grip;
    const StepHook h2 = [&](const StepEvent& e) { grip.push_back(e.executed.v[6] >= 0 ? 1 : -1); };
    c.env.reset(4);
    const auto st2 = run_episode(Mode::Corki, c.env, c.vla, c.svla, c.sp(5, 0.2), c.pf, c.dp, nullptr, h2);
    EXPECT_EQ(st2.committed, 20);
    ASSERT_FALSE(grip.empty());
    EXPECT_EQ(grip.front(), 1);
  }
}

// Straight motion, a long inference (many periods), cap 30. The release's rollout:
// the segment, then the next inference on the frame after it, the robot waiting for
// all of it: segments of 7 (the last action of each chunk is a keyframe), 4 x 7 + 2.
// With corki_stream, as v4 / v5 stream: the frame before the segment's last action,
// the chunk aligned by that action, the robot waiting for the rest of the inference:
// segments 7, then 6 of each aligned 7-action chunk, 7 + 6 + 6 + 6 + 5; segment
// k >= 2 starts when the inference streamed P before the end of segment k - 1
// returns: V, then + 6P + V, then 3 x (+ 5P + V), then 5 actions.
TEST(Dataflow, CorkiInfersAfterTheSegmentOrStreamsTheLastActionsFrame) {
  for (bool stream : {false, true}) {
    SCOPED_TRACE(fmt::format("corki_stream {}", stream));
    Rig r;
    r.dp.corki_stream = stream;
    r.pf.vla_chunk = openvla_7b(8, ChunkDecoding::Autoregressive);
    r.env.target = {1.0, 0.0, 0.1};
    r.env.cap = 30;
    const double v = r.tv(), p = r.dp.period_s;
    ASSERT_GT(v, p);
    const auto st = r.run(Mode::Corki, 4);
    EXPECT_EQ(st.committed, 30);
    EXPECT_EQ(st.vla_calls, 5);  // streamed: the first chunk and 4 streamed; the 5th segment is cut by the cap
    EXPECT_EQ(st.streamed, stream ? 4 : 0);
    EXPECT_NEAR(st.wall_s, 5 * v + (stream ? 26 : 30) * p, 1e-9);
  }
}

// The stall behind corki_stream's failures (docs/sw.md "Dataflow"): the fake plan
// moves to the object, then closes without moving, and its moves fall 20 % short.
// A chunk streamed from a frame less than a step from the object, aligned by that
// step, is [C, C, ...] with no motion left (its entry 0 was the last move), so the
// robot stays short of the object to the cap; a chunk inferred on the frame after
// the segment starts with that move.
TEST(Dataflow, CorkiStreamedChunksStallOneStepShortOfTheGoal) {
  for (uint64_t seed : testing::test_seeds(1, 8)) {
    SCOPED_TRACE(fmt::format("seed {} (replay: SPECVLA_SEED={})", seed, seed));
    Rig r;
    r.env.cap = 120;
    r.vla.gain = 0.8;
    const auto rel = r.run(Mode::Corki, seed);
    EXPECT_TRUE(rel.success);
    r.dp.corki_stream = true;
    const auto str = r.run(Mode::Corki, seed);
    EXPECT_FALSE(str.success);
    EXPECT_EQ(str.committed, r.env.cap);
    EXPECT_GT(r.env.dist(), 1e-3);          // short of the object ...
    EXPECT_LT(r.env.dist(), r.env.vmax);    // ... by less than one step
  }
}

// v4 / v5 on Dadu-Corki's pipeline: the next chunk's inference runs during the
// chunk's last action (the completed speculative run when that action is verified,
// a streamed inference when it is not), and the chunk drops the action executed
// since its frame: chunks of 8, then 7 actions, and no inference but the first
// one with the robot idle.
TEST(Dataflow, SpeculativeStreamsTheNextChunkDuringTheLastAction) {
  for (Mode m : {Mode::V4, Mode::V5}) {
    for (double t_d : {10.0, 0.0}) {  // every stale action verified / none
      SCOPED_TRACE(fmt::format("{} T_d {}", mode_name(m), t_d));
      Rig r;
      r.env.target = {1.0, 0.0, 0.1};  // far: straight motion, the cap ends the episode
      r.env.cap = 40;
      Timeline tl;
      tl.keep = true;
      const auto st = r.run(m, 3, 1.0, t_d, &tl);
      EXPECT_EQ(st.committed, 40);  // 8 + 4 x 7 = 36, then 4 of the sixth chunk
      EXPECT_EQ(st.streamed, 5);
      EXPECT_EQ(st.vla_calls, 6);
      EXPECT_EQ(st.rollbacks, 0);
      EXPECT_EQ(st.verified, t_d > 0 ? 39 : 0);  // only the first chunk's head is fresh
      EXPECT_EQ(st.spec_terminated, t_d > 0 ? 39 - 5 : 0);
      int plain = 0, streamed = 0;
      for (const auto& iv : tl.iv[GPU1]) {
        plain += iv.what == "VLA";
        streamed += iv.what == (t_d > 0 ? "VLA (spec, streamed)" : "VLA (streamed)");
      }
      EXPECT_EQ(plain, 1);
      EXPECT_EQ(streamed, 5);
    }
  }
}

// The sVLA agrees with the expert on the calls listed true, else opposes it.
class ScriptedSVla final : public SVla {
 public:
  std::vector<bool> agree;
  size_t calls = 0;
  Action expected_action(const TaskEnv& env) override {
    Action a = env.expert_action();
    if (calls < agree.size() && !agree[calls])
      for (int k = 0; k < 3; ++k) a.v[k] = -a.v[k];
    ++calls;
    return a;
  }
};

const Interval& nth(const std::vector<Interval>& iv, const std::string& what, int n) {
  for (const auto& i : iv)
    if (i.what == what && n-- == 0) return i;
  throw std::runtime_error("no interval '" + what + "'");
}

// The paper's worked example of dataflow (b) (Speculative Dataflow): GPU2 verifies
// A_1 while GPU1 speculatively predicts A_1:8 (cycles 2-11); the accept terminates
// GPU1, which starts the next round A_2:9 at once; A_2 is rejected at cycle 20 and
// GPU1 completes at 29 = 11 + one VLA time, so the overlap saves the sVLA time
// (11-20) against running the VLA after the reject. Here with the kit's v4 times:
// S = sVLA + verification on GPU2, V = the chunk inference, P = the robot period.
TEST(Dataflow, PaperDataflowBWorkedExample) {
  Rig r;
  ScriptedSVla sv;
  sv.agree = {true, false};
  r.env.target = {1.0, 0.0, 0.1};  // far: every chunk action moves, none is the last
  r.env.reset(3);
  Timeline tl;
  tl.keep = true;
  const auto sp = r.sp(1.0, 10.0);  // T_d = 10 m: always active, every stale action verified
  run_episode(Mode::V4, r.env, r.vla, sv, sp, r.pf, r.dp, &tl);
  const auto& g1 = tl.iv[GPU1];
  const auto& g2 = tl.iv[GPU2];
  const auto& rb = tl.iv[ROBOT];
  const double V = r.tv(), P = r.dp.period_s;
  const GpuPlan plan = r.gpu.plan(r.pf.vla_chunk);
  // Chunk A_0:7 from the first frame, its fresh head executed unverified.
  EXPECT_EQ(nth(g1, "VLA", 0).t0, 0.0);
  EXPECT_DOUBLE_EQ(nth(g1, "VLA", 0).t1, V);
  // Round 1 (A_1, accepted): sVLA + verification, speculative VLA and robot start together.
  const Interval& s1 = nth(g2, "sVLA", 0);
  const Interval& d1 = nth(g2, "verify (accept)", 0);
  const double t0 = s1.t0, S = d1.t1 - t0;
  EXPECT_DOUBLE_EQ(nth(g1, "VLA (terminated)", 0).t0, t0);
  EXPECT_DOUBLE_EQ(nth(rb, "act (spec)", 0).t0, t0);
  const double t_stop = t0 + plan.stop_time(S);  // termination at the next layer boundary
  EXPECT_DOUBLE_EQ(nth(g1, "VLA (terminated)", 0).t1, t_stop);
  EXPECT_TRUE(nth(g1, "VLA (terminated)", 0).wasted);
  // Round 2 (A_2, rejected) starts as soon as the robot, the verifier and GPU1 are free
  // (after its state prediction), and GPU1 completes the speculative run: the
  // replacement chunk is ready V after the round started, not V after the reject.
  const double t_free = std::max({t0 + P, d1.t1, t_stop});
  const Interval& st2 = nth(g2, "state", 2);
  EXPECT_DOUBLE_EQ(st2.t0, t_free);
  const double t0b = st2.t1;
  const Interval& d2 = nth(g2, "verify (reject)", 0);
  EXPECT_DOUBLE_EQ(nth(g2, "sVLA", 1).t0, t0b);
  EXPECT_DOUBLE_EQ(d2.t1 - t0b, S);
  const Interval& used = nth(g1, "VLA (spec, used)", 0);
  EXPECT_DOUBLE_EQ(used.t0, t0b);
  EXPECT_DOUBLE_EQ(used.t1, t0b + V);
  EXPECT_FALSE(used.wasted);
  EXPECT_DOUBLE_EQ((d2.t1 + V) - used.t1, S);  // the time the overlap saves
  // The robot undid A_2 after the reject.
  EXPECT_DOUBLE_EQ(nth(rb, "rollback", 0).t0, std::max(t0b + P, d2.t1));
  EXPECT_GE(sv.calls, 2u);
}

// Invariants over seeds and modes: intervals of a resource never overlap, and
// accounting adds up.
TEST(Dataflow, TimelineInvariants) {
  for (uint64_t seed : testing::test_seeds(100, 12)) {
    for (Mode m : all_modes()) {
      SCOPED_TRACE(fmt::format("seed {} mode {} (replay: SPECVLA_SEED={})", seed, mode_name(m), seed));
      Rig r;
      r.env.perturb_at = 2 + static_cast<int>(seed % 7);
      r.env.perturb_by = {0.01 * (seed % 3), -0.02, 0};
      r.svla.disagree = (seed % 4 == 0);
      Timeline tl;
      tl.keep = true;
      const auto st = r.run(m, seed, 2.0 + seed % 5, 0.02 + 0.02 * (seed % 5), &tl);
      for (int res = 0; res < NUM_RESOURCES; ++res) {
        auto iv = tl.iv[res];
        std::sort(iv.begin(), iv.end(), [](const Interval& a, const Interval& b) { return a.t0 < b.t0; });
        double sum = 0, wasted = 0;
        for (size_t i = 0; i < iv.size(); ++i) {
          sum += iv[i].t1 - iv[i].t0;
          if (iv[i].wasted) wasted += iv[i].t1 - iv[i].t0;
          if (i) {
            ASSERT_LE(iv[i - 1].t1, iv[i].t0 + 1e-12) << resource_name(res) << " overlaps at " << iv[i].t0;
          }
          ASSERT_LE(iv[i].t1, st.wall_s + 1e-12);
        }
        EXPECT_NEAR(sum, st.busy[res], 1e-9);
        EXPECT_NEAR(wasted, st.wasted[res], 1e-9);
      }
      EXPECT_NEAR(st.busy[ROBOT], st.env_steps * r.dp.period_s, 1e-9);
      if (m != Mode::V4 && m != Mode::V5) {
        EXPECT_EQ(st.rollbacks, 0);
      }
      // Only speculation wastes work (and corki's last streamed inference when the episode ends).
      if (m != Mode::V4 && m != Mode::V5 && m != Mode::Corki) {
        EXPECT_EQ(st.wasted[GPU1], 0.0);
      }
      if (m == Mode::Corki) {
        EXPECT_LE(st.wasted[GPU1], r.tv() + 1e-12);
      }
      if (m != Mode::V4) {
        EXPECT_EQ(st.busy[GPU2], 0.0);
      }
      if (m != Mode::V5) {
        EXPECT_EQ(st.busy[HWM], 0.0);
      }
      EXPECT_EQ(st.active + st.inactive, st.committed);
    }
  }
}

// The step hook sees every robot step once, before it is executed, with the
// decisions of that step (what a co-simulation trace records).
TEST(Dataflow, StepHookReportsEveryRobotStep) {
  int total_rollbacks = 0;
  for (uint64_t seed : testing::test_seeds(200, 6)) {
    SCOPED_TRACE(fmt::format("seed {} (replay: SPECVLA_SEED={})", seed, seed));
    Rig r;
    r.env.perturb_at = 3;
    r.env.perturb_by = {0, 0.03, 0};
    int steps = 0, rollbacks = 0, verified = 0, accepted = 0, with_frame = 0;
    int64_t last = -1;
    const StepHook hook = [&](const StepEvent& e) {
      ++steps;
      EXPECT_EQ(e.observed.step, last + 1);  // before env.step(): one observation per step
      last = e.observed.step;
      rollbacks += e.rollback;
      verified += e.verified;
      accepted += e.verified && e.accept;
      with_frame += e.features != nullptr;
      if (e.verified) {
        ASSERT_TRUE(e.predicted && e.expected);
        EXPECT_EQ(e.executed.v, e.predicted->v);  // v5 executes the action while verifying it
      }
      if (e.rollback) {
        EXPECT_FALSE(e.predicted.has_value());
      }
    };
    r.env.reset(seed);
    const auto st = run_episode(Mode::V5, r.env, r.vla, r.svla, r.sp(1.0, 0.2), r.pf, r.dp, nullptr, hook);
    EXPECT_EQ(steps, st.env_steps);
    EXPECT_EQ(rollbacks, st.rollbacks);
    EXPECT_EQ(verified, st.verified);
    EXPECT_EQ(accepted, st.accepted);
    EXPECT_EQ(with_frame, st.svla_frames);
    total_rollbacks += rollbacks;
  }
  if (testing::test_seeds(200, 6).size() > 1) {  // the rollback path was exercised
    EXPECT_GT(total_rollbacks, 0);
  }
}

// Per-layer statistics reported by the sVLA drive its timing (layers it does not
// report, the readout, are dense).
TEST(Dataflow, SvlaReportedBlockStatsSetTheModuleTime) {
  for (const std::vector<BlockStats>& rep :
       {std::vector<BlockStats>{{1, 0, 0}, {1, 0, 0}}, std::vector<BlockStats>{{0, 0, 1}, {0.5, 0.5, 0}}}) {
    Rig r;
    r.pf.svla_stats = [&](std::vector<BlockStats>& out) {
      out = rep;
      return true;
    };
    Timeline tl;
    tl.keep = true;
    const auto st = r.run(Mode::V5, 11, 5, 0.2, &tl);
    ASSERT_GT(st.svla_frames, 0);
    const double want = r.hw.svla_seconds(svla_layers(4, 64, r.pf.hidden), rep);
    int n = 0;
    for (const auto& iv : tl.iv[HWM])
      if (iv.what == "sVLA") {
        EXPECT_NEAR(iv.t1 - iv.t0, want, 1e-15);
        ++n;
      }
    EXPECT_EQ(n, st.svla_frames);
    EXPECT_NEAR(st.block_zero, (rep[0].zero + rep[1].zero) / 2, 1e-12);
  }
}

TEST(Dataflow, DeterministicForASeed) {
  Rig a, b;
  const auto x = a.run(Mode::V5, 77), y = b.run(Mode::V5, 77);
  EXPECT_EQ(x.committed, y.committed);
  EXPECT_EQ(x.wall_s, y.wall_s);
  EXPECT_EQ(x.energy_j, y.energy_j);
}

TEST(Dataflow, EnergyFromBusyAndIdleTime) {
  Rig r;
  const auto st = r.run(Mode::V1, 1);
  const double e = st.busy[GPU1] * r.gpu.busy_power_w() + (st.wall_s - st.busy[GPU1]) * r.gpu.idle_power_w();
  EXPECT_NEAR(st.energy_j, e, 1e-9);
}

TEST(Dataflow, BlockStatsOfStaticAndMovingFrames) {
  FeatureFrame f;
  f.rows = 2;
  f.cols = 64;
  f.data.assign(128, 0.25);
  // Identical frames: every residual is 0 -> all zero blocks.
  auto s = frame_block_stats(f, &f, 0.2, 2.0);
  EXPECT_EQ(s.zero, 1.0);
  // One block changes by 0.5 per element: sum 16 > T_h = 2 -> high; others zero.
  FeatureFrame g = f;
  for (int c = 0; c < 32; ++c) g.data[c] += 0.5;
  s = frame_block_stats(g, &f, 0.2, 2.0);
  EXPECT_DOUBLE_EQ(s.high, 0.25);
  EXPECT_DOUBLE_EQ(s.zero, 0.75);
  // A change of 0.03 per element in one block: sum 0.96, between T_z and T_h -> low.
  g = f;
  for (int c = 32; c < 64; ++c) g.data[c] += 0.03;
  s = frame_block_stats(g, &f, 0.2, 2.0);
  EXPECT_DOUBLE_EQ(s.low, 0.25);
  FeatureFrame bad = f;
  bad.data.pop_back();
  EXPECT_THROW(frame_block_stats(bad, nullptr, 0.2, 2.0), std::invalid_argument);
}

// The verifier's sigma: the measured one raised to the workload's resolution floor,
// or to the sensitivity sweep's uniform floor (0 = none); the gripper has no floor.
TEST(Dataflow, VerifierSigmaFloors) {
  FakeEnv env;
  EvalSettings s;
  s.workload = "openvla_7b";
  s.sigma_fn = [](TaskEnv&) {
    std::array<double, ACTION_DIMS> m;
    m.fill(0.001);
    m[0] = 0.2;
    return m;
  };
  auto v = verifier_sigma(env, s);
  EXPECT_EQ(v.sigma[0], 0.2);
  // The fake's bounds are +-0.01 in every dimension: the Panda's 0.1 mm and 1 mrad
  // (0.005 and 0.05 of the 0.02 range) exceed OpenVLA's 1/256 bin.
  for (int k = 1; k < 3; ++k) EXPECT_DOUBLE_EQ(v.sigma[k], 1e-4 / 0.02) << k;
  for (int k = 3; k < 6; ++k) EXPECT_DOUBLE_EQ(v.sigma[k], 1e-3 / 0.02) << k;
  EXPECT_EQ(v.sigma[6], 0.001);
  EXPECT_EQ(v.measured[1], 0.001);
  s.sigma_uniform_floor = 0.02;
  v = verifier_sigma(env, s);
  for (int k = 1; k < 6; ++k) EXPECT_EQ(v.sigma[k], 0.02) << k;
  EXPECT_EQ(v.sigma[6], 0.001);
  s.sigma_uniform_floor = 0;
  v = verifier_sigma(env, s);
  for (int k = 1; k < 7; ++k) EXPECT_EQ(v.sigma[k], 0.001) << k;
  s.sigma_uniform_floor = -1;
  s.workload = "gpt";
  EXPECT_THROW(verifier_sigma(env, s), std::invalid_argument);
}

TEST(Dataflow, SummaryAggregates) {
  EpisodeStats a, b;
  a.success = true;
  a.committed = 10;
  a.vla_calls = 2;
  a.wall_s = 1.0;
  a.rollbacks = 1;
  a.active = 4;
  a.inactive = 6;
  b.committed = 30;
  b.vla_calls = 3;
  b.wall_s = 2.0;
  b.rollbacks = 3;
  b.active = 10;
  b.inactive = 20;
  const auto s = summarize("x", Mode::V5, {a, b});
  EXPECT_DOUBLE_EQ(s.success_rate, 50.0);
  EXPECT_DOUBLE_EQ(s.per_action_ms, 1e3 * 3.0 / 40);
  EXPECT_DOUBLE_EQ(s.eff_action_len, 40.0 / 5);
  EXPECT_DOUBLE_EQ(s.rollback_pct, 100.0 * 4 / 40);
  EXPECT_DOUBLE_EQ(s.rollback_complex_pct, 100.0 * 3 / 30);  // the longer half: b
  EXPECT_DOUBLE_EQ(s.active_pct, 100.0 * 14 / 40);
  // With differing sub-task counts the complex episodes are those with the most.
  a.stages = 3;
  b.stages = 1;
  EXPECT_DOUBLE_EQ(summarize("x", Mode::V5, {a, b}).rollback_complex_pct, 100.0 * 1 / 10);
}

}  // namespace
}  // namespace specvla::sw
