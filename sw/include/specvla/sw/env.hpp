// The robot task environment (docs/sw.md "Environment"): make_env() builds one
// of the built-in suites, with optional sensor noise and perturbations, on one
// of two backends: the kinematic world of tasks.hpp (the fast default, always
// built) or the MuJoCo physics world of mujoco_env.hpp (only in builds that
// found libmujoco-dev; docs/sw.md "MuJoCo backend").
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "specvla/sw/features.hpp"
#include "specvla/sw/interfaces.hpp"
#include "specvla/sw/tasks.hpp"

namespace specvla::sw {

struct EnvOptions {
  SensorNoise noise = SensorNoise::None;
  NoiseParams noise_params;
  // Std of the perception error on every reported coordinate (gripper and
  // objects), metres, when noise != None. Assumption: a few millimetres, the
  // order of a depth camera's error at 0.5-1 m; 0 disables it.
  double obs_pos_sigma = 0.004;
  // Perturbations: `perturb_count` times per episode (at steps drawn from the
  // seed in [10, max(11, step_cap / 4))) the current sub-task's object (or, while it is
  // held, another movable body) is nudged by `perturb_magnitude` metres in a
  // random horizontal direction. This is what makes open-loop chunks stale.
  int perturb_count = 0;
  double perturb_magnitude = 0.03;
  FeatureConfig features;
  int step_cap = 0;               // 0: the suite's default
  double control_period_s = 0.05;  // 20 Hz, as LIBERO and ManiSkill control
  std::string backend = "kinematic";  // "kinematic" | "mujoco" (env_backends())
  void validate() const;          // throws std::invalid_argument
};

// The backends every build knows: {"kinematic", "mujoco"}.
const std::vector<std::string>& env_backends();
// Was this build configured with MuJoCo (SPECVLA_MUJOCO, libmujoco-dev found)?
bool mujoco_compiled();
// Why "mujoco" cannot be used in a build without it (what to install, how to reconfigure).
std::string mujoco_missing_message();

// Parses "none" | "low_light" | "fog"; throws std::invalid_argument otherwise.
SensorNoise parse_noise(const std::string& s);
std::string to_string(SensorNoise n);

// One of suite_names() on opt.backend; throws std::invalid_argument listing the
// valid names for any other suite or backend, with mujoco_missing_message() for
// "mujoco" in a build without it, and for a suite the MuJoCo backend lacks.
std::unique_ptr<TaskEnv> make_env(const std::string& suite, const EnvOptions& opt = {});

// What both backends share: the World of tasks.hpp as the state the expert,
// the success predicates, the renderer and the observations read (the MuJoCo
// backend keeps it in sync with its simulated bodies), the perturbation
// schedule, sensor noise and the feature cache. Subclasses implement step().
class WorldEnv : public TaskEnv {
 public:
  WorldEnv(const std::string& suite, const EnvOptions& opt);
  std::string suite() const override { return suite_; }
  void reset(uint64_t seed) override;
  Observation observe() const override;
  Observation observe_true() const override;
  bool success() const override { return world_success(w_); }
  bool done() const override { return success() || w_.step >= step_cap(); }
  int step_cap() const override { return cap_; }
  Action expert_action() const override { return expert(w_); }
  FeatureFrame features() const override;
  double path_length() const override { return w_.path; }
  ActionBounds bounds() const override { return w_.params.bounds; }
  std::vector<Action> expert_plan(const Observation& from, int L) const override;
  double control_period() const override { return opt_.control_period_s; }
  int stage() const override { return w_.stage; }
  int stages() const override { return static_cast<int>(w_.tasks.size()); }
  std::vector<double> policy_state(const Observation& from) const override {
    return specvla::sw::policy_state(w_, from);
  }

  const World& world() const { return w_; }
  const EnvOptions& options() const { return opt_; }
  const std::vector<int64_t>& perturb_steps() const { return perturb_at_; }

 protected:
  // The world the renderer draws (the MuJoCo backend draws its measured finger opening).
  virtual const World& render_world() const { return w_; }
  // The perturbations due at the current step (perturb_steps() may repeat a
  // step): the body each nudges (-1: none) and its horizontal displacement,
  // drawn from hash(seed, step) on the current world.
  struct Nudge {
    int body = -1;
    double dx = 0, dy = 0;
  };
  int perturbs_due() const;
  Nudge nudge() const;
  std::string suite_;
  EnvOptions opt_;
  FeatureRenderer renderer_;
  World w_;
  int cap_ = 0;
  std::vector<int64_t> perturb_at_;

 private:
  mutable int64_t feat_step_ = -1;  // features() cache: the frame of step feat_step_
  mutable FeatureFrame feat_;
};

// The built-in kinematic backend (exposed for tests and the policies).
class KinematicEnv final : public WorldEnv {
 public:
  KinematicEnv(const std::string& suite, const EnvOptions& opt) : WorldEnv(suite, opt) {}
  void step(const Action& a) override;

 private:
  void perturb();
};

}  // namespace specvla::sw
