// HwTiming on top of the cycle-level performance model of the accelerator top
// (specvla::perf, docs/perf_model.md): sVLA layers from the RTL's phase
// structure and a DRAM preset; state prediction / verification from the state
// predictor's pipeline (docs/arch.md "State predictor": one beat per cycle,
// 3 cycles latency). Drop-in replacement for AnalyticHwTiming.
#pragma once
#include <string>
#include <vector>

#include "specvla/perf_model.hpp"
#include "specvla/sw/hw_timing.hpp"

namespace specvla::sw {

struct PerfHwParams {
  perf::HwConfig hw;              // default: the paper's configuration (8 x 32 x 32, 8 KB, 500 MHz)
  std::string dram = "ddr4-3200"; // perf::dram_preset name (overrides hw.dram)
  double dram_gbps = 0;           // > 0: peak GB/s replacing the preset's, with the presets' assumed 70 % efficiency
  int regs_per_layer = 15;        // register writes to program one layer (arch.md register map)
  double reg_write_ns = 100.0;    // ASSUMPTION: one posted register write over the host link
  double host_link_us = 2.0;      // ASSUMPTION (as AnalyticHwParams): doorbell + result read per call
  double busy_power_w = 0.56774;  // paper table (area/power): 567.74 mW total
  double idle_power_w = 0.057;    // ASSUMPTION: 10 % of busy power
};

class PerfModelHwTiming final : public HwTiming {
 public:
  explicit PerfModelHwTiming(PerfHwParams p = {});
  std::string name() const override;
  double svla_seconds(const std::vector<LinearShape>& layers, const BlockStats& stats) const override;
  double svla_seconds(const std::vector<LinearShape>& layers, const std::vector<BlockStats>& per_layer) const override;
  perf::LayerTiming layer(const LinearShape& s, const BlockStats& stats) const;
  double state_predict_seconds(int n_objects) const override;
  double verify_seconds() const override;
  double busy_power_w() const override { return p_.busy_power_w; }
  double idle_power_w() const override { return p_.idle_power_w; }

 private:
  PerfHwParams p_;
};

}  // namespace specvla::sw
