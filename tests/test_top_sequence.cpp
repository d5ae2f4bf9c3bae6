// End to end: a multi-layer network over a frame sequence, RTL (Vtop_l2p4)
// vs golden model bit for bit at every layer and frame, RTL cycles vs the
// performance model, and the drift of Y_t from the float computation with and
// without periodic refresh frames (docs/numerics.md §10).
#include <random>

#include <gtest/gtest.h>

#include "Vtop_l2p4.h"
#include "specvla/workload.hpp"
#include "top_check.hpp"

using namespace specvla;
using namespace specvla::top::tb;
namespace stb = specvla::tb;

namespace {

wl::Workload small_workload() {
  return wl::load_workload("rtl_small", std::string(SPECVLA_SOURCE_DIR) + "/workloads");
}

// The RTL engine: one harness, one memory, reused for every layer step.
struct RtlEngine {
  TopHarness<Vtop_l2p4> h;
  Memory mem;
  RtlEngine(const std::string& name, const top::TopConfig& c, const MemTiming& mt) : h(name, c), mem(mt) {}
  wl::Engine engine() {
    return [this](const FeatMat& cur, const FeatMat& prev, const pe::WeightMat& wp, const top::YMat& yp,
                  const top::LayerRegs& r, uint64_t* cyc) {
      const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
      if (res.err) throw std::runtime_error("RTL refused the registers: " + describe(r));
      *cyc = res.cnt[CYCLES];
      return res.y;
    };
  }
};

void run(uint64_t seed, bool noisy) {
  wl::Workload w = small_workload();
  w.gen.seed = seed;
  const auto net = wl::make_network(w, seed);
  const auto frames = wl::generate_frames(w.gen, w.tokens, w.layers[0].k);
  MemTiming mt;
  mt.seed = seed;
  mt.latency = 4;
  if (noisy) {
    mt.req_stall = 0.25;
    mt.rsp_gap = 0.25;
    mt.wr_stall = 0.25;
  }
  RtlEngine rtl(fmt::format("top_seq_{}_{}", noisy ? "noisy" : "ideal", seed), w.hw.top, mt);
  const wl::Engine e = rtl.engine();
  w.hw.dram.latency = mt.latency;
  // Wait states as a bandwidth derating: a word per 1 / (1 - p) cycles.
  w.hw.dram.bytes_per_cycle = 64.0 * (1.0 - std::max(mt.req_stall, mt.rsp_gap));
  const wl::SequenceReport rep = wl::run_sequence(w, net, frames, &e);
  if (!rep.mismatch.empty()) FAIL() << "seed " << seed << ": " << rep.mismatch << "; FST " << rtl.h.dut().keep();
  ASSERT_EQ(rep.steps.size(), frames.size() * net.size());
  int64_t zero = 0, low = 0, high = 0;
  double worst = 0;
  for (const auto& s : rep.steps) {
    zero += s.zero;
    low += s.low;
    high += s.high;
    const double err = (static_cast<double>(s.timing.cycles) - s.rtl_cycles) / s.rtl_cycles;
    worst = std::max(worst, std::abs(err));
    // Ideal memory: the 5 % target. Random wait states: the model only knows
    // the derated bandwidth; a loose bound catches gross regressions.
    EXPECT_LE(std::abs(err), noisy ? 0.25 : 0.05) << "frame " << s.frame << " layer " << s.layer << " seed " << seed;
  }
  fmt::print("[seq] seed {} {} memory: {} frames x {} layers bit-exact; blocks zero {} low {} high {}; "
             "max |perf err| {:.2f}%\n", seed, noisy ? "noisy" : "ideal", frames.size(), net.size(), zero, low,
             high, 100 * worst);
  EXPECT_GT(zero, 0) << "the workload should exercise zero blocks";
  EXPECT_GT(low, 0);
  EXPECT_GT(high, 0);
}

TEST(TopSequence, BitExactIdealMemory) {
  for (uint64_t seed : stb::seeds(11, 2)) run(seed, false);
}
TEST(TopSequence, BitExactNoisyMemory) {
  for (uint64_t seed : stb::seeds(21, 2)) run(seed, true);
}

// Model only (long sequence): drift of layer 0's Y_t from the float product
// with no refresh after frame 0 and with a refresh every R = 8 frames. At a
// refresh frame the error is one 8-bit quantization of X_t (no saturation by
// the choice of the shift): |e| <= (s 2^k / 2) max_m sum_k |W[k, m]|.
TEST(TopSequence, DriftAndRefresh) {
  wl::Workload w = small_workload();
  w.layers.resize(1);
  w.gen.count = 40;
  w.gen.drift = 0.02;
  w.gen.sparse = 0.02;
  const auto net = wl::make_network(w, 5);
  const auto frames = wl::generate_frames(w.gen, w.tokens, w.layers[0].k);
  w.refresh_period = 0;
  const auto none = wl::run_sequence(w, net, frames, nullptr);
  w.refresh_period = 8;
  const auto ref8 = wl::run_sequence(w, net, frames, nullptr);
  const auto& l = net[0];
  const RealMat wr = l.w.cast<double>().cwiseAbs() * l.w_step;
  const double colsum = wr.colwise().sum().maxCoeff();
  fmt::print("[drift] frame  rms(no refresh)  rms(R=8)  (relative to rms(y_float))\n");
  for (size_t t = 0; t < frames.size(); ++t) {
    const auto& a = none.steps[t];
    const auto& b = ref8.steps[t];
    if (t % 4 == 0 || t + 1 == frames.size())
      fmt::print("[drift] {:5d}  {:14.5f}  {:8.5f}{}\n", t, a.drift_rms / a.ref_rms, b.drift_rms / b.ref_rms,
                 b.refresh ? "  (refresh)" : "");
    if (b.refresh) {
      const double xmax = frames[t].cwiseAbs().maxCoeff();
      const auto r = wl::refresh_regs(l, w.tokens, xmax + 1.0 / 256, w.hw.top);
      QuantStep q = l.qs;
      q.sh = r.pp.qsh;
      // Half a code step of the refresh quantizer plus half a Q7.8 LSB of the
      // host's feature conversion, per element.
      const double bound = (q.step() / 2 + 1.0 / 512) * colsum;
      EXPECT_LE(b.drift_max, bound) << "frame " << t;
    }
  }
  // Drift accumulates without refresh and is reset by it.
  double max_none = 0, max_r8 = 0;
  for (size_t t = 8; t < frames.size(); ++t) {
    max_none = std::max(max_none, none.steps[t].drift_rms);
    max_r8 = std::max(max_r8, ref8.steps[t].drift_rms);
  }
  fmt::print("[drift] max rms drift over frames 8..{}: no refresh {:.5f}, R=8 {:.5f} (rms y_float {:.4f})\n",
             frames.size() - 1, max_none, max_r8, none.steps.back().ref_rms);
  EXPECT_LT(max_r8, max_none);
}

}  // namespace
