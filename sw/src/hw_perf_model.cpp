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

double PerfModelHwTiming::cached_seconds(const LinearShape& s, const BlockStats& st) const {
  const Key k{s.n, s.k, s.m, st.zero, st.low, st.high};
  {
    std::lock_guard<std::mutex> lock(cache_->mu);
    if (auto it = cache_->seconds.find(k); it != cache_->seconds.end()) {
      ++cache_->hits;
      return it->second;
    }
  }
  const double t = layer(s, st).seconds;  // outside the lock: the model takes milliseconds
  std::lock_guard<std::mutex> lock(cache_->mu);
  ++cache_->misses;
  cache_->seconds.emplace(k, t);
  return t;
}

std::pair<int64_t, int64_t> PerfModelHwTiming::cache_stats() const {
  std::lock_guard<std::mutex> lock(cache_->mu);
  return {cache_->hits, cache_->misses};
}

double PerfModelHwTiming::svla_seconds(const std::vector<LinearShape>& layers, const BlockStats& stats) const {
  return svla_seconds(layers, std::vector<BlockStats>(layers.size(), stats));
}

double PerfModelHwTiming::svla_seconds(const std::vector<LinearShape>& layers,
                                       const std::vector<BlockStats>& per_layer) const {
  double t = p_.host_link_us * 1e-6;
  // A paper-size call repeats a few layer shapes with the same block mix (224 layers, 7
  // shapes): each distinct (shape, mix) is timed once; the sum is the same as layer by layer.
  struct Seen {
    LinearShape s;
    BlockStats st;
    double seconds;
  };
  std::vector<Seen> seen;
  for (size_t i = 0; i < layers.size(); ++i) {
    const BlockStats st = i < per_layer.size() ? per_layer[i] : BlockStats{0, 0, 1};  // dense: every block high
    const LinearShape& s = layers[i];
    auto it = std::find_if(seen.begin(), seen.end(), [&](const Seen& x) {
      return x.s.n == s.n && x.s.k == s.k && x.s.m == s.m && x.st.zero == st.zero && x.st.low == st.low &&
             x.st.high == st.high;
    });
    if (it == seen.end()) it = seen.insert(seen.end(), Seen{s, st, cached_seconds(s, st)});
    t += it->seconds + p_.regs_per_layer * p_.reg_write_ns * 1e-9;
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

namespace {
// "<dram>, timed on the RTL's one <w>-byte port (<n> would carry the DRAM" (the
// caller closes the parenthesis), or "<c> <w>-byte channels" on a design with
// memory channels: perf::layer_timing times the RTL's request streams (at most
// one request of PortWords words per cycle and channel); port.count only keeps
// the DRAM from being clipped.
std::string memory_text(const PerfHwParams& p) {
  const int ch = p.hw.top.channels;
  return fmt::format("{}, timed on the RTL's {} {}-byte {} ({} would carry the DRAM", p.dram,
                     ch == 1 ? std::string("one") : std::to_string(ch), p.hw.port_width(), ch == 1 ? "port" : "channels",
                     p.hw.port.count);
}
}  // namespace

namespace {
double call_s(const PerfHwParams& p, const std::vector<LinearShape>& layers) {
  return PerfModelHwTiming(p).svla_seconds(layers, paper_block_mix());
}
void carry(PerfHwParams& p) {  // enough memory ports of the RTL's width for the DRAM (perf::PortConfig)
  perf::HwConfig h = p.hw;
  h.dram = perf::dram_preset(p.dram, h.freq_hz);
  p.hw.port.count = h.ports_needed();
}
}  // namespace

HwScenario paper_array_scenario(const std::vector<LinearShape>& layers) {
  HwScenario a;
  a.key = "paper_array";
  a.params.dram = best_dram_preset();
  carry(a.params);
  a.svla_call_s = call_s(a.params, layers);
  a.multipliers = int64_t(a.params.hw.top.lanes) * a.params.hw.top.pe_per_line * 32;
  a.label = fmt::format("paper array ({} lanes x {} PEs, 500 MHz) + {})", a.params.hw.top.lanes,
                        a.params.hw.top.pe_per_line, memory_text(a.params));
  a.source = "array: paper (8192 4-bit multipliers, 500 MHz) = rtl/specvla_params.vh; memory: the fastest "
             "perf::dram_presets() entry with the ports it needs";
  return a;
}

HwScenario design_for_target(const std::vector<LinearShape>& layers, double target_s) {
  // The smallest design-space point (perf::dse_smallest, RTL-timed: every candidate
  // through perf::layer_timing on its dse_array) at the paper's operating point
  // (256 tokens, the paper's block mix, 16-bit weights) meeting the target.
  std::vector<perf::LayerShape> ls;
  for (const auto& l : layers) ls.push_back({l.n, l.k, l.m});
  perf::DseAxes ax;
  ax.zero = {paper_block_mix().zero};
  ax.tokens = {256};
  ax.weight_bits = {16};
  ax.timing = perf::DseTiming::kRtl;
  const auto best = perf::dse_smallest(ls, target_s, ax);
  // None meets it: the most multipliers on the fastest DRAM, as the RTL times it.
  const perf::DsePoint pt = best ? *best
                                 : perf::dse_point(ls, ax.multipliers.back(), ax.zero.front(), 256,
                                                   best_dram_preset(), 16, target_s, ax);
  HwScenario d;
  d.key = "dse";
  d.target_s = target_s;
  d.met = best.has_value();
  d.bound_s = pt.bound_s;
  d.dse_rtl_s = pt.seconds;
  d.multipliers = pt.multipliers;
  d.params.dram = pt.dram;
  // The configuration dse_smallest timed (dse_array's depths and dse_channels'
  // memory channels), so the call below is timed on the same design.
  d.params.hw.top = pt.hw.top;
  carry(d.params);
  d.svla_call_s = call_s(d.params, layers);
  d.label = fmt::format("{} {} multipliers ({} lanes x {} PEs, 500 MHz) + {}; design-space bound {:.1f} ms, RTL-timed "
                        "{:.1f} ms = {:.2f}x its bound)",
                        best ? "smallest RTL-timed design-space point meeting" : "largest design-space point (target "
                                                                               "missed by the RTL's dataflow):",
                        d.multipliers, pt.lanes, pt.pe_per_line, memory_text(d.params), 1e3 * d.bound_s,
                        1e3 * pt.seconds, pt.ratio());
  d.source = fmt::format("perf::dse_smallest, RTL-timed (DseTiming::kRtl; model/, docs/perf_model.md \"Design "
                         "space\") at 256 tokens, the paper's mix, 16-bit weights, target {:.1f} ms; the call timed "
                         "again here with perf::layer_timing plus register writes and the host link",
                         1e3 * target_s);
  // ASSUMPTION: power scales with the multiplier count from the paper's 567.74 mW at 8192.
  const PerfHwParams paper;
  d.params.busy_power_w = paper.busy_power_w * double(d.multipliers) / 8192.0;
  d.params.idle_power_w = 0.1 * d.params.busy_power_w;
  return d;
}

std::vector<HwScenario> hw_scenarios(const std::vector<LinearShape>& layers, double target_s) {
  std::vector<HwScenario> out{paper_array_scenario(layers), design_for_target(layers, target_s)};
  out.back().key = "dse_27ms";
  return out;
}

}  // namespace specvla::sw
