#include "specvla/sw/hw_perf_model.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace specvla::sw {

PerfModelHwTiming::PerfModelHwTiming(PerfHwParams p) : p_(std::move(p)) {
  p_.hw.dram = perf::dram_preset(p_.dram, p_.hw.freq_hz);
  if (p_.dram_gbps > 0) p_.hw.dram.bytes_per_cycle = p_.dram_gbps * 1e9 * 0.70 / p_.hw.freq_hz;  // preset efficiency (assumption)
}

std::string PerfModelHwTiming::name() const {
  return fmt::format("cycle-level performance model of the accelerator top (docs/perf_model.md; {} latency {} cycles, {:.1f} B/cycle)",
                     p_.dram, p_.hw.dram.latency, p_.hw.dram.bytes_per_cycle);
}

perf::LayerTiming PerfModelHwTiming::layer(const LinearShape& s, const BlockStats& st) const {
  return perf::layer_timing({s.n, s.k, s.m}, perf::BlockMix{st.zero, st.low, st.high}, p_.hw);
}

double PerfModelHwTiming::svla_seconds(const std::vector<LinearShape>& layers, const BlockStats& stats) const {
  return svla_seconds(layers, std::vector<BlockStats>(layers.size(), stats));
}

double PerfModelHwTiming::svla_seconds(const std::vector<LinearShape>& layers,
                                       const std::vector<BlockStats>& per_layer) const {
  double t = p_.host_link_us * 1e-6;
  for (size_t i = 0; i < layers.size(); ++i) {
    const BlockStats st = i < per_layer.size() ? per_layer[i] : BlockStats{0, 0, 1};  // dense: every block high
    t += layer(layers[i], st).seconds + p_.regs_per_layer * p_.reg_write_ns * 1e-9;
  }
  return t;
}

double PerfModelHwTiming::state_predict_seconds(int n_objects) const {
  // Header + one beat per object, result 3 cycles after the last beat.
  return (1 + std::max(0, n_objects) + 3) / p_.hw.freq_hz + p_.host_link_us * 1e-6;
}

double PerfModelHwTiming::verify_seconds() const { return (1 + 3) / p_.hw.freq_hz + p_.host_link_us * 1e-6; }

}  // namespace specvla::sw
