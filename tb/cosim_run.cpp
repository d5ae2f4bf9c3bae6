// Live and replayed co-simulation runs (cosim_run.hpp).
#include "cosim_run.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <unistd.h>

#include <fmt/format.h>

#include "specvla/fixed.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/gpu_model.hpp"
#include "specvla/sw/metrics.hpp"
#include "specvla/sw/policy.hpp"
#include "specvla/sw/trace.hpp"

namespace specvla::cosim {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double cpu_since(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

void finite_nonneg(double v, const char* what) {
  if (!std::isfinite(v) || v < 0) throw std::invalid_argument(fmt::format("{} = {} must be finite and >= 0", what, v));
}

void fill_counts(CosimReport& r) {
  for (const StepLog& s : r.steps) {
    if (s.has_state) (s.active ? r.active : r.inactive) += 1;
    if (s.verified) {
      ++r.verified;
      (s.accept ? r.accepted : r.rejected) += 1;
    }
    r.svla_frames += s.svla;
    r.rtl_cycles += s.rtl_cycles();
    r.modeled_cycles += s.modeled_cycles();
  }
}

constexpr int kFitEpisodes = 6;  // as specvla_eval (assumption: demonstrations for the sVLA readout)
}  // namespace

void LiveOptions::validate() const {
  if (rows < 1 || cols < 32 || cols % 32 != 0 || hidden < 32 || hidden % 32 != 0)
    throw std::invalid_argument(fmt::format(
        "frame {}x{}, hidden {}: rows must be >= 1, cols and hidden positive multiples of 32", rows, cols, hidden));
  if (L < 1) throw std::invalid_argument(fmt::format("L = {} must be >= 1", L));
  finite_nonneg(t_s, "T_s");
  finite_nonneg(t_d, "T_d");
  finite_nonneg(t_z, "T_z");
  finite_nonneg(t_h, "T_h");
  if (t_z > t_h) throw std::invalid_argument(fmt::format("T_z = {} must not exceed T_h = {}", t_z, t_h));
  if (perturb < 0 || step_cap < 0) throw std::invalid_argument("perturb and step cap must be >= 0");
  if (engine.fault.step < 0) throw std::invalid_argument("fault step must be >= 0");
}

uint64_t CosimReport::digest() const {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a
  auto mix = [&](uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xFF;
      h *= 1099511628211ULL;
    }
  };
  for (const StepLog& s : steps) {
    mix(static_cast<uint64_t>(s.step));
    mix(s.has_state | (s.active << 1) | (s.verified << 2) | (s.accept << 3) | (s.terminate << 4) | (s.svla << 5) |
        (s.refresh << 6));
    mix(static_cast<uint64_t>(s.objects));
    mix(static_cast<uint64_t>(s.sp_cycles));
    mix(s.dist_raw);
    mix(static_cast<uint64_t>(s.verify_cycles));
    for (const LayerLog& l : s.layer) {
      mix(static_cast<uint64_t>(l.cycles));
      mix(static_cast<uint64_t>(l.pre_cycles) | (static_cast<uint64_t>(l.wload_cycles) << 32));
      mix(static_cast<uint64_t>(l.comp_cycles) | (static_cast<uint64_t>(l.k_parts) << 48));
      mix(static_cast<uint64_t>(l.zero) | (static_cast<uint64_t>(l.low) << 21) | (static_cast<uint64_t>(l.high) << 42));
    }
  }
  return h;
}

// ---- live ---------------------------------------------------------------------------

CosimReport run_live(const LiveOptions& o) {
  o.validate();
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  sw::EnvOptions eo;
  eo.noise = sw::parse_noise(o.noise);
  eo.perturb_count = o.perturb;
  eo.features.rows = o.rows;
  eo.features.cols = o.cols;
  eo.step_cap = o.step_cap;
  auto env = sw::make_env(o.suite, eo);

  sw::EvalSettings es;
  es.seed = o.seed;
  es.dp.L = o.L;
  es.svla_hidden = o.hidden;
  es.t_s = o.t_s, es.t_d = o.t_d, es.t_z = o.t_z, es.t_h = o.t_h;
  es.workload = o.workload;
  const auto sigma = sw::expert_sigma(*env, es);
  sw::SvlaConfig sc;
  sc.hidden = o.hidden;
  sc.t_z = o.t_z;
  sc.t_h = o.t_h;
  auto demo = sw::make_env(o.suite, eo);
  const auto weights = sw::fit_svla(*demo, sc, kFitEpisodes, 0, o.seed + 7000001ULL);
  const sw::SpSettings sps{env->bounds(), sigma, o.t_s, o.t_d};

  Setup s;
  s.sp_cfg = sw::StatePredictorAdapter(sps).config();
  const QuantStep qs = choose_quant_step(sc.quant_step);
  s.pre = PreprocConfig{encode_tz(o.t_z), encode_th(o.t_h), qs.m, qs.sh};
  s.rows = weights->rows, s.cols = weights->cols, s.hidden = weights->hidden;
  s.w = {weights->w1, weights->w2};
  s.w_frac = {weights->w1_frac, weights->w2_frac};
  Engine eng(s, o.engine);

  env->reset(o.seed);
  sw::ChunkVla vla(o.seed * 2654435761ULL + 17);  // as specvla_eval's policies
  RtlSVla svla(weights, sc, eng);
  const RtlStatePredictor spa(sps, eng);
  const sw::GpuModel gpu(sw::device_profile(o.device));
  const RtlHwTiming hw(eng, svla, *env);
  es.gpu = &gpu;
  es.hw = &hw;
  sw::Platform pf;
  pf.gpu = &gpu;
  pf.hw = &hw;
  pf.vla_chunk = sw::vla_workload(es, o.L);
  pf.vla_single = sw::vla_workload(es, 1);
  pf.hidden = o.hidden;
  pf.t_z = o.t_z;
  pf.t_h = o.t_h;

  std::unique_ptr<sw::TraceWriter> tw;
  std::string tmp;
  if (!o.trace_out.empty()) {
    sw::TraceHeader h = sw::trace_header_for(*env, sc, o.seed);
    h.L = o.L;
    h.t_s = o.t_s;
    h.t_d = o.t_d;
    for (int k = 0; k < sw::ACTION_DIMS; ++k) h.l1_weights[k] = 1.0 / sigma[k];
    h.noise = o.noise;
    h.extra = {{"producer", "specvla_cosim"}, {"mode", "v5"}, {"device", o.device}, {"workload", o.workload},
               {"perturb", o.perturb}, {"sigma", sigma},
               {"features", "present on the steps where the sVLA processed a frame (full frame)"}};
    tmp = fmt::format("{}.tmp.{}", o.trace_out, static_cast<long>(::getpid()));
    tw = std::make_unique<sw::TraceWriter>(tmp, h);
    for (const auto& w : sw::trace_weights(*weights)) tw->add_weights(w);
  }
  const sw::StepHook hook = [&](const sw::StepEvent& e) {
    if (!tw) return;
    tw->add_step(sw::trace_step_of(e));
  };
  sw::Timeline tl;
  sw::EpisodeStats st;
  try {
    st = sw::run_episode(sw::Mode::V5, *env, vla, svla, spa, pf, es.dp, &tl, hook);
    if (tw) {
      tw->close();
      tw.reset();
      if (std::rename(tmp.c_str(), o.trace_out.c_str()) != 0)
        throw std::runtime_error(fmt::format("cannot rename '{}' to '{}'", tmp, o.trace_out));
    }
  } catch (...) {
    if (tw) {
      tw.reset();
      std::remove(tmp.c_str());
    }
    throw;
  }
  CosimReport r;
  r.source = fmt::format("live {} seed {} (v5, {}x{} frames, hidden {})", o.suite, o.seed, s.rows, s.cols, s.hidden);
  r.steps = eng.log();
  r.robot_steps = st.env_steps;
  r.success = st.success;
  r.wall_episode_s = st.wall_s;
  r.hwm_busy_s = st.busy[sw::HWM];
  r.rtl_cycles_simulated = eng.simulated_cycles();
  r.dram = eng.dram();
  fill_counts(r);
  r.host_seconds = since(t0);
  r.cpu_seconds = cpu_since(c0);
  return r;
}

// ---- replay --------------------------------------------------------------------------

CosimReport run_replay(const std::string& path, const EngineOptions& eo) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  const sw::Trace t = sw::read_trace(path);
  const sw::TraceHeader& h = t.header;
  auto bad = [&](const std::string& what) {
    return std::invalid_argument(fmt::format("{}: trace cannot be co-simulated: {}", path, what));
  };
  Setup s;
  sw::SpSettings sps;
  sps.bounds = h.bounds;
  sps.t_s = h.t_s;
  sps.t_d = h.t_d;
  const bool has_sigma = h.extra.contains("sigma");
  if (has_sigma && !(h.extra["sigma"].is_array() && h.extra["sigma"].size() == sw::ACTION_DIMS))
    throw bad("header extra.sigma is not an array of 7 numbers");
  for (int k = 0; k < sw::ACTION_DIMS; ++k) {
    const double w = h.l1_weights[k];
    if (!std::isfinite(w) || w <= 0) throw bad(fmt::format("l1_weights[{}] = {} is not positive", k, w));
    if (has_sigma) {
      if (!h.extra["sigma"][k].is_number()) throw bad(fmt::format("extra.sigma[{}] is not a number", k));
      sps.sigma[k] = h.extra["sigma"][k].get<double>();
      if (!(std::abs(1.0 / sps.sigma[k] - w) <= 1e-12 * w))
        throw bad(fmt::format("extra.sigma[{}] = {} does not match l1_weights[{}] = {}", k, sps.sigma[k], k, w));
    } else {
      sps.sigma[k] = 1.0 / w;
    }
  }
  try {
    s.sp_cfg = sw::StatePredictorAdapter(sps).config();
  } catch (const std::invalid_argument& e) {
    throw bad(fmt::format("state predictor configuration: {}", e.what()));
  }
  s.pre = h.preproc;
  s.rows = h.feature_rows, s.cols = h.feature_cols, s.hidden = h.svla_hidden;
  const sw::TraceWeights* w[2] = {nullptr, nullptr};
  for (const auto& tw : t.weights) {
    if (tw.layer < 1 || tw.layer > 2 || w[tw.layer - 1]) throw bad(fmt::format("unexpected weights record for layer {}", tw.layer));
    w[tw.layer - 1] = &tw;
  }
  if (!w[0] || !w[1]) throw bad("the trace needs the weights of layers 1 and 2");
  // A trace may keep only the leading columns of each frame: layer 1 then uses
  // the leading rows of its weights (the hardware work on the kept columns).
  if (w[0]->rows < s.cols || w[0]->cols != s.hidden || w[1]->rows != s.hidden || w[1]->cols != s.hidden)
    throw bad(fmt::format("weights {}x{} and {}x{} do not fit frames of {} columns and hidden width {}", w[0]->rows,
                          w[0]->cols, w[1]->rows, w[1]->cols, s.cols, s.hidden));
  for (int l = 0; l < 2; ++l) {
    const int rows = l == 0 ? s.cols : s.hidden;
    s.w[l] = pe::WeightMat(rows, w[l]->cols);
    std::memcpy(s.w[l].data(), w[l]->data.data(), sizeof(int16_t) * static_cast<size_t>(rows) * w[l]->cols);
    s.w_frac[l] = w[l]->frac;
  }
  try {
    s.check();
  } catch (const std::invalid_argument& e) {
    throw bad(e.what());
  }
  Engine eng(s, eo);
  HostLayers host(s);
  for (size_t i = 0; i < t.steps.size(); ++i) {
    const sw::TraceStep& ts = t.steps[i];
    eng.begin_step(ts.step);
    auto disagree = [&](const std::string& what, const std::string& rec, const std::string& rtl) {
      return Mismatch(ts.step, "trace decision", 0, what, rec + " (recorded in the trace)", rtl + " (RTL, equal to the golden model)",
                      "(none: the RTL agreed with the golden model; the trace's recorded decision differs)");
    };
    if (ts.state != sw::EnvState::Unknown) {
      const sp::EnvResult r = eng.state(ts.observed);
      const bool want = ts.state == sw::EnvState::Active;
      if (r.active != want)
        throw disagree("environmental state", want ? "active" : "inactive", r.active ? "active" : "inactive");
    }
    if (!ts.features.empty()) {
      FeatMat x(s.rows, s.cols);
      std::memcpy(x.data(), ts.features.data(), sizeof(int16_t) * static_cast<size_t>(s.rows) * s.cols);
      try {
        eng.svla_frame(ts.step, x, ts.refresh, host);
      } catch (const std::invalid_argument& e) {
        throw bad(fmt::format("step record {}: {}", i, e.what()));
      }
    }
    if (ts.verify != sw::Verify::None) {
      if (!ts.predicted || !ts.expected)
        throw bad(fmt::format("step record {} (step {}) is verified but lacks the predicted or expected action", i, ts.step));
      const sp::VerifyResult r = eng.verify(*ts.predicted, *ts.expected);
      const bool want = ts.verify == sw::Verify::Accept;
      if (r.accept != want) throw disagree("verification", want ? "accept" : "reject", r.accept ? "accept" : "reject");
      if (ts.l1 && *ts.l1 != r.dist)
        throw disagree("weighted L1 distance", fmt::format("{:.17g}", *ts.l1), fmt::format("{:.17g}", r.dist));
    }
  }
  CosimReport r;
  r.source = fmt::format("replay {} ({} seed {}, {}x{} frames, hidden {})", path, h.suite, h.episode_seed, s.rows,
                         s.cols, s.hidden);
  r.steps = eng.log();
  r.robot_steps = static_cast<int>(t.steps.size());
  r.rtl_cycles_simulated = eng.simulated_cycles();
  r.dram = eng.dram();
  fill_counts(r);
  r.host_seconds = since(t0);
  r.cpu_seconds = cpu_since(c0);
  return r;
}

// ---- output ---------------------------------------------------------------------------

void print_report(std::FILE* f, const CosimReport& r, int max_rows) {
  fmt::print(f, "co-simulation: {}\n", r.source);
  fmt::print(f, "  RTL: rtl/specvla_top.v (2 lanes x 4 PEs, Vtop_l2p4), Verilator; programmed through its registers; "
             "memory port served by the {} DRAM model ({:.1f} B/cycle{}, latency {} cycles)\n",
             r.dram.preset, r.dram.timing.bytes_per_cycle,
             r.dram.clipped ? fmt::format(": the preset's {:.1f} clipped to the port's one word per cycle", r.dram.preset_bytes_per_cycle) : "",
             r.dram.timing.latency);
  if (r.wall_episode_s > 0)
    fmt::print(f, "  episode: {}, {} robot steps\n", r.success ? "success" : "failure", r.robot_steps);
  else
    fmt::print(f, "  trace: {} step records\n", r.robot_steps);
  fmt::print(f, "  decisions by the RTL: {} states ({} active, {} inactive), {} verifications ({} accepted, {} rejected), "
             "{} sVLA frames (2 layers each)\n",
             r.active + r.inactive, r.active, r.inactive, r.verified, r.accepted, r.rejected, r.svla_frames);
  fmt::print(f, "  checks: every decision, Y_t, block/beat counter and layer cycle count equal to the golden model "
             "and the performance model (0 mismatches)\n");
  fmt::print(f, "  hardware cycles per step, RTL vs modeled (layers: performance model; state predictor: analytic stand-in):\n");
  fmt::print(f, "  {:>6} {:>8} {:>11} {:>11} {:>23} {:>23} {:>15}\n", "step", "state", "sp rtl/mod", "vfy rtl/mod",
             "L1 pre+wl+comp / mod", "L2 pre+wl+comp / mod", "total rtl/mod");
  int shown = 0;
  for (const StepLog& s : r.steps) {
    if (shown++ >= max_rows) {
      fmt::print(f, "  ... ({} more steps; --csv writes all)\n", r.steps.size() - static_cast<size_t>(max_rows));
      break;
    }
    const std::string state = s.has_state ? fmt::format("{}({})", s.active ? "act" : "inact", s.objects) : "-";
    const std::string spc = s.has_state ? fmt::format("{}/{:.0f}", s.sp_cycles, s.sp_modeled) : "-";
    const std::string vc = s.verified ? fmt::format("{}/{:.0f} {}", s.verify_cycles, s.verify_modeled, s.accept ? "A" : "R") : "-";
    auto lay = [&](const LayerLog& l) {
      return l.ran ? fmt::format("{}+{}+{}/{:.0f}", l.pre_cycles, l.wload_cycles, l.comp_cycles, l.modeled_cycles)
                   : std::string("-");
    };
    fmt::print(f, "  {:>6} {:>8} {:>11} {:>11} {:>23} {:>23} {:>15}\n", s.step, state, spc, vc,
               lay(s.layer[0]) + (s.refresh ? "*" : ""), lay(s.layer[1]), fmt::format("{}/{:.0f}", s.rtl_cycles(), s.modeled_cycles()));
  }
  fmt::print(f, "  (* refresh frame: the RTL computes it with CTRL.REFRESH (X_t-1 = 0, Y_t-1 = 0); the host sVLA "
             "computes it densely)\n");
  fmt::print(f, "  totals: RTL {} cycles, modeled {:.0f} cycles (RTL / modeled = {:.3f})\n", r.rtl_cycles,
             r.modeled_cycles, r.modeled_cycles > 0 ? r.rtl_cycles / r.modeled_cycles : 0.0);
  if (r.wall_episode_s > 0)
    fmt::print(f, "  dataflow with RTL timing: episode {:.3f} s, hardware module busy {:.3f} ms\n", r.wall_episode_s,
               r.hwm_busy_s * 1e3);
  // Process CPU time (the machine may be shared): the rates below; wall time beside it.
  const double sps = r.cpu_seconds > 0 ? r.robot_steps / r.cpu_seconds : 0;
  const double cps = r.cpu_seconds > 0 ? r.rtl_cycles_simulated / r.cpu_seconds : 0;
  fmt::print(f, "  speed: {} steps in {:.2f} CPU-s ({:.2f} s wall) = {:.1f} episode steps per CPU-second; {} RTL clock "
             "cycles simulated = {:.3g} cycles per CPU-second\n",
             r.robot_steps, r.cpu_seconds, r.host_seconds, sps, r.rtl_cycles_simulated, cps);
  fmt::print(f, "  digest of decisions and RTL cycles: {:016x}\n", r.digest());
}

void write_csv(const std::string& path, const CosimReport& r) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(fmt::format("cannot write '{}'", path));
  fmt::print(f, "step,has_state,active,objects,sp_rtl_cycles,sp_modeled_cycles,verified,accept,terminate,dist_raw,"
             "verify_rtl_cycles,verify_modeled_cycles,svla,refresh,l1_cycles,l1_pre_cycles,l1_wload_cycles,l1_comp_cycles,"
             "l1_modeled_cycles,l1_k_parts,l1_dram_bytes,l1_zero,l1_low,l1_high,l2_cycles,l2_pre_cycles,l2_wload_cycles,"
             "l2_comp_cycles,l2_modeled_cycles,l2_k_parts,l2_dram_bytes,l2_zero,l2_low,l2_high,rtl_cycles,"
             "modeled_cycles\n");
  for (const StepLog& s : r.steps) {
    fmt::print(f, "{},{},{},{},{},{},{},{},{},{},{},{},{},{}", s.step, int(s.has_state), int(s.active), s.objects,
               s.sp_cycles, s.sp_modeled, int(s.verified), int(s.accept), int(s.terminate), s.dist_raw,
               s.verify_cycles, s.verify_modeled, int(s.svla), int(s.refresh));
    for (const LayerLog& l : s.layer)
      fmt::print(f, ",{},{},{},{},{},{},{},{},{},{}", l.cycles, l.pre_cycles, l.wload_cycles, l.comp_cycles,
                 l.modeled_cycles, l.k_parts, l.dram_bytes, l.zero, l.low, l.high);
    fmt::print(f, ",{},{}\n", s.rtl_cycles(), s.modeled_cycles());
  }
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(fmt::format("cannot write '{}'", path));
}

}  // namespace specvla::cosim
