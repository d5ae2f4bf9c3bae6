// MuJoCo physics backend (mujoco_env.hpp). Compiled only when CMake found
// libmujoco-dev (SPECVLA_MUJOCO); the World of tasks.hpp is kept in sync with
// the simulated bodies after every control step, so the expert, the success
// predicates, the observations and the renderer are the kinematic backend's.
#include "specvla/sw/mujoco_env.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace specvla::sw {
namespace {

double wrap(double a) { return wrap_angle(a); }

// Quaternion (w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll), the World's rpy convention.
std::array<double, 4> quat_of_rpy(const Vec3& r) {
  const double cr = std::cos(r[0] / 2), sr = std::sin(r[0] / 2), cp = std::cos(r[1] / 2), sp = std::sin(r[1] / 2),
               cy = std::cos(r[2] / 2), sy = std::sin(r[2] / 2);
  return {cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
          sy * cp * cr - cy * sp * sr};
}
double yaw_of_quat(const double* q) {
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}
// Inverse of quat_of_rpy.
Vec3 rpy_of_quat(const double* q) {
  const double r20 = 2 * (q[1] * q[3] - q[0] * q[2]), r21 = 2 * (q[2] * q[3] + q[0] * q[1]),
               r22 = 1 - 2 * (q[1] * q[1] + q[2] * q[2]);
  return {std::atan2(r21, r22), -std::asin(std::clamp(r20, -1.0, 1.0)), yaw_of_quat(q)};
}

// Workspace of the TCP: as the kinematic world's, but the fingertips stay above the table.
constexpr double WS_XY = 0.4, WS_Z_MAX = 0.5;
constexpr double MIN_GRASP_GAP = 0.004;  // m between the pads: thinner than any body (smallest 2.4 cm)
constexpr double HAND_CLEARANCE = 0.005;  // m: a perturbation does not put a body closer to the hand's geoms
constexpr double TRACK_FRACTION = 0.6;  // assumption: the arm reaches its setpoint within 60 % of a period

std::string body_geom(const Body& b, const std::string& extra) {
  if (b.shape == Shape::Cylinder)
    return fmt::format(R"(<geom name="{}" type="cylinder" size="{} {}" {}/>)", b.name, b.half[0], b.half[2], extra);
  return fmt::format(R"(<geom name="{}" type="box" size="{} {} {}" {}/>)", b.name, b.half[0], b.half[1], b.half[2],
                     extra);
}

// The MJCF of world w's bodies (their sizes; poses are set at reset).
std::string build_mjcf(const World& w, const MujocoParams& p) {
  std::string s = fmt::format(
      R"(<mujoco model="specvla_{}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{}" gravity="0 0 -9.81" cone="elliptic" impratio="10"/>
  <default><geom friction="{} 0.005 0.0001" density="{}"/></default>
  <worldbody>
    <geom name="table" type="plane" size="1 1 0.01"/>
)",
      w.params.name, p.timestep, p.friction, p.density);
  // Hand: a free body welded to the mocap body `hand_target` (the commanded
  // pose), so that it has real velocities for friction and can be blocked by
  // contacts. Local +z points down the fingers (nominal rpy (pi, 0, yaw) turns it
  // to world -z); the TCP is the hand's origin, between the fingertips' centres.
  const double tip = p.tip_below_tcp, fl = 0.03, fz = tip - fl;  // finger half length, centre (local z)
  s += fmt::format(R"(    <body name="hand_target" mocap="true" pos="0 0 0.3" quat="0 1 0 0"/>
    <body name="hand" pos="0 0 0.3" quat="0 1 0 0">
      <freejoint/>
      <geom name="palm" type="box" size="0.012 {} 0.01" pos="0 0 {}" mass="{}"/>
)",
                   p.finger_travel + 0.012, fz - fl - 0.01, p.hand_mass);
  for (int side : {1, -1})
    s += fmt::format(R"(      <body name="finger_{0}">
        <joint name="slide_{0}" type="slide" axis="0 {1} 0" range="0 {2}" damping="{3}"/>
        <geom name="pad_{0}" type="box" size="0.01 0.005 {4}" pos="0 {5} {6}" mass="{7}" friction="{8} 0.005 0.0001"/>
      </body>
)",
                     side > 0 ? "l" : "r", side, p.finger_travel, 2 * std::sqrt(p.finger_kp * p.finger_mass), fl,
                     side * 0.005, fz, p.finger_mass, p.finger_friction);
  s += "    </body>\n";
  for (const Body& b : w.bodies) {
    if (b.movable)
      s += fmt::format("    <body name=\"{}\"><freejoint/>{}</body>\n", b.name, body_geom(b, ""));
    else
      s += fmt::format("    <body name=\"{}\" mocap=\"true\">{}</body>\n", b.name, body_geom(b, ""));
  }
  s += fmt::format(R"(  </worldbody>
  <contact><exclude body1="finger_l" body2="finger_r"/></contact>
  <equality><weld body1="hand" body2="hand_target" solref="{} 1"/></equality>
  <actuator>
)",
                   p.weld_timeconst);
  for (const char* side : {"l", "r"})
    s += fmt::format(R"(    <position name="grip_{0}" joint="slide_{0}" kp="{1}" ctrlrange="0 {2}" forcerange="-{3} {3}"/>
)",
                     side, p.finger_kp, p.finger_travel, p.finger_force);
  s += "  </actuator>\n</mujoco>\n";
  return s;
}

// mjModel from an MJCF string through MuJoCo's in-memory file system.
mjModel* load_model(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* fname = "specvla.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), fname, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  const int i = mj_findFileVFS(vfs.get(), fname);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(fname, vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(fmt::format("MuJoCo rejected the generated model: {}", err));
  return m;
}

class MujocoEnv final : public WorldEnv {
 public:
  MujocoEnv(const std::string& suite, const EnvOptions& opt, const MujocoParams& mp)
      : WorldEnv(suite, opt), mp_(mp), model_(load_model(build_mjcf(w_, mp)), mj_deleteModel),
        data_(mj_makeData(model_.get()), mj_deleteData) {
    const mjModel* m = model_.get();
    auto id = [&](int type, const std::string& n) {
      const int k = mj_name2id(m, type, n.c_str());
      if (k < 0) throw std::logic_error("MuJoCo model lacks " + n);
      return k;
    };
    hand_mocap_ = m->body_mocapid[id(mjOBJ_BODY, "hand_target")];
    hand_body_ = id(mjOBJ_BODY, "hand");
    hand_qpos_ = m->jnt_qposadr[m->body_jntadr[hand_body_]];
    finger_body_[0] = id(mjOBJ_BODY, "finger_l"), finger_body_[1] = id(mjOBJ_BODY, "finger_r");
    finger_qpos_[0] = m->jnt_qposadr[id(mjOBJ_JOINT, "slide_l")];
    finger_qpos_[1] = m->jnt_qposadr[id(mjOBJ_JOINT, "slide_r")];
    for (const Body& b : w_.bodies) body_id_.push_back(id(mjOBJ_BODY, b.name));
    substeps_ = std::max(1, static_cast<int>(std::lround(opt_.control_period_s / mp_.timestep)));
    MujocoEnv::reset(0);
  }

  void reset(uint64_t seed) override {
    WorldEnv::reset(seed);
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    mj_resetData(m, d);
    for (size_t i = 0; i < w_.bodies.size(); ++i) set_body_pose(i, w_.bodies[i].pos, w_.bodies[i].yaw);
    set_target(w_.grip, w_.rpy);
    const auto q = quat_of_rpy(w_.rpy);
    for (int k = 0; k < 3; ++k) d->qpos[hand_qpos_ + k] = w_.grip[k];
    for (int k = 0; k < 4; ++k) d->qpos[hand_qpos_ + 3 + k] = q[k];
    for (int f = 0; f < 2; ++f) d->qpos[finger_qpos_[f]] = d->ctrl[f] = mp_.finger_travel;  // open
    // The arm's controller compensates the hand's weight (the held body's is not).
    for (int b : {hand_body_, finger_body_[0], finger_body_[1]}) d->xfrc_applied[6 * b + 2] = m->body_mass[b] * 9.81;
    mj_forward(m, d);
    aperture_cmd_ = 0;
    sync();
  }

  void step(const Action& a_in) override {
    if (done()) throw std::logic_error(fmt::format("{}: step() after the episode ended (step {})", suite_, w_.step));
    const Action a = clamped(a_in);
    const Vec3 g0 = w_.grip, r0 = w_.rpy;  // measured: the command is relative to where the hand is
    Vec3 g1 = g0, dr{};
    for (int k = 0; k < 3; ++k) g1[k] += a.v[k], dr[k] = a.v[3 + k];
    g1[0] = std::clamp(g1[0], -WS_XY, WS_XY);
    g1[1] = std::clamp(g1[1], -WS_XY, WS_XY);
    g1[2] = std::clamp(g1[2], mp_.tip_below_tcp + 0.002, WS_Z_MAX);
    // Gripper command: the finger targets move at the kinematic world's APERTURE_RATE.
    w_.grip_cmd = a.v[6] > 0 ? 1 : -1;
    const double ap0 = aperture_cmd_;
    aperture_cmd_ = std::clamp(aperture_cmd_ + (w_.grip_cmd > 0 ? APERTURE_RATE : -APERTURE_RATE), 0.0, 1.0);
    // The commanded pose moves linearly over the first TRACK_FRACTION of the control
    // period and then holds, so the hand settles on it before the period ends
    // (no teleport into bodies).
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    for (int s = 1; s <= substeps_; ++s) {
      const double f = std::min(1.0, static_cast<double>(s) / (TRACK_FRACTION * substeps_));
      Vec3 g, r;
      for (int k = 0; k < 3; ++k) g[k] = g0[k] + f * (g1[k] - g0[k]), r[k] = r0[k] + f * dr[k];
      set_target(g, r);
      const double ap = ap0 + f * (aperture_cmd_ - ap0);
      for (int k = 0; k < 2; ++k) d->ctrl[k] = mp_.finger_travel * (1.0 - ap);
      mj_step(m, d);
    }
    if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0)
      throw std::runtime_error(fmt::format("{}: MuJoCo simulation diverged at step {} (seed {})", suite_, w_.step,
                                           w_.seed));
    sync();
    w_.path += std::sqrt((w_.grip[0] - g0[0]) * (w_.grip[0] - g0[0]) + (w_.grip[1] - g0[1]) * (w_.grip[1] - g0[1]) +
                         (w_.grip[2] - g0[2]) * (w_.grip[2] - g0[2]));
    ++w_.step;
    while (!world_success(w_) && subtask_done(w_, w_.tasks[w_.stage])) ++w_.stage;
    for (int k = perturbs_due(); k > 0; --k) perturb();
  }

 protected:
  const World& render_world() const override { return render_; }

 private:
  Action clamped(const Action& a_in) const {
    Action a = a_in;
    const ActionBounds& b = w_.params.bounds;
    for (int k = 0; k < ACTION_DIMS; ++k) {
      if (!std::isfinite(a.v[k])) throw std::invalid_argument(fmt::format("action dimension {} is not finite", k));
      a.v[k] = std::clamp(a.v[k], b.low[k], b.high[k]);
    }
    return a;
  }

  void set_target(const Vec3& pos, const Vec3& rpy) {
    mjData* d = data_.get();
    const auto q = quat_of_rpy(rpy);
    for (int k = 0; k < 3; ++k) d->mocap_pos[3 * hand_mocap_ + k] = pos[k];
    for (int k = 0; k < 4; ++k) d->mocap_quat[4 * hand_mocap_ + k] = q[k];
  }

  // Puts body i at (pos, yaw), at rest (free joint) or there (fixture).
  void set_body_pose(size_t i, const Vec3& pos, double yaw) {
    const mjModel* m = model_.get();
    mjData* d = data_.get();
    const int b = body_id_[i];
    const std::array<double, 4> q = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
    if (m->body_mocapid[b] >= 0) {
      const int mc = m->body_mocapid[b];
      for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mc + k] = pos[k];
      for (int k = 0; k < 4; ++k) d->mocap_quat[4 * mc + k] = q[k];
      return;
    }
    const int j = m->body_jntadr[b];
    const int qa = m->jnt_qposadr[j], va = m->jnt_dofadr[j];
    for (int k = 0; k < 3; ++k) d->qpos[qa + k] = pos[k];
    for (int k = 0; k < 4; ++k) d->qpos[qa + 3 + k] = q[k];
    for (int k = 0; k < 6; ++k) d->qvel[va + k] = 0;
  }

  // Body held: in contact with both fingers while they are commanded closed and
  // stopped apart by it (closed fingers pushing a face touch it with both pads).
  int held_body() const {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    if (w_.grip_cmd <= 0 || d->qpos[finger_qpos_[0]] + d->qpos[finger_qpos_[1]] < MIN_GRASP_GAP) return -1;
    std::vector<int> touch(w_.bodies.size(), 0);
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
      for (int f = 0; f < 2; ++f) {
        const int other = b1 == finger_body_[f] ? b2 : (b2 == finger_body_[f] ? b1 : -1);
        for (size_t i = 0; i < body_id_.size() && other >= 0; ++i)
          if (body_id_[i] == other && w_.bodies[i].movable) touch[i] |= 1 << f;
      }
    }
    for (size_t i = 0; i < touch.size(); ++i)
      if (touch[i] == 3) return static_cast<int>(i);
    return -1;
  }

  // World <- simulation: hand and body poses, the held body, the command and measured finger opening.
  void sync() {
    const mjData* d = data_.get();
    for (int k = 0; k < 3; ++k) w_.grip[k] = d->xpos[3 * hand_body_ + k];
    w_.rpy = rpy_of_quat(&d->xquat[4 * hand_body_]);
    for (size_t i = 0; i < w_.bodies.size(); ++i) {
      Body& b = w_.bodies[i];
      if (!b.movable) continue;
      for (int k = 0; k < 3; ++k) b.pos[k] = d->xpos[3 * body_id_[i] + k];
      b.yaw = yaw_of_quat(&d->xquat[4 * body_id_[i]]);
    }
    const int h = held_body();
    if (h >= 0 && h != w_.held) w_.held_dyaw = wrap(w_.bodies[h].yaw - w_.rpy[2]);
    w_.held = h;
    for (size_t i = 0; i < w_.bodies.size(); ++i) w_.bodies[i].grasped = static_cast<int>(i) == h;
    w_.aperture = aperture_cmd_;
    render_ = w_;
    const double open = (d->qpos[finger_qpos_[0]] + d->qpos[finger_qpos_[1]]) / (2 * mp_.finger_travel);
    render_.aperture = std::clamp(1.0 - open, 0.0, 1.0);
  }

  // A perturbation moves the body horizontally onto whatever is below it, at
  // rest, unless that would put it into the hand (skipped: physically impossible).
  void perturb() {
    const Nudge n = nudge();
    if (n.body < 0) return;
    Body& b = w_.bodies[n.body];
    const Vec3 old = b.pos;
    b.pos[0] = std::clamp(b.pos[0] + n.dx, -0.3, 0.3);
    b.pos[1] = std::clamp(b.pos[1] + n.dy, -0.3, 0.3);
    settle(w_, n.body);
    if (hits_hand(b)) {
      b.pos = old;
      return;
    }
    const mjData* d = data_.get();
    const double* q = &d->xquat[4 * body_id_[n.body]];
    set_body_pose(static_cast<size_t>(n.body), {b.pos[0], b.pos[1], b.pos[2] + 0.001}, yaw_of_quat(q));
    mj_forward(model_.get(), data_.get());
    sync();
  }

  // Would body b (as a vertical prism of its bounding disc) overlap a hand geom (box)?
  bool hits_hand(const Body& b) const {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    const double rb = std::hypot(b.half[0], b.half[1]) + HAND_CLEARANCE;
    for (int g = 0; g < m->ngeom; ++g) {
      const int gb = m->geom_bodyid[g];
      if (gb != hand_body_ && gb != finger_body_[0] && gb != finger_body_[1]) continue;
      const double* c = &d->geom_xpos[3 * g];
      const double* R = &d->geom_xmat[9 * g];
      const double* sz = &m->geom_size[3 * g];
      double zext = 0, l[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) zext += std::abs(R[6 + k]) * sz[k];
      if (c[2] - zext > b.pos[2] + b.half[2] + HAND_CLEARANCE || c[2] + zext < b.pos[2] - b.half[2]) continue;
      const double p[2] = {b.pos[0] - c[0], b.pos[1] - c[1]};
      for (int k = 0; k < 3; ++k) l[k] = R[k] * p[0] + R[3 + k] * p[1];  // R^T (p - c), horizontal part
      double out2 = 0;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(R[6 + k]) > 0.7) continue;  // the (near-)vertical axis: handled by the height test
        const double e = std::max(std::abs(l[k]) - sz[k], 0.0);
        out2 += e * e;
      }
      if (std::sqrt(out2) < rb) return true;
    }
    return false;
  }

  MujocoParams mp_;
  std::unique_ptr<mjModel, void (*)(mjModel*)> model_;
  std::unique_ptr<mjData, void (*)(mjData*)> data_;
  int hand_mocap_ = -1, hand_body_ = -1, hand_qpos_ = -1;
  int finger_body_[2] = {-1, -1}, finger_qpos_[2] = {-1, -1};
  std::vector<int> body_id_;  // MuJoCo body of World::bodies[i]
  int substeps_ = 25;
  double aperture_cmd_ = 0;   // commanded finger closure 0..1 (what the expert reads as World::aperture)
  World render_;              // w_ with the measured finger opening, for the renderer
};

void check_suite(const std::string& suite) {
  make_world(suite, 0);  // unknown names: the list of all suites
  const auto& ok = mujoco_suites();
  if (std::find(ok.begin(), ok.end(), suite) == ok.end()) {
    std::string list;
    for (const auto& n : ok) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument(
        fmt::format("suite '{}' is not modelled by the MuJoCo backend; MuJoCo suites: {} (the kinematic backend "
                    "runs every suite)",
                    suite, list));
  }
}

}  // namespace

std::unique_ptr<TaskEnv> make_mujoco_env(const std::string& suite, const EnvOptions& opt, const MujocoParams& mp) {
  check_suite(suite);
  return std::make_unique<MujocoEnv>(suite, opt, mp);
}

std::string mujoco_mjcf(const std::string& suite, const MujocoParams& mp) {
  check_suite(suite);
  return build_mjcf(make_world(suite, 0), mp);
}

}  // namespace specvla::sw
