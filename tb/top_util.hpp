// Helpers of the accelerator top's harnesses without GoogleTest (also used by
// the specvla_workload command): first mismatch of Y_t, register dump,
// performance-model configuration of a testbench memory, cycle statistics of
// repeated runs.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "specvla/perf_model.hpp"
#include "specvla/top.hpp"
#include "top_mem.hpp"

namespace specvla::top::tb {

inline std::string first_mismatch(const YMat& got, const YMat& want) {
  if (got.rows() != want.rows() || got.cols() != want.cols())
    return fmt::format("shape {}x{} != {}x{}", got.rows(), got.cols(), want.rows(), want.cols());
  for (int n = 0; n < got.rows(); ++n)
    for (int m = 0; m < got.cols(); ++m)
      if (got(n, m) != want(n, m))
        return fmt::format("first mismatch Y[{}][{}]: rtl {} model {}", n, m, got(n, m), want(n, m));
  return {};
}

inline std::string describe(const LayerRegs& r) {
  return fmt::format("rows {} kblk {} tiles {} grp {} tz {} th {} qm {} qsh {} shift {} refresh {} tile_outer {} condensed {} overlap {}",
                     r.rows, r.k_blocks, r.tiles, r.grp_rows, r.pp.tz, r.pp.th, r.pp.qm, r.pp.qsh,
                     r.dy_shift, r.refresh, r.tile_outer, r.condensed, r.overlap);
}

// The block and beat counters (CNT5, CNT6, CNT4) a layer run must end with,
// from the golden model's residual and streams: blocks are counted once per
// preprocessing run (tile-outer order with several groups preprocesses every
// tile again), beats once per tile replay.
struct ExpectedCounters {
  uint32_t blk_low = 0, blk_high = 0, pe_beats = 0;
};
inline ExpectedCounters expected_counters(const StepResult& ref, const LayerRegs& regs, const TopConfig& c) {
  const perf::BeatCounts bc = perf::beat_counts(ref.streams, ref.qr, c.lanes);
  const int64_t groups = static_cast<int64_t>(perf::row_groups(regs, c, bc).size());
  const int64_t pre_runs = (regs.tile_outer && groups > 1) ? regs.tiles : 1;
  int64_t beats = 0;
  for (int64_t v : bc.beats) beats += v;
  return {static_cast<uint32_t>(bc.low * pre_runs), static_cast<uint32_t>(bc.high * pre_runs),
          static_cast<uint32_t>(beats * regs.tiles)};
}

inline perf::HwConfig hw_of(const TopConfig& c, const MemTiming& mt) {
  perf::HwConfig hw;
  hw.top = c;
  hw.dram.latency = mt.latency;
  hw.dram.bytes_per_cycle = mt.bytes_per_cycle;
  hw.dram.req_stall = mt.req_stall;
  hw.dram.rsp_gap = mt.rsp_gap;
  hw.dram.wr_stall = mt.wr_stall;
  hw.dram.name = "testbench";
  hw.dram.trials = 256;  // Monte-Carlo draws with wait states: standard error of the mean < 0.5 %
  return hw;
}

// Mean and spread of a sample of cycle counts.
struct CycleStats {
  double mean = 0, sd = 0;
  int runs = 0;
  double se = 0;  // standard error of the mean
};
inline CycleStats stats_of(const std::vector<double>& v) {
  CycleStats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

// Runs run_once() (one RTL run of a layer under a noisy memory, returning its
// CYCLES) at least min_runs times and until the standard error of the mean is
// at most rel_se of the mean (or max_runs, with a warning): the RTL's mean is
// then known well enough to judge a 2 % model error (4 standard errors).
template <class F>
CycleStats sample_cycles(F run_once, int min_runs = 16, int max_runs = 512, double rel_se = 0.005) {
  std::vector<double> v;
  for (int i = 0; i < max_runs; ++i) {
    v.push_back(run_once(i));
    if (static_cast<int>(v.size()) >= min_runs) {
      const CycleStats s = stats_of(v);
      if (s.sd / std::sqrt(static_cast<double>(v.size())) <= rel_se * s.mean) break;
    }
  }
  CycleStats s = stats_of(v);
  s.runs = static_cast<int>(v.size());
  s.se = s.sd / std::sqrt(static_cast<double>(s.runs));
  if (s.se > rel_se * s.mean)
    fmt::print("[perf] WARNING: after {} runs the RTL mean {:.1f} has a standard error of {:.1f} (> {:.0f} %)\n",
               s.runs, s.mean, s.se, 100 * rel_se);
  return s;
}

}  // namespace specvla::top::tb
