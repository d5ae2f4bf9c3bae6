// The Verilated hardware units of the co-simulation (docs/cosim.md): the state
// predictor (rtl/state_predictor.v) and the sVLA layer path, the preprocessing
// module (rtl/preproc.v, LANES = 2) chained with the PE array
// (rtl/pe_array.v, 2 lines x 4 PEs) in this harness. Each call is one
// self-contained hardware transaction (the layer path is reset before each
// layer), so a failing transaction can be re-simulated on a fresh, traced unit
// to produce its FST waveform.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "specvla/pe_array.hpp"
#include "specvla/preproc.hpp"
#include "specvla/state_predictor.hpp"

namespace specvla::cosim {

// Faults the command can inject into the RTL's inputs (to show that the checks
// fire; docs/cosim.md "Fault injection"). Applied to the first transaction of
// the matching kind at a step >= `step`.
enum class FaultKind { None, SpThreshold, PreThreshold, PeWeight };
struct Fault {
  FaultKind kind = FaultKind::None;
  int64_t step = 0;
};
FaultKind parse_fault(const std::string& s);  // none | sp | pre | pe; throws std::invalid_argument
std::string to_string(FaultKind k);

// ---- state predictor -----------------------------------------------------------
struct SpResult {
  bool state = false, accept = false, active = false;
  int count = 0;
  uint64_t dist = 0;
  int terminate_pulses = 0;      // terminate_o pulses seen during the transaction
  bool terminate_outside = false;  // terminate_o high in a cycle without a valid result
  int64_t cycles = 0;            // first input beat .. result handshake, inclusive
  int beats = 0;
};

class SpUnit {
 public:
  SpUnit(const std::string& name, bool trace);
  ~SpUnit();
  void set_config(const sp::Config& c);
  SpResult verify(const sp::ActionRaw& predicted, const sp::ActionRaw& expected);
  SpResult state(bool closed, const sp::CoordRaw& g, const std::vector<sp::CoordRaw>& objs);
  std::string keep_wave();
  uint64_t sim_cycles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- layer path: preprocessing -> PE array -------------------------------------
inline constexpr int LAYER_LANES = 2;       // Vpreproc_l2
inline constexpr int LAYER_PE_PER_LINE = 4;  // Vpe_array_l2p4 (2 lines, ResDepth 16)
pe::ArrayConfig layer_array_config();

struct LayerResult {
  std::vector<std::vector<Beat>> streams;  // condensed per-lane streams the preproc RTL emitted
  pe::OutMat out;                          // the PE array's rows x M output
  int64_t pre_cycles = 0;   // first input cycle .. last active cycle of the preprocessing module
  int64_t pe_cycles = 0;    // first cycle after reset .. last row result, inclusive
  int64_t pe_outputs = 0;   // row results the PE array delivered (tiles x rows expected)
  bool pre_timeout = false, pe_timeout = false;
  std::vector<std::string> protocol;  // valid/ready violations seen on the preproc outputs
};

class LayerUnit {
 public:
  LayerUnit(const std::string& name, bool trace);
  ~LayerUnit();
  // One layer: residual of (cur, prev) with the registers cfg, condensed, then
  // multiplied by w (K x M, K = cur.cols() a multiple of 32) on the PE array.
  // The PE array is fed the preprocessing RTL's own output streams.
  LayerResult run(const FeatMat& cur, const FeatMat& prev, const PreprocConfig& cfg, const pe::WeightMat& w);
  std::string keep_wave();  // keeps both waveforms; returns "<pre.fst> and <pe.fst>"
  uint64_t sim_cycles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace specvla::cosim
