// The built-in robot task environment (env.hpp).
#include "specvla/sw/env.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "specvla/sw/mujoco_env.hpp"
#include "specvla/sw/rng.hpp"

namespace specvla::sw {
namespace {
void check_finite_nonneg(double v, const char* what) {
  if (!std::isfinite(v) || v < 0) throw std::invalid_argument(fmt::format("{} = {} must be finite and >= 0", what, v));
}
}  // namespace

void EnvOptions::validate() const {
  check_finite_nonneg(obs_pos_sigma, "obs_pos_sigma");
  check_finite_nonneg(perturb_magnitude, "perturb_magnitude");
  if (perturb_count < 0) throw std::invalid_argument(fmt::format("perturb_count = {} must be >= 0", perturb_count));
  if (step_cap < 0) throw std::invalid_argument(fmt::format("step_cap = {} must be >= 0 (0: suite default)", step_cap));
  if (std::find(env_backends().begin(), env_backends().end(), backend) == env_backends().end())
    throw std::invalid_argument(fmt::format("unknown environment backend '{}'; valid: kinematic, mujoco", backend));
  if (!std::isfinite(control_period_s) || control_period_s <= 0)
    throw std::invalid_argument(fmt::format("control_period_s = {} must be positive", control_period_s));
  const NoiseParams& n = noise_params;
  for (auto [v, name] : {std::pair{n.gain, "noise gain"}, {n.shot, "shot noise"}, {n.read, "read noise"},
                         {n.beta, "fog beta"}, {n.airlight, "fog airlight"}, {n.camera_height, "camera height"}})
    check_finite_nonneg(v, name);
  features.validate();
}

SensorNoise parse_noise(const std::string& s) {
  if (s == "none") return SensorNoise::None;
  if (s == "low_light") return SensorNoise::LowLight;
  if (s == "fog") return SensorNoise::Fog;
  throw std::invalid_argument(fmt::format("unknown sensor noise '{}'; valid: none, low_light, fog", s));
}

std::string to_string(SensorNoise n) {
  switch (n) {
    case SensorNoise::None: return "none";
    case SensorNoise::LowLight: return "low_light";
    case SensorNoise::Fog: return "fog";
  }
  return "?";
}

const std::vector<std::string>& env_backends() {
  static const std::vector<std::string> names = {"kinematic", "mujoco"};
  return names;
}

const std::vector<std::string>& mujoco_suites() {
  static const std::vector<std::string> names = {"libero_spatial", "maniskill_pickcube", "maniskill_pushcube"};
  return names;
}

bool mujoco_compiled() {
#ifdef SPECVLA_HAVE_MUJOCO
  return true;
#else
  return false;
#endif
}

std::string mujoco_missing_message() {
  return "the MuJoCo backend (--env mujoco) is not compiled into this build: it was configured with "
         "SPECVLA_MUJOCO=OFF, or CMake did not find libmujoco-dev (mujoco/mujoco.h, libmujoco.so). Install it "
         "(apt-get install libmujoco-dev, or scripts/setup.sh as root) and reconfigure (cmake -DSPECVLA_MUJOCO=ON "
         "...), or use --env kinematic";
}

std::unique_ptr<TaskEnv> make_env(const std::string& suite, const EnvOptions& opt) {
  opt.validate();
  if (opt.backend == "mujoco") {
#ifdef SPECVLA_HAVE_MUJOCO
    return make_mujoco_env(suite, opt);
#else
    throw std::invalid_argument(mujoco_missing_message());
#endif
  }
  return std::make_unique<KinematicEnv>(suite, opt);
}

WorldEnv::WorldEnv(const std::string& suite, const EnvOptions& opt)
    : suite_(suite), opt_((opt.validate(), opt)), renderer_(opt.features), w_(make_world(suite, 0)) {
  WorldEnv::reset(0);
}

void WorldEnv::reset(uint64_t seed) {
  w_ = make_world(suite_, seed);
  cap_ = opt_.step_cap > 0 ? opt_.step_cap : w_.params.step_cap;
  perturb_at_.clear();
  Rng r(hash_seed(seed, 0x9E27, 1));
  const int64_t lo = 10, hi = std::max<int64_t>(lo + 1, cap_ / 4);
  for (int i = 0; i < opt_.perturb_count; ++i) perturb_at_.push_back(lo + static_cast<int64_t>(r.below(hi - lo)));
  std::sort(perturb_at_.begin(), perturb_at_.end());
  feat_step_ = -1;
}

Observation WorldEnv::observe_true() const {
  Observation o;
  o.step = w_.step;
  o.gripper_pos = w_.grip;
  o.gripper_rpy = w_.rpy;
  o.gripper_state = w_.grip_cmd;
  for (const Body& b : w_.bodies) o.objects.push_back(ObjectState{b.name, b.pos, b.grasped});
  return o;
}

Observation WorldEnv::observe() const {
  Observation o = observe_true();
  if (opt_.noise == SensorNoise::None || opt_.obs_pos_sigma <= 0) return o;
  Rng r(hash_seed(w_.seed, static_cast<uint64_t>(w_.step), 0x0B5));
  for (double& v : o.gripper_pos) v += r.normal(0.0, opt_.obs_pos_sigma);
  for (auto& ob : o.objects)
    for (double& v : ob.pos) v += r.normal(0.0, opt_.obs_pos_sigma);
  return o;
}

void KinematicEnv::step(const Action& a) {
  if (done()) throw std::logic_error(fmt::format("{}: step() after the episode ended (step {})", suite_, w_.step));
  world_step(w_, a);
  for (int k = perturbs_due(); k > 0; --k) perturb();
}

void KinematicEnv::perturb() {
  const Nudge n = nudge();
  if (n.body < 0) return;
  Body& b = w_.bodies[n.body];
  b.pos[0] = std::clamp(b.pos[0] + n.dx, -0.3, 0.3);
  b.pos[1] = std::clamp(b.pos[1] + n.dy, -0.3, 0.3);
  settle(w_, n.body);
}

int WorldEnv::perturbs_due() const {
  return static_cast<int>(std::count(perturb_at_.begin(), perturb_at_.end(), w_.step));
}

WorldEnv::Nudge WorldEnv::nudge() const {
  int target = -1;
  if (!world_success(w_)) {
    const int o = w_.tasks[w_.stage].obj;
    if (w_.bodies[o].movable && w_.held != o) target = o;
  }
  Rng r(hash_seed(w_.seed, static_cast<uint64_t>(w_.step), 0x9E28));
  if (target < 0) {
    std::vector<int> cand;
    for (size_t i = 0; i < w_.bodies.size(); ++i)
      if (w_.bodies[i].movable && static_cast<int>(i) != w_.held) cand.push_back(static_cast<int>(i));
    if (cand.empty()) return {};
    target = cand[r.below(cand.size())];
  }
  const double ang = r.uniform(-PI, PI);
  return {target, opt_.perturb_magnitude * std::cos(ang), opt_.perturb_magnitude * std::sin(ang)};
}

FeatureFrame WorldEnv::features() const {
  if (feat_step_ != w_.step) {
    feat_ = renderer_.render(render_world(), opt_.noise, opt_.noise_params, hash_seed(w_.seed, 0xFEA7));
    feat_step_ = w_.step;
  }
  return feat_;
}

std::vector<Action> WorldEnv::expert_plan(const Observation& from, int L) const {
  if (L < 1) throw std::invalid_argument(fmt::format("expert_plan: L = {} must be >= 1", L));
  if (from.objects.size() != w_.bodies.size())
    throw std::invalid_argument(fmt::format("expert_plan: observation has {} objects, the scene {}",
                                            from.objects.size(), w_.bodies.size()));
  World m = w_;  // internal state (stage, held body, aperture) is known to the VLA: it follows its instruction
  m.grip = from.gripper_pos;
  m.rpy = from.gripper_rpy;
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    if (from.objects[i].name != m.bodies[i].name)
      throw std::invalid_argument(fmt::format("expert_plan: object {} is '{}', expected '{}'", i,
                                              from.objects[i].name, m.bodies[i].name));
    m.bodies[i].pos = static_cast<int>(i) == m.held ? m.grip : from.objects[i].pos;
  }
  std::vector<Action> plan;
  plan.reserve(static_cast<size_t>(L));
  for (int k = 0; k < L; ++k) {
    plan.push_back(expert(m));
    world_step(m, plan.back());
  }
  return plan;
}

}  // namespace specvla::sw
