// Discrete-event simulation of the SpecVLA dataflows (see dataflow.hpp, docs/sw.md).
//
// The simulation advances one decision at a time: every piece of work is placed
// on its resource's timeline at the earliest time its inputs exist, and the
// environment is stepped in the logical order of the events (a frame is taken
// before the action it verifies is executed; a rollback follows its action).
#include "specvla/sw/dataflow.hpp"

#include <algorithm>
#include <cmath>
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

struct Sim {
  Mode mode;
  TaskEnv& env;
  Vla& vla;
  SVla& svla;
  const StatePredictorAdapter& sp;
  const Platform& pf;
  const DataflowParams& dp;
  Timeline& tl;
  const StepHook& hook;
  EpisodeStats st;
  GpuPlan plan_chunk, plan_single;
  FeatureFrame prev_frame;
  bool have_prev = false;
  bool last_refresh = false;

  bool verifying() const { return mode == Mode::V3 || mode == Mode::V4 || mode == Mode::V5; }
  bool speculative() const { return mode == Mode::V4 || mode == Mode::V5; }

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
    if (mode == Mode::V5) return pf.hw->svla_seconds(layers, per_layer);
    return pf.gpu->plan(svla_on_gpu(layers, per_layer)).total_s;
  }
  double sp_time(int n_obj) const {
    return mode == Mode::V5 ? pf.hw->state_predict_seconds(n_obj) : pf.gpu->plan(state_predict_on_gpu(n_obj)).total_s;
  }
  double verify_time() const {
    return mode == Mode::V5 ? pf.hw->verify_seconds() : pf.gpu->plan(verify_on_gpu()).total_s;
  }
  // Where the sVLA side runs.
  int side() const { return mode == Mode::V5 ? HWM : mode == Mode::V4 ? GPU2 : GPU1; }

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

  void run() {
    plan_chunk = pf.gpu->plan(pf.vla_chunk);
    plan_single = pf.gpu->plan(pf.vla_single);
    const int L = mode == Mode::V1 ? 1 : dp.L;
    const GpuPlan& pv = mode == Mode::V1 ? plan_single : plan_chunk;
    double now = 0;
    std::vector<Action> chunk;
    size_t idx = 0;
    bool fresh = false;  // chunk[idx] was predicted from the current state
    const long guard = 8L * std::max(1, env.step_cap()) + 64;
    long iters = 0;
    while (!env.done() && !(dp.action_cap > 0 && st.committed >= dp.action_cap)) {
      if (++iters > guard) throw std::runtime_error("dataflow: episode did not terminate (step cap ignored by env?)");
      if (idx >= chunk.size() && !pending.empty()) {  // corki: the streamed inference's chunk
        chunk = std::move(pending);
        pending.clear();
        idx = 0;
      } else if (idx >= chunk.size()) {  // a new chunk from the current frame
        chunk = vla.predict_chunk(env, L);
        if (chunk.empty()) throw std::runtime_error("dataflow: VLA returned an empty chunk");
        tl.add(GPU1, now, now + pv.total_s, "VLA");
        now += pv.total_s;
        ++st.vla_calls;
        idx = 0;
        fresh = true;
      }
      if (mode == Mode::Corki) {
        now = corki_segment(now, chunk, pv);
        idx = chunk.size();
        continue;
      }
      const Observation obs = env.observe();
      const bool act = sp.active(obs);
      if (verifying()) {  // state prediction before each action
        const double t = sp_time(static_cast<int>(obs.objects.size()));
        tl.add(side(), now, now + t, "state");
        now += t;
      }
      const Action a = chunk[idx];
      if (!verifying() || !act || fresh) {  // commit without verification
        StepEvent ev;
        ev.predicted = a;
        ev.active = act;
        ev.has_state = verifying();
        now = robot_step(now, a, "act", &ev);
        count_state(act);
        ++st.committed;
        ++idx;
        fresh = false;
        continue;
      }
      // Verification of a stale predicted action against the sVLA's expected action.
      const double t0 = now;
      const Action expected = svla.expected_action(env);
      const double t_sv = svla_time();
      const auto verdict = sp.verify(a, expected);
      if (pf.fresh_action) {
        const Action fresh = pf.fresh_action(env);
        VerifyRecord vr;
        vr.step = obs.step;
        vr.chunk_index = static_cast<int>(idx);
        const auto ref = sp.verify(a, fresh);  // the verdict a float sVLA (= the VLA now) would give
        vr.staleness = ref.dist;
        vr.quant_error = sp.verify(fresh, expected).dist;
        vr.dist = verdict.dist;
        vr.accept = verdict.accept;
        vr.bad = !ref.accept;
        st.verifications.push_back(vr);
      }
      const double t_dec = t0 + t_sv + verify_time();
      tl.add(side(), t0, t0 + t_sv, "sVLA");
      tl.add(side(), t0 + t_sv, t_dec, verdict.accept ? "verify (accept)" : "verify (reject)");
      ++st.verified;
      StepEvent ev;
      ev.predicted = a;
      ev.expected = expected;
      ev.active = act;
      ev.has_state = true;
      ev.verified = true;
      ev.accept = verdict.accept;
      ev.l1 = verdict.dist;
      ev.refresh = last_refresh;
      ev.features = &prev_frame;
      if (!speculative()) {  // v3: sequential
        if (verdict.accept) {
          ++st.accepted;
          now = robot_step(t_dec, a, "act", &ev);
          count_state(act);
          ++st.committed;
          ++idx;
        } else {
          ++st.rejected;
          chunk = vla.predict_chunk(env, L);
          tl.add(GPU1, t_dec, t_dec + pv.total_s, "VLA");
          now = t_dec + pv.total_s;
          ++st.vla_calls;
          idx = 0;
          fresh = true;
        }
        continue;
      }
      // v4 / v5: the speculative VLA of the replacement chunk starts with the sVLA,
      // and the robot executes the action speculatively meanwhile.
      ++st.spec_launched;
      const int grip_before = obs.gripper_state;
      std::vector<Action> replacement;
      if (!verdict.accept) replacement = vla.predict_chunk(env, L);  // from the frame at t0
      const double t_robot = robot_step(t0, a, "act (spec)", &ev);
      if (verdict.accept) {
        ++st.accepted;
        count_state(act);
        ++st.committed;
        ++idx;
        const double t_stop = t0 + pv.stop_time(t_dec - t0);  // termination at the next layer boundary
        tl.add(GPU1, t0, t_stop, "VLA (terminated)", true);
        ++st.spec_terminated;
        now = std::max({t_robot, t_dec, t_stop});
      } else {
        ++st.rejected;
        if (env.done()) {  // the speculative action ended the episode (cap or success): nothing to undo
          now = std::max(t_robot, t_dec);
          tl.add(GPU1, t0, std::min(now, t0 + pv.total_s), "VLA (spec, unused)", true);
          ++st.committed;
          count_state(act);
          break;
        }
        ++st.rollbacks;
        tl.add(GPU1, t0, t0 + pv.total_s, "VLA (spec, used)");
        StepEvent back;
        back.rollback = true;
        const double t_back =
            robot_step(std::max(t_robot, t_dec), compensating_action(a, grip_before), "rollback", &back);
        chunk = std::move(replacement);
        if (chunk.empty()) throw std::runtime_error("dataflow: VLA returned an empty chunk");
        ++st.vla_calls;
        idx = 0;
        fresh = true;
        now = std::max(t_back, t0 + pv.total_s);
      }
    }
    st.wall_s = now;
  }

  // Executes the leading actions of `chunk` up to its first waypoint; the next
  // chunk's inference starts with the last of them, on the frame streamed then.
  double corki_segment(double now, const std::vector<Action>& chunk, const GpuPlan& pv) {
    const int n = waypoint_cut(chunk, dp.corki_angle_deg);
    double t_start = -1;
    std::vector<Action> next;
    for (int i = 0; i < n && !env.done(); ++i) {
      const bool act = sp.active(env.observe());
      if (i == n - 1) {  // stream this frame: the next inference overlaps the last action
        next = vla.predict_chunk(env, dp.L);
        t_start = now;
      }
      StepEvent ev;
      ev.predicted = chunk[i];
      ev.active = act;
      now = robot_step(now, chunk[i], "act", &ev);
      count_state(act);
      ++st.committed;
    }
    if (t_start >= 0) {
      if (!env.done()) {
        if (next.empty()) throw std::runtime_error("dataflow: VLA returned an empty chunk");
        tl.add(GPU1, t_start, t_start + pv.total_s, "VLA (streamed)");
        ++st.vla_calls;
        // The streamed frame precedes the action in progress, whose motion the new
        // chunk's first action repeats: it is dropped (unless it is the only one).
        if (next.size() > 1) next.erase(next.begin());
        pending = std::move(next);
        now = std::max(now, t_start + pv.total_s);
      } else {  // the episode ended meanwhile: the streamed inference is discarded
        tl.add(GPU1, t_start, std::min(now, t_start + pv.total_s), "VLA (streamed, unused)", true);
      }
    }
    return now;
  }
  std::vector<Action> pending;
};

}  // namespace

EpisodeStats run_episode(Mode mode, TaskEnv& env, Vla& vla, SVla& svla, const StatePredictorAdapter& sp,
                         const Platform& pf, const DataflowParams& dp, Timeline* tl_in, const StepHook& hook) {
  if (!pf.gpu || !pf.hw) throw std::invalid_argument("run_episode: platform needs a GPU model and a HW timing");
  if (dp.L < 1) throw std::invalid_argument("run_episode: L must be >= 1");
  if (!(dp.period_s > 0)) throw std::invalid_argument("run_episode: control period must be positive");
  Timeline local;
  Timeline& tl = tl_in ? *tl_in : local;
  Sim sim{mode, env, vla, svla, sp, pf, dp, tl, hook, {}, {}, {}, {}, false, false, {}};
  sim.run();
  EpisodeStats st = sim.st;
  st.success = env.success();
  st.success_past_cap = st.success && dp.action_cap > 0 && st.env_steps > dp.action_cap;
  st.path_m = env.path_length();
  st.stages = env.stages();
  st.busy = tl.busy;
  st.wasted = tl.wasted;
  st.present = {true, mode == Mode::V4, mode == Mode::V5, true};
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
