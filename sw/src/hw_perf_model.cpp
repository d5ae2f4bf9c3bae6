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

std::string best_dram_preset(double freq_hz) {
  std::string best;
  double bw = -1;
  for (const auto& n : perf::dram_presets()) {
    if (n == "ideal") continue;
    const perf::DramConfig d = perf::dram_preset(n, freq_hz);
    if (d.bytes_per_cycle > bw) bw = d.bytes_per_cycle, best = n;
  }
  return best;
}

BlockStats paper_block_mix() { return {0.358, 0.593, 0.049}; }

std::vector<HwScenario> hw_scenarios(const std::vector<LinearShape>& layers, double target_s) {
  const std::string dram = best_dram_preset();
  auto call_s = [&](const PerfHwParams& p) { return PerfModelHwTiming(p).svla_seconds(layers, paper_block_mix()); };
  std::vector<HwScenario> out;
  HwScenario a;
  a.key = "paper_array";
  a.params.dram = dram;
  a.svla_call_s = call_s(a.params);
  a.multipliers = int64_t(a.params.hw.top.lanes) * a.params.hw.top.pe_per_line * 32;
  a.label = fmt::format("paper array ({} lanes x {} PEs, 500 MHz) + {}", a.params.hw.top.lanes,
                        a.params.hw.top.pe_per_line, dram);
  a.source = "array: paper (8192 4-bit multipliers, 500 MHz) = rtl/specvla_params.vh; memory: the fastest "
             "perf::dram_presets() entry";
  out.push_back(a);
  // Candidates in order of multipliers; the first that meets the target wins.
  struct Cand {
    int lanes, pe;
  };
  std::vector<Cand> cands;
  for (int lanes = 8; lanes <= 1024; lanes *= 2)
    for (int pe : {32, 64, 128, 255}) cands.push_back({lanes, pe});
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) { return x.lanes * x.pe < y.lanes * y.pe; });
  HwScenario d;
  d.key = "dse_27ms";
  d.params.dram = dram;
  bool found = false;
  for (const auto& c : cands) {
    PerfHwParams p;
    p.dram = dram;
    p.hw.top.lanes = c.lanes;
    p.hw.top.pe_per_line = c.pe;
    const double t = call_s(p);
    if (t <= target_s) {
      d.params = p;
      d.svla_call_s = t;
      found = true;
      break;
    }
    d.params = p, d.svla_call_s = t;  // the largest tried, if none meets it
  }
  d.multipliers = int64_t(d.params.hw.top.lanes) * d.params.hw.top.pe_per_line * 32;
  // ASSUMPTION: power scales with the multiplier count from the paper's 567.74 mW at 8192.
  d.params.busy_power_w = a.params.busy_power_w * double(d.multipliers) / double(a.multipliers);
  d.params.idle_power_w = 0.1 * d.params.busy_power_w;
  d.label = fmt::format("{} ({} lanes x {} PEs, 500 MHz) + {}", found ? "smallest array meeting 27 ms" : "largest array tried (27 ms not met)",
                        d.params.hw.top.lanes, d.params.hw.top.pe_per_line, dram);
  d.source = fmt::format("derived here with perf::layer_timing (sw/src/hw_perf_model.cpp hw_scenarios: lanes 8..1024 "
                         "powers of two x 32/64/128/255 PEs, fewest multipliers first, the paper's block mix, target "
                         "{:.0f} ms = the paper's sVLA call); not the model/ design-space table",
                         1e3 * target_s);
  out.push_back(d);
  return out;
}

}  // namespace specvla::sw
