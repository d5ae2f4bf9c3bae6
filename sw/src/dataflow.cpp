// Discrete-event simulation of the SpecVLA dataflows (see dataflow.hpp, docs/sw.md).
//
// The simulation advances one decision at a time: every piece of work is placed
// on its resource's timeline at the earliest time its inputs exist, and the
// environment is stepped in the logical order of the events (a frame is taken
// before the action it verifies is executed; a rollback follows its action).
#include "specvla/sw/dataflow.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "specvla/fixed.hpp"

namespace specvla::sw {

std::string mode_name(Mode m) {
  switch (m) {
    case Mode::V1: return "v1";
    case Mode::V2: return "v2";
    case Mode::V3: return "v3";
    case Mode::V4: return "v4";
    case Mode::V5: return "v5";
    case Mode::Corki: return "corki";
  }
  return "?";
}

const std::vector<Mode>& all_modes() {
  static const std::vector<Mode> m{Mode::V1, Mode::V2, Mode::V3, Mode::V4, Mode::V5, Mode::Corki};
  return m;
}

Mode parse_mode(const std::string& s) {
  for (Mode m : all_modes())
    if (mode_name(m) == s) return m;
  throw std::invalid_argument("unknown mode '" + s + "' (known: v1, v2, v3, v4, v5, corki)");
}

std::string resource_name(int r) {
  switch (r) {
    case GPU1: return "GPU1";
    case GPU2: return "GPU2";
    case HWM: return "HW module";
    case ROBOT: return "robot";
  }
  return "?";
}

void Timeline::add(int r, double t0, double t1, const std::string& what, bool wasted_work) {
  if (t1 <= t0) return;
  busy[r] += t1 - t0;
  if (wasted_work) wasted[r] += t1 - t0;
  if (keep && iv[r].size() < max_intervals) iv[r].push_back({t0, t1, wasted_work, what});
}

std::vector<LinearShape> svla_layers(int rows, int cols, int hidden) {
  if (rows < 1 || cols < 1 || hidden < 1) throw std::invalid_argument("svla_layers: shapes must be positive");
  return {{rows, cols, hidden}, {rows, hidden, hidden}, {1, hidden, ACTION_DIMS}};
}

std::vector<LinearShape> openvla_svla_layers() {
  constexpr int N = 256, D = 4096, F = 11008;
  std::vector<LinearShape> v;
  for (int l = 0; l < 32; ++l) {
    for (int i = 0; i < 4; ++i) v.push_back({N, D, D});  // q, k, v, o
    v.push_back({N, D, F});                             // gate
    v.push_back({N, D, F});                             // up
    v.push_back({N, F, D});                             // down
  }
  return v;
}

BlockStats frame_block_stats(const FeatureFrame& cur, const FeatureFrame* prev, double t_z, double t_h) {
  if (cur.rows < 1 || cur.cols < 1 || cur.data.size() != size_t(cur.rows) * cur.cols)
    throw std::invalid_argument("frame_block_stats: malformed feature frame");
  FeatMat c(cur.rows, cur.cols), p = FeatMat::Zero(cur.rows, cur.cols);
  for (int i = 0; i < cur.rows * cur.cols; ++i) c.data()[i] = feature_to_fixed(cur.data[i]);
  if (prev && prev->rows == cur.rows && prev->cols == cur.cols)
    for (int i = 0; i < cur.rows * cur.cols; ++i) p.data()[i] = feature_to_fixed(prev->data[i]);
  PreprocConfig cfg;
  cfg.tz = encode_tz(t_z);
  cfg.th = encode_th(t_h);
  const auto qr = quantize_residual(c, p, cfg);
  double z = 0, lo = 0, hi = 0;
  for (int i = 0; i < qr.cls.size(); ++i) {
    const auto k = static_cast<BlockClass>(qr.cls.data()[i]);
    (k == BlockClass::Zero ? z : k == BlockClass::Low ? lo : hi) += 1;
  }
  const double n = z + lo + hi;
  return {z / n, lo / n, hi / n};
}

namespace {

struct Sim;

// One dataflow configuration (v1 ... v5, corki): where its pieces run and what
// one decision of the episode loop does. Adding a configuration means one class
// here and one line in configuration_of().
class Configuration {
 public:
  virtual ~Configuration() = default;
  // Actions per VLA inference and the inference's workload.
  virtual int chunk_len(const DataflowParams& dp) const { return dp.L; }
  virtual bool single_action() const { return false; }  // times pf.vla_single (v1)
  // Where state prediction, the sVLA and verification run; on_module: timed by
  // the hardware module, otherwise by the GPU model.
  virtual int side() const { return GPU1; }
  virtual bool on_module() const { return false; }
  // Resources of the configuration (energy accounting).
  virtual std::array<bool, NUM_RESOURCES> present() const { return {true, false, false, true}; }
  // One decision: commits at most a segment of actions; false ends the episode.
  virtual bool step(Sim& s) const = 0;
};

struct Sim {
  Sim(const Configuration& c, TaskEnv& e, Vla& v, SVla& s, const StatePredictorAdapter& p, const Platform& f,
      const DataflowParams& d, Timeline& t, const StepHook& h)
      : cfg(c), env(e), vla(v), svla(s), sp(p), pf(f), dp(d), tl(t), hook(h) {}
  const Configuration& cfg;
  TaskEnv& env;
  Vla& vla;
  SVla& svla;
  const StatePredictorAdapter& sp;
  const Platform& pf;
  const DataflowParams& dp;
  Timeline& tl;
  const StepHook& hook;
  EpisodeStats st{};
  GpuPlan plan_chunk{}, plan_single{};
  FeatureFrame prev_frame{};
  bool have_prev = false;
  bool last_refresh = false;
  // The episode's chunk state.
  double now = 0;
  std::vector<Action> chunk;
  size_t idx = 0;
  bool fresh = false;            // chunk[idx] was predicted from the current state
  std::vector<Action> pending;   // corki: the streamed inference's chunk

  const GpuPlan& pv() const { return cfg.single_action() ? plan_single : plan_chunk; }
  int L() const { return cfg.chunk_len(dp); }

  // sVLA inference time on the frame the robot sees now, called after the sVLA
  // ran on it (updates the block statistics).
  double svla_time() {
    const FeatureFrame f = env.features();
    const BlockStats bs = frame_block_stats(f, have_prev ? &prev_frame : nullptr, pf.t_z, pf.t_h);
    last_refresh = !have_prev;
    prev_frame = f;
    have_prev = true;
    std::vector<BlockStats> per_layer;
    if (pf.svla_openvla || !pf.svla_stats || !pf.svla_stats(per_layer) || per_layer.empty()) per_layer = {bs};
    BlockStats mean{0, 0, 0};
    for (const auto& b : per_layer) {
      mean.zero += b.zero / per_layer.size();
      mean.low += b.low / per_layer.size();
      mean.high += b.high / per_layer.size();
    }
    st.block_zero += mean.zero;
    st.block_low += mean.low;
    st.block_high += mean.high;
    ++st.svla_frames;
    std::vector<LinearShape> layers;
    if (pf.svla_openvla) {
      layers = openvla_svla_layers();
      per_layer.assign(layers.size(), bs);
    } else if (!pf.svla_shapes.empty()) {
      // The sVLA's own layers (the learned network): its per-layer mix, or every
      // layer dense on a frame it computed densely (no statistics).
      layers = pf.svla_shapes;
      if (per_layer.size() != layers.size()) per_layer.assign(layers.size(), BlockStats{0, 0, 1});
    } else {
      layers = svla_layers(f.rows, f.cols, pf.hidden);
      if (per_layer.size() == 1) per_layer.assign(2, bs);  // the readout (layer 3) is dense
    }
    if (cfg.on_module()) return pf.hw->svla_seconds(layers, per_layer);
    return pf.gpu->svla_seconds(layers, per_layer);
  }
  double sp_time(int n_obj) const {
    return cfg.on_module() ? pf.hw->state_predict_seconds(n_obj) : pf.gpu->plan(state_predict_on_gpu(n_obj)).total_s;
  }
  double verify_time() const {
    return cfg.on_module() ? pf.hw->verify_seconds() : pf.gpu->plan(verify_on_gpu()).total_s;
  }

  double robot_step(double t, const Action& a, const char* what, StepEvent* ev = nullptr) {
    if (hook) {
      StepEvent local;
      StepEvent& e = ev ? *ev : local;
      e.observed = env.observe();
      e.truth = env.observe_true();
      e.executed = a;
      hook(e);
    }
    tl.add(ROBOT, t, t + dp.period_s, what);
    env.step(a);
    ++st.env_steps;
    return t + dp.period_s;
  }
  void count_state(bool active) { (active ? st.active : st.inactive) += 1; }
  bool over() const { return env.done() || (dp.action_cap > 0 && st.committed >= dp.action_cap); }

  // A chunk streamed from the frame at t_start, after `since` actions were executed
  // since that frame: they are dropped (aligned), the rest is the next chunk; the
  // robot waits for it. Discarded if the episode ended meanwhile.
  void take_streamed(std::vector<Action> next, double t_start, size_t since, const char* what) {
    const double t_end = t_start + pv().total_s;
    if (over()) {
      tl.add(GPU1, t_start, std::min(now, t_end), "VLA (streamed, unused)", true);
      return;
    }
    if (next.empty()) throw std::runtime_error("dataflow: VLA returned an empty chunk");
    tl.add(GPU1, t_start, t_end, what);
    ++st.vla_calls;
    ++st.streamed;
    next.erase(next.begin(), next.begin() + static_cast<long>(std::min(since, next.size())));
    pending = std::move(next);  // empty: every predicted action is past, a fresh inference follows
    now = std::max(now, t_end);
  }

  // A VLA inference from the current frame starting at t; its chunk replaces the current one.
  void infer_chunk(double t) {
    chunk = vla.predict_chunk(env, L());
    if (chunk.empty()) throw std::runtime_error("dataflow: VLA returned an empty chunk");
    tl.add(GPU1, t, t + pv().total_s, "VLA");
    now = t + pv().total_s;
    ++st.vla_calls;
    idx = 0;
    fresh = true;
  }
  // Executes chunk[idx] at `now` and commits it.
  void commit(bool active, StepEvent& ev, const char* what = "act") {
    now = robot_step(now, chunk[idx], what, &ev);
    count_state(active);
    ++st.committed;
    ++idx;
    fresh = false;
  }

  // The sVLA's verdict on the stale predicted action chunk[idx], from t0 = now.
  struct Verification {
    Action expected;
    StatePredictorAdapter::Verdict verdict;
    double t0 = 0, t_sv = 0, t_dec = 0;
    StepEvent ev;
  };
  Verification verify_current(const Observation& obs, bool active) {
    Verification v;
    const Action a = chunk[idx];
    v.t0 = now;
    v.expected = svla.expected_action(env);
    v.t_sv = svla_time();
    v.verdict = sp.verify(a, v.expected);
    if (pf.fresh_action) log_verification(obs, a, v);
    v.t_dec = v.t0 + v.t_sv + verify_time();
    tl.add(cfg.side(), v.t0, v.t0 + v.t_sv, "sVLA");
    tl.add(cfg.side(), v.t0 + v.t_sv, v.t_dec, v.verdict.accept ? "verify (accept)" : "verify (reject)");
    ++st.verified;
    v.ev.predicted = a;
    v.ev.expected = v.expected;
    v.ev.active = active;
    v.ev.has_state = true;
    v.ev.verified = true;
    v.ev.accept = v.verdict.accept;
    v.ev.l1 = v.verdict.dist;
    v.ev.refresh = last_refresh;
    v.ev.features = &prev_frame;
    return v;
  }
  void log_verification(const Observation& obs, const Action& a, const Verification& v) {
    const Action fresh_a = pf.fresh_action(env);
    VerifyRecord vr;
    vr.step = obs.step;
    vr.chunk_index = static_cast<int>(idx);
    const auto ref = sp.verify(a, fresh_a);  // the verdict a float sVLA (= the VLA now) would give
    vr.staleness = ref.dist;
    vr.quant_error = sp.verify(fresh_a, v.expected).dist;
    vr.dist = v.verdict.dist;
    vr.accept = v.verdict.accept;
    vr.bad = !ref.accept;
    vr.terms = sp.terms(a, v.expected);
    st.verifications.push_back(vr);
  }

  void run() {
    plan_chunk = pf.gpu->plan(pf.vla_chunk);
    plan_single = pf.gpu->plan(pf.vla_single);
    const long guard = 8L * std::max(1, env.step_cap()) + 64;
    long iters = 0;
    while (!over()) {
      if (++iters > guard) throw std::runtime_error("dataflow: episode did not terminate (step cap ignored by env?)");
      if (idx >= chunk.size() && !pending.empty()) {  // the streamed inference's chunk
        chunk = std::move(pending);
        pending.clear();
        idx = 0;
      } else if (idx >= chunk.size()) {  // a new chunk from the current frame
        infer_chunk(now);
      }
      if (!cfg.step(*this)) break;
    }
    st.wall_s = now;
  }
};

// v1 / v2: the chunk (1 or L actions) is executed open loop.
class OpenLoop final : public Configuration {
 public:
  explicit OpenLoop(bool single) : single_(single) {}
  int chunk_len(const DataflowParams& dp) const override { return single_ ? 1 : dp.L; }
  bool single_action() const override { return single_; }
  bool step(Sim& s) const override {
    const bool act = s.sp.active(s.env.observe());
    StepEvent ev;
    ev.predicted = s.chunk[s.idx];
    ev.active = act;
    s.commit(act, ev);
    return true;
  }

 private:
  bool single_;
};

// v3 ... v5: state prediction before each action; an active stale action is
// verified (resolve()), every other action is committed unverified.
class Verifying : public Configuration {
 public:
  bool step(Sim& s) const override {
    const Observation obs = s.env.observe();
    const bool act = s.sp.active(obs);
    const double t = s.sp_time(static_cast<int>(obs.objects.size()));
    s.tl.add(side(), s.now, s.now + t, "state");
    s.now += t;
    if (!act || s.fresh) {
      StepEvent ev;
      ev.predicted = s.chunk[s.idx];
      ev.active = act;
      ev.has_state = true;
      commit_unverified(s, act, ev);
      return true;
    }
    return resolve(s, obs, act);
  }

 protected:
  virtual void commit_unverified(Sim& s, bool act, StepEvent& ev) const { s.commit(act, ev); }
  virtual bool resolve(Sim& s, const Observation& obs, bool act) const = 0;
};

// v3: sequential on one GPU; a rejected action is not executed, the VLA is
// re-invoked from the current frame.
class SequentialVerify final : public Verifying {
 protected:
  bool resolve(Sim& s, const Observation& obs, bool act) const override {
    Sim::Verification v = s.verify_current(obs, act);
    if (v.verdict.accept) {
      ++s.st.accepted;
      s.now = v.t_dec;
      s.commit(act, v.ev);
    } else {
      ++s.st.rejected;
      s.infer_chunk(v.t_dec);
    }
    return true;
  }
};

// v4 / v5: the speculative VLA of the replacement chunk starts with the sVLA,
// and the robot executes the action speculatively meanwhile. On Dadu-Corki's
// pipeline (issue 23 part 2) the chunk's last action also streams its frame: the
// next chunk's inference runs on GPU1 while the robot executes it (for a verified
// last action that is the speculative run itself, completed instead of terminated
// on an accept), and that chunk is aligned by the one action executed since.
class Speculative final : public Verifying {
 public:
  explicit Speculative(bool module) : module_(module) {}
  int side() const override { return module_ ? HWM : GPU2; }
  bool on_module() const override { return module_; }
  std::array<bool, NUM_RESOURCES> present() const override { return {true, !module_, module_, true}; }

 protected:
  static bool last(const Sim& s) { return s.L() > 1 && s.idx + 1 == s.chunk.size(); }
  void commit_unverified(Sim& s, bool act, StepEvent& ev) const override {
    if (!last(s)) {
      s.commit(act, ev);
      return;
    }
    const double t_start = s.now;
    std::vector<Action> next = s.vla.predict_chunk(s.env, s.L());  // the streamed frame
    s.commit(act, ev);
    s.take_streamed(std::move(next), t_start, 1, "VLA (streamed)");
  }
  bool resolve(Sim& s, const Observation& obs, bool act) const override {
    Sim::Verification v = s.verify_current(obs, act);
    const Action a = s.chunk[s.idx];
    const GpuPlan& pv = s.pv();
    const double t0 = v.t0, t_dec = v.t_dec;
    ++s.st.spec_launched;
    const int grip_before = obs.gripper_state;
    const bool stream = last(s);
    std::vector<Action> replacement;
    if (!v.verdict.accept || stream) replacement = s.vla.predict_chunk(s.env, s.L());  // from the frame at t0
    const double t_robot = s.robot_step(t0, a, "act (spec)", &v.ev);
    if (v.verdict.accept) {
      ++s.st.accepted;
      s.count_state(act);
      ++s.st.committed;
      ++s.idx;
      if (stream) {  // the speculative run completes: it is the next chunk
        s.now = std::max(t_robot, t_dec);
        s.take_streamed(std::move(replacement), t0, 1, "VLA (spec, streamed)");
        return true;
      }
      const double t_stop = t0 + pv.stop_time(t_dec - t0);  // termination at the next layer boundary
      s.tl.add(GPU1, t0, t_stop, "VLA (terminated)", true);
      ++s.st.spec_terminated;
      s.now = std::max({t_robot, t_dec, t_stop});
      return true;
    }
    ++s.st.rejected;
    if (s.env.done()) {  // the speculative action ended the episode (cap or success): nothing to undo
      s.now = std::max(t_robot, t_dec);
      s.tl.add(GPU1, t0, std::min(s.now, t0 + pv.total_s), "VLA (spec, unused)", true);
      ++s.st.committed;
      s.count_state(act);
      return false;
    }
    ++s.st.rollbacks;
    s.tl.add(GPU1, t0, t0 + pv.total_s, "VLA (spec, used)");
    StepEvent back;
    back.rollback = true;
    const double t_back =
        s.robot_step(std::max(t_robot, t_dec), compensating_action(a, grip_before), "rollback", &back);
    s.chunk = std::move(replacement);
    if (s.chunk.empty()) throw std::runtime_error("dataflow: VLA returned an empty chunk");
    ++s.st.vla_calls;
    s.idx = 0;
    s.fresh = true;
    s.now = std::max(t_back, t0 + pv.total_s);
    return true;
  }

 private:
  bool module_;
};

// corki (Dadu-Corki-ADAP): the chunk is split at its first waypoint within a
// bounded error (waypoint_segment, as the Corki release extracts it: a tolerance
// tube, and a gripper change inside the chunk ends the segment before it, so the
// change is the first action of the next chunk); the robot executes the segment.
// The next chunk is inferred on the frame after the segment, as the release's
// rollout does. With dp.corki_stream it is streamed instead, as v4 / v5 stream
// theirs: from the frame before the segment's last action, its chunk aligned by
// that one action (not when that frame would precede a gripper change, a 1-action
// segment that changes it). The aligned chunk never starts with the policy's
// entry 0 for the frame it was inferred on; a step before the end of a sub-task
// that entry is the only one still moving (the plan holds after it), so the robot
// stalls there: 75 % on libero_spatial and 15 % on plugcharger against 95 / 70 %
// with the release's rollout (docs/sw.md "Dataflow").
class Corki final : public Configuration {
 public:
  bool step(Sim& s) const override {
    const std::vector<Action> seg(s.chunk.begin() + static_cast<long>(s.idx), s.chunk.end());
    const int n = waypoint_segment(seg, s.dp.corki_tol_m);
    const bool changes = !seg.empty() && (seg[0].v[6] >= 0) != (s.env.observe().gripper_state >= 0);
    const int lead = s.dp.corki_stream && s.dp.L > 1 && !(n == 1 && changes) ? 1 : 0;
    double t_start = -1;
    size_t since = 0;  // actions executed after the streamed frame
    std::vector<Action> next;
    for (int i = 0; i < n && !s.over(); ++i) {
      const bool act = s.sp.active(s.env.observe());
      if (lead > 0 && i == n - lead) {  // stream this frame: the next inference overlaps the motion
        next = s.vla.predict_chunk(s.env, s.dp.L);
        t_start = s.now;
      }
      StepEvent ev;
      ev.predicted = seg[i];
      ev.active = act;
      s.now = s.robot_step(s.now, seg[i], "act", &ev);
      s.count_state(act);
      ++s.st.committed;
      if (t_start >= 0) ++since;
    }
    if (t_start >= 0) s.take_streamed(std::move(next), t_start, since, "VLA (streamed)");
    s.idx = s.chunk.size();
    return true;
  }
};

// The one place that maps a mode to its configuration.
std::unique_ptr<Configuration> configuration_of(Mode m) {
  switch (m) {
    case Mode::V1: return std::make_unique<OpenLoop>(true);
    case Mode::V2: return std::make_unique<OpenLoop>(false);
    case Mode::V3: return std::make_unique<SequentialVerify>();
    case Mode::V4: return std::make_unique<Speculative>(false);
    case Mode::V5: return std::make_unique<Speculative>(true);
    case Mode::Corki: return std::make_unique<Corki>();
  }
  throw std::invalid_argument("run_episode: unknown mode");
}

}  // namespace

EpisodeStats run_episode(Mode mode, TaskEnv& env, Vla& vla, SVla& svla, const StatePredictorAdapter& sp,
                         const Platform& pf, const DataflowParams& dp, Timeline* tl_in, const StepHook& hook) {
  if (!pf.gpu || !pf.hw) throw std::invalid_argument("run_episode: platform needs a GPU model and a HW timing");
  if (dp.L < 1) throw std::invalid_argument("run_episode: L must be >= 1");
  if (!(dp.period_s > 0)) throw std::invalid_argument("run_episode: control period must be positive");
  Timeline local;
  Timeline& tl = tl_in ? *tl_in : local;
  const auto cfg = configuration_of(mode);
  Sim sim(*cfg, env, vla, svla, sp, pf, dp, tl, hook);
  sim.run();
  EpisodeStats st = sim.st;
  st.success = env.success();
  st.success_past_cap = st.success && dp.action_cap > 0 && st.env_steps > dp.action_cap;
  st.path_m = env.path_length();
  st.stages = env.stages();
  st.busy = tl.busy;
  st.wasted = tl.wasted;
  st.present = cfg->present();
  double e = 0;
  for (int r : {GPU1, GPU2})
    if (st.present[r]) e += st.busy[r] * pf.gpu->busy_power_w() + (st.wall_s - st.busy[r]) * pf.gpu->idle_power_w();
  if (st.present[HWM]) e += st.busy[HWM] * pf.hw->busy_power_w() + (st.wall_s - st.busy[HWM]) * pf.hw->idle_power_w();
  st.energy_j = e;
  if (st.svla_frames > 0) {
    st.block_zero /= st.svla_frames;
    st.block_low /= st.svla_frames;
    st.block_high /= st.svla_frames;
  }
  return st;
}

}  // namespace specvla::sw
