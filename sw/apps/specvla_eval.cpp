// specvla_eval: SpecVLA's evaluation regenerated on the modeled GPU, the
// hardware module's timing model and the built-in robot task environment.
// With no arguments: a short evaluation on built-in defaults, printing the
// tables (the README's main job, `make demo`). See docs/sw.md "CLI".
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "specvla/sw/breakeven.hpp"
#include "specvla/sw/cli.hpp"
#include "specvla/sw/config.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/hw_perf_model.hpp"
#include "specvla/sw/policy.hpp"
#include "specvla/sw/policy_net.hpp"
#include "specvla/sw/report.hpp"
#include "specvla/sw/trace.hpp"

namespace fs = std::filesystem;
using namespace specvla::sw;

namespace {

// Policies of a suite: the sVLA readout is fitted once per (suite, T_z, T_h) on
// expert demonstrations whose seeds are disjoint from the evaluation's.
class Policies {
 public:
  explicit Policies(const EvalConfig& c) : cfg_(c) {}
  SvlaConfig svla_config(const PolicyParams& p) const {
    SvlaConfig sc;
    sc.hidden = cfg_.svla_hidden;
    sc.t_z = p.t_z;
    sc.t_h = p.t_h;
    return sc;
  }
  std::shared_ptr<SvlaWeights> weights(const std::string& suite, const PolicyParams& p) {
    const std::string key = fmt::format("{}|{}|{}", suite, p.t_z, p.t_h);
    auto it = weights_.find(key);
    if (it == weights_.end()) {
      auto demo_env = make_env(suite, env_options(cfg_, suite));
      it = weights_.emplace(key, fit_svla(*demo_env, svla_config(p), kFitEpisodes, 0, cfg_.seed + 7000001ULL)).first;
    }
    return it->second;
  }
  // The learned policy of a suite (loaded once; PolicyFileError names the file
  // and the command that regenerates it).
  std::shared_ptr<const PolicyWeights> learned(const std::string& suite) {
    if (!file_) file_ = std::make_unique<PolicyFile>(load_policy_file(policy_path()));
    const auto it = file_->suites.find(suite);
    if (it == file_->suites.end())
      throw PolicyFileError(fmt::format("policy weights '{}' have no network for suite '{}'; regenerate them with '{}'",
                                        policy_path(), suite, policy_regen_command()));
    return it->second;
  }
  std::string policy_path() const { return cfg_.policy.empty() ? default_policy_path() : cfg_.policy; }
  bool is_learned() const { return cfg_.vla_model == "learned"; }
  const PolicyFile* file() const { return file_.get(); }

  PolicySet make(TaskEnv& env, const PolicyParams& p) {
    if (is_learned()) return make_learned(env, p);
    PolicySet ps;
    ps.vla = std::make_unique<ChunkVla>(p.seed * 2654435761ULL + 17);
    auto q = std::make_unique<QuantSVla>(weights(env.suite(), p), svla_config(p));
    const QuantSVla* qp = q.get();
    // Block statistics of both quantized layers of the frame the sVLA just ran on.
    ps.svla_stats = [qp](std::vector<BlockStats>& out) {
      const SvlaFrameStats& s = qp->last_stats();
      if (s.refresh) return false;
      out.clear();
      for (int l = 0; l < 2; ++l) {
        const double n = double(s.zero[l] + s.low[l] + s.high[l]);
        if (!(n > 0)) return false;
        out.push_back({s.zero[l] / n, s.low[l] / n, s.high[l] / n});
      }
      return true;
    };
    ps.svla = std::move(q);
    return ps;
  }
  PolicySet make_learned(TaskEnv& env, const PolicyParams& p) { return learned_policy_set(learned(env.suite()), p); }
  // sigma of the verification weights from the learned policy's own actions
  // (learned_policy_sigma, seeds disjoint from the evaluation's).
  std::array<double, ACTION_DIMS> policy_sigma(TaskEnv& env) {
    return learned_policy_sigma(env, *learned(env.suite()), cfg_.L, cfg_.sigma_episodes, cfg_.seed);
  }
  // The suite's step cap: --step-cap, else derived from the paper's path length
  // (expert_noise keeps the environment's own caps, as before issue 13).
  static int cap_for(const EvalConfig& c, const std::string& suite) {
    if (c.step_cap > 0) return c.step_cap;
    return c.vla_model == "learned" ? paper_step_cap(suite) : 0;
  }
  // The environment's cap is 3x the suite's so that episodes can continue while
  // rollbacks are not counted (DataflowParams::action_cap ends them).
  static EnvOptions env_options(const EvalConfig& c, const std::string& suite = "") {
    EnvOptions o;
    o.noise = parse_noise(c.noise);
    o.perturb_count = c.perturb;
    const int cap = suite.empty() ? c.step_cap : cap_for(c, suite);
    o.step_cap = cap > 0 ? 3 * cap : 0;
    o.control_period_s = c.period_s;
    o.backend = c.env;
    o.validate();
    return o;
  }
  static constexpr int kFitEpisodes = 6;  // assumption: demonstrations for the sVLA readout

 private:
  EvalConfig cfg_;
  std::map<std::string, std::shared_ptr<SvlaWeights>> weights_;
  std::unique_ptr<PolicyFile> file_;
};

EvalSettings settings_for(const EvalConfig& cfg, const std::string& suite, const GpuModel& gpu, const HwTiming& hw,
                          Policies* pol = nullptr, const std::vector<std::pair<std::string, const HwTiming*>>& hwv = {}) {
  EvalSettings s;
  s.cap = Policies::cap_for(cfg, suite);
  s.dp.action_cap = s.cap;
  s.hw_variants = hwv;
  if (pol && pol->is_learned()) s.sigma_fn = [pol](TaskEnv& e) { return pol->policy_sigma(e); };
  s.modes.clear();
  for (const auto& m : cfg.modes) s.modes.push_back(parse_mode(m));
  s.episodes = cfg.episodes;
  s.seed = cfg.seed;
  s.dp.L = cfg.L;
  s.dp.period_s = cfg.period_s;
  s.dp.corki_tol_m = cfg.corki_tol_m;
  s.dp.corki_stream = cfg.corki_stream;
  s.gpu = &gpu;
  s.hw = &hw;
  s.workload = workload_for(cfg, suite);
  s.decoding = cfg.decoding == "parallel" ? ChunkDecoding::Parallel : ChunkDecoding::Autoregressive;
  s.rdt_steps = cfg.rdt_steps;
  s.svla_hidden = cfg.svla_hidden;
  s.svla_openvla = cfg.svla_timing == "openvla";
  s.t_s = cfg.ts;
  s.t_d = cfg.td;
  s.t_z = cfg.tz;
  s.t_h = cfg.th;
  s.sigma_floor = cfg.sigma_floor;
  s.sigma_episodes = cfg.sigma_episodes;
  return s;
}

// Episodes done / total with the elapsed time and an ETA (the mean time per
// episode so far times the episodes left), on stderr so the tables on stdout
// stay clean. On a terminal it is one line rewritten in place; otherwise (CI
// logs, pipes) one line per episode.
struct Progress {
  int total = 0, done = 0;
  bool tty = ::isatty(STDERR_FILENO) == 1;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  void operator()(const std::string& what) {
    ++done;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done < total ? el / done * (total - done) : 0.0;
    fmt::print(stderr, "{}[{:>4}/{} episodes] {:6.1f} s, ETA {:5.0f} s  {}{}", tty ? "\r\033[K" : "", done, total, el,
               eta, what, tty ? "" : "\n");
    pending = tty;
  }
  // Ends the rewritten line before anything else is printed.
  void end_line() {
    if (pending) fmt::print(stderr, "\n");
    pending = false;
  }
  bool pending = false;
};

// The directory the plots script is found in: $SPECVLA_PLOT_SCRIPT, or
// <exe>/../../scripts/plot_eval.py (build*/bin -> source tree).
fs::path plot_script() {
  if (const char* p = std::getenv("SPECVLA_PLOT_SCRIPT"); p && *p) return p;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().parent_path().parent_path() / "scripts" / "plot_eval.py";
}

// The learned policy's five layers as trace weights records 1..5 (t1 = layer 1,
// cols -> tok, t2 = layer 2, tok -> tok, then h1, h2, out), and their shapes,
// fraction bits and float64 biases for the header's `extra.policy`
// (docs/trace_format.md "Learned policy traces").
std::vector<TraceWeights> learned_trace_weights(const PolicyWeights& w) {
  std::vector<TraceWeights> out;
  for (int l = 0; l < POLICY_LAYERS; ++l) {
    const PolicyLayer& ly = w.layers[l];
    out.push_back(TraceWeights{l + 1, static_cast<int>(ly.w.rows()), static_cast<int>(ly.w.cols()), ly.frac,
                               std::vector<int16_t>(ly.w.data(), ly.w.data() + ly.w.size())});
  }
  return out;
}
nlohmann::json learned_trace_info(const PolicyWeights& w, const std::string& file) {
  nlohmann::json layers = nlohmann::json::array();
  for (int l = 0; l < POLICY_LAYERS; ++l) {
    const PolicyLayer& ly = w.layers[l];
    layers.push_back({{"record", l + 1}, {"name", policy_layer_names()[l]}, {"in", ly.w.rows()},
                      {"out", ly.w.cols()}, {"frac", ly.frac},
                      {"bias", std::vector<double>(ly.b.data(), ly.b.data() + ly.b.size())}});
  }
  return {{"file", file},
          {"layers", layers},
          {"state_dims", w.shape.state},
          {"rows", w.shape.rows},
          {"L", w.shape.L},
          {"residual_reference",
           "reconstruction: every layer's residual is X_t - Xhat_{t-1}, Xhat += dequantized codes "
           "(Xhat = X on a refresh frame); layer 1's Xhat follows from the traced frames alone"}};
}

// One v5 episode of `suite` (seed cfg.seed) written as a co-simulation trace
// (sw/include/specvla/sw/trace.hpp, docs/trace_format.md) through a temporary
// file renamed into place when complete. The episode runs the same policies as
// the evaluation (--vla-model): the learned network by default, whose five
// layers are the weights records, or the expert_noise models with their two.
void write_trace(const EvalConfig& cfg, const std::string& suite, const GpuModel& gpu, const HwTiming& hw,
                 int rows, int cols) {
  Policies pol(cfg);
  const bool learned = pol.is_learned();
  EvalSettings es = settings_for(cfg, suite, gpu, hw, &pol);
  auto env = make_env(suite, Policies::env_options(cfg, suite));
  const auto sigma = learned ? pol.policy_sigma(*env) : expert_sigma(*env, es);
  const StatePredictorAdapter sp(SpSettings{env->bounds(), sigma, cfg.ts, cfg.td});
  Platform pf = platform_for(es);
  env->reset(cfg.seed);
  const PolicyParams pp{cfg.seed, cfg.tz, cfg.th, cfg.L};
  PolicySet ps = pol.make(*env, pp);
  pf.svla_stats = ps.svla_stats;
  pf.fresh_action = ps.fresh_action;
  pf.svla_shapes = ps.svla_shapes;
  SvlaConfig sc = pol.svla_config(pp);
  if (learned) sc.hidden = pol.learned(suite)->shape.tok;  // layer 1's outputs, as svla_hidden means
  TraceHeader h = trace_header_for(*env, sc, cfg.seed);
  if (rows > 0) h.feature_rows = std::min(rows, h.feature_rows);
  if (cols > 0) h.feature_cols = std::min(cols, h.feature_cols);
  h.L = cfg.L;
  h.t_s = cfg.ts;
  h.t_d = cfg.td;
  for (int k = 0; k < ACTION_DIMS; ++k) h.l1_weights[k] = 1.0 / sigma[k];
  h.noise = cfg.noise;
  h.extra = {{"producer", "specvla_eval --trace"}, {"mode", "v5"}, {"device", cfg.device},
             {"workload", es.workload}, {"perturb", cfg.perturb}, {"vla_model", cfg.vla_model},
             {"step_cap", es.cap},
             {"features", "present on the steps where the sVLA processed a frame; the residual is taken "
                          "against the previous step that has features; refresh marks a frame without one"}};
  if (learned) {
    h.extra["policy"] = learned_trace_info(*pol.learned(suite), pol.policy_path());
    h.extra["features"] = "present on the steps where the sVLA processed a frame (layer 1's input); refresh marks "
                          "a dense frame; residuals against the reconstruction (policy.residual_reference)";
  }
  const std::string tmp = fmt::format("{}.tmp.{}", cfg.trace_file, static_cast<long>(::getpid()));
  try {
    TraceWriter w(tmp, h);
    for (const auto& tw : learned ? learned_trace_weights(*pol.learned(suite)) : trace_weights(*pol.weights(suite, pp)))
      w.add_weights(tw);
    const StepHook hook = [&](const StepEvent& e) {
      w.add_step(trace_step_of(e, h.feature_rows, h.feature_cols, learned ? env.get() : nullptr));
    };
    const auto st = run_episode(Mode::V5, *env, *ps.vla, *ps.svla, sp, pf, es.dp, nullptr, hook);
    w.close();
    if (std::rename(tmp.c_str(), cfg.trace_file.c_str()) != 0)
      throw std::runtime_error(fmt::format("cannot rename '{}' to '{}'", tmp, cfg.trace_file));
    fmt::print("\nwrote trace {} ({} {} v5 episode, {} policy, seed {}: {} robot steps, {} verified, {} rollbacks)\n",
               cfg.trace_file, suite, st.success ? "successful" : "failed", cfg.vla_model, cfg.seed, st.env_steps,
               st.verified, st.rollbacks);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

// The weights an evaluation ran with (results.json "policy"): file, payload hash, the
// command that made it and each suite's training record (scripts/eval_tables.py's
// training table).
nlohmann::json policy_json(const PolicyFile& f, const std::string& path) {
  nlohmann::json suites = nlohmann::json::object();
  for (const auto& [name, w] : f.suites) suites[name] = w->info;
  return {{"file", path}, {"payload_fnv1a64", f.hash}, {"command", f.command}, {"suites", suites}};
}

// RDT-1B's chunk time split into its image-encoder pass and the per-step DiT pass
// (steps x per-step; docs/sw.md "GPU model"), from two plans that differ by one step.
struct RdtSplit {
  double encoder_s = 0, step_s = 0, total_s = 0;
  int steps = 0;
};
RdtSplit rdt_split(const GpuModel& gpu, int steps) {
  const double t1 = gpu.plan(rdt_1b(1)).total_s, t2 = gpu.plan(rdt_1b(2)).total_s;
  return {t1 - (t2 - t1), t2 - t1, gpu.plan(rdt_1b(steps)).total_s, steps};
}

// The regime line every table starts with (issue 23 part 1).
std::string regime_tag(const EvalConfig& cfg, const GpuModel& gpu) {
  const RdtSplit r = rdt_split(gpu, cfg.rdt_steps);
  const std::string rdt = fmt::format(
      "RDT-1B (maniskill_*) = encoder {:.1f} ms + {} denoising steps (DPM-Solver++, RDT's sampler) x {:.1f} ms per "
      "DiT pass = {:.1f} ms per 64-action chunk (roofline + the host term's call part once and its pass part per "
      "pass, MODELLED: no published A100 figure)",
      1e3 * r.encoder_s, r.steps, 1e3 * r.step_s, 1e3 * r.total_s);
  if (regime_of(cfg) == "paper")
    return "[regime paper: OpenVLA decoded autoregressively as the paper runs it, 7 tokens per action, 0.240 s per "
           "action on the A100 (OpenVLA-OFT paper, one of the host term's two calibration points); " + rdt + "]\n";
  return fmt::format("[regime parallel: OFT-style parallel decoding; a VLA chunk takes about one control period "
                     "({:.0f} ms), so the robot sets the floor (L control periods per chunk) and speculation cannot "
                     "beat v2 by much (floor table after the tables); {}]\n",
                     1e3 * cfg.period_s, rdt);
}

// Per suite: the VLA chunk against the robot's time for it, the per-action floor (one
// control period: the robot cannot move faster) and how much of v2's latency any
// speculation could remove (v2 - floor). This is why the parallel regime cannot show
// the paper's gains (issue 23 part 1) and why the paper regime can.
void print_regime_floor(std::ostream& os, const EvalConfig& cfg, const std::vector<SuiteResult>& results) {
  fmt::print(os, "\nRegime {} floor (per committed action the robot's control period {:.0f} ms is the bound; v2 = "
                 "chunk + L periods, so no configuration can save more than v2 - floor):\n",
             regime_of(cfg), 1e3 * cfg.period_s);
  fmt::print(os, "{:<22} {:<11} {:>12} {:>13} {:>11} {:>9} {:>8} {:>9} {:>13}  {}\n", "suite", "workload",
             "VLA chunk ms", "robot ms (L)", "chunk/robot", "floor ms", "v2 ms", "v2/floor", "max saving %", "verdict");
  for (const auto& sr : results) {
    const double robot = cfg.L * cfg.period_s, floor = cfg.period_s;
    double v2 = 0;
    for (const auto& x : sr.summaries)
      if (x.mode == "v2") v2 = 1e-3 * x.per_action_ms;
    const double ratio = sr.vla_chunk_s / robot;
    const std::string verdict = ratio < 0.5 ? "robot-bound: speculation cannot help much"
                                : ratio < 1 ? "mostly robot-bound"
                                            : "VLA-bound: speculation can hide the chunk";
    fmt::print(os, "{:<22} {:<11} {:>12.1f} {:>13.1f} {:>11.2f} {:>9.1f} {:>8} {:>9} {:>13}  {}\n", sr.suite,
               sr.workload, 1e3 * sr.vla_chunk_s, 1e3 * robot, ratio, 1e3 * floor,
               v2 > 0 ? fmt::format("{:.1f}", 1e3 * v2) : "-", v2 > 0 ? fmt::format("{:.2f}x", v2 / floor) : "-",
               v2 > 0 ? fmt::format("{:.0f}", 100 * (v2 - floor) / v2) : "-", verdict);
  }
}

// The line every table of a --svla-ms run starts with ("" without it).
std::string whatif_tag(const EvalConfig& cfg) {
  if (!(cfg.svla_ms > 0)) return "";
  return fmt::format("[WHAT-IF --svla-ms {:g}: every v5 sVLA call timed at {:g} ms, not by the hardware model; "
                     "v3/v4 keep the GPU model's sVLA]",
                     cfg.svla_ms, cfg.svla_ms);
}

// The synthesis report beside this executable's build tree (docs/synth.md "Report
// JSON"): BUILD/synth_range.json (two real libraries bracketing 28 nm) if a
// two-library make synth wrote it, else BUILD/synth/synth_report.json (the shipped
// library: a smoke test); or $SPECVLA_SYNTH_REPORT.
std::string synth_report_path() {
  if (const char* p = std::getenv("SPECVLA_SYNTH_REPORT"); p && *p) return p;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path build = ec ? fs::path("build") : exe.parent_path().parent_path();
  if (fs::exists(build / "synth_range.json", ec)) return (build / "synth_range.json").string();
  return (build / "synth" / "synth_report.json").string();
}

// Part 4 of issue 23 (docs/sw.md "GPU model"): what each GPU call is charged.
void print_gpu_accounting(const GpuModel& gpu) {
  const auto& a = gpu.assumptions();
  const double sp = gpu.plan(state_predict_on_gpu(3)).total_s, vf = gpu.plan(verify_on_gpu()).total_s;
  fmt::print("GPU accounting: the host term is charged to VLA and sVLA forward passes only; state prediction {:.3f} ms "
             "and verification {:.3f} ms on the GPU are kernel launches ({:.0f} us each, ASSUMPTION) + the sync "
             "({:.0f} us)\n",
             1e3 * sp, 1e3 * vf, a.launch_us, a.sync_us);
  GpuAssumptions bare = a;
  bare.svla_call_s = 0;
  const auto c = svla_gpu_comparison(GpuModel(gpu.device(), bare), openvla_svla_layers(), paper_block_mix());
  fmt::print("sVLA on the GPU (v4, paper-size, the paper's mix): {:.1f} ms = host {:.1f} + compute {:.1f} + memory "
             "{:.1f} + {:.1f} launches; the same layers dense BF16 {:.1f} ms: {:.2f}x faster (bits promise {:.0f}x; "
             "paper, Challenge 3: ~2x; 4-bit codes dequantized to BF16, no 4x16-bit tensor op on the A100)\n",
             1e3 * c.svla_s, 1e3 * c.host_s, 1e3 * c.svla_compute_s, 1e3 * c.svla_memory_s, 1e3 * c.svla_launch_s,
             1e3 * c.dense_s, c.speedup(), c.bits_promise);
  const double vla1 = gpu.plan(openvla_7b(1, ChunkDecoding::Autoregressive)).total_s;
  const GpuPlan ar8 = gpu.plan(openvla_7b(8, ChunkDecoding::Autoregressive));
  fmt::print("OpenVLA 8-action chunk decoded autoregressively (paper regime): {:.1f} ms = roofline {:.1f} + host: call "
             "{:.1f} once + {} passes x {:.1f} = {:.2f}x the 1-action {:.1f} ms\n",
             1e3 * ar8.total_s, 1e3 * ar8.roofline_s, 1e3 * a.host_call_s, ar8.pass_begin.size(), 1e3 * a.host_pass_s,
             ar8.total_s / vla1, 1e3 * vla1);
  if (a.svla_call_s > 0)
    fmt::print("v3/v4 sVLA call on the GPU: {:.1f} ms = the 1-action VLA {:.1f} ms / {:.0f}, as the paper measured it "
               "(--gpu-svla paper; the per-layer model above gives {:.1f} ms = VLA / {:.1f})\n",
               1e3 * a.svla_call_s, 1e3 * vla1, PAPER_SVLA_GPU_SPEEDUP, 1e3 * c.svla_s, vla1 / c.svla_s);
  else
    fmt::print("v3/v4 sVLA call on the GPU: the per-layer model (--gpu-svla model), {:.1f} ms at the paper's mix = the "
               "1-action VLA {:.1f} ms / {:.1f} (paper: / 2)\n",
               1e3 * c.svla_s, 1e3 * vla1, vla1 / c.svla_s);
}

void check_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw ConfigError(fmt::format("--out: cannot create directory '{}'", dir));
  if (::access(dir.c_str(), W_OK) != 0) throw ConfigError(fmt::format("--out: directory '{}' is not writable", dir));
}

}  // namespace

int main(int argc, char** argv) {
  int rc = 0;
  const auto cli = parse_eval_cli(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr, rc);
  if (!cli) return rc;
  EvalConfig cfg = cli->cfg;
  const bool no_plots = cli->no_plots, list = cli->calibration_only;
  const int trace_rows = cli->trace_rows, trace_cols = cli->trace_cols;
  try {
    if (!cfg.trace_file.empty()) {
      const fs::path parent = fs::absolute(cfg.trace_file).parent_path();
      if (!fs::is_directory(parent) || ::access(parent.c_str(), W_OK) != 0)
        throw ConfigError(fmt::format("--trace: cannot write into directory '{}'", parent.string()));
    }
    if (!cfg.out_dir.empty()) check_out_dir(cfg.out_dir);

    GpuAssumptions ga;
    if (cfg.host_term) ga = with_calibrated_host(ga);
    if (cfg.gpu_svla == "paper" && cfg.svla_timing == "openvla")
      ga.svla_call_s = paper_svla_call_s(GpuModel(device_profile(cfg.device), ga));
    const GpuModel gpu(device_profile(cfg.device), ga);
    fmt::print("GPU host/framework term: {:.1f} ms per inference call + {:.1f} ms per forward pass ({}; the roofline "
               "alone is the lower bound)\n",
               1e3 * ga.host_call_s, 1e3 * ga.host_pass_s,
               cfg.host_term ? "calibrated: OpenVLA on the A100, 0.240 s for 1 action in 7 autoregressive passes and "
                               "8/108.8 s for 8 actions in 1 parallel pass (OpenVLA-OFT paper), minus their rooflines"
                             : "off, --no-host-term");
    print_gpu_accounting(gpu);
    std::unique_ptr<HwTiming> hw_ptr;
    std::vector<std::unique_ptr<HwTiming>> scen_hw;
    std::vector<std::pair<std::string, const HwTiming*>> hwv;
    if (cfg.hw_model == "perf") {
      // Named hardware scenarios for v5 (docs/sw.md "Hardware scenarios"), sized on the paper-size sVLA.
      const auto scen = hw_scenarios(openvla_svla_layers());
      std::stringstream ss(cfg.hw_scenarios);
      for (std::string k; std::getline(ss, k, ',');)
        for (const auto& sc : scen)
          if (sc.key == k) {
            PerfHwParams pp = sc.params;
            if (cfg.hw_dram_gbps != 25.6) pp.dram_gbps = cfg.hw_dram_gbps;  // explicit override only
            scen_hw.push_back(std::make_unique<PerfModelHwTiming>(pp));
            hwv.emplace_back(sc.key, scen_hw.back().get());
            fmt::print("hardware scenario {}: {}; {:.0f} multipliers; sVLA call at OpenVLA-7B size with the paper's "
                       "block mix {:.1f} ms (paper ~27 ms); busy power {:.0f} mW; source: {}\n",
                       sc.key, sc.label, double(sc.multipliers), 1e3 * sc.svla_call_s, 1e3 * pp.busy_power_w,
                       sc.source);
          }
      // A named variable, not `cond ? PerfHwParams{} : ...`: GCC 12 -O3 reports the temporary's
      // strings as maybe-uninitialized (-Werror).
      PerfHwParams first;
      if (!hwv.empty()) first = scen.front().params;
      hw_ptr = std::make_unique<PerfModelHwTiming>(first);
    } else {
      AnalyticHwParams hp;
      hp.dram_gbps = cfg.hw_dram_gbps;
      hw_ptr = std::make_unique<AnalyticHwTiming>(hp);
    }
    const HwTiming& hw = *hw_ptr;
    fmt::print("hardware timing: {}\n", hw.name());
    // --svla-ms: v5 runs once, every sVLA call at the given latency (a what-if).
    std::unique_ptr<FixedSvlaHwTiming> whatif;
    if (cfg.svla_ms > 0) {
      whatif = std::make_unique<FixedSvlaHwTiming>(hwv.empty() ? hw : *hwv.front().second, 1e-3 * cfg.svla_ms);
      hwv = {{fmt::format("whatif_{:g}ms", cfg.svla_ms), whatif.get()}};
      fmt::print("{}\nv5 timing: {}\n", whatif_tag(cfg), whatif->name());
    }
    fmt::print("environment: {}\n", cfg.env == "mujoco" ? "mujoco (MuJoCo physics, docs/sw.md \"MuJoCo backend\")"
                                                          : "kinematic");
    const auto cal = calibration(gpu.assumptions());
    print_calibration(std::cout, cal);
    if (list) return 0;
    Policies pol(cfg);
    if (pol.is_learned()) {
      for (const auto& st : cfg.full ? known_suites() : cfg.suites) pol.learned(st);  // fail early on a bad file
      fmt::print("policy: learned network from {} (made by: {})\n", pol.policy_path(), pol.file()->command);
      for (const auto& [name, w] : pol.file()->suites)
        fmt::print("  {:<22} closed-loop success at training {:.0f} % ({} episodes), step cap {}\n", name,
                   w->info.value("closed_loop_success_pct", -1.0), w->info.value("eval_episodes", 0),
                   Policies::cap_for(cfg, name));
    } else {
      fmt::print("policy: expert_noise perturbation experiment (expert plan + Gaussian error, random-feature sVLA)\n");
    }
    if (!cfg.trace_file.empty()) write_trace(cfg, cfg.suites.front(), gpu, hw, trace_rows, trace_cols);

    const std::vector<std::string> table_suites = cfg.full ? suites_of_env(cfg.env) : cfg.suites;
    std::vector<std::string> sweeps;
    if (cfg.full) sweeps = {"ts", "td", "tz", "th", "L"};
    else if (!cfg.sweep.empty() && cfg.sweep != "svla_ms") sweeps = {cfg.sweep};
    const std::vector<double> svla_xs = cfg.sweep == "svla_ms" ? svla_sweep_ms(cfg) : std::vector<double>{};
    const bool run_table = cfg.full || cfg.sweep.empty();

    const EnvFactory envs = [&](const std::string& s) { return make_env(s, Policies::env_options(cfg, s)); };
    const PolicyFactory pf = [&](TaskEnv& e, const PolicyParams& p) { return pol.make(e, p); };

    Progress prog;
    // v5 runs once per hardware scenario (evaluate_suite), so it counts that many times.
    const size_t v5_runs = std::max<size_t>(1, hwv.size());
    size_t table_runs = 0;
    for (const auto& m : cfg.modes) table_runs += m == "v5" ? v5_runs : 1;
    if (run_table) prog.total += static_cast<int>(table_suites.size() * table_runs) * cfg.episodes;
    for (const auto& sw : sweeps)
      prog.total += static_cast<int>(cfg.suites.size() * (1 + sweep_values(sw).size() * v5_runs)) * cfg.episodes;
    if (!svla_xs.empty()) prog.total += static_cast<int>(cfg.suites.size() * (3 + svla_xs.size())) * cfg.episodes;
    auto progress = [&](const std::string& w) { prog(w); };

    std::vector<SuiteResult> results;
    if (run_table) {
      for (const auto& s : table_suites) {
        EvalSettings es = settings_for(cfg, s, gpu, hw, &pol, hwv);
        es.progress = progress;
        results.push_back(evaluate_suite(s, es, envs, pf));
      }
      prog.end_line();
      const std::string tag = regime_tag(cfg, gpu) + whatif_tag(cfg);
      auto tagged = [&](auto print) {
        if (!tag.empty()) fmt::print("\n{}", tag);
        print(std::cout, results);
      };
      tagged(print_summaries);
      tagged(print_speculation_table);
      tagged(print_ablation);
      tagged(print_discrimination);
      print_regime_floor(std::cout, cfg, results);
    }
    std::vector<SvlaSweep> svla_sweeps;
    nlohmann::json svla_json = nlohmann::json::array();
    if (!svla_xs.empty()) {
      SynthDesigns syn;
      try {
        syn = read_synth_designs(synth_report_path());
      } catch (const std::runtime_error& e) {  // a malformed input file: exit 2
        throw ConfigError(e.what());
      }
      for (const auto& s : cfg.suites) {
        EvalSettings es = settings_for(cfg, s, gpu, hwv.empty() ? hw : *hwv.front().second, &pol);
        es.progress = progress;
        svla_sweeps.push_back(sweep_svla(s, regime_of(cfg), es, svla_xs, envs, pf));
        auto be = break_evens(svla_sweeps.back());
        attach_designs(be, openvla_svla_layers());
        prog.end_line();
        print_svla_sweep(std::cout, svla_sweeps.back(), be, syn);
        svla_json.push_back(svla_sweep_json(svla_sweeps.back(), be, syn));
      }
    }
    std::map<std::string, std::vector<SweepPoint>> sweep_pts;
    for (const auto& p : sweeps) {
      for (const auto& s : cfg.suites) {
        EvalSettings base = settings_for(cfg, s, gpu, hw, &pol, hwv);
        base.progress = progress;
        base.modes = {Mode::V1};
        const double v1_ms = evaluate_suite(s, base, envs, pf).summaries.at(0).per_action_ms;
        for (double v : sweep_values(p)) {
          EvalConfig c = cfg;
          if (p == "ts") c.ts = v;
          if (p == "td") c.td = v;
          if (p == "tz") c.tz = std::min(v, c.th);
          if (p == "th") c.th = std::max(v, c.tz);
          if (p == "L") c.L = static_cast<int>(v);
          EvalSettings es = settings_for(c, s, gpu, hw, &pol, hwv);
          es.progress = progress;
          es.modes = {Mode::V5};
          const auto r = evaluate_suite(s, es, envs, pf);
          SweepPoint sp{p, v, s, r.summaries.at(0), v1_ms, {}};
          sp.v5_other.assign(r.summaries.begin() + 1, r.summaries.end());
          sweep_pts[p].push_back(sp);
        }
      }
      prog.end_line();
      print_sweep(std::cout, sweep_pts[p]);
    }

    if (!cfg.out_dir.empty()) {
      const fs::path dir(cfg.out_dir);
      std::vector<SweepPoint> all_pts;
      for (const auto& [p, v] : sweep_pts) all_pts.insert(all_pts.end(), v.begin(), v.end());
      nlohmann::json rj = results_json(cfg, cal, results, all_pts);
      if (pol.file()) rj["policy"] = policy_json(*pol.file(), pol.policy_path());
      rj["config"]["svla_ms"] = cfg.svla_ms;
      rj["config"]["regime"] = regime_of(cfg);
      if (cfg.svla_ms > 0) rj["what_if"] = whatif_tag(cfg);
      if (!svla_sweeps.empty()) {
        rj["svla_sweep"] = svla_json;
        write_file_atomic((dir / "sweep_svla_ms.csv").string(), svla_sweep_csv(svla_sweeps));
      }
      write_file_atomic((dir / "results.json").string(), rj.dump(2) + "\n");
      write_file_atomic((dir / "calibration.csv").string(), calibration_csv(cal));
      if (!results.empty()) {
        write_file_atomic((dir / "summaries.csv").string(), summaries_csv(results));
        write_file_atomic((dir / "timeline.csv").string(), timeline_csv(results.front().timeline));
      }
      for (const auto& [p, v] : sweep_pts) write_file_atomic((dir / ("sweep_" + p + ".csv")).string(), sweep_csv(v));
      if (!results.empty()) write_file_atomic((dir / "verifications.csv").string(), verifications_csv(results));
      fmt::print("\nwrote results.json and CSV files to {}\n", dir.string());
      if (!no_plots) {
        const fs::path script = plot_script();
        if (script.empty() || !fs::exists(script)) {
          fmt::print(stderr, "specvla_eval: warning: plot script not found ({}); no PNG plots\n", script.string());
        } else {
          const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}'", script.string(), dir.string());
          std::cout.flush();
          std::fflush(stdout);
          if (std::system(cmd.c_str()) != 0)
            fmt::print(stderr, "specvla_eval: warning: '{}' failed; JSON/CSV outputs are complete\n", cmd);
        }
      }
    }
    return 0;
  } catch (const ConfigError& e) {
    fmt::print(stderr, "specvla_eval: error: {}\n", e.what());
    return 2;
  } catch (const PolicyFileError& e) {
    fmt::print(stderr, "specvla_eval: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "specvla_eval: error: {}\n", e.what());
    return 1;
  }
}
