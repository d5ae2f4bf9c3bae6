// Terminal tables, JSON / CSV outputs and the paper's reference figures.
#include "specvla/sw/report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace specvla::sw {

using nlohmann::json;

namespace {
const std::vector<std::string>& paper_suites() {
  static const std::vector<std::string> s{"libero_spatial",     "libero_object",      "libero_goal",
                                          "libero_10",          "maniskill_pickcube", "maniskill_pushcube",
                                          "maniskill_plugcharger"};
  return s;
}
int paper_index(const std::string& suite) {
  const auto& s = paper_suites();
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] == suite) return static_cast<int>(i);
  return -1;
}
const Summary* find(const SuiteResult& r, const std::string& mode) {
  for (const auto& s : r.summaries)
    if (s.mode == mode) return &s;
  return nullptr;
}
std::string ref(const json& row, int i, const char* f = "{:.2f}") {
  if (i < 0 || !row.is_array() || row[i].is_null()) return "-";
  return fmt::format(fmt::runtime(f), row[i].get<double>());
}
}  // namespace

std::vector<double> sweep_values(const std::string& p) {
  if (p == "ts") return {3, 4, 5, 6, 7, 8};
  if (p == "td") return {0.05, 0.1, 0.15, 0.2, 0.3, 0.4};
  if (p == "tz") return {0.05, 0.1, 0.15, 0.2, 0.25, 0.3};
  if (p == "th") return {0.5, 1, 1.5, 2, 3, 4};
  if (p == "L") return {4, 6, 8, 10, 12, 14};
  // sigma floor on dimensions 0-5 (fraction of the range) instead of the resolution
  // floor: 0 = none, 1/256 = OpenVLA's action bin, up to the expert_noise floor 0.05.
  if (p == "sfloor") return {0, 1.0 / 256, 0.005, 0.01, 0.02, 0.05};
  throw std::invalid_argument("unknown sweep '" + p + "' (known: ts, td, tz, th, L, sfloor)");
}

json paper_reference() {
  json p;
  p["source"] = "SpecVLA paper (/work/shared/paper/specvla.tex), Evaluation; references, not targets";
  p["suites"] = paper_suites();
  p["speculation_table"] = {
      {"active_pct", {24.59, 24.12, 22.57, 27.76, 26.19, 26.64, 28.48}},
      {"rollback_all_pct", {8.43, 7.33, 8.21, 9.45, 8.78, 9.44, 15.23}},
      {"rollback_complex_pct", {12.57, 12.27, 13.17, 14.16, 11.82, 12.58, 16.41}},
      {"eff_len_specvla", {7.58, 7.47, 7.52, 7.13, 7.14, 7.08, 6.12}},
      {"eff_len_dadu_corki_adap", {4.16, 4.03, 4.17, 3.98, 3.87, 3.91, 3.27}},
      {"path_nonspeculative", {148, 174, 226, 492, 508, 374, 990}},
      {"path_specvla", {153, 173, 230, 507, 524, 361, 1020}}};
  p["ablation"] = {{"v3_vs_v2_success_pts", 7.0},
                   {"v4_vs_v3_latency_pct", -79.8},
                   {"v5_vs_v4_latency_pct", -20.6},
                   {"specvla_per_action_ms", 61.0},
                   {"specvla_speedup_vs_gpu", 2.9},
                   {"specvla_speedup_vs_dadu_corki", 1.9}};
  // Fig. "proportion of zero / low / high blocks in the sVLA model", averages.
  p["block_mix_pct"] = {{"zero", 35.8}, {"low", 59.3}, {"high", 4.9}};
  p["chosen"] = {{"ts", 5.0}, {"td", 0.2}, {"tz", 0.2}, {"th", 2.0}, {"L", 8}};
  return p;
}

void print_calibration(std::ostream& os, const std::vector<CalibrationPoint>& c) {
  fmt::print(os, "\nGPU model calibration (roofline = lower bound; host = labelled framework term, once per call + once "
                 "per forward pass, calibrated on the two A100 OpenVLA points, which it reproduces by construction)\n");
  fmt::print(os, "{:<16} {:<11} {:<36} {:>10} {:>9} {:>10} {:>10}  {}\n", "device", "workload", "setting",
             "roofline", "host", "model [s]", "published", "source");
  for (const auto& p : c)
    fmt::print(os, "{:<16} {:<11} {:<36} {:>10.3f} {:>9.3f} {:>10.3f} {:>10}  {}\n", p.device, p.workload, p.setting,
               p.roofline_s, p.host_s, p.predicted_s, p.published_s > 0 ? fmt::format("{:.3f}", p.published_s) : "-",
               p.source);
}

void print_summaries(std::ostream& os, const std::vector<SuiteResult>& r) {
  fmt::print(os, "\nPer configuration (modeled time; success and motion from the simulated episodes; succ% counts "
                 "reverse motions against the step cap, [95 % Wilson interval], 'no-rb' counts only committed actions)\n");
  fmt::print(os, "{:<22} {:<16} {:>3} {:>5} {:>7} {:>13} {:>6} {:>9} {:>7} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>8} {:>16} {:>7} {:>7}\n",
             "suite", "mode", "ep", "cap", "succ%", "[95% CI]", "no-rb", "ms/act", "speedup", "effL", "rollb%", "reject%", "active%", "path_m",
             "steps", "J/act", "GPU1 busy/wasted", "GPU2 %", "HW %");
  for (const auto& sr : r)
    for (const auto& s : sr.summaries)
      fmt::print(os,
                 "{:<22} {:<16} {:>3} {:>5.0f} {:>7.1f} {:>13} {:>6.1f} {:>9.1f} {:>7} {:>6.2f} {:>7.2f} {:>7.2f} {:>7.2f} {:>7.3f} {:>6.0f} "
                 "{:>8.2f} {:>8.1f}/{:<7.1f} {:>7} {:>7}\n",
                 s.suite, s.mode, s.episodes, s.cap, s.success_rate,
                 fmt::format("[{:.0f},{:.0f}]", s.success_ci_lo, s.success_ci_hi), s.success_uncounted_pct,
                 s.per_action_ms, find(sr, "v1") ? fmt::format("{:.2f}", s.speedup_vs_v1) : "n/a", s.eff_action_len,
                 s.rollback_pct, s.reject_pct, s.active_pct, s.path_m, s.steps, s.energy_per_action_j,
                 s.busy_pct[GPU1], s.wasted_pct[GPU1],
                 s.present[GPU2] ? fmt::format("{:.1f}", s.busy_pct[GPU2]) : "-",
                 s.present[HWM] ? fmt::format("{:.3f}", s.busy_pct[HWM]) : "-");
}

void print_speculation_table(std::ostream& os, const std::vector<SuiteResult>& r) {
  const json p = paper_reference()["speculation_table"];
  fmt::print(os, "\nSpeculation metrics (ours = v5, corki = Dadu-Corki-ADAP, v1 = non-speculative; paper in [brackets])\n");
  fmt::print(os, "{:<22} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15}\n", "suite", "active %", "rollback all %",
             "rollback cplx %", "effL SpecVLA", "effL corki", "steps v1", "steps v5");
  for (const auto& sr : r) {
    const Summary* v5 = find(sr, "v5");
    const Summary* v1 = find(sr, "v1");
    const Summary* ck = find(sr, "corki");
    const int i = paper_index(sr.suite);
    auto cell = [&](const Summary* s, double Summary::*f, const char* key, const char* fm = "{:.2f}") {
      return fmt::format("{:>6} [{:>6}]", s ? fmt::format(fmt::runtime(fm), s->*f) : "-", ref(p[key], i, fm));
    };
    fmt::print(os, "{:<22} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15}\n", sr.suite,
               cell(v5, &Summary::active_pct, "active_pct"), cell(v5, &Summary::rollback_pct, "rollback_all_pct"),
               cell(v5, &Summary::rollback_complex_pct, "rollback_complex_pct"),
               cell(v5, &Summary::eff_action_len, "eff_len_specvla"),
               cell(ck, &Summary::eff_action_len, "eff_len_dadu_corki_adap"),
               cell(v1, &Summary::steps, "path_nonspeculative", "{:.0f}"), cell(v5, &Summary::steps, "path_specvla", "{:.0f}"));
  }
  fmt::print(os, "(the paper's 'path length' is read as robot steps per episode; our gripper path in metres is in the table above)\n");
}

void print_ablation(std::ostream& os, const std::vector<SuiteResult>& r) {
  const json a = paper_reference()["ablation"];
  fmt::print(os, "\nAblation (per-action latency change; paper's claim in [brackets])\n");
  fmt::print(os, "{:<22} {:>14} {:>18} {:>18} {:>18} {:>14} {:>14}\n", "suite", "v2 vs v1", "v3 vs v2 succ pts",
             "v4 vs v3", "v5 vs v4", "v5 speedup", "v5 vs corki");
  for (const auto& sr : r) {
    auto chg = [&](const char* a_, const char* b_) {
      const Summary *x = find(sr, a_), *y = find(sr, b_);
      if (!x || !y || !(x->per_action_ms > 0)) return std::string("-");
      return success_overlaps(*x, *y) ? fmt::format("{:+.1f}%", latency_change_pct(*x, *y)) : std::string("disjoint");
    };
    const Summary *v2 = find(sr, "v2"), *v3 = find(sr, "v3"), *v5 = find(sr, "v5"), *ck = find(sr, "corki");
    const std::string succ = v2 && v3 ? fmt::format("{:+.1f}", v3->success_rate - v2->success_rate) : "-";
    std::string vs_ck = "-";
    if (v5 && ck && v5->per_action_ms > 0)
      vs_ck = success_overlaps(*v5, *ck) ? fmt::format("{:.2f}x", ck->per_action_ms / v5->per_action_ms) : "disjoint";
    // speedup_vs_v1 is 0 when v1 did not run (add_speedups): say so instead of "0.00x".
    const std::string sp = !v5 ? "-" : find(sr, "v1") ? fmt::format("{:.2f}x", v5->speedup_vs_v1) : "n/a (v1 not run)";
    fmt::print(os, "{:<22} {:>14} {:>9} [{:>+5.1f}] {:>9} [{:>+5.1f}] {:>9} [{:>+5.1f}] {:>8} [{:.1f}] {:>7} [{:.1f}]\n", sr.suite,
               chg("v1", "v2"), succ, a["v3_vs_v2_success_pts"].get<double>(), chg("v3", "v4"),
               a["v4_vs_v3_latency_pct"].get<double>(), chg("v4", "v5"), a["v5_vs_v4_latency_pct"].get<double>(),
               sp, a["specvla_speedup_vs_gpu"].get<double>(), vs_ck,
               a["specvla_speedup_vs_dadu_corki"].get<double>());
  }
  for (const auto& sr : r)
    for (const auto& x : sr.summaries)
      if (x.mode.rfind("v5@", 0) == 0) {
        const Summary *v4 = find(sr, "v4"), *v1 = find(sr, "v1");
        fmt::print(os, "{:<22} {} (HW scenario {}): {:.1f} ms/action, vs v4 {}, speedup over v1 {}\n", sr.suite, x.mode,
                   x.hw_scenario, x.per_action_ms,
                   v4 && v4->per_action_ms > 0
                       ? (success_overlaps(*v4, x) ? fmt::format("{:+.1f}%", latency_change_pct(*v4, x)) : "disjoint")
                       : "-",
                   v1 && x.per_action_ms > 0 ? fmt::format("{:.2f}x", v1->per_action_ms / x.per_action_ms)
                                             : std::string("n/a (v1 not run)"));
      }
  fmt::print(os, "(paper: SpecVLA generates an action every ~{:.0f} ms; 'disjoint': the two success intervals do not "
                 "overlap, so their latencies are not compared)\n", a["specvla_per_action_ms"].get<double>());
  fmt::print(os,
             "(v4/v5 execute an action while verifying it, so each reject costs a reverse motion of one control "
             "period;\n v3 rejects before moving. v5 vs v4 only differs by where the sVLA runs: see the GPU2 / HW "
             "busy columns.)\n");
}

void print_discrimination(std::ostream& os, const std::vector<SuiteResult>& r) {
  fmt::print(os, "\nVerifier discrimination (truly bad = rejected by the verifier against the float VLA on the current "
                 "frame; target: reject rate of bad >= 3x that of good)\n");
  fmt::print(os, "{:<22} {:<5} {:>9} {:>9} {:>9} {:>9} {:>8} {:>11} {:>11}\n", "suite", "mode", "verified", "bad",
             "rej bad%", "rej good%", "ratio", "staleness", "quant err");
  for (const auto& sr : r)
    for (const auto& s : sr.summaries) {
      if (s.verify_bad + s.verify_good == 0) continue;
      const std::string ratio = s.reject_good_pct > 0 ? fmt::format("{:.1f}x", s.reject_bad_pct / s.reject_good_pct)
                                : s.reject_bad_pct > 0 ? "inf" : "-";
      fmt::print(os, "{:<22} {:<5} {:>9} {:>9} {:>9.1f} {:>9.1f} {:>8} {:>11.3f} {:>11.3f}\n", s.suite, s.mode,
                 s.verify_bad + s.verify_good, s.verify_bad, s.reject_bad_pct, s.reject_good_pct, ratio,
                 s.mean_staleness, s.mean_quant_error);
    }
  fmt::print(os, "(staleness: weighted L1 between the stale predicted action and the float VLA's action on the current "
                 "frame; quant err: float VLA vs quantized sVLA on the same frame; both in T_s units, T_s = 5)\n");
}

std::string verifications_csv(const std::vector<SuiteResult>& r) {
  std::string s = "suite,mode,episode,step,chunk_index,staleness,quant_error,dist,accept,bad\n";
  for (const auto& sr : r)
    for (const auto& v : sr.verifications)
      s += fmt::format("{},{},{},{},{},{:.5f},{:.5f},{:.5f},{},{}\n", sr.suite, v.mode, v.episode, v.r.step,
                       v.r.chunk_index, v.r.staleness, v.r.quant_error, v.r.dist, v.r.accept ? 1 : 0, v.r.bad ? 1 : 0);
  return s;
}

void print_sweep(std::ostream& os, const std::vector<SweepPoint>& pts) {
  if (pts.empty()) return;
  const json chosen = paper_reference()["chosen"];
  const std::string& par = pts[0].param;
  fmt::print(os, "\nSweep of {} (v5; speedup = v1 latency / v5 latency on the same episodes; {})\n", par,
             chosen.contains(par) ? fmt::format("paper chose {} = {}", par, chosen[par].dump())
                                  : std::string("not a paper parameter"));
  fmt::print(os, "{:<22} {:>8} {:>8} {:>13} {:>9} {:>11} {:>8} {:>7} {:>8} {:>8} {:>7}\n", "suite", "value", "succ%",
             "[95% CI]", "ms/act", "ms/act dse", "speedup", "effL", "rollb%", "active%", "zero%");
  for (const auto& p : pts)
    fmt::print(os, "{:<22} {:>8.3g} {:>8.1f} {:>13} {:>9.1f} {:>11} {:>8.2f} {:>7.2f} {:>8.2f} {:>8.2f} {:>7.1f}\n", p.suite,
               p.value, p.v5.success_rate, fmt::format("[{:.0f},{:.0f}]", p.v5.success_ci_lo, p.v5.success_ci_hi),
               p.v5.per_action_ms,
               p.v5_other.empty() ? std::string("-") : fmt::format("{:.1f}", p.v5_other.front().per_action_ms), p.v5.per_action_ms > 0 ? p.v1_ms / p.v5.per_action_ms : 0.0,
               p.v5.eff_action_len, p.v5.rollback_pct, p.v5.active_pct, 100 * p.v5.block_zero);
}

json to_json(const Summary& s) {
  json j{{"suite", s.suite},
         {"mode", s.mode},
         {"episodes", s.episodes},
         {"success_rate_pct", s.success_rate},
         {"per_action_ms", s.per_action_ms},
         {"speedup_vs_v1", s.speedup_vs_v1},
         {"eff_action_len", s.eff_action_len},
         {"rollback_pct", s.rollback_pct},
         {"rollback_complex_pct", s.rollback_complex_pct},
         {"reject_pct", s.reject_pct},
         {"active_pct", s.active_pct},
         {"inactive_pct", s.active_pct > 0 || s.actions > 0 ? 100.0 - s.active_pct : 0.0},
         {"path_m", s.path_m},
         {"steps", s.steps},
         {"actions", s.actions},
         {"vla_calls", s.vla_calls},
         {"streamed", s.streamed},
         {"energy_per_action_j", s.energy_per_action_j},
         {"blocks", {{"zero", s.block_zero}, {"low", s.block_low}, {"high", s.block_high}}},
         {"success_ci95_pct", {s.success_ci_lo, s.success_ci_hi}},
         {"success_uncounted_pct", s.success_uncounted_pct},
         {"success_uncounted_ci95_pct", {s.success_uncounted_ci_lo, s.success_uncounted_ci_hi}},
         {"step_cap", s.cap},
         {"hw_scenario", s.hw_scenario},
         {"verification", {{"bad", s.verify_bad}, {"good", s.verify_good}, {"reject_bad_pct", s.reject_bad_pct},
                           {"reject_good_pct", s.reject_good_pct}, {"mean_staleness", s.mean_staleness},
                           {"mean_quant_error", s.mean_quant_error}}}};
  json res = json::object();
  for (int r = 0; r < NUM_RESOURCES; ++r)
    if (s.present[r])
      res[resource_name(r)] = {{"busy_pct", s.busy_pct[r]}, {"wasted_pct", s.wasted_pct[r]}, {"idle_pct", s.idle_pct[r]}};
  j["resources"] = res;
  return j;
}

json results_json(const EvalConfig& cfg, const std::vector<CalibrationPoint>& cal, const std::vector<SuiteResult>& r,
                  const std::vector<SweepPoint>& sweeps) {
  json j;
  j["format"] = "specvla_eval results";
  j["version"] = 1;
  j["config"] = {{"suites", cfg.suites}, {"device", cfg.device}, {"workload", cfg.workload}, {"modes", cfg.modes},
                 {"episodes", cfg.episodes}, {"seed", cfg.seed}, {"L", cfg.L}, {"ts", cfg.ts}, {"td", cfg.td},
                 {"tz", cfg.tz}, {"th", cfg.th}, {"period_s", cfg.period_s}, {"decoding", cfg.decoding},
                 {"rdt_steps", cfg.rdt_steps}, {"svla_hidden", cfg.svla_hidden}, {"svla_timing", cfg.svla_timing}, {"hw_dram_gbps", cfg.hw_dram_gbps}, {"hw_model", cfg.hw_model},
                 {"sigma_floor", cfg.sigma_floor}, {"sigma_episodes", cfg.sigma_episodes},
                 {"corki_tol_m", cfg.corki_tol_m}, {"corki_stream", cfg.corki_stream}, {"noise", cfg.noise}, {"perturb", cfg.perturb},
                 {"step_cap", cfg.step_cap}, {"env", cfg.env}, {"vla_model", cfg.vla_model}, {"policy", cfg.policy},
                 {"host_term", cfg.host_term}, {"hw_scenarios", cfg.hw_scenarios}};
  json c = json::array();
  for (const auto& p : cal)
    c.push_back({{"device", p.device}, {"workload", p.workload}, {"setting", p.setting}, {"predicted_s", p.predicted_s},
                 {"published_s", p.published_s > 0 ? json(p.published_s) : json()}, {"source", p.source},
                 {"roofline_s", p.roofline_s}, {"host_s", p.host_s}});
  j["calibration"] = c;
  json suites = json::array();
  for (const auto& sr : r) {
    json s{{"suite", sr.suite}, {"workload", sr.workload}, {"sigma", sr.sigma}, {"sigma_measured", sr.sigma_measured},
           {"sigma_floor", {{"value", sr.sigma_floor.value}, {"source", sr.sigma_floor.source}}},
           {"vla_chunk_s", sr.vla_chunk_s},
           {"vla_single_s", sr.vla_single_s}, {"vla_chunk_roofline_s", sr.vla_chunk_roofline_s},
           {"vla_single_roofline_s", sr.vla_single_roofline_s}, {"step_cap", sr.cap}};
    json sums = json::array();
    for (const auto& x : sr.summaries) sums.push_back(to_json(x));
    s["summaries"] = sums;
    suites.push_back(s);
  }
  j["suites"] = suites;
  // One entry per (sweep value, suite, hardware scenario): v5's decisions are the same
  // under every scenario, its timing is not.
  json sw = json::object();
  for (const auto& p : sweeps)
    for (const Summary* x : sweep_summaries(p)) {
      json e = to_json(*x);
      e["value"] = p.value;
      e["v1_per_action_ms"] = p.v1_ms;
      e["speedup_vs_v1"] = x->per_action_ms > 0 ? p.v1_ms / x->per_action_ms : 0.0;
      sw[p.param].push_back(e);
    }
  j["sweeps"] = sw;
  j["paper"] = paper_reference();
  return j;
}

std::string summaries_csv(const std::vector<SuiteResult>& r) {
  std::string s =
      "suite,mode,episodes,success_pct,per_action_ms,speedup_vs_v1,eff_action_len,rollback_pct,rollback_complex_pct,"
      "reject_pct,active_pct,path_m,steps,energy_per_action_j,gpu1_busy_pct,gpu1_wasted_pct,gpu2_busy_pct,hw_busy_pct,"
      "robot_busy_pct\n";
  for (const auto& sr : r)
    for (const auto& x : sr.summaries)
      s += fmt::format("{},{},{},{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.2f},{:.5f},{:.4f},{:.4f},{:.4f},{:.6f},{:.4f}\n",
                       x.suite, x.mode, x.episodes, x.success_rate, x.per_action_ms, x.speedup_vs_v1,
                       x.eff_action_len, x.rollback_pct, x.rollback_complex_pct, x.reject_pct, x.active_pct, x.path_m,
                       x.steps, x.energy_per_action_j, x.busy_pct[GPU1], x.wasted_pct[GPU1], x.busy_pct[GPU2],
                       x.busy_pct[HWM], x.busy_pct[ROBOT]);
  return s;
}

std::vector<const Summary*> sweep_summaries(const SweepPoint& p) {
  std::vector<const Summary*> v{&p.v5};
  for (const auto& o : p.v5_other) v.push_back(&o);
  return v;
}

std::string sweep_csv(const std::vector<SweepPoint>& pts) {
  std::string s =
      "param,value,suite,hw_scenario,success_pct,per_action_ms,v1_per_action_ms,speedup_vs_v1,eff_action_len,"
      "rollback_pct,active_pct,block_zero\n";
  for (const auto& p : pts)
    for (const Summary* x : sweep_summaries(p))
      s += fmt::format("{},{},{},{},{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", p.param, p.value,
                       p.suite, x->hw_scenario, x->success_rate, x->per_action_ms, p.v1_ms,
                       x->per_action_ms > 0 ? p.v1_ms / x->per_action_ms : 0.0, x->eff_action_len, x->rollback_pct,
                       x->active_pct, x->block_zero);
  return s;
}

std::string timeline_csv(const Timeline& tl) {
  std::string s = "resource,t0_s,t1_s,wasted,what\n";
  for (int r = 0; r < NUM_RESOURCES; ++r)
    for (const auto& iv : tl.iv[r])
      s += fmt::format("{},{:.7f},{:.7f},{},{}\n", resource_name(r), iv.t0, iv.t1, iv.wasted ? 1 : 0, iv.what);
  return s;
}

std::string calibration_csv(const std::vector<CalibrationPoint>& c) {
  std::string s = "device,workload,setting,predicted_s,published_s,source\n";
  for (const auto& p : c)
    s += fmt::format("{},{},\"{}\",{:.5f},{},\"{}\"\n", p.device, p.workload, p.setting, p.predicted_s,
                     p.published_s > 0 ? fmt::format("{:.5f}", p.published_s) : "", p.source);
  return s;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", tmp));
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(fmt::format("write to '{}' failed", tmp));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}'", tmp, path));
  }
}

}  // namespace specvla::sw
