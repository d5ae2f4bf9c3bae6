// Test-side stimulus for the PE array: random layers (codes, block classes,
// weights), their condensed per-lane streams written independently from
// docs/numerics.md §6 (not with specvla::condense, so the PE tests do not
// depend on the preprocessing model), and the plain int64 reference product.
#pragma once
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "specvla/pe_array.hpp"

namespace specvla::pe::tb {

using CodeMat = Eigen::Matrix<int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ClassMat = Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
inline constexpr uint8_t kZero = 0, kLow = 1, kHigh = 2;  // block classes

struct Layer {
  LayerShape shape;
  CodeMat q;     // rows x K: q4 / q8 codes, 0 in zero blocks
  ClassMat cls;  // rows x k_blocks
  WeightMat w;   // K x cols
};

// Where a lane's row ends (docs/arch.md "Row ends"):
//   Marker: the §6 stream: row_last on the lane's last block of the row, a
//           label-3 marker when that block is zero;
//   Ride:   row_last on the lane's last payload beat of the row, a marker only
//           when the lane has no payload in the row.
enum class RowEnd { Marker, Ride };

// Striping block b to lane b % lanes.
inline Streams streams_of(const Layer& ly, int lanes, RowEnd re = RowEnd::Marker) {
  constexpr int B = param::BLOCK;
  Streams out(lanes);
  const int nb = ly.shape.k_blocks;
  std::vector<int> last_nz(lanes);
  for (int n = 0; n < ly.shape.rows; ++n) {
    std::fill(last_nz.begin(), last_nz.end(), -1);
    for (int b = 0; b < nb; ++b)
      if (ly.cls(n, b) != kZero) last_nz[b % lanes] = b;
    for (int b = 0; b < nb; ++b) {
      const bool lane_end = b + lanes >= nb;  // no later block of this row in this lane
      const bool last = re == RowEnd::Marker ? lane_end : b == last_nz[b % lanes];
      const bool marker = lane_end && (re == RowEnd::Marker || last_nz[b % lanes] < 0);
      Beat bt;
      bt.bidx = static_cast<uint32_t>(b);
      switch (ly.cls(n, b)) {
        case kZero:
          if (marker) {
            bt.label = LABEL_MARKER;
            bt.row_last = true;
            out[b % lanes].push_back(bt);
          }
          break;
        case kLow:
          for (int e = 0; e < B; ++e) bt.code[e] = static_cast<uint8_t>(ly.q(n, b * B + e) & 0xF);
          bt.label = LABEL_LOW;
          bt.row_last = last;
          out[b % lanes].push_back(bt);
          break;
        default:
          for (int e = 0; e < B; ++e) bt.code[e] = static_cast<uint8_t>(ly.q(n, b * B + e) & 0xF);
          bt.label = LABEL_HI_LO;
          out[b % lanes].push_back(bt);
          for (int e = 0; e < B; ++e) bt.code[e] = static_cast<uint8_t>((ly.q(n, b * B + e) >> 4) & 0xF);
          bt.label = LABEL_HI_HI;
          bt.row_last = last;
          out[b % lanes].push_back(bt);
          break;
      }
    }
  }
  return out;
}

// Plain reference: q (as int64) times W (as int64). No PE arithmetic.
inline OutMat plain_product(const Layer& ly) {
  return ly.q.cast<int64_t>() * ly.w.cast<int64_t>();
}

// Knobs of a random layer. Fractions of zero / low / high blocks; the rest of
// the switches force the edge cases the tests must cover.
struct LayerGen {
  int rows = 8, k_blocks = 6, cols = 10;
  double zero = 0.358, low = 0.593;  // high = 1 - zero - low (paper mix by default)
  double zero_row = 0.1;             // probability a row is all zero
  double high_row = 0.1;             // probability a row is all high
  double w_extreme = 0.2;            // probability a weight is -32768 or 32767
  double q_extreme = 0.2;            // probability a code is at its minimum or maximum
  bool max_magnitude = false;        // every code at its minimum, every weight -32768
};

inline Layer random_layer(std::mt19937_64& rng, const LayerGen& g) {
  constexpr int B = param::BLOCK;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Layer ly;
  ly.shape = LayerShape{g.rows, g.k_blocks, g.cols};
  const int k = g.k_blocks * B;
  ly.q = CodeMat::Zero(g.rows, k);
  ly.cls = ClassMat::Zero(g.rows, g.k_blocks);
  for (int n = 0; n < g.rows; ++n) {
    const double rk = u(rng);
    const int row_kind = rk < g.zero_row ? 0 : rk < g.zero_row + g.high_row ? 1 : 2;
    for (int b = 0; b < g.k_blocks; ++b) {
      uint8_t c = kZero;
      if (row_kind == 1 || g.max_magnitude) {
        c = kHigh;
      } else if (row_kind == 2) {
        const double x = u(rng);
        c = x < g.zero ? kZero : x < g.zero + g.low ? kLow : kHigh;
      }
      ly.cls(n, b) = c;
      if (c == kZero) continue;
      const int lo = c == kLow ? param::LP_MIN : param::HP_MIN;
      const int hi = c == kLow ? param::LP_MAX : param::HP_MAX;
      std::uniform_int_distribution<int> dq(lo, hi);
      for (int e = 0; e < B; ++e) {
        int v = dq(rng);
        if (u(rng) < g.q_extreme) v = (rng() & 1) ? lo : hi;
        if (g.max_magnitude) v = lo;
        ly.q(n, b * B + e) = v;
      }
    }
  }
  ly.w = WeightMat::Zero(k, g.cols);
  std::uniform_int_distribution<int> dw(-32768, 32767);
  for (int i = 0; i < k; ++i)
    for (int m = 0; m < g.cols; ++m) {
      int v = dw(rng);
      if (u(rng) < g.w_extreme) v = (rng() & 1) ? -32768 : 32767;
      if (g.max_magnitude) v = -32768;
      ly.w(i, m) = static_cast<int16_t>(v);
    }
  return ly;
}

}  // namespace specvla::pe::tb
