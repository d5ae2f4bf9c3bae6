// The MuJoCo physics backend of the task environment (docs/sw.md "MuJoCo
// backend"): the same suites, expert, success predicates, observations and
// rendered features as the kinematic world (env.hpp), but the bodies are
// simulated by MuJoCo 2.2.2 (Debian libmujoco-dev, headless: no rendering
// context is ever created). The model is an MJCF string generated here:
// free-body objects on a table plane, fixtures as static mocap bodies, and a
// mocap-driven hand with two fingers on slide joints closed by position
// actuators, so grasps hold by contact friction and a push is not undone by
// moving back. Select it with EnvOptions::backend = "mujoco" (specvla_eval
// --env mujoco); it exists only in builds that found MuJoCo (mujoco_compiled()).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "specvla/sw/env.hpp"

namespace specvla::sw {

// Physical parameters of the backend (sources and assumptions in docs/sw.md).
struct MujocoParams {
  double timestep = 0.002;         // s; MuJoCo's default and robosuite's (LIBERO's) 500 Hz simulation
  double density = 1000;           // kg/m^3 of every object; MuJoCo's and SAPIEN's (ManiSkill's) default
  double friction = 0.5;           // sliding friction of table and objects (assumption)
  double finger_friction = 1.0;    // finger pads (MuJoCo's default; assumption)
  double finger_travel = 0.045;    // m per finger from the closed position (assumption, see docs)
  double finger_kp = 1000;         // N/m, finger position servo (assumption)
  double finger_force = 70;        // N, per-finger force limit (Franka Hand: 70 N continuous)
  double finger_mass = 0.05;       // kg (assumption)
  double hand_mass = 0.73;         // kg (Franka Hand)
  double weld_timeconst = 0.005;   // s, stiffness of the weld that pulls the hand to its commanded pose (assumption)
  double tip_below_tcp = 0.012;    // m: fingertips reach this far below the TCP (assumption)
};

// Suites the MuJoCo backend models (a subset of suite_names()).
const std::vector<std::string>& mujoco_suites();

#ifdef SPECVLA_HAVE_MUJOCO
// The backend; make_env() with backend "mujoco" is the public entry. Throws
// std::invalid_argument for a suite outside mujoco_suites().
std::unique_ptr<TaskEnv> make_mujoco_env(const std::string& suite, const EnvOptions& opt,
                                         const MujocoParams& mp = {});
// The generated MJCF model of `suite` (inspection, tests).
std::string mujoco_mjcf(const std::string& suite, const MujocoParams& mp = {});
#endif

}  // namespace specvla::sw
