// Random layer stimulus for the accelerator top tests: frames with temporal
// redundancy (most blocks change little, some a lot), random weights, random
// registers within what the RTL accepts.
#pragma once
#include <algorithm>
#include <cstdint>
#include <random>

#include "specvla/pe_array.hpp"
#include "specvla/preproc.hpp"
#include "specvla/top.hpp"

namespace specvla::top::tb {

struct LayerCase {
  FeatMat cur, prev;
  pe::WeightMat w;   // K x M
  pe::WeightMat wp;  // padded
  YMat yprev;
  LayerRegs regs;
  int cols = 0;
};

// A random case for configuration c. Block classes mix zero/low/high; the
// quantizer step is chosen so that low codes are small and high codes use
// most of the 8-bit range; refresh frames appear with probability p_refresh.
inline LayerCase random_case(std::mt19937_64& rng, const TopConfig& c, double p_refresh = 0.2,
                             int max_rows = 6) {
  auto ui = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  LayerCase lc;
  const int rows = ui(1, max_rows);
  const int kb = ui(1, std::min(c.max_k_blocks(), c.lanes * (c.bb_depth / 2)));  // one row must fit
  const int k = kb * param::BLOCK - (ui(0, 3) == 0 ? ui(0, param::BLOCK - 1) : 0);
  lc.cols = ui(1, 3 * c.pe_per_line);
  lc.prev = FeatMat(rows, k);
  lc.cur = FeatMat(rows, k);
  for (int n = 0; n < rows; ++n)
    for (int b = 0; b * param::BLOCK < k; ++b) {
      const int kind = ui(0, 9);  // 0-3 unchanged/tiny, 4-7 small, 8-9 large change
      const int amp = kind < 4 ? 1 : (kind < 8 ? 24 : 3000);
      for (int e = 0; e < param::BLOCK && b * param::BLOCK + e < k; ++e) {
        const int j = b * param::BLOCK + e;
        const int p = ui(-8000, 8000);
        lc.prev(n, j) = static_cast<int16_t>(p);
        const int d = (kind < 2) ? 0 : ui(-amp, amp);
        lc.cur(n, j) = static_cast<int16_t>(std::max(-32768, std::min(32767, p + d)));
      }
    }
  if (ui(0, 9) == 0) lc.cur.setConstant(static_cast<int16_t>(ui(0, 1) ? 32767 : -32768));  // extremes
  lc.w = pe::WeightMat(k, lc.cols);
  for (int i = 0; i < k; ++i)
    for (int m = 0; m < lc.cols; ++m) lc.w(i, m) = static_cast<int16_t>(ui(-32768, 32767));
  PreprocConfig pp;
  pp.tz = static_cast<uint32_t>(ui(0, 400));
  pp.th = pp.tz + static_cast<uint32_t>(ui(0, 4000));
  pp.qm = static_cast<uint32_t>(ui(1, 65535));
  pp.qsh = static_cast<uint32_t>(ui(10, 24));
  const bool refresh = std::uniform_real_distribution<double>(0, 1)(rng) < p_refresh;
  lc.regs = make_regs(rows, kb, lc.cols, pp, ui(0, 3), refresh, c);
  // two of three layers with condensed groups (CTRL.CONDENSED, GRP_ROWS a cap),
  // the others with worst-case groups
  lc.regs.condensed = ui(0, 2) != 0;
  lc.regs.grp_rows = ui(1, lc.regs.condensed ? rows : std::min(rows, max_group_rows(kb, c)));
  // CTRL.OVERLAP (make_regs sets it when two tiles fit) in two of three layers
  lc.regs.overlap = lc.regs.overlap && ui(0, 2) != 0;
  lc.wp = pad_weights(lc.w, kb, lc.regs.tiles, c);
  lc.yprev = YMat(rows, lc.regs.tiles * c.pe_per_line);
  const int64_t ylim = (ui(0, 4) == 0) ? Y_MAX : (int64_t{1} << 40);
  std::uniform_int_distribution<int64_t> yd(-ylim, ylim);
  for (int n = 0; n < rows; ++n)
    for (int m = 0; m < lc.yprev.cols(); ++m) lc.yprev(n, m) = yd(rng);
  return lc;
}

}  // namespace specvla::top::tb
