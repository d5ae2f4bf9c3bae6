// COMP of the accelerator top beside its compute bound, over ResDepth (exact
// performance model, perf::layer_timing from beat counts; docs/arch.md "Where
// COMP's cycles go"). Blocks are drawn i.i.d. from the paper mix (35.8 / 59.3
// / 4.9 % zero / low / high, an assumption of the benchmark), 256 rows, 4
// seeds; hbm2e on the channels and port of the design point; one pass of K
// (the host's K split gives 2048-wide passes for q_proj at 8 x 32). Prints
// COMP / compute bound (real columns) and the busiest lane x tiles / bound
// (lane imbalance and padded columns), the rest being drain and coupling.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "specvla/perf_model.hpp"
#include "specvla/top.hpp"

namespace {
using namespace specvla;

struct Mix {
  double zero = 0.358, low = 0.593;
};

// Beat counts of one i.i.d. layer as the top's block buffer stores it (row
// ends ridden: a lane row without payload keeps one marker).
perf::BeatCounts draw(int rows, int kb, int lanes, uint64_t seed, const Mix& m, std::vector<int64_t>& lane_tot) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  perf::BeatCounts bc;
  bc.rows = rows;
  bc.lanes = lanes;
  bc.kb = kb;
  bc.beats.assign(static_cast<size_t>(rows) * lanes, 0);
  bc.last_high.assign(static_cast<size_t>(rows), 0);
  bc.cls.assign(static_cast<size_t>(rows) * kb, 0);
  lane_tot.assign(static_cast<size_t>(lanes), 0);
  for (int n = 0; n < rows; ++n) {
    std::vector<int64_t> pay(static_cast<size_t>(lanes), 0);
    for (int b = 0; b < kb; ++b) {
      const double x = u(rng);
      const BlockClass c = x < m.zero ? BlockClass::Zero : x < m.zero + m.low ? BlockClass::Low : BlockClass::High;
      bc.cls[static_cast<size_t>(n) * kb + b] = static_cast<uint8_t>(c);
      const int v = c == BlockClass::High ? 2 : c == BlockClass::Low ? 1 : 0;
      pay[static_cast<size_t>(b % lanes)] += v;
      bc.payload += v;
      (c == BlockClass::Zero ? bc.zero : c == BlockClass::Low ? bc.low : bc.high) += 1;
    }
    bc.last_high[static_cast<size_t>(n)] = static_cast<BlockClass>(bc.cls[static_cast<size_t>(n) * kb + kb - 1]) == BlockClass::High;
    for (int l = 0; l < std::min(lanes, kb); ++l) {
      const int64_t e = std::max<int64_t>(pay[static_cast<size_t>(l)], 1);
      bc.beats[static_cast<size_t>(n) * lanes + l] = e;
      lane_tot[static_cast<size_t>(l)] += e;
    }
  }
  return bc;
}

struct Point {
  int lanes, pes, channels, port_words, kb, cols;
};

void sweep(const Point& pt, const std::vector<int>& depths) {
  constexpr int rows = 256, seeds = 4;
  perf::HwConfig hw;
  hw.top.lanes = pt.lanes;
  hw.top.pe_per_line = pt.pes;
  hw.top.channels = pt.channels;
  hw.top.port_words = pt.port_words;
  hw.top.yf_depth = std::max(hw.top.yf_depth, 16 * ((pt.pes + 7) / 8));  // 16 rows of Y words
  hw.dram = perf::dram_preset("hbm2e");
  hw.port.clip = true;
  for (int d : depths) {
    hw.top.res_depth = d;
    double comp = 0, bound = 0, busiest = 0;
    for (int s = 1; s <= seeds; ++s) {
      std::vector<int64_t> tot;
      const perf::BeatCounts bc = draw(rows, pt.kb, pt.lanes, static_cast<uint64_t>(s), Mix{}, tot);
      top::LayerRegs r = top::make_regs(rows, pt.kb, pt.cols, PreprocConfig{}, 0, false, hw.top, true);
      r.overlap = r.tiles > 1 && 2 * top::blocks_per_lane(pt.kb, hw.top) <= hw.top.wb_depth;
      comp += static_cast<double>(perf::layer_timing(r, pt.cols, bc, hw).comp_cycles);
      bound += static_cast<double>(bc.payload) / pt.lanes * pt.cols / pt.pes;
      busiest += static_cast<double>(*std::max_element(tot.begin(), tot.end())) * r.tiles;
    }
    fmt::print("  {:2} x {:3}, K {:5} -> {:5}, ResDepth {:3}: COMP {:9.0f} cycles, compute bound {:9.0f}: {:.3f}x"
               " (busiest lane x tiles {:.3f}x the bound)\n",
               pt.lanes, pt.pes, 32 * pt.kb, pt.cols, d, comp / seeds, bound / seeds, comp / bound, busiest / bound);
  }
}
}  // namespace

int main() {
  fmt::print("bench_top_comp: COMP of the top beside its compute bound (exact model, i.i.d. paper mix, 256 rows, "
             "4 seeds, hbm2e, row ends ridden, fixed lanes)\n");
  sweep({8, 32, 1, 8, 64, 4096}, {4, 8, 16, 32});
  sweep({8, 32, 1, 8, 128, 4096}, {8, 16, 32});
  sweep({16, 192, 8, 8, 128, 4096}, {48, 96, 192});
  return 0;
}
