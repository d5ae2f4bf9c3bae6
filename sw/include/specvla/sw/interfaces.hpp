// Interfaces between the parts of the host software. The robot world and the
// policies (sw/env, sw/policy) sit behind these, so that the speculative
// dataflow, the timing models and the co-simulation only see this header, and
// a physics backend (MuJoCo) can replace the built-in kinematics later.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace specvla::sw {

inline constexpr int ACTION_DIMS = 7;  // dx, dy, dz, droll, dpitch, dyaw, gripper

// One 7-D action. Units: metres and radians per control step; gripper -1 open, +1 closed.
struct Action {
  std::array<double, ACTION_DIMS> v{};
};

// Per-dimension bounds of the robot's control interface (A_low, A_high).
struct ActionBounds {
  std::array<double, ACTION_DIMS> low{};
  std::array<double, ACTION_DIMS> high{};
};

struct ObjectState {
  std::string name;
  std::array<double, 3> pos{};  // metres, world frame
  bool grasped = false;
};

// What the robot's perception gives the controller at one control step.
struct Observation {
  int64_t step = 0;
  std::array<double, 3> gripper_pos{};  // metres
  std::array<double, 3> gripper_rpy{};  // radians
  int gripper_state = -1;               // -1 open, +1 closed (paper's G_s)
  std::vector<ObjectState> objects;
};

// A frame's layer input as the hardware module sees it: rows x cols real features
// (converted to Q7.8 by specvla::feature_to_fixed). Row-major.
struct FeatureFrame {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;
};

// A robot task. Deterministic for a given seed.
class TaskEnv {
 public:
  virtual ~TaskEnv() = default;
  virtual std::string suite() const = 0;   // e.g. "libero_spatial", "maniskill_pickcube"
  virtual void reset(uint64_t seed) = 0;
  virtual Observation observe() const = 0;  // with sensor noise if enabled
  virtual Observation observe_true() const = 0;  // ground truth
  virtual void step(const Action& a) = 0;   // one control period
  virtual bool success() const = 0;
  virtual bool done() const = 0;            // success or step cap reached
  virtual int step_cap() const = 0;
  virtual Action expert_action() const = 0;  // scripted expert at the current state
  virtual FeatureFrame features() const = 0;  // sVLA layer input of the current frame
  virtual double path_length() const = 0;    // gripper path so far, metres
  virtual ActionBounds bounds() const = 0;

  // ---- Added by the environment's owner (non-pure: existing implementations
  // and test doubles keep compiling). ----
  // The scripted expert's open-loop plan of L actions from the state described
  // by `from` (what the VLA perceived at the start of its inference), rolled out
  // on the environment's own model of the world without future perturbations
  // or noise. The VLA model (policy.hpp) is built on it.
  virtual std::vector<Action> expert_plan(const Observation& from, int L) const {
    (void)from, (void)L;
    throw std::logic_error(suite() + ": expert_plan not supported by this environment");
  }
  virtual double control_period() const { return 0.05; }  // seconds per action (20 Hz)
  virtual int stage() const { return 0; }                  // sub-tasks completed so far
  virtual int stages() const { return 1; }                 // sub-tasks of the episode
  // The learned policy's non-image input for the state described by `from`
  // (proprioception and the current sub-task's instruction as object-centric
  // perception; tasks.hpp policy_state, POLICY_STATE_DIMS values).
  virtual std::vector<double> policy_state(const Observation& from) const {
    (void)from;
    throw std::logic_error(suite() + ": policy_state not supported by this environment");
  }
};

// The big model: predicts an action chunk of length L from one observation;
// the chunk is executed open loop and goes stale as the world changes.
class Vla {
 public:
  virtual ~Vla() = default;
  virtual std::vector<Action> predict_chunk(const TaskEnv& env, int L) = 0;
};

// The small verification model: next action from the latest frame.
class SVla {
 public:
  virtual ~SVla() = default;
  virtual Action expected_action(const TaskEnv& env) = 0;
};

}  // namespace specvla::sw
