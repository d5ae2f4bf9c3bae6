// Settings of an evaluation run (CLI options and the --config JSON file).
// docs/sw.md "CLI" lists every key with its default and source.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace specvla::sw {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct EvalConfig {
  std::vector<std::string> suites{"libero_spatial", "maniskill_pickcube"};
  std::string device = "a100_pcie_80gb";
  std::string workload = "auto";   // auto: openvla_7b for libero_*, rdt_1b for maniskill_*
  std::vector<std::string> modes{"v1", "v2", "v3", "v4", "v5", "corki"};
  int episodes = 4;
  uint64_t seed = 1;
  int L = 8;                       // paper: prediction length 8
  double ts = 5.0;                 // paper: T_s = 5
  double td = 0.2;                 // paper: T_d = 0.2
  double tz = 0.2;                 // paper: T_z = 0.2
  double th = 2.0;                 // paper: T_h = 2
  double period_s = 0.05;          // 20 Hz control (LIBERO, ManiSkill)
  // Regime (issue 23 part 1), named in every table: paper = OpenVLA decoded
  // autoregressively as the paper runs it (7 tokens per action, the chunk time
  // grows with L; the host term calibrated to the published 0.240 s per action on
  // the A100), parallel = OFT-style parallel decoding. Empty: from `decoding`
  // (autoregressive -> paper); given, it sets `decoding` (regime_of()).
  std::string regime;
  std::string decoding = "parallel";  // OpenVLA chunk decoding: parallel (OpenVLA-OFT) | autoregressive
  int rdt_steps = 5;               // RDT-1B denoising steps (RDT paper: DPM-Solver++, 5 steps)
  int svla_hidden = 256;           // assumption (sVLA layer shapes, docs/sw.md)
  // v3/v4's sVLA on the GPU (with svla_timing openvla): paper = the paper's
  // measurement (the modelled 1-action OpenVLA / 2, paper_svla_call_s) | model =
  // the per-layer model (svla_on_gpu). docs/sw.md "sVLA on the GPU".
  std::string gpu_svla = "paper";
  std::string svla_timing = "openvla";  // sVLA timed as: openvla (the paper-size workload, default) | policy (the network that runs)
  double hw_dram_gbps = 25.6;      // assumption (HW module DRAM peak; JEDEC DDR4-3200 x64)
  std::string hw_model = "perf";   // HW timing: perf (the top's RTL-validated model) | analytic (stand-in)
  double sigma_floor = 0.05;       // assumption (verification weights)
  int sigma_episodes = 4;          // expert episodes used to measure sigma
  double corki_tol_m = 0.005;      // assumption (Corki-ADAP waypoint tolerance, DataflowParams)
  bool corki_stream = false;       // corki streams its next inference (DataflowParams; not the release's rollout)
  std::string noise = "none";      // sensor noise: none | low_light | fog (the paper evaluates under noise; see docs/sw.md)
  int perturb = 2;                 // assumption: object nudges per episode (makes open-loop chunks stale)
  int step_cap = 0;                // 0: the suite's default
  std::string env = "kinematic";   // environment backend: kinematic | mujoco (builds with MuJoCo only)
  std::string out_dir;             // empty: no files
  std::string trace_file;          // empty: no trace
  std::string sweep;               // "", ts, td, tz, th, L, svla_ms
  // What-if (docs/sw.md "Break-even"): > 0 times every sVLA call on the hardware
  // module (v5) at this many ms instead of the hardware model; 0 = off.
  double svla_ms = 0;
  // --sweep svla_ms: the sVLA latencies, "LO:HI" with sweep_points points spaced
  // geometrically (both ends included), or sweep_values (a comma list, ms) if given.
  std::string sweep_range = "5:400";
  int sweep_points = 9;
  std::string sweep_values;
  bool full = false;
  // Policies: learned (the trained network from `policy`, VLA float / sVLA
  // differential quantized) | expert_noise (perturbation experiment: the expert's
  // plan plus Gaussian error, random-feature sVLA; the models before issue 13).
  std::string vla_model = "learned";
  std::string policy;              // weights file; empty: default_policy_path()
  bool host_term = true;           // GPU host / framework term (calibrated); false = bare roofline
  std::string hw_scenarios = "paper_array,dse_27ms";  // v5 runs once per scenario (hw_scenarios())
};

// Step cap of a suite derived from the paper's non-speculative path length:
// round(1.5 x path), 1.5 = the ratio of OpenVLA's LIBERO max_steps to the paper's
// LIBERO path lengths (1.06-1.61, mean 1.37, rounded up). docs/sw.md lists the numbers.
int paper_step_cap(const std::string& suite);

// Merges the keys of a JSON object file into cfg. Unknown key, wrong type,
// unreadable or malformed file -> ConfigError naming the file and the key.
void load_config_file(const std::string& path, EvalConfig& cfg);
// The same on JSON text; `origin` names it in messages (load_config_file passes the path).
void parse_config_text(const std::string& text, const std::string& origin, EvalConfig& cfg);
// Checks every field (thresholds finite and >= 0, T_z <= T_h, L >= 1, known
// names, ...). Throws ConfigError with the offending option. `have_mujoco`:
// whether the MuJoCo backend is compiled in (mujoco_compiled(); a parameter so
// that the error of a build without it can be tested in any build).
void validate(const EvalConfig& cfg, bool have_mujoco);
void validate(const EvalConfig& cfg);  // validate(cfg, mujoco_compiled())
// The workload a suite runs under cfg ("auto" resolved).
std::string workload_for(const EvalConfig& cfg, const std::string& suite);
// The what-if options alone (part of validate()): --svla-ms finite and > 0 and
// only with v5 among the modes, not together with --sweep svla_ms, a sweep range
// that is not empty.
void validate_svla_whatif(const EvalConfig& cfg);
// The sVLA latencies (ms) of --sweep svla_ms: sweep_values if given, else
// sweep_points points from sweep_range (geometric, ends included). ConfigError
// on an empty or malformed range, a value that is not finite and > 0.
std::vector<double> svla_sweep_ms(const EvalConfig& cfg);
// The regime a configuration runs: cfg.regime, or the one its decoding is.
std::string regime_of(const EvalConfig& cfg);
// Known suite names (the environment's list).
std::vector<std::string> known_suites();
// The suites backend `env` runs (every suite for kinematic, mujoco_suites() for mujoco).
std::vector<std::string> suites_of_env(const std::string& env);

}  // namespace specvla::sw
