// VLA and sVLA behaviour models (sw/policy.hpp).
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "specvla/fixed.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/policy.hpp"
#include "test_env_util.hpp"

using namespace specvla;
using namespace specvla::sw;

namespace {

SvlaConfig small_svla() {
  SvlaConfig c;
  c.hidden = 64;
  return c;
}
double half(const ActionBounds& b, int d) { return 0.5 * (b.high[d] - b.low[d]); }

}  // namespace

TEST(Vla, ChunkIsExpertPlanPlusGrowingError) {
  auto env = make_env("libero_spatial", test::small_opts(8));
  env->reset(3);
  for (int i = 0; i < 5; ++i) env->step(env->expert_action());
  const int L = 8;
  const std::vector<Action> plan = env->expert_plan(env->observe(), L);
  // Without error the chunk is the plan.
  ChunkVla exact(1, VlaErrorModel{0.0, 0.0, 1.0});
  const std::vector<Action> c0 = exact.predict_chunk(*env, L);
  ASSERT_EQ(c0.size(), static_cast<size_t>(L));
  for (int k = 0; k < L; ++k)
    for (int d = 0; d < ACTION_DIMS; ++d) ASSERT_DOUBLE_EQ(c0[k].v[d], plan[k].v[d]);
  // With the error model, the spread of chunk - plan grows as sigma0 (1 + growth k).
  const VlaErrorModel em{0.05, 0.15, 1.0};
  ChunkVla vla(7, em);
  const ActionBounds b = env->bounds();
  std::vector<double> sq(L, 0.0);
  const int calls = 400;
  for (int c = 0; c < calls; ++c) {
    const std::vector<Action> ch = vla.predict_chunk(*env, L);
    for (int k = 0; k < L; ++k) {
      for (int d = 0; d < 6; ++d) {
        ASSERT_GE(ch[k].v[d], b.low[d]);
        ASSERT_LE(ch[k].v[d], b.high[d]);
        sq[k] += std::pow((ch[k].v[d] - plan[k].v[d]) / half(b, d), 2);
      }
      ASSERT_EQ(ch[k].v[6], plan[k].v[6]) << "gripper is taken from the plan";
    }
  }
  for (int k : {0, L - 1}) {
    const double sd = std::sqrt(sq[k] / (calls * 6.0));
    const double want = em.sigma0 * (1 + em.growth * k);
    EXPECT_NEAR(sd, want, 0.1 * want) << "k=" << k;
  }
  // Deterministic per seed and call sequence.
  ChunkVla a(9), bb(9);
  EXPECT_EQ(a.predict_chunk(*env, 4)[3].v, bb.predict_chunk(*env, 4)[3].v);
  EXPECT_THROW(a.predict_chunk(*env, 0), std::invalid_argument);
  EXPECT_THROW(ChunkVla(1, VlaErrorModel{std::nan(""), 0, 1}), std::invalid_argument);
  EXPECT_THROW(ChunkVla(1, VlaErrorModel{0.05, 0.1, -1}), std::invalid_argument);
  // rot_scale = 0 leaves the rotation dimensions exactly as planned.
  ChunkVla norot(3, VlaErrorModel{0.05, 0.15, 0.0});
  const std::vector<Action> nr = norot.predict_chunk(*env, L);
  for (int k = 0; k < L; ++k)
    for (int d = 3; d < 6; ++d) EXPECT_EQ(nr[k].v[d], plan[k].v[d]);
}

TEST(Svla, FitBeatsMeanPredictorAndReportsError) {
  for (const auto& suite : suite_names()) {
    auto env = make_env(suite, test::small_opts(8));
    SvlaFitReport r;
    auto w = fit_svla(*env, small_svla(), 6, 2, 1000000, &r);
    ASSERT_GT(r.val_samples, 0);
    // Baseline: the mean expert action of the same training demos, on the held-out demos.
    const ActionBounds b = env->bounds();
    std::array<double, ACTION_DIMS> mean{};
    int n = 0;
    for (int e = 0; e < 6; ++e) {
      env->reset(1000000 + e);
      while (!env->done()) {
        const Action a = env->expert_action();
        for (int d = 0; d < ACTION_DIMS; ++d) mean[d] += a.v[d];
        ++n;
        env->step(a);
      }
    }
    double base = 0;
    int m = 0;
    for (int e = 6; e < 8; ++e) {
      env->reset(1000000 + e);
      while (!env->done()) {
        const Action a = env->expert_action();
        for (int d = 0; d < ACTION_DIMS; ++d) base += std::abs(mean[d] / n - a.v[d]) / half(b, d);
        ++m;
        env->step(a);
      }
    }
    base /= m;
    fmt::print("[sVLA fit] {:22s} train {:4d} val {:4d} | val RMSE/half-range xyz {:.3f} {:.3f} {:.3f} rpy {:.3f} {:.3f} "
               "{:.3f} grip {:.3f} | L1 {:.3f} (mean predictor {:.3f}) | quantized vs float L1 {:.4f}\n",
               suite, r.train_samples, r.val_samples, r.val_rmse[0], r.val_rmse[1], r.val_rmse[2], r.val_rmse[3],
               r.val_rmse[4], r.val_rmse[5], r.val_rmse[6], r.val_mean_l1, base, r.val_quant_vs_float_l1);
    EXPECT_LT(r.val_mean_l1, base) << suite << ": the fitted sVLA must beat the mean action";
    // The quantized path drifts from its float twin as dropped (zero-block) residuals
    // accumulate over an episode; it must stay well below the fit error itself.
    EXPECT_LT(r.val_quant_vs_float_l1, 0.5 * r.val_mean_l1)
        << suite << ": quantization error should be small against the fit error";
  }
}

TEST(Svla, QuantizedPathEqualsIndependentReference) {
  // h1 after frame t must equal X_0 W + sum over frames of dequantize(residual) W,
  // computed here with plain double products from the bit-exact quantize_residual.
  auto env = make_env("libero_goal", test::small_opts(8));
  const SvlaConfig cfg = small_svla();
  auto w = fit_svla(*env, cfg, 1, 0, 42);
  for (uint64_t seed : test::seeds(500, 3)) {
    env->reset(seed);
    SvlaNet net(w, cfg);
    FeatMat prev = frame_to_fixed(env->features());
    SvlaFrameStats st;
    net.forward_quantized(env->features(), env->observe(), &st);
    EXPECT_TRUE(st.refresh);
    Eigen::MatrixXd ref = prev.cast<double>() / 256.0 * w->w1_real;
    ASSERT_LT((net.h1() - ref).cwiseAbs().maxCoeff(), 1e-9);
    for (int t = 0; t < 25 && !env->done(); ++t) {
      env->step(env->expert_action());
      const FeatMat cur = frame_to_fixed(env->features());
      const QuantizedResidual qr = quantize_residual(cur, prev, net.preproc());
      ref += dequantize(qr, net.preproc()) * w->w1_real;
      net.forward_quantized(env->features(), env->observe(), &st);
      EXPECT_FALSE(st.refresh);
      const double err = (net.h1() - ref).cwiseAbs().maxCoeff();
      ASSERT_LT(err, 1e-9) << "seed " << seed << " frame " << t;
      int64_t z = 0, lo = 0, hi = 0;
      for (int i = 0; i < qr.cls.size(); ++i) {
        const auto c = static_cast<BlockClass>(qr.cls.data()[i]);
        (c == BlockClass::Zero ? z : c == BlockClass::Low ? lo : hi) += 1;
      }
      ASSERT_EQ(st.zero[0], z);
      ASSERT_EQ(st.low[0], lo);
      ASSERT_EQ(st.high[0], hi);
      prev = cur;
    }
  }
}

TEST(Svla, StaticFrameIsAllZeroBlocksAndSameAction) {
  auto env = make_env("maniskill_pickcube", test::small_opts(8));
  const SvlaConfig cfg = small_svla();
  auto w = fit_svla(*env, cfg, 2, 0, 77);
  env->reset(5);
  SvlaNet net(w, cfg);
  const Action a0 = net.forward_quantized(env->features(), env->observe());
  SvlaFrameStats st;
  const Action a1 = net.forward_quantized(env->features(), env->observe(), &st);
  EXPECT_FALSE(st.refresh);
  EXPECT_EQ(st.low[0] + st.high[0] + st.low[1] + st.high[1], 0);
  EXPECT_GT(st.zero[0], 0);
  EXPECT_DOUBLE_EQ(st.frac_zero(), 1.0);
  for (int d = 0; d < ACTION_DIMS; ++d) EXPECT_DOUBLE_EQ(a0.v[d], a1.v[d]);
}

TEST(Svla, InterfaceStartsEpisodesDenseAndReportsBlockStats) {
  auto env = make_env("libero_object", test::small_opts(8));
  SvlaConfig cfg = small_svla();
  cfg.refresh_period = 10;
  auto w = fit_svla(*env, cfg, 2, 0, 88);
  QuantSVla sv(w, cfg);
  FloatSVla fl(w, cfg);
  const ActionBounds b = env->bounds();
  double zsum = 0, lsum = 0, hsum = 0;
  int frames = 0, refreshes = 0;
  for (uint64_t ep : {1u, 2u}) {
    env->reset(ep);
    int t = 0;
    while (!env->done()) {
      const Action q = sv.expected_action(*env);
      const Action q2 = sv.expected_action(*env);  // same step: same answer, no second residual
      EXPECT_EQ(q.v, q2.v);
      const Action f = fl.expected_action(*env);
      for (int d = 0; d < ACTION_DIMS; ++d) {
        ASSERT_GE(q.v[d], b.low[d]);
        ASSERT_LE(q.v[d], b.high[d]);
        ASSERT_TRUE(std::isfinite(f.v[d]));
      }
      const SvlaFrameStats& st = sv.last_stats();
      if (t == 0) {
        EXPECT_TRUE(st.refresh) << "episode " << ep << " must start dense";
      }
      refreshes += st.refresh;
      if (!st.refresh) {
        EXPECT_NEAR(st.frac_zero() + st.frac_low() + st.frac_high(), 1.0, 1e-12);
        zsum += st.frac_zero(), lsum += st.frac_low(), hsum += st.frac_high(), ++frames;
      }
      env->step(env->expert_action());
      ++t;
    }
  }
  EXPECT_GT(refreshes, 2) << "refresh_period = 10 must add dense frames";
  fmt::print("[sVLA blocks] libero_object 16x64, hidden 64: zero {:.3f} low {:.3f} high {:.3f} over {} frames\n",
             zsum / frames, lsum / frames, hsum / frames, frames);
  EXPECT_GT(zsum / frames, 0.0);
}

TEST(Svla, BadInputsRejected) {
  auto env = make_env("libero_goal", test::small_opts(8));
  SvlaConfig c = small_svla();
  c.t_z = 3.0;  // above T_h
  EXPECT_THROW(fit_svla(*env, c, 1, 0, 1), std::invalid_argument);
  c = small_svla();
  c.quant_step = std::nan("");
  EXPECT_THROW(fit_svla(*env, c, 1, 0, 1), std::invalid_argument);
  c = small_svla();
  EXPECT_THROW(fit_svla(*env, c, 0, 0, 1), std::invalid_argument);
  auto w = fit_svla(*env, c, 1, 0, 1);
  SvlaNet net(w, c);
  FeatureFrame f = env->features();
  f.data[3] = std::nan("");
  EXPECT_THROW(net.forward_quantized(f, env->observe()), std::invalid_argument);
  EXPECT_THROW(net.forward_float(f, env->observe()), std::invalid_argument);
  FeatureFrame g;
  g.rows = 2, g.cols = 32, g.data.assign(64, 0.0);
  EXPECT_THROW(net.forward_quantized(g, env->observe()), std::invalid_argument);
}

// Closed-loop VLA (one fresh inference per action, what v1 runs): with zero error it
// is the expert, so it must succeed on every suite within the cap; with the default
// error model (5 % of the half range per step: 5 mm in ManiSkill) it must still
// pick the cube. Regression: the expert aborted its grasp on any drift beyond 6 mm
// (tighter than the world's 12 mm grasp window) and climbed back to the hover
// height on a 6 mm lateral drift, so with ManiSkill's 5 mm per-step jitter v1
// never grasped (0/8 pickcube, every episode at the 50-step cap).
namespace {
int closed_loop_successes(const std::string& suite, double sigma0, const std::vector<uint64_t>& seeds, int perturb) {
  EnvOptions o = test::small_opts(8);
  o.perturb_count = perturb;
  auto env = make_env(suite, o);
  int ok = 0;
  for (uint64_t s : seeds) {
    env->reset(s);
    VlaErrorModel em;
    em.sigma0 = sigma0;
    ChunkVla vla(s, em);
    while (!env->done()) env->step(vla.predict_chunk(*env, 1).front());
    if (env->success()) ++ok;
    else ADD_FAILURE() << suite << " sigma0 " << sigma0 << " failed, seed " << s << " (SPECVLA_SEED=" << s << ")";
  }
  return ok;
}
}  // namespace

TEST(Vla, ClosedLoopWithZeroErrorSucceedsOnEverySuite) {
  const auto seeds = test::seeds(1, 4);
  for (const std::string& suite : suite_names()) EXPECT_EQ(closed_loop_successes(suite, 0.0, seeds, 2), (int)seeds.size()) << suite;
}

TEST(Vla, ClosedLoopWithDefaultErrorPicksTheCube) {
  const auto seeds = test::seeds(1, 8);
  for (const std::string suite : {"maniskill_pickcube", "libero_spatial", "libero_goal"})
    EXPECT_EQ(closed_loop_successes(suite, VlaErrorModel{}.sigma0, seeds, 2), (int)seeds.size()) << suite;
}
