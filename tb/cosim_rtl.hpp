// The Verilated hardware module of the co-simulation (docs/cosim.md): the
// accelerator top rtl/specvla_top.v in any of its Verilated configurations
// (tb/top.cmake, tb/top_configs.hpp; default the quick 2 lanes x 4 PEs
// Vtop_l2p4) with its memory port served by a DRAM model (tb/top_mem.hpp,
// latency and bandwidth of a perf::dram_preset). The host talks to it as a
// driver does: register writes and reads, DRAM images at word addresses, and
// the state predictor's stream ports. Every call is one hardware transaction;
// the DRAM keeps its contents between calls (weights, Y buffers), so a layer
// run is described completely by its registers and the images at its bases,
// and a failing one can be re-simulated on a fresh, traced unit to produce
// its FST waveform.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "specvla/state_predictor.hpp"
#include "specvla/top.hpp"
#include "top_mem.hpp"
#include "top_sp_port.hpp"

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

// The Verilated top configurations this build has (tb/top.cmake): l2p4 (the
// default), l2p4w2, l2p10, and full (the paper's, only in a -DSPECVLA_LONG=ON
// build). `label` describes it for the report.
inline constexpr const char* DEFAULT_TOP = "l2p4";
struct TopChoice {
  std::string name;    // a configuration of rtl/specvla_top_spec.toml (top_names())
  std::string label;   // "2 lanes x 4 PEs, one-word port (Vtop_l2p4)"
  top::TopConfig config;
};
std::vector<std::string> top_names();  // the configurations built here
// Throws std::invalid_argument naming the configurations built here on an
// unknown (or not built) name.
TopChoice top_choice(const std::string& name);

// The DRAM model behind the memory port: a perf::dram_preset's latency and
// bandwidth, the bandwidth clipped to what the ports carry (PortWords
// 64-byte words per cycle on each of Channels; `clipped` says so).
inline constexpr const char* DEFAULT_DRAM = "ddr4-3200";
struct DramModel {
  std::string preset = DEFAULT_DRAM;
  top::tb::MemTiming timing;
  double preset_bytes_per_cycle = 0;
  double port_bytes_per_cycle = 64;
  bool clipped = false;
};
// Throws std::invalid_argument on an unknown name.
DramModel dram_model(const std::string& preset, const top::TopConfig& c);

// ---- state predictor (through the top's sp_* ports: tb/top_sp_port.hpp) -----------
using SpResult = top::tb::SpResult;

// ---- one layer run (one K pass) ---------------------------------------------------
struct TopRun {
  bool timeout = false;
  bool err = false;            // STATUS.ERR: the top refused the registers
  uint32_t err_code = 0;       // STATUS.ERR_CODE
  std::array<uint32_t, 10> cnt{};  // CNT0..CNT9 (top::tb::Counter)
};

class TopUnit {
 public:
  TopUnit(const TopChoice& top, const std::string& name, bool trace, const DramModel& dram);
  ~TopUnit();
  // State predictor: registers SP_COEF0..6, SP_TS_LO/HI, SP_TD_LO/HI.
  void set_sp_config(const sp::Config& c);
  SpResult verify(const sp::ActionRaw& predicted, const sp::ActionRaw& expected);
  SpResult state(bool closed, const sp::CoordRaw& g, const std::vector<sp::CoordRaw>& objs);
  // The DRAM behind the memory port (the driver writes the images here).
  top::tb::Memory& dram();
  // Programs every layer register (docs/arch.md register map), starts the
  // layer, runs until BUSY falls (or max_cycles: timeout) and reads STATUS
  // and the counters back.
  TopRun run_layer(const top::LayerRegs& r, const top::tb::Bases& b, uint64_t max_cycles);
  std::string keep_wave();
  uint64_t sim_cycles() const;

 private:
  struct Impl;
  template <class V>
  struct ImplOf;
  std::unique_ptr<Impl> impl_;
};

}  // namespace specvla::cosim
