// Checks shared by the accelerator top tests: first mismatch of Y_t, counters
// vs the golden model, RTL cycles vs the performance model.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "specvla/perf_model.hpp"
#include "specvla/top.hpp"
#include "top_harness.hpp"
#include "top_stim.hpp"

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
  return fmt::format("rows {} kblk {} tiles {} grp {} tz {} th {} qm {} qsh {} shift {} refresh {} tile_outer {}",
                     r.rows, r.k_blocks, r.tiles, r.grp_rows, r.pp.tz, r.pp.th, r.pp.qm, r.pp.qsh,
                     r.dy_shift, r.refresh, r.tile_outer);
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

// Block and beat counters against the golden model's residual and streams.
inline void check_counters(const RunResult& r, const StepResult& ref, const LayerRegs& regs,
                           const TopConfig& c, uint64_t seed) {
  const perf::BeatCounts bc = perf::beat_counts(ref.streams, ref.qr, c.lanes);
  const int64_t groups = (regs.rows + regs.grp_rows - 1) / regs.grp_rows;
  const int64_t pre_runs = (regs.tile_outer && groups > 1) ? regs.tiles : 1;
  EXPECT_EQ(r.cnt[BLK_LOW], static_cast<uint32_t>(bc.low * pre_runs)) << "seed " << seed;
  EXPECT_EQ(r.cnt[BLK_HIGH], static_cast<uint32_t>(bc.high * pre_runs)) << "seed " << seed;
  int64_t beats = 0;
  for (int64_t v : bc.beats) beats += v;
  EXPECT_EQ(r.cnt[PE_BEATS], static_cast<uint32_t>(beats * regs.tiles)) << "seed " << seed;
  EXPECT_EQ(r.cnt[CYCLES], r.cnt[PRE_CYC] + r.cnt[WLOAD_CYC] + r.cnt[COMP_CYC]) << "seed " << seed;
}

// Relative error of the performance model (exact beat counts) vs the RTL's
// CYCLES counter; asserts |error| <= tol and prints the comparison. With a
// noisy memory (wait states) both sides are random variables: pass the mean
// and spread of several RTL runs (rtl_sd > 0) and the model's Monte-Carlo
// mean is compared with that mean.
inline double check_perf_cycles(double rtl, double rtl_sd, const StepResult& ref, const LayerRegs& regs,
                                const TopConfig& c, const MemTiming& mt, uint64_t seed, const std::string& tag,
                                int64_t real_cols = -1, double tol = 0.05) {
  const perf::HwConfig hw = hw_of(c, mt);
  const perf::BeatCounts bc = perf::beat_counts(ref.streams, ref.qr, c.lanes);
  const perf::LayerTiming lt = perf::layer_timing(regs, real_cols > 0 ? real_cols : regs.tiles * c.pe_per_line, bc, hw);
  const double err = (static_cast<double>(lt.cycles) - rtl) / rtl;
  const std::string spread = hw.dram.stochastic()
      ? fmt::format(" (means; sd of one run: rtl {:.1f} model {:.1f})", rtl_sd, lt.cycles_sd) : std::string();
  fmt::print("[perf] {} seed {}: rtl {:.1f} model {} (pre {} wload {} comp {}){} err {:+.2f}%\n", tag, seed, rtl,
             lt.cycles, lt.pre_cycles, lt.wload_cycles, lt.comp_cycles, spread, 100 * err);
  EXPECT_LE(std::abs(err), tol) << tag << " seed " << seed << ": " << describe(regs);
  return err;
}

inline double check_perf(const RunResult& r, const StepResult& ref, const LayerRegs& regs,
                         const TopConfig& c, const MemTiming& mt, uint64_t seed, const std::string& tag,
                         int64_t real_cols = -1, double tol = 0.05) {
  fmt::print("[perf] {} seed {}: rtl phases pre {} wload {} comp {}\n", tag, seed, r.cnt[PRE_CYC], r.cnt[WLOAD_CYC],
             r.cnt[COMP_CYC]);
  return check_perf_cycles(r.cnt[CYCLES], 0.0, ref, regs, c, mt, seed, tag, real_cols, tol);
}

// Mean and spread of a sample of cycle counts.
struct CycleStats {
  double mean = 0, sd = 0;
  int runs = 0;
  double se = 0;  // standard error of the mean
};
inline CycleStats stats_of(const std::vector<double>& v);

// Runs run_once() (one RTL run of a layer under a noisy memory, returning its
// CYCLES) at least min_runs times and until the standard error of the mean is
// at most rel_se of the mean (or max_runs, with a warning): the RTL's mean is
// then known well enough to judge a 5 % model error.
template <class F>
CycleStats sample_cycles(F run_once, int min_runs = 16, int max_runs = 128, double rel_se = 0.01) {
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

inline CycleStats stats_of(const std::vector<double>& v) {
  CycleStats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

}  // namespace specvla::top::tb
