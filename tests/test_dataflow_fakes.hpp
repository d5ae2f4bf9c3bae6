// Small test doubles for the dataflow / controller tests: a reversible 3-D
// point-robot world, a VLA whose chunks go stale and a configurable sVLA.
// Also the replayable seed list (SPECVLA_SEED / SPECVLA_SEEDS, tb/tb_seeds.hpp).
#pragma once
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "specvla/sw/interfaces.hpp"
#include "tb_seeds.hpp"

namespace specvla::sw::testing {

inline std::vector<uint64_t> test_seeds(uint64_t base, uint64_t count) { return specvla::tb::seeds(base, count); }

// The gripper moves by the clamped action (exactly reversible); the task is to
// reach the object (within 1 mm) and close the gripper there. An optional
// "perturbation" moves the object once at step `perturb_at`.
class FakeEnv final : public TaskEnv {
 public:
  double vmax = 0.01;
  int cap = 200;
  int perturb_at = -1;
  std::array<double, 3> perturb_by{0.03, 0, 0};
  std::array<double, 3> start{0, 0, 0.1};
  std::array<double, 3> target{0.1, 0.05, 0.1};

  std::string suite() const override { return "fake"; }
  void reset(uint64_t seed) override {
    std::mt19937_64 r(seed);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    g_ = start;
    obj_ = {target[0] + u(r), target[1] + u(r), target[2]};
    grip_ = -1;
    steps_ = 0;
    path_ = 0;
  }
  Observation observe() const override { return observe_true(); }
  Observation observe_true() const override {
    Observation o;
    o.step = steps_;
    o.gripper_pos = g_;
    o.gripper_state = grip_;
    o.objects.push_back({"obj", obj_, false});
    return o;
  }
  void step(const Action& a) override {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::max(-vmax, std::min(vmax, a.v[k]));
      g_[k] += d;
      d2 += d * d;
    }
    path_ += std::sqrt(d2);
    grip_ = a.v[6] >= 0 ? 1 : -1;
    ++steps_;
    if (steps_ == perturb_at)
      for (int k = 0; k < 3; ++k) obj_[k] += perturb_by[k];
  }
  double dist() const {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (g_[k] - obj_[k]) * (g_[k] - obj_[k]);
    return std::sqrt(d2);
  }
  bool success() const override { return dist() < 1e-3 && grip_ == 1; }
  bool done() const override { return success() || steps_ >= cap; }
  int step_cap() const override { return cap; }
  // Expert: move straight to the object at vmax, close when there.
  Action expert_from(const std::array<double, 3>& g, const std::array<double, 3>& o) const {
    Action a;
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (o[k] - g[k]) * (o[k] - g[k]);
    const double d = std::sqrt(d2);
    const double s = d > vmax ? vmax / d : 1.0;
    for (int k = 0; k < 3; ++k) a.v[k] = (o[k] - g[k]) * s;
    a.v[6] = d < 1e-3 ? 1.0 : -1.0;
    return a;
  }
  Action expert_action() const override { return expert_from(g_, obj_); }
  FeatureFrame features() const override {
    FeatureFrame f;
    f.rows = 4;
    f.cols = 64;
    f.data.assign(f.rows * f.cols, 0.5);
    const int cell = std::min(3, std::max(0, static_cast<int>((g_[0] + 0.2) / 0.1)));
    for (int c = 0; c < f.cols; ++c) f.data[cell * f.cols + c] = 1.0 + 10 * g_[0] + 5 * g_[1];
    return f;
  }
  double path_length() const override { return path_; }
  ActionBounds bounds() const override {
    ActionBounds b;
    for (int k = 0; k < 6; ++k) {
      b.low[k] = -vmax;
      b.high[k] = vmax;
    }
    b.low[6] = -1;
    b.high[6] = 1;
    return b;
  }
  std::array<double, 3> gripper() const { return g_; }
  int steps() const { return steps_; }

 private:
  std::array<double, 3> g_{}, obj_{};
  int grip_ = -1, steps_ = 0;
  double path_ = 0;
};

// Plans the expert's open-loop trajectory from the state at the call (stale
// afterwards). With `toggle_at` >= 0, the chunk's gripper command flips there.
class FakeVla final : public Vla {
 public:
  int calls = 0;
  int toggle_at = -1;
  double gain = 1.0;  // < 1: every predicted move falls short by this factor (the plan believes it moved fully)
  std::vector<Action> predict_chunk(const TaskEnv& env, int L) override {
    ++calls;
    const auto& fe = dynamic_cast<const FakeEnv&>(env);
    auto g = fe.gripper();
    const auto o = fe.observe_true().objects[0].pos;
    std::vector<Action> out;
    for (int i = 0; i < L; ++i) {
      Action a = fe.expert_from(g, o);
      for (int k = 0; k < 3; ++k) g[k] += a.v[k];
      if (toggle_at >= 0 && i >= toggle_at) a.v[6] = -a.v[6];
      for (int k = 0; k < 3; ++k) a.v[k] *= gain;
      out.push_back(a);
    }
    return out;
  }
};

// The expert at the latest frame, or (disagree = true) its opposite motion.
class FakeSVla final : public SVla {
 public:
  bool disagree = false;
  Action expected_action(const TaskEnv& env) override {
    Action a = env.expert_action();
    if (disagree)
      for (int k = 0; k < 3; ++k) a.v[k] = -a.v[k];
    return a;
  }
};

}  // namespace specvla::sw::testing
