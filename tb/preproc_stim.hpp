// Stimulus for the preprocessing module: constrained-random frames that hit the
// class boundaries and the saturation corners, random configurations, and a
// feature sequence with temporal redundancy for the demo and the benchmark.
#pragma once
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "specvla/preproc.hpp"

namespace specvla::tb {

struct FramePair {
  FeatMat cur, prev;
};

// Random register values: a mix of realistic steps (codes mostly in range) and
// raw corner values (M = 0, M = 65535, SH = 0, SH = 31, T_z = T_h, T_z > T_h,
// high blocks disabled, zero blocks disabled).
PreprocConfig random_config(std::mt19937_64& rng);

// rows x cols frames (cols need not be a multiple of BLOCK). Each block is drawn
// from a mix of kinds: a sum exactly at T_z, T_z - 1, T_h, T_h + 1, below T_z,
// between, above T_h, full-range extremes (+32767 vs -32768), all-zero, and
// uniformly random elements. Every element pair is inside s16.
FramePair random_frames(std::mt19937_64& rng, int rows, int cols, const PreprocConfig& cfg);

// A residual block with sum |dX| == target (target <= BLOCK * 65535) turned into
// a (cur, prev) pair of s16 elements; written to row n, columns [c0, c0+len).
void write_block_with_sum(std::mt19937_64& rng, FramePair& fp, int n, int c0, int len, uint32_t target);

// A sequence of real feature frames with temporal redundancy: a static
// background pattern, a bright patch that moves by `step` columns per frame
// (and step/4 rows per frame), a band of rows (a quarter of them) drifting by up
// to `drift` per frame, plus small Gaussian noise of std `noise`.
struct SceneSpec {
  int frames = 6, rows = 256, cols = 256;
  int step = 8;          // patch motion per frame, columns
  double noise = 0.002;  // feature units
  double drift = 0.03;   // feature units per frame
  uint64_t seed = 1;
};
std::vector<RealMat> moving_patch_scene(const SceneSpec& spec);

// Real -> Q7.8 frame (numerics §1).
FeatMat to_fixed(const RealMat& x);

// One input block of a lane.
struct LaneIn {
  std::array<int16_t, param::BLOCK> cur{}, prev{};
  uint32_t bidx = 0;
  bool row_last = false;
};
// The per-lane input streams of one frame pair (K padded with zeros), striped
// block b -> lane b % lanes like the accelerator top does.
inline std::vector<std::vector<LaneIn>> lane_inputs(const FeatMat& cur, const FeatMat& prev, int lanes) {
  const int k = static_cast<int>(cur.cols());
  const int nb = padded_cols(k) / param::BLOCK;
  const auto st = stripe(static_cast<int>(cur.rows()), nb, lanes);
  std::vector<std::vector<LaneIn>> out(lanes);
  for (int l = 0; l < lanes; ++l) {
    out[l].reserve(st[l].size());
    for (const LaneBlock& lb : st[l]) {
      LaneIn in;
      in.bidx = lb.bidx;
      in.row_last = lb.row_last;
      for (int e = 0; e < param::BLOCK; ++e) {
        const int c = static_cast<int>(lb.bidx) * param::BLOCK + e;
        in.cur[e] = c < k ? cur(lb.row, c) : int16_t{0};
        in.prev[e] = c < k ? prev(lb.row, c) : int16_t{0};
      }
      out[l].push_back(in);
    }
  }
  return out;
}

}  // namespace specvla::tb
