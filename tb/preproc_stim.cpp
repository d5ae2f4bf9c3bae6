#include "preproc_stim.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "specvla/fixed.hpp"

namespace specvla::tb {

namespace {
constexpr int B = param::BLOCK;
constexpr int32_t DMAX = 65535;  // |dX| maximum (numerics §2)

uint32_t uni(std::mt19937_64& rng, uint64_t lo, uint64_t hi) {
  return static_cast<uint32_t>(std::uniform_int_distribution<uint64_t>(lo, hi)(rng));
}
bool coin(std::mt19937_64& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

// Splits a residual dx (|dx| <= 65535) into cur - prev with both in s16.
void put_pair(std::mt19937_64& rng, FramePair& fp, int n, int c, int32_t dx) {
  const int32_t lo = dx >= 0 ? -32768 : -32768 - dx;
  const int32_t hi = dx >= 0 ? 32767 - dx : 32767;
  const int32_t prev = static_cast<int32_t>(uni(rng, 0, static_cast<uint64_t>(hi - lo))) + lo;
  fp.prev(n, c) = static_cast<int16_t>(prev);
  fp.cur(n, c) = static_cast<int16_t>(prev + dx);
}
}  // namespace

PreprocConfig random_config(std::mt19937_64& rng) {
  PreprocConfig c;
  // Thresholds: mostly realistic (a few hundred LSB per block), sometimes corners.
  const uint32_t kind = uni(rng, 0, 9);
  c.tz = uni(rng, 0, 4096);
  c.th = c.tz + uni(rng, 0, 1u << 16);
  if (kind == 0) c.th = c.tz;                                      // T_z = T_h
  if (kind == 1) std::swap(c.tz, c.th), c.tz += 1 + uni(rng, 0, 100);  // T_z > T_h
  if (kind == 2) c.tz = 0;                                         // no zero blocks
  if (kind == 3) c.th = static_cast<uint32_t>(param::THR_MAX);     // no high blocks
  if (kind == 4) c.tz = uni(rng, 0, static_cast<uint32_t>(param::THR_MAX)), c.th = uni(rng, 0, static_cast<uint32_t>(param::THR_MAX));
  // Step: realistic (element magnitudes of tens to thousands of LSB land in a few
  // codes) or raw register corners.
  const uint32_t q = uni(rng, 0, 9);
  if (q < 6) {
    const double s_want = std::ldexp(1.0, static_cast<int>(uni(rng, 0, 14)) - param::X_FRAC) *
                          std::uniform_real_distribution<double>(1.0, 2.0)(rng);
    const QuantStep st = choose_quant_step(s_want);
    c.qm = st.m;
    c.qsh = st.sh;
  } else if (q == 6) {
    c.qm = 0;
    c.qsh = uni(rng, 0, 31);
  } else if (q == 7) {
    c.qm = static_cast<uint32_t>(param::QM_MAX);
    c.qsh = uni(rng, 0, 1) ? 31 : 0;
  } else {
    c.qm = uni(rng, 0, static_cast<uint32_t>(param::QM_MAX));
    c.qsh = uni(rng, 0, 31);
  }
  return c;
}

void write_block_with_sum(std::mt19937_64& rng, FramePair& fp, int n, int c0, int len, uint32_t target) {
  if (len <= 0) return;
  target = std::min<uint32_t>(target, static_cast<uint32_t>(len) * DMAX);
  std::vector<double> w(len);
  double ws = 0;
  for (auto& x : w) ws += (x = coin(rng, 0.2) ? 0.0 : std::uniform_real_distribution<double>(0.0, 1.0)(rng));
  std::vector<int32_t> mag(len, 0);
  uint32_t used = 0;
  if (ws > 0)
    for (int e = 0; e < len; ++e) {
      mag[e] = std::min<int32_t>(DMAX, static_cast<int32_t>(std::floor(target * (w[e] / ws))));
      used += static_cast<uint32_t>(mag[e]);
    }
  // Distribute the remainder (at most a few units per element, or all of it if
  // every weight was zero) onto elements with room.
  int e = static_cast<int>(uni(rng, 0, static_cast<uint64_t>(len - 1)));
  while (used < target) {
    const uint32_t room = static_cast<uint32_t>(DMAX - mag[e]);
    const uint32_t add = std::min(room, target - used);
    mag[e] += static_cast<int32_t>(add);
    used += add;
    e = (e + 1) % len;
  }
  for (int i = 0; i < len; ++i) put_pair(rng, fp, n, c0 + i, coin(rng, 0.5) ? -mag[i] : mag[i]);
}

FramePair random_frames(std::mt19937_64& rng, int rows, int cols, const PreprocConfig& cfg) {
  FramePair fp;
  fp.cur.setZero(rows, cols);
  fp.prev.setZero(rows, cols);
  const int nb = (cols + B - 1) / B;
  const uint32_t smax = static_cast<uint32_t>(B) * DMAX;
  // A few rows are all zero (row markers), whatever the per-block kinds.
  for (int n = 0; n < rows; ++n) {
    const bool zero_row = coin(rng, 0.05);
    for (int b = 0; b < nb; ++b) {
      const int c0 = b * B;
      const int len = std::min(B, cols - c0);
      const uint32_t kind = zero_row ? 0 : uni(rng, 0, 13);
      auto clampt = [&](int64_t t) { return static_cast<uint32_t>(std::clamp<int64_t>(t, 0, smax)); };
      switch (kind) {
        case 0: break;                                             // dX = 0 (also prev = cur = 0)
        case 1: write_block_with_sum(rng, fp, n, c0, len, clampt(cfg.tz)); break;
        case 2: write_block_with_sum(rng, fp, n, c0, len, clampt(int64_t{cfg.tz} - 1)); break;
        case 3: write_block_with_sum(rng, fp, n, c0, len, clampt(cfg.th)); break;
        case 4: write_block_with_sum(rng, fp, n, c0, len, clampt(int64_t{cfg.th} + 1)); break;
        case 5: write_block_with_sum(rng, fp, n, c0, len, cfg.tz ? uni(rng, 0, std::min(cfg.tz, smax) - 1) : 0); break;
        case 6: write_block_with_sum(rng, fp, n, c0, len, uni(rng, std::min(cfg.tz, smax), std::min(std::max(cfg.tz, cfg.th), smax))); break;
        case 7: write_block_with_sum(rng, fp, n, c0, len, uni(rng, std::min(cfg.th, smax), smax)); break;
        case 8:  // full-range extremes: +32767 vs -32768 and the like
          for (int e = 0; e < len; ++e) {
            const uint32_t x = uni(rng, 0, 3);
            fp.cur(n, c0 + e) = static_cast<int16_t>(x & 1 ? 32767 : -32768);
            fp.prev(n, c0 + e) = static_cast<int16_t>(x & 2 ? 32767 : -32768);
          }
          break;
        case 9:  // nonzero features, identical frames: dX = 0
          for (int e = 0; e < len; ++e) fp.cur(n, c0 + e) = fp.prev(n, c0 + e) = static_cast<int16_t>(uni(rng, 0, 65535) - 32768);
          break;
        default:  // uniformly random elements, small or full-range
          for (int e = 0; e < len; ++e) {
            const int32_t span = kind == 10 ? 32767 : (kind == 11 ? 255 : 15);
            fp.cur(n, c0 + e) = static_cast<int16_t>(static_cast<int32_t>(uni(rng, 0, 2 * span)) - span);
            fp.prev(n, c0 + e) = static_cast<int16_t>(static_cast<int32_t>(uni(rng, 0, 2 * span)) - span);
          }
      }
    }
  }
  return fp;
}

std::vector<RealMat> moving_patch_scene(const SceneSpec& s) {
  if (s.frames < 1 || s.rows < 1 || s.cols < 1) throw std::invalid_argument("scene: frames, rows, cols must be >= 1");
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> noise(0.0, s.noise);
  // Static background: a smooth pattern per (row, col), in feature units.
  RealMat bg(s.rows, s.cols);
  for (int n = 0; n < s.rows; ++n)
    for (int c = 0; c < s.cols; ++c) bg(n, c) = 0.5 * std::sin(0.07 * c + 0.31 * n) + 0.25 * std::cos(0.013 * c * (n % 7 + 1));
  const int pw = std::max(1, s.cols / 8), ph = std::max(1, s.rows / 8);
  std::vector<RealMat> out;
  for (int f = 0; f < s.frames; ++f) {
    RealMat x = bg;
    const int pc = (f * s.step) % s.cols, pr = (f * std::max(1, s.step / 4)) % s.rows;
    for (int n = 0; n < ph; ++n)
      for (int c = 0; c < pw; ++c) {
        const int rr = (pr + n) % s.rows, cc = (pc + c) % s.cols;
        x(rr, cc) += 3.0 + 0.5 * std::sin(0.5 * c);
      }
    // A band of rows whose features drift slowly (a lighting change): residual
    // sums of a few tenths per block, i.e. mostly low-precision blocks.
    for (int n = s.rows / 2; n < s.rows / 2 + std::max(1, s.rows / 4) && n < s.rows; ++n)
      for (int c = 0; c < s.cols; ++c) x(n, c) += s.drift * f * (0.5 + 0.5 * std::cos(0.05 * c + n));
    for (int n = 0; n < s.rows; ++n)
      for (int c = 0; c < s.cols; ++c) x(n, c) += noise(rng);
    out.push_back(std::move(x));
  }
  return out;
}

FeatMat to_fixed(const RealMat& x) {
  FeatMat q(x.rows(), x.cols());
  for (Eigen::Index n = 0; n < x.rows(); ++n)
    for (Eigen::Index c = 0; c < x.cols(); ++c) q(n, c) = feature_to_fixed(x(n, c));
  return q;
}

}  // namespace specvla::tb
