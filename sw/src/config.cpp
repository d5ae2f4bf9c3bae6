// Evaluation settings: JSON config file and validation.
#include "specvla/sw/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "specvla/json_num.hpp"
#include "specvla/sw/dataflow.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/gpu_model.hpp"
#include "specvla/sw/mujoco_env.hpp"

namespace specvla::sw {

namespace {
using json = nlohmann::json;

template <class T>
T get(const json& j, const std::string& key, const std::string& path) {
  if (auto v = json_value<T>(j)) return *v;
  throw ConfigError(
      fmt::format("{}: key '{}' has the wrong type or is out of range ({} {})", path, key, j.type_name(), j.dump()));
}

std::vector<std::string> str_list(const json& j, const std::string& key, const std::string& path) {
  if (j.is_string()) return {j.get<std::string>()};
  return get<std::vector<std::string>>(j, key, path);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void check_threshold(const char* name, double v) {
  if (!std::isfinite(v) || v < 0)
    throw ConfigError(fmt::format("--{} must be a finite number >= 0 (got {})", name, v));
}
}  // namespace

std::vector<std::string> known_suites() { return suite_names(); }

std::vector<std::string> suites_of_env(const std::string& env) {
  return env == "mujoco" ? mujoco_suites() : suite_names();
}

int paper_step_cap(const std::string& suite) {
  // Non-speculative path lengths of the paper's speculation table (steps).
  static const std::map<std::string, int> path{{"libero_spatial", 148},   {"libero_object", 174},
                                               {"libero_goal", 226},      {"libero_10", 492},
                                               {"maniskill_pickcube", 508}, {"maniskill_pushcube", 374},
                                               {"maniskill_plugcharger", 990}};
  const auto it = path.find(suite);
  if (it == path.end()) throw ConfigError(fmt::format("no paper path length for suite '{}'", suite));
  return static_cast<int>(std::lround(1.5 * it->second));
}

void load_config_file(const std::string& path, EvalConfig& cfg) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("cannot read config file '{}'", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(fmt::format("cannot read config file '{}'", path));
  parse_config_text(ss.str(), path, cfg);
}

void parse_config_text(const std::string& text, const std::string& path, EvalConfig& cfg) {
  json j;
  try {
    j = json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number too large for a double
    throw ConfigError(fmt::format("{}: malformed JSON: {}", path, e.what()));
  }
  if (!j.is_object()) throw ConfigError(fmt::format("{}: the top level must be a JSON object", path));
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (k == "suites" || k == "suite") cfg.suites = str_list(v, k, path);
    else if (k == "modes") cfg.modes = str_list(v, k, path);
    else if (k == "device") cfg.device = get<std::string>(v, k, path);
    else if (k == "workload") cfg.workload = get<std::string>(v, k, path);
    else if (k == "episodes") cfg.episodes = get<int>(v, k, path);
    else if (k == "seed") cfg.seed = get<uint64_t>(v, k, path);
    else if (k == "L") cfg.L = get<int>(v, k, path);
    else if (k == "ts") cfg.ts = get<double>(v, k, path);
    else if (k == "td") cfg.td = get<double>(v, k, path);
    else if (k == "tz") cfg.tz = get<double>(v, k, path);
    else if (k == "th") cfg.th = get<double>(v, k, path);
    else if (k == "period_s") cfg.period_s = get<double>(v, k, path);
    else if (k == "decoding") cfg.decoding = get<std::string>(v, k, path);
    else if (k == "regime") cfg.regime = get<std::string>(v, k, path);
    else if (k == "rdt_steps") cfg.rdt_steps = get<int>(v, k, path);
    else if (k == "svla_hidden") cfg.svla_hidden = get<int>(v, k, path);
    else if (k == "svla_timing") cfg.svla_timing = get<std::string>(v, k, path);
    else if (k == "hw_dram_gbps") cfg.hw_dram_gbps = get<double>(v, k, path);
    else if (k == "hw_model") cfg.hw_model = get<std::string>(v, k, path);
    else if (k == "sigma_floor") cfg.sigma_floor = get<double>(v, k, path);
    else if (k == "sigma_episodes") cfg.sigma_episodes = get<int>(v, k, path);
    else if (k == "corki_tol_m") cfg.corki_tol_m = get<double>(v, k, path);
    else if (k == "corki_stream") cfg.corki_stream = get<bool>(v, k, path);
    else if (k == "noise") cfg.noise = get<std::string>(v, k, path);
    else if (k == "perturb") cfg.perturb = get<int>(v, k, path);
    else if (k == "step_cap") cfg.step_cap = get<int>(v, k, path);
    else if (k == "env") cfg.env = get<std::string>(v, k, path);
    else if (k == "vla_model") cfg.vla_model = get<std::string>(v, k, path);
    else if (k == "policy") cfg.policy = get<std::string>(v, k, path);
    else if (k == "host_term") cfg.host_term = get<bool>(v, k, path);
    else if (k == "hw_scenarios") cfg.hw_scenarios = get<std::string>(v, k, path);
    else if (k == "gpu_svla") cfg.gpu_svla = get<std::string>(v, k, path);
    else if (k == "svla_ms") cfg.svla_ms = get<double>(v, k, path);
    else if (k == "sweep_range") cfg.sweep_range = get<std::string>(v, k, path);
    else if (k == "sweep_points") cfg.sweep_points = get<int>(v, k, path);
    else if (k == "sweep_values") cfg.sweep_values = get<std::string>(v, k, path);
    else if (k == "corki_angle_deg")  // the Dadu-Corki-like turn test, replaced by Corki-ADAP's tolerance tube
      throw ConfigError(fmt::format("{}: key 'corki_angle_deg' was removed: the baseline is now Dadu-Corki-ADAP; "
                                    "use 'corki_tol_m' (waypoint tolerance in metres, default 0.005)",
                                    path));
    else
      throw ConfigError(fmt::format("{}: unknown key '{}'", path, k));
  }
}

std::string workload_for(const EvalConfig& cfg, const std::string& suite) {
  if (cfg.workload != "auto") return cfg.workload;
  return suite.rfind("maniskill", 0) == 0 ? "rdt_1b" : "openvla_7b";
}

void validate(const EvalConfig& cfg) { validate(cfg, mujoco_compiled()); }

void validate(const EvalConfig& cfg, bool have_mujoco) {
  check_threshold("ts", cfg.ts);
  check_threshold("td", cfg.td);
  check_threshold("tz", cfg.tz);
  check_threshold("th", cfg.th);
  if (cfg.tz > cfg.th) throw ConfigError(fmt::format("--tz ({}) must not exceed --th ({})", cfg.tz, cfg.th));
  if (cfg.L < 1) throw ConfigError(fmt::format("--L must be >= 1 (got {})", cfg.L));
  if (cfg.L > 64) throw ConfigError(fmt::format("--L must be <= 64 (RDT-1B predicts 64-action chunks; got {})", cfg.L));
  if (cfg.episodes < 1) throw ConfigError(fmt::format("--episodes must be >= 1 (got {})", cfg.episodes));
  if (!std::isfinite(cfg.period_s) || cfg.period_s <= 0) throw ConfigError("period_s must be a positive number");
  if (cfg.rdt_steps < 1) throw ConfigError("rdt_steps must be >= 1");
  if (cfg.svla_hidden < 1) throw ConfigError("svla_hidden must be >= 1");
  if (!std::isfinite(cfg.hw_dram_gbps) || cfg.hw_dram_gbps <= 0) throw ConfigError("hw_dram_gbps must be positive");
  if (!std::isfinite(cfg.sigma_floor) || cfg.sigma_floor <= 0 || cfg.sigma_floor > 1)
    throw ConfigError("sigma_floor must be in (0, 1]");
  if (cfg.sigma_episodes < 1) throw ConfigError("sigma_episodes must be >= 1");
  if (!std::isfinite(cfg.corki_tol_m) || cfg.corki_tol_m < 0 || cfg.corki_tol_m > 1)
    throw ConfigError("corki_tol_m must be in [0, 1] metres");
  if (cfg.perturb < 0) throw ConfigError("--perturb must be >= 0");
  if (cfg.step_cap < 0) throw ConfigError("step_cap must be >= 0");
  if (cfg.suites.empty()) throw ConfigError("no suite given");
  const auto suites = known_suites();
  for (const auto& s : cfg.suites)
    if (std::find(suites.begin(), suites.end(), s) == suites.end())
      throw ConfigError(fmt::format("unknown suite '{}' (known: {})", s, join(suites)));
  if (cfg.env != "kinematic" && cfg.env != "mujoco")
    throw ConfigError(fmt::format("unknown env '{}' (known: kinematic, mujoco)", cfg.env));
  if (cfg.env == "mujoco" && !have_mujoco) throw ConfigError("--env mujoco: " + mujoco_missing_message());
  const auto env_suites = suites_of_env(cfg.env);
  for (const auto& s : cfg.suites)
    if (std::find(env_suites.begin(), env_suites.end(), s) == env_suites.end())
      throw ConfigError(fmt::format("--env {}: suite '{}' is not modelled by this backend (its suites: {})", cfg.env,
                                    s, join(env_suites)));
  const auto devs = device_names();
  if (std::find(devs.begin(), devs.end(), cfg.device) == devs.end())
    throw ConfigError(fmt::format("unknown device '{}' (known: {})", cfg.device, join(devs)));
  auto wls = workload_names();
  if (cfg.workload != "auto" && std::find(wls.begin(), wls.end(), cfg.workload) == wls.end())
    throw ConfigError(fmt::format("unknown workload '{}' (known: auto, {})", cfg.workload, join(wls)));
  if (!cfg.regime.empty() && cfg.regime != "paper" && cfg.regime != "parallel")
    throw ConfigError(fmt::format("unknown regime '{}' (known: paper, parallel)", cfg.regime));
  if ((regime_of(cfg) == "paper") != (cfg.decoding == "autoregressive"))
    throw ConfigError(fmt::format("--regime {} decodes {}, but --decoding is {}", cfg.regime,
                                  cfg.regime == "paper" ? "autoregressive" : "parallel", cfg.decoding));
  if (cfg.decoding != "autoregressive" && cfg.decoding != "parallel")
    throw ConfigError(fmt::format("unknown decoding '{}' (known: autoregressive, parallel)", cfg.decoding));
  if (cfg.hw_model != "analytic" && cfg.hw_model != "perf")
    throw ConfigError(fmt::format("unknown hw_model '{}' (known: analytic, perf)", cfg.hw_model));
  if (cfg.vla_model != "learned" && cfg.vla_model != "expert_noise")
    throw ConfigError(fmt::format("unknown vla_model '{}' (known: learned, expert_noise)", cfg.vla_model));
  {
    std::stringstream ss(cfg.hw_scenarios);
    int n = 0;
    for (std::string x; std::getline(ss, x, ',');) {
      if (x.empty()) continue;
      if (x != "paper_array" && x != "dse_27ms")
        throw ConfigError(fmt::format("unknown hw scenario '{}' (known: paper_array, dse_27ms)", x));
      ++n;
    }
    if (n == 0) throw ConfigError("--hw-scenarios: give at least one of paper_array, dse_27ms");
  }
  if (cfg.gpu_svla != "paper" && cfg.gpu_svla != "model")
    throw ConfigError(fmt::format("unknown gpu_svla '{}' (known: paper, model)", cfg.gpu_svla));
  if (cfg.svla_timing != "policy" && cfg.svla_timing != "openvla")
    throw ConfigError(fmt::format("unknown svla_timing '{}' (known: policy, openvla)", cfg.svla_timing));
  if (cfg.modes.empty()) throw ConfigError("no mode given");
  for (const auto& m : cfg.modes) {
    try {
      parse_mode(m);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(e.what());
    }
  }
  try {
    parse_noise(cfg.noise);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("--noise: ") + e.what());
  }
  static const std::set<std::string> sweeps{"", "ts", "td", "tz", "th", "L", "svla_ms"};
  if (!sweeps.count(cfg.sweep))
    throw ConfigError(fmt::format("unknown sweep '{}' (known: ts, td, tz, th, L, svla_ms)", cfg.sweep));
  validate_svla_whatif(cfg);
}

std::string regime_of(const EvalConfig& cfg) {
  if (!cfg.regime.empty()) return cfg.regime;
  return cfg.decoding == "autoregressive" ? "paper" : "parallel";
}

void validate_svla_whatif(const EvalConfig& cfg) {
  if (cfg.svla_ms != 0 && !(std::isfinite(cfg.svla_ms) && cfg.svla_ms > 0))
    throw ConfigError(fmt::format("--svla-ms must be a finite number of milliseconds > 0 (got {})", cfg.svla_ms));
  if (cfg.svla_ms > 0 && std::find(cfg.modes.begin(), cfg.modes.end(), "v5") == cfg.modes.end())
    throw ConfigError(fmt::format("--svla-ms times the sVLA calls of the hardware module, which only v5 runs; --modes "
                                  "{} has none (v1, v2 and corki run no sVLA, v3 and v4 run it on the GPU model)",
                                  join(cfg.modes)));
  if (cfg.svla_ms > 0 && cfg.sweep == "svla_ms")
    throw ConfigError("--svla-ms and --sweep svla_ms both set the sVLA latency; give one");
  if (cfg.sweep == "svla_ms") (void)svla_sweep_ms(cfg);
}

std::vector<double> svla_sweep_ms(const EvalConfig& cfg) {
  std::vector<double> v;
  auto number = [](const std::string& x, const char* what) {
    size_t used = 0;
    double d = 0;
    try {
      d = std::stod(x, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != x.size() || !std::isfinite(d) || !(d > 0))
      throw ConfigError(fmt::format("{}: '{}' is not a finite number of milliseconds > 0", what, x));
    return d;
  };
  if (!cfg.sweep_values.empty()) {
    std::stringstream ss(cfg.sweep_values);
    for (std::string x; std::getline(ss, x, ',');)
      if (!x.empty()) v.push_back(number(x, "--sweep-values"));
    if (v.empty()) throw ConfigError("--sweep-values: no value given");
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
  const auto colon = cfg.sweep_range.find(':');
  if (colon == std::string::npos)
    throw ConfigError(fmt::format("--sweep-range must be LO:HI in ms (got '{}')", cfg.sweep_range));
  const double lo = number(cfg.sweep_range.substr(0, colon), "--sweep-range");
  const double hi = number(cfg.sweep_range.substr(colon + 1), "--sweep-range");
  if (!(lo < hi))
    throw ConfigError(fmt::format("--sweep-range {}: empty range (LO must be below HI)", cfg.sweep_range));
  if (cfg.sweep_points < 2)
    throw ConfigError(fmt::format("--sweep-points must be >= 2 (got {}): a range needs both ends", cfg.sweep_points));
  for (int i = 0; i < cfg.sweep_points; ++i)
    v.push_back(lo * std::pow(hi / lo, double(i) / (cfg.sweep_points - 1)));
  v.back() = hi;
  return v;
}

}  // namespace specvla::sw
