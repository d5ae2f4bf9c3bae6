// Named workloads (workloads/<name>.json) and the multi-layer, multi-frame
// sequence runner shared by the specvla_workload command and the tests:
// frames X_0..X_T (generated or from a file) go through a chain of linear
// layers; the accelerator computes each layer's Y_t = Y_{t-1} + dY_t, the host
// requantizes Y_t to the next layer's Q7.8 input (and applies ReLU if the
// layer asks for it). Every R frames a refresh frame (X_{t-1} = 0, Y_{t-1} = 0,
// 8-bit codes at a coarser step, docs/numerics.md §10) bounds the drift.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "specvla/fixed.hpp"
#include "specvla/perf_model.hpp"
#include "specvla/top.hpp"
#include "specvla/top_plan.hpp"

namespace specvla::wl {

struct LayerSpec {
  std::string name;
  int64_t k = 0, m = 0;
  bool relu = false;
};

struct FrameGen {
  int count = 8;            // frames X_0..X_{count-1}
  uint64_t seed = 1;
  double amplitude = 1.0;   // std of X_0 (feature units)
  double drift = 0.01;      // std of the per-frame change of every element
  double sparse = 0.05;     // probability that a block jumps in a frame
  double jump = 1.0;        // std of a jump
};

// A fixed block mix of a perf-only workload, with where it comes from.
struct NamedMix {
  std::string name;
  perf::BlockMix mix;
  std::string source;
};

struct Workload {
  std::string name;
  int64_t tokens = 0;
  int steps = 1;                   // the layer list runs `steps` times per frame, one after the
                                   // other (autoregressive decode steps); perf only when > 1
  std::vector<LayerSpec> layers;   // after "repeat"
  bool chain = true;               // layer l+1 consumes layer l's output (k == previous m)
  double t_z = 0.2, t_h = 2.0;     // real thresholds (paper: 0.2, 2)
  double step = 0.0;               // quantizer step; 0: t_h / 128
  int refresh_period = 0;          // R: frames 0, R, 2R, ... are refresh frames; 0: frame 0 only
  FrameGen gen;
  std::string frames_file;         // if set: frames from this JSON file instead of gen
  bool has_mix = false;            // fixed block mixes for the perf model (perf-only workloads)
  perf::BlockMix mix;              // = mixes[0].mix: the headline mix
  std::vector<NamedMix> mixes;     // "mix" (one, named "fixed") or "mixes" (first = headline)
  perf::HwConfig hw;               // default: the paper's configuration, DRAM "ddr4-3200"
};

// Parses a workload; throws std::runtime_error naming the origin and the
// offending field on malformed JSON, unknown keys' wrong types, bad values.
Workload parse_workload(const std::string& json_text, const std::string& origin);
// Reads workloads/<name>.json (or a path ending in .json). Throws on a missing file.
Workload load_workload(const std::string& name_or_path, const std::string& dir);

// Real frames: frames x tokens x k, row-major per frame.
using Frames = std::vector<RealMat>;
Frames generate_frames(const FrameGen& g, int64_t tokens, int64_t k);
// File format: {"frames": [ [[x, ...], ...], ... ]} (frames x tokens x k).
Frames load_frames(const std::string& path, int64_t tokens, int64_t k);

struct NetLayer {
  LayerSpec spec;
  pe::WeightMat w;        // K x M, s16
  double w_step = 1.0;    // real weight = w * w_step
  QuantStep qs;           // normal frames
  PreprocConfig pp;
  int k_blocks = 0;
  pe::WeightMat wp;       // padded for the top
  double y_step() const { return qs.step() * w_step; }
};
// Random weights N(0, 1/K) quantized to s16 with a per-layer step (seed).
std::vector<NetLayer> make_network(const Workload& w, uint64_t seed);

// One layer step on some engine (golden model or RTL): returns Y_t and the
// engine's cycle count (0 if it has none).
using Engine = std::function<top::YMat(const FeatMat& cur, const FeatMat& prev, const pe::WeightMat& wp,
                                       const top::YMat& yprev, const top::LayerRegs& r, uint64_t* cycles)>;

struct StepReport {
  int frame = 0, layer = 0;
  bool refresh = false;
  int k_parts = 1;                      // passes of the host's K split (= plan.k_parts)
  top::LayerPlan plan;                  // the host's plan of this step (plan_step)
  int64_t zero = 0, low = 0, high = 0;  // block classes
  perf::LayerTiming timing;             // perf model (exact beat counts)
  uint64_t rtl_cycles = 0;              // if an RTL engine ran
  double drift_rms = 0, drift_max = 0;  // |Y_t * y_step - y_float| (rms, max)
  double ref_rms = 0;                   // rms of y_float
};
struct SequenceReport {
  std::vector<StepReport> steps;        // frame-major
  std::string mismatch;                 // first RTL vs model difference ("" if none or no RTL)
};
// Runs every frame through every layer with the golden model and, if rtl is
// set, the RTL engine too (compared bit for bit; the first difference stops
// the run and is reported). Every layer step runs as the host's plan
// (plan_step: K-split passes, each through the engine, with the plan's CTRL
// bits). Requires w.chain.
SequenceReport run_sequence(const Workload& w, const std::vector<NetLayer>& net, const Frames& frames,
                            const Engine* rtl);

// Refresh-frame registers for a frame whose largest |X| is xmax: T_z = 0,
// T_h = 0 (every block high), SH + k with the smallest k such that xmax fits
// 127 codes, DY_SHIFT = k (numerics §10). Throws if no k <= 15 works.
top::LayerRegs refresh_regs(const NetLayer& l, int64_t rows, double xmax, const top::TopConfig& c);
// The host's plan of one layer step, exact form (docs/perf_model.md, "Host
// plan"): every top::plan_candidates plan timed by perf::layer_timing with
// the golden model's beat counts of each of its passes (x, prev_x: this and
// the previous frame's input; r0: the step's PreprocConfig and DY_SHIFT;
// refresh_frame: pass 0 is a refresh, later passes read a zero X_{t-1}), on
// hw's memory without wait states. The fastest wins (top::choose_plan).
top::PlanChoice plan_step(const NetLayer& l, const FeatMat& x, const FeatMat& prev_x, const top::LayerRegs& r0,
                          bool refresh_frame, const perf::HwConfig& hw);
top::LayerRegs normal_regs(const NetLayer& l, int64_t rows, const top::TopConfig& c);

}  // namespace specvla::wl
