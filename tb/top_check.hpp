// Checks shared by the accelerator top tests: first mismatch of Y_t, counters
// vs the golden model, RTL cycles vs the performance model.
#pragma once
#include <cmath>
#include <string>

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
  hw.dram.bytes_per_cycle = 64.0;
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
// CYCLES counter; asserts |error| <= tol and prints the comparison.
inline double check_perf(const RunResult& r, const StepResult& ref, const LayerRegs& regs,
                         const TopConfig& c, const MemTiming& mt, uint64_t seed, const std::string& tag,
                         int64_t real_cols = -1, double tol = 0.05) {
  const perf::HwConfig hw = hw_of(c, mt);
  const perf::BeatCounts bc = perf::beat_counts(ref.streams, ref.qr, c.lanes);
  const perf::LayerTiming lt = perf::layer_timing(regs, real_cols > 0 ? real_cols : regs.tiles * c.pe_per_line, bc, hw);
  const double rtl = r.cnt[CYCLES];
  const double err = (static_cast<double>(lt.cycles) - rtl) / rtl;
  fmt::print("[perf] {} seed {}: rtl {} (pre {} wload {} comp {}) model {} (pre {} wload {} comp {}) err {:+.2f}%\n",
             tag, seed, r.cnt[CYCLES], r.cnt[PRE_CYC], r.cnt[WLOAD_CYC], r.cnt[COMP_CYC], lt.cycles,
             lt.pre_cycles, lt.wload_cycles, lt.comp_cycles, 100 * err);
  EXPECT_LE(std::abs(err), tol) << tag << " seed " << seed << ": " << describe(regs);
  return err;
}

}  // namespace specvla::top::tb
