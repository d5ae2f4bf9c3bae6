// The break-even answer (docs/sw.md "Break-even"): how fast must the sVLA be
// for v5 to match v4, the Dadu-Corki-ADAP baseline (corki), or 1.9x that baseline, and
// the smallest hardware design that reaches each latency. The sweep itself is a
// what-if (every v5 sVLA call timed at X ms, FixedSvlaHwTiming); the designs come
// from perf::dse_smallest and are timed with perf::layer_timing (the RTL's dataflow).
#pragma once
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "specvla/sw/hw_perf_model.hpp"
#include "specvla/sw/metrics.hpp"

namespace specvla::sw {

// One suite (and regime) swept over the sVLA latency.
struct SvlaSweep {
  std::string suite, regime;
  std::vector<Summary> refs;  // the X-independent configurations (v2, v4, corki), as run
  struct Row {
    double svla_ms = 0;
    Summary v5;
  };
  std::vector<Row> rows;  // ascending svla_ms
  const Summary* ref(const std::string& mode) const;
};

// Runs `suite` under base (its modes replaced): v2, v4 and corki once, then v5
// once per latency of svla_ms with every sVLA call timed at it
// (FixedSvlaHwTiming over base.hw; base.hw_variants ignored).
SvlaSweep sweep_svla(const std::string& suite, const std::string& regime, const EvalSettings& base,
                     const std::vector<double>& svla_ms, const EnvFactory& envs, const PolicyFactory& policies);

// Area / power of design points from the synthesis flow (docs/synth.md "Report JSON"):
// either BUILD/synth_range.json (the 28 nm range between two real libraries: each
// total.{area28_mm2, power28_mw} is {low, high, ...}) or one library's
// BUILD/<lib>/synth_report.json (plain numbers). Entries are keyed by {lanes,
// pe_per_line, channels} (channels absent = 1). No scaling, no estimate: a design
// without an entry is "not synthesized"; an entry whose total is null or incomplete
// is "listed, not costed". A report of the shipped generic library is a smoke test:
// its figures are labelled so and never read as a power claim.
struct SynthDesigns {
  bool present = false;  // the file exists
  bool range = false;    // synth_range.json: low .. high between two libraries
  bool smoke_only = false;  // the shipped generic library (liberty_is_default)
  std::string path, library;
  struct Point {
    int lanes = 0, pe_per_line = 0, channels = 1;
    bool costed = false;  // a complete total
    double area_lo = 0, area_hi = 0, power_lo = 0, power_hi = 0;  // mm^2, mW at 28 nm (lo = hi: one library)
    std::string note;  // the entry's label, and "INCOMPLETE" when total.incomplete
  };
  std::vector<Point> points;
  const Point* find(int lanes, int pe_per_line, int channels) const;
};
// Reads the report if the file exists (present = false otherwise). A file that is
// not JSON, or a design_points entry without lanes / pe_per_line / total, or with a
// total that is neither a number, a {low, high} range nor null, throws
// std::runtime_error naming the file.
SynthDesigns read_synth_designs(const std::string& path);
// "area / power X mm^2 / Y mW at 28 nm (...)" (a range "X .. X'" from synth_range.json)
// from the report, else "not synthesized: run make synth (...)".
std::string area_power(const SynthDesigns& syn, int lanes, int pe_per_line, int channels);

struct BreakEven {
  std::string name;           // "v5 = v4", "v5 = corki", "v5 = 1.9x corki"
  double target_ms = 0;       // v5 per-action latency to reach
  bool reachable = false;     // v5 reaches the target at some swept latency
  bool beyond_sweep = false;  // v5 meets it even at the sweep's largest latency
  double svla_ms = 0;         // the break-even sVLA latency (interpolated; the sweep's largest if beyond_sweep)
  std::string how;            // "interpolated between 27.0 and 50.0 ms", ...
  std::optional<HwScenario> design;  // the smallest design reaching svla_ms (reachable only)
};

// v5 = v4, v5 = corki and v5 = corki / 1.9 (the paper's 1.9x over Dadu-Corki-ADAP):
// the largest swept latency whose v5 still meets the target, linearly
// interpolated between the last point that meets it and the first that does not.
std::vector<BreakEven> break_evens(const SvlaSweep& s);
// The smallest design for each reachable break-even (design_for_target on `layers`).
void attach_designs(std::vector<BreakEven>& b, const std::vector<LinearShape>& layers);

// The sweep table (v5 per action, ratio = reference / v5 for v4, v2, corki), the
// break-even lines and each design beside its bound and ratio, area and power.
void print_svla_sweep(std::ostream& os, const SvlaSweep& s, const std::vector<BreakEven>& b, const SynthDesigns& syn);
nlohmann::json svla_sweep_json(const SvlaSweep& s, const std::vector<BreakEven>& b, const SynthDesigns& syn);
// regime,suite,svla_ms,v5_ms,v4_ms,v2_ms,corki_ms,v5_success_pct (one row per point).
std::string svla_sweep_csv(const std::vector<SvlaSweep>& s);

}  // namespace specvla::sw
