// The Verilated top as a wl::Engine (the sequence runner's layer-step
// callback): one harness reused for every layer step. With a noisy memory
// every step runs with several memory seeds (Y_t must be the same each time)
// until its mean cycles are known to 0.5 % (sample_cycles): the cycles are then
// a random variable and the performance model predicts their mean.
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "specvla/workload.hpp"
#include "top_harness.hpp"
#include "top_util.hpp"

namespace specvla::top::tb {

template <class V>
struct TopEngine {
  TopHarness<V> h;
  MemTiming mt;
  bool noisy;
  uint64_t step = 0;
  int runs = 0;  // RTL layer runs so far
  TopEngine(const std::string& name, const TopConfig& c, const MemTiming& m, bool n, bool trace = true)
      : h(name, c, trace), mt(m), noisy(n) {}
  wl::Engine engine() {
    return [this](const FeatMat& cur, const FeatMat& prev, const pe::WeightMat& wp, const YMat& yp,
                  const LayerRegs& r, uint64_t* cyc) {
      YMat y;
      auto run_once = [&](int i) -> double {
        MemTiming m = mt;
        m.seed = mt.seed * 1000000 + step * 1024 + static_cast<uint64_t>(i);  // 1024 > sample_cycles max_runs
        Memory mem(m);
        const RunResult res = h.run_layer(mem, cur, prev, wp, yp, r);
        if (res.err) throw std::runtime_error("RTL refused the registers: " + describe(r));
        if (i > 0 && res.y != y)
          throw std::runtime_error(fmt::format("Y_t differs between memory seeds (run {}): {}", i, first_mismatch(res.y, y)));
        y = res.y;
        return res.cnt[CYCLES];
      };
      const CycleStats st = noisy ? sample_cycles(run_once) : CycleStats{run_once(0), 0, 1, 0};
      runs += st.runs;
      ++step;
      *cyc = static_cast<uint64_t>(std::llround(st.mean));
      return y;
    };
  }
};

}  // namespace specvla::top::tb
