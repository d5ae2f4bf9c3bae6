// Outputs of an evaluation: terminal tables (with the paper's figures printed
// beside ours as references, never targets), JSON and CSV files written
// atomically (temp file + rename), docs/sw.md "Metrics".
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "specvla/sw/config.hpp"
#include "specvla/sw/gpu_model.hpp"
#include "specvla/sw/metrics.hpp"

namespace specvla::sw {

struct SweepPoint {
  std::string param;  // ts, td, tz, th, L
  double value = 0;
  std::string suite;
  Summary v5;          // the swept configuration (speculative dataflow + HW module), first HW scenario
  double v1_ms = 0;    // per-action latency of v1 on the same episodes
  std::vector<Summary> v5_other;  // the same episodes under the other HW scenarios
};

// The summaries of a sweep point, first hardware scenario first (results.json and
// sweep_<p>.csv have one entry per scenario).
std::vector<const Summary*> sweep_summaries(const SweepPoint& p);

// Values of a sweep: the paper's ranges (Design Exploration); T_h has no stated
// range, ours brackets its choice of 2.
std::vector<double> sweep_values(const std::string& param);

// The paper's published figures (references only).
nlohmann::json paper_reference();

void print_calibration(std::ostream& os, const std::vector<CalibrationPoint>& c);
void print_summaries(std::ostream& os, const std::vector<SuiteResult>& r);
void print_speculation_table(std::ostream& os, const std::vector<SuiteResult>& r);
void print_ablation(std::ostream& os, const std::vector<SuiteResult>& r);
void print_sweep(std::ostream& os, const std::vector<SweepPoint>& pts);

nlohmann::json to_json(const Summary& s);
nlohmann::json results_json(const EvalConfig& cfg, const std::vector<CalibrationPoint>& cal,
                            const std::vector<SuiteResult>& r, const std::vector<SweepPoint>& sweeps);
std::string summaries_csv(const std::vector<SuiteResult>& r);
std::string sweep_csv(const std::vector<SweepPoint>& pts);
std::string timeline_csv(const Timeline& tl);
std::string calibration_csv(const std::vector<CalibrationPoint>& c);
// Every logged verification (staleness, quantization error, distance, decision).
std::string verifications_csv(const std::vector<SuiteResult>& r);
// Verifier discrimination per suite and mode: reject rate of truly bad vs good actions.
void print_discrimination(std::ostream& os, const std::vector<SuiteResult>& r);

// Writes `content` to path through a temporary file in the same directory and
// a rename, so an existing file is either replaced whole or left untouched.
// Throws std::runtime_error with the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace specvla::sw
