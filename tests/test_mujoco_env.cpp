// MuJoCo backend of the task environment (sw/include/specvla/sw/mujoco_env.hpp,
// docs/sw.md "MuJoCo backend"): determinism, gravity / contact sanity, the
// scripted expert in closed loop, and the errors for unsupported requests.
// Seeds: SPECVLA_SEED / SPECVLA_SEEDS (tests/test_env_util.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "specvla/sw/config.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/mujoco_env.hpp"
#include "test_env_util.hpp"

namespace specvla::sw {
namespace {

EnvOptions mj_opts() {
  EnvOptions o = test::small_opts();
  o.backend = "mujoco";
  return o;
}

// A MuJoCo environment of `suite` reset to `seed`, with step cap `cap` (0: the suite's).
std::unique_ptr<TaskEnv> mj_env(const std::string& suite, uint64_t seed, int cap = 0) {
  EnvOptions o = mj_opts();
  o.step_cap = cap;
  auto env = make_env(suite, o);
  env->reset(seed);
  return env;
}

double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

Action move(double dx, double dy, double dz, double grip) {
  Action a;
  a.v[0] = dx, a.v[1] = dy, a.v[2] = dz, a.v[6] = grip;
  return a;
}

#ifdef SPECVLA_HAVE_MUJOCO

TEST(MujocoEnv, DeterministicForASeed) {
  for (const auto& suite : mujoco_suites()) {
    for (uint64_t seed : test::seeds(1, 2)) {
      SCOPED_TRACE(suite + " seed " + std::to_string(seed));
      auto a = make_env(suite, mj_opts()), b = make_env(suite, mj_opts());
      a->reset(seed), b->reset(seed);
      for (int k = 0; k < 40 && !a->done(); ++k) {
        const Action act = a->expert_action();
        a->step(act), b->step(b->expert_action());
        const Observation oa = a->observe_true(), ob = b->observe_true();
        ASSERT_EQ(oa.objects.size(), ob.objects.size());
        for (size_t i = 0; i < oa.objects.size(); ++i)
          for (int c = 0; c < 3; ++c) ASSERT_EQ(oa.objects[i].pos[c], ob.objects[i].pos[c]) << "step " << k << " body " << i;
        ASSERT_EQ(a->features().data, b->features().data) << "step " << k;
      }
    }
  }
}

TEST(MujocoEnv, ObjectsRestOnTheTable) {
  for (const auto& suite : mujoco_suites()) {
    for (uint64_t seed : test::seeds(10, 3)) {
      SCOPED_TRACE(suite + " seed " + std::to_string(seed));
      auto env = mj_env(suite, seed);
      const Observation o0 = env->observe_true();
      for (int k = 0; k < 40; ++k) env->step(move(0, 0, 0, -1));
      const Observation o1 = env->observe_true();
      for (size_t i = 0; i < o0.objects.size(); ++i) {
        EXPECT_LT(dist(o0.objects[i].pos, o1.objects[i].pos), 1e-3) << o0.objects[i].name;  // settles < 1 mm
        EXPECT_GT(o1.objects[i].pos[2], 0.0) << o0.objects[i].name;                         // not through the table
      }
    }
  }
}

// Runs the expert until it holds the sub-task's object (or `max` steps).
bool expert_until_held(TaskEnv& env, int max) {
  for (int k = 0; k < max && !env.done(); ++k) {
    env.step(env.expert_action());
    for (const auto& ob : env.observe_true().objects)
      if (ob.grasped) return true;
  }
  return false;
}

TEST(MujocoEnv, GraspedObjectLiftsWithTheGripper) {
  for (uint64_t seed : test::seeds(20, 3)) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto env = mj_env("maniskill_pickcube", seed, 200);
    ASSERT_TRUE(expert_until_held(*env, 60));
    const Observation o0 = env->observe_true();
    for (int k = 0; k < 8; ++k) env->step(move(0, 0, 0.01, 1));  // 8 cm straight up, fingers closed
    const Observation o1 = env->observe_true();
    const double lift = o1.gripper_pos[2] - o0.gripper_pos[2];
    EXPECT_GT(lift, 0.075);  // the hand tracks its command (it carries the cube's weight)
    // The cube rises with the fingers (slip below 2 mm) and is still held.
    EXPECT_NEAR(o1.objects[0].pos[2] - o0.objects[0].pos[2], lift, 0.002);
    EXPECT_TRUE(o1.objects[0].grasped);
    // Opening drops it back onto the table.
    for (int k = 0; k < 20; ++k) env->step(move(0, 0, 0, -1));
    const Observation o2 = env->observe_true();
    EXPECT_FALSE(o2.objects[0].grasped);
    EXPECT_NEAR(o2.objects[0].pos[2], 0.02, 0.002);
  }
}

// Drives the TCP towards `to` (at most `vmax` m/step) with the gripper command `grip`.
void drive_to(TaskEnv& env, const std::array<double, 3>& to, double grip, int steps, double vmax = 0.02) {
  for (int k = 0; k < steps; ++k) {
    const auto g = env.observe_true().gripper_pos;
    double d[3], n = 0;
    for (int c = 0; c < 3; ++c) d[c] = to[c] - g[c], n += d[c] * d[c];
    n = std::sqrt(n);
    const double s = n > vmax ? vmax / n : 1.0;
    env.step(move(d[0] * s, d[1] * s, d[2] * s, grip));
  }
}

TEST(MujocoEnv, APushIsNotUndoneByMovingBack) {
  for (uint64_t seed : test::seeds(30, 3)) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    auto env = mj_env("maniskill_pushcube", seed, 500);
    const auto c0 = env->observe_true().objects[0].pos;
    // Closed fingers 6 cm behind the cube (-x) at 1.5 cm height, then 7 cm along +x:
    // the fingers (1 cm) meet the cube's face (2 cm) after 3 cm and push it about 4 cm.
    drive_to(*env, {c0[0] - 0.06, c0[1], 0.06}, 1, 20);
    drive_to(*env, {c0[0] - 0.06, c0[1], 0.015}, 1, 10);
    const Observation before = env->observe_true();
    EXPECT_LT(std::abs(before.objects[0].pos[0] - c0[0]), 1e-3);  // not touched yet
    for (int k = 0; k < 7; ++k) env->step(move(0.01, 0, 0, 1));
    for (int k = 0; k < 5; ++k) env->step(move(0, 0, 0, 1));  // let it come to rest
    const Observation pushed = env->observe_true();
    EXPECT_GT(pushed.objects[0].pos[0] - c0[0], 0.03);
    EXPECT_NEAR(pushed.objects[0].pos[2], 0.02, 0.002);  // slid, not lifted or tipped
    // Moving the gripper back does not pull the cube back.
    for (int k = 0; k < 5; ++k) env->step(move(-0.01, 0, 0, 1));
    for (int k = 0; k < 5; ++k) env->step(move(0, 0, 0, 1));
    const Observation back = env->observe_true();
    EXPECT_LT(back.gripper_pos[0], pushed.gripper_pos[0] - 0.045);
    EXPECT_NEAR(back.objects[0].pos[0], pushed.objects[0].pos[0], 1e-3);
    EXPECT_FALSE(env->success());
  }
}

TEST(MujocoEnv, ExpertSucceedsInClosedLoop) {
  for (const auto& suite : mujoco_suites()) {
    for (uint64_t seed : test::seeds(40, 4)) {
      auto env = mj_env(suite, seed);
      while (!env->done()) env->step(env->expert_action());
      EXPECT_TRUE(env->success()) << suite << " seed " << seed << ": " << env->observe_true().step << " steps";
    }
  }
}

TEST(MujocoEnv, ModelIsGeneratedInCode) {
  const std::string xml = mujoco_mjcf("maniskill_pickcube");
  EXPECT_NE(xml.find("<freejoint/>"), std::string::npos);
  EXPECT_NE(xml.find("mocap=\"true\""), std::string::npos);
  EXPECT_NE(xml.find("type=\"slide\""), std::string::npos);
  EXPECT_NE(xml.find("<position"), std::string::npos);
}

TEST(MujocoEnv, UnsupportedSuiteIsAClearError) {
  try {
    make_env("maniskill_plugcharger", mj_opts());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not modelled by the MuJoCo backend"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("maniskill_pickcube"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_env("libero_nonsense", mj_opts()), std::invalid_argument);
}

#else

TEST(MujocoEnv, AbsentBackendIsAClearError) {
  EXPECT_FALSE(mujoco_compiled());
  try {
    make_env("libero_spatial", mj_opts());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("libmujoco-dev"), std::string::npos) << e.what();
  }
}

#endif

// specvla_eval's validation of --env mujoco in a build without MuJoCo (checked
// in every build through validate()'s have_mujoco parameter; the CLI's exit
// status in such a build: tests/test_cli_mujoco.sh).
TEST(MujocoEnv, EvalWithoutMujocoIsAClearError) {
  EvalConfig c;
  c.env = "mujoco";
  try {
    validate(c, false);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not compiled into this build"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("libmujoco-dev"), std::string::npos) << e.what();
  }
  c.suites = {"libero_goal"};
  EXPECT_THROW(validate(c, true), ConfigError);  // a suite the backend does not model
  c.suites = {"libero_spatial", "maniskill_pickcube"};
  EXPECT_NO_THROW(validate(c, true));
  c.env = "bullet";
  EXPECT_THROW(validate(c, true), ConfigError);
}

TEST(MujocoEnv, UnknownBackendIsAClearError) {
  EnvOptions o = test::small_opts();
  o.backend = "bullet";
  try {
    make_env("libero_spatial", o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kinematic, mujoco"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace specvla::sw
