// The learned policy (docs/sw.md "Learned policy"): training learns (loss
// falls, closed-loop success above a floor), the weights file round-trips and
// rejects corruption with a message naming the file and the regeneration
// command, and the differential quantized path tracks the float pass.
#include <cmath>
#include <cstdio>
#include <limits>
#include <fstream>

#include <gtest/gtest.h>

#include "specvla/sw/env.hpp"
#include "specvla/sw/hw_timing.hpp"
#include "specvla/sw/metrics.hpp"
#include "specvla/sw/policy_net.hpp"
#include "tb_seeds.hpp"

using namespace specvla::sw;

namespace {

// A tiny model on the shortest suite: a couple of minutes on 2 busy cores at most.
TrainConfig tiny_config(uint64_t seed) {
  TrainConfig c;
  c.shape.tok = 8;
  c.shape.hidden = 64;
  c.shape.L = 8;
  c.demo_episodes = 20;
  c.dagger_rounds = 2;
  c.dagger_episodes = 10;
  c.epochs = 25;
  c.max_samples = 2000;
  c.eval_episodes = 10;
  c.seed = seed;
  return c;
}

std::shared_ptr<PolicyWeights>& tiny() {
  static std::shared_ptr<PolicyWeights> w;
  static TrainReport rep;
  if (!w) {
    const uint64_t seed = specvla::tb::seeds(20261215, 1).front();
    w = train_policy("maniskill_pickcube", tiny_config(seed), &rep);
    w->info["first_loss"] = rep.loss.front();
    std::printf("tiny policy: seed %llu, %d samples, loss %.4f -> %.4f, closed-loop success %.0f %% (%d episodes), %.1f s\n",
                static_cast<unsigned long long>(seed), rep.samples, rep.loss.front(), rep.loss.back(), rep.success,
                rep.eval_episodes, rep.seconds);
  }
  return w;
}

}  // namespace

namespace {
void check_learns() {
  const auto& w = tiny();
  const double first = w->info.at("first_loss").get<double>(), last = w->info.at("final_loss").get<double>();
  // Measured: 2.2 -> ~0.1 (seed 20261215). A net that does not learn stays near its first epoch.
  EXPECT_LT(last, 0.25 * first) << "loss " << first << " -> " << last;
  // Floor: the tiny model reaches ~50-90 % on pickcube (cap 50 steps, 2 perturbations); the
  // untrained network never succeeds (checked below), so 20 % separates learning from luck.
  EXPECT_GE(w->info.at("closed_loop_success_pct").get<double>(), 20.0);
}

}  // namespace

TEST(PolicyNet, UntrainedNeverSucceeds) {
  TrainConfig c = tiny_config(1);
  c.epochs = 1;
  c.demo_episodes = 1;
  c.dagger_rounds = 0;
  c.eval_episodes = 0;
  c.max_samples = 64;
  c.batch = 64;
  // One epoch over a handful of batches: far from the expert.
  auto w = train_policy("maniskill_pickcube", c);
  EXPECT_LE(policy_success(*w, 5, 777, 2), 20.0);
}

namespace {
void check_file() {
  PolicyFile f;
  f.command = "test";
  f.suites["maniskill_pickcube"] = tiny();
  const std::string path = testing::TempDir() + "policy_test.bin";
  save_policy_file(path, f);
  const PolicyFile back = load_policy_file(path);
  const auto& a = *f.suites.at("maniskill_pickcube");
  const auto& b = *back.suites.at("maniskill_pickcube");
  for (int l = 0; l < POLICY_LAYERS; ++l) {
    ASSERT_EQ(a.layers[l].w, b.layers[l].w) << "layer " << l;
    ASSERT_EQ(a.layers[l].b, b.layers[l].b) << "layer " << l;
  }
  // Flip one payload byte: hash mismatch, message names the file and the command.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& s) {
    std::ofstream o(path, std::ios::binary | std::ios::trunc);
    o << s;
  };
  std::string bad = bytes;
  bad[bad.size() - 3] ^= 0x10;
  write(bad);
  try {
    load_policy_file(path);
    FAIL() << "corrupted file accepted";
  } catch (const PolicyFileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hash mismatch"), std::string::npos) << m;
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(policy_regen_command()), std::string::npos) << m;
  }
  write(bytes.substr(0, bytes.size() - 100));  // truncated
  EXPECT_THROW(load_policy_file(path), PolicyFileError);
  // Wrong shape in the header (hash still matches the payload): the layers do not fit.
  std::string hdr = bytes;
  const auto pos = hdr.find("\"hidden\":64");
  ASSERT_NE(pos, std::string::npos);
  hdr.replace(pos, 11, "\"hidden\":96");
  write(hdr);
  try {
    load_policy_file(path);
    FAIL() << "wrong shape accepted";
  } catch (const PolicyFileError& e) {
    EXPECT_NE(std::string(e.what()).find("wrong shape"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(load_policy_file(path), PolicyFileError);  // missing
}

void check_quantized() {
  // The sVLA (differential, quantized) against the float pass on the same frames
  // of a closed-loop episode: close on average, and a static frame gives zero blocks.
  const auto w = tiny();
  EnvOptions o;
  o.perturb_count = 2;
  auto env = make_env("maniskill_pickcube", o);
  env->reset(4242);
  DiffPolicy q(w, DiffConfig{});
  double err = 0;
  int n = 0;
  DiffFrameStats st;
  while (!env->done()) {
    const auto s = env->policy_state(env->observe());
    const Action f = policy_chunk(*w, env->features(), s, 1).front();
    const Action a = q.first_action(env->features(), s, &st);
    for (int d = 0; d < 6; ++d) err += std::abs(a.v[d] - f.v[d]) / (0.5 * (env->bounds().high[d] - env->bounds().low[d]));
    ++n;
    env->step(f);
  }
  ASSERT_GT(n, 5);
  // Measured ~0.02 per dimension (normalized by the half range); an uncorrected
  // residual path or a wrong weight scale is off by > 0.2.
  EXPECT_LT(err / (6 * n), 0.08);
  // A static frame: the residual against Xhat (what the outputs stand for) is
  // worked off within a few frames, then the action no longer changes.
  const auto s = env->policy_state(env->observe());
  for (int i = 0; i < 12; ++i) q.first_action(env->features(), s, &st);
  const Action a1 = q.first_action(env->features(), s, &st);
  const Action a2 = q.first_action(env->features(), s, &st);
  for (int d = 0; d < ACTION_DIMS; ++d) EXPECT_EQ(a1.v[d], a2.v[d]) << "dimension " << d;
  // ... and the float pass agrees with it to within the quantization step's effect.
  const Action f = policy_chunk(*w, env->features(), s, 1).front();
  for (int d = 0; d < 6; ++d)
    EXPECT_NEAR(a2.v[d], f.v[d], 0.1 * 0.5 * (env->bounds().high[d] - env->bounds().low[d])) << "dimension " << d;
}
}  // namespace

TEST(PolicyNet, BadInputs) {
  TrainConfig c = tiny_config(1);
  c.epochs = 1, c.demo_episodes = 1, c.dagger_rounds = 0, c.eval_episodes = 0, c.max_samples = 64;
  const auto w = train_policy("maniskill_pickcube", c);
  FeatureFrame f{2, 32, std::vector<double>(64, 0.0)};
  EXPECT_THROW(policy_chunk(*w, f, std::vector<double>(w->shape.state, 0.0), 1), std::invalid_argument);
  auto env = make_env("maniskill_pickcube");
  env->reset(1);
  EXPECT_THROW(policy_chunk(*w, env->features(), std::vector<double>(3, 0.0), 1), std::invalid_argument);
  EXPECT_THROW(policy_chunk(*w, env->features(), env->policy_state(env->observe()), w->shape.L + 1),
               std::invalid_argument);
}

// The DAgger schedule and first-action weight options: out-of-range values are refused
// before any training (specvla_train turns this into exit 2), the edge values accepted.
TEST(PolicyNet, TrainConfigRefusesBadReplanAndWeight) {
  TrainConfig c = tiny_config(1);
  c.validate();
  for (int r : {0, -1}) {
    TrainConfig b = c;
    b.dagger_replan = r;
    EXPECT_THROW(b.validate(), std::invalid_argument) << "dagger_replan " << r;
  }
  for (double fw : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    TrainConfig b = c;
    b.first_weight = fw;
    EXPECT_THROW(b.validate(), std::invalid_argument) << "first_weight " << fw;
  }
  for (double qn : {-0.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    TrainConfig b = c;
    b.quant_noise = qn;
    EXPECT_THROW(b.validate(), std::invalid_argument) << "quant_noise " << qn;
  }
  c.dagger_replan = 1, c.first_weight = 1e-3, c.quant_noise = 0.0;
  EXPECT_NO_THROW(c.validate());
  // The defaults are what the earlier shipped suites were trained with (their commands must regenerate them).
  const TrainConfig d = train_defaults("libero_spatial");
  EXPECT_EQ(d.dagger_replan, 8);
  EXPECT_EQ(d.first_weight, 1.0);
  EXPECT_EQ(d.quant_noise, 0.0);
}

namespace {
// Every layer's s16 weights, fraction and bias equal.
bool same_weights(const PolicyWeights& a, const PolicyWeights& b) {
  for (int l = 0; l < POLICY_LAYERS; ++l)
    if (a.layers[l].frac != b.layers[l].frac || a.layers[l].w != b.layers[l].w || a.layers[l].b != b.layers[l].b)
      return false;
  return true;
}
}  // namespace

// --dagger-replan 1 --first-weight 4 --quant-noise 0.05 (the libero_object / libero_goal recipe) is
// deterministic for a seed, and each option changes the weights (an option that is ignored fails here);
// the defaults' values given explicitly give the default run's weights (the older suites' commands).
TEST(PolicyNet, RecipeOptionsDeterministicAndEffective) {
  TrainConfig c = tiny_config(specvla::tb::seeds(7, 1).front());
  c.epochs = 2, c.demo_episodes = 2, c.dagger_rounds = 1, c.dagger_episodes = 2, c.eval_episodes = 0;
  c.max_samples = 400, c.batch = 32;
  const auto base = train_policy("maniskill_pickcube", c);
  TrainConfig explicit_defaults = c;
  explicit_defaults.dagger_replan = 8, explicit_defaults.first_weight = 1.0, explicit_defaults.quant_noise = 0.0;
  EXPECT_TRUE(same_weights(*base, *train_policy("maniskill_pickcube", explicit_defaults)));
  TrainConfig r = c;
  r.dagger_replan = 1, r.first_weight = 4, r.quant_noise = 0.05;
  const auto a = train_policy("maniskill_pickcube", r), b = train_policy("maniskill_pickcube", r);
  EXPECT_TRUE(same_weights(*a, *b)) << "seed " << c.seed;
  EXPECT_FALSE(same_weights(*a, *base));
  for (int which = 0; which < 3; ++which) {  // each option alone moves the weights
    TrainConfig o = c;
    if (which == 0) o.dagger_replan = 1;
    if (which == 1) o.first_weight = 4;
    if (which == 2) o.quant_noise = 0.05;
    EXPECT_FALSE(same_weights(*train_policy("maniskill_pickcube", o), *base)) << "option " << which;
  }
}

// One process trains the tiny model once (ctest runs every TEST in its own process).
TEST(PolicyNet, TinyModelLearnsRoundTripsAndQuantizes) {
  check_learns();
  check_file();
  check_quantized();
}

namespace {
// Records what the dataflow asks the hardware to time.
struct RecordingHw final : HwTiming {
  mutable std::vector<std::pair<std::vector<LinearShape>, std::vector<BlockStats>>> calls;
  std::string name() const override { return "recording"; }
  double svla_seconds(const std::vector<LinearShape>& l, const BlockStats& s) const override {
    return svla_seconds(l, std::vector<BlockStats>(l.size(), s));
  }
  double svla_seconds(const std::vector<LinearShape>& l, const std::vector<BlockStats>& p) const override {
    calls.emplace_back(l, p);
    return 1e-4;
  }
  double state_predict_seconds(int) const override { return 1e-6; }
  double verify_seconds() const override { return 1e-6; }
  double busy_power_w() const override { return 1; }
  double idle_power_w() const override { return 0; }
};
bool same(const BlockStats& a, const BlockStats& b) { return a.zero == b.zero && a.low == b.low && a.high == b.high; }
}  // namespace

// --svla-timing policy with the learned policy times the learned network's five
// layers (t1, t2 on the frame's tokens, h1, h2, the first action's outputs) with
// the mix each layer reported for that frame, every layer dense on a dense frame;
// not the expert_noise sVLA's svla_layers shapes (a bug until issue 13's fix).
TEST(PolicyNet, PolicyTimingUsesTheNetworksOwnLayers) {
  TrainConfig c = tiny_config(1);
  c.epochs = 1, c.demo_episodes = 1, c.dagger_rounds = 0, c.eval_episodes = 0, c.max_samples = 64, c.batch = 64;
  const std::shared_ptr<const PolicyWeights> w = train_policy("maniskill_pickcube", c);
  const std::vector<LinearShape> want = svla_policy_layers(w->shape);
  ASSERT_EQ(want.size(), size_t(POLICY_LAYERS));
  EXPECT_EQ(want[0].n, w->shape.rows);
  EXPECT_EQ(want[0].k, w->shape.cols);
  EXPECT_EQ(want[2].k, w->shape.head_in());
  EXPECT_EQ(want[4].m, ACTION_DIMS);

  const GpuModel gpu(device_profile("a100_pcie_80gb"));
  RecordingHw hw;
  EvalSettings es;
  es.modes = {Mode::V5};
  es.episodes = 2;
  es.seed = specvla::tb::seeds(41, 1).front();
  es.gpu = &gpu;
  es.hw = &hw;
  es.svla_openvla = false;  // --svla-timing policy
  es.sigma_episodes = 1;
  std::vector<std::vector<BlockStats>> reported;  // what the sVLA reported before each timed call
  const EnvFactory envs = [](const std::string& s) {
    EnvOptions o;
    o.perturb_count = 2;
    o.step_cap = 60;
    return make_env(s, o);
  };
  const PolicyFactory pols = [&](TaskEnv&, const PolicyParams& p) {
    PolicySet ps = learned_policy_set(w, p);
    auto inner = ps.svla_stats;
    ps.svla_stats = [inner, &reported](std::vector<BlockStats>& out) {
      const bool ok = inner(out);
      reported.push_back(ok ? out : std::vector<BlockStats>{});
      return ok;
    };
    return ps;
  };
  evaluate_suite("maniskill_pickcube", es, envs, pols);
  ASSERT_FALSE(hw.calls.empty());
  ASSERT_EQ(hw.calls.size(), reported.size());
  int differential = 0;
  for (size_t i = 0; i < hw.calls.size(); ++i) {
    const auto& [layers, mix] = hw.calls[i];
    ASSERT_EQ(layers.size(), want.size()) << "call " << i;
    for (size_t l = 0; l < want.size(); ++l) {
      EXPECT_EQ(layers[l].n, want[l].n) << "call " << i << " layer " << l;
      EXPECT_EQ(layers[l].k, want[l].k) << "call " << i << " layer " << l;
      EXPECT_EQ(layers[l].m, want[l].m) << "call " << i << " layer " << l;
    }
    ASSERT_EQ(mix.size(), want.size()) << "call " << i;
    for (size_t l = 0; l < want.size(); ++l)
      EXPECT_TRUE(same(mix[l], reported[i].empty() ? BlockStats{0, 0, 1} : reported[i][l]))
          << "call " << i << " layer " << l;
    differential += !reported[i].empty();
  }
  EXPECT_GT(differential, 0) << "no differential frame was timed";
  std::printf("%zu sVLA calls timed, %d differential; layer 1 %dx%d->%d\n", hw.calls.size(), differential, want[0].n,
              want[0].k, want[0].m);
}
