#include "specvla/preproc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace specvla {

namespace {
constexpr int B = param::BLOCK;

template <class T>
T clampv(T v, T lo, T hi) {
  return std::min(std::max(v, lo), hi);
}
}  // namespace

void check_config(const PreprocConfig& cfg, bool host_rules) {
  if (cfg.tz > param::THR_MAX || cfg.th > param::THR_MAX)
    throw std::invalid_argument(
        fmt::format("thresholds T_z={} T_h={} exceed the u{} registers", cfg.tz, cfg.th, param::THR_W));
  if (cfg.qm > param::QM_MAX)
    throw std::invalid_argument(fmt::format("multiplier M={} exceeds u{}", cfg.qm, param::QM_W));
  if (cfg.qsh > static_cast<uint32_t>(param::QSH_MAX))
    throw std::invalid_argument(fmt::format("shift SH={} exceeds u{}", cfg.qsh, param::QSH_W));
  if (host_rules && cfg.tz > cfg.th)
    throw std::invalid_argument(fmt::format("T_z={} is above T_h={} (must be T_z <= T_h)", cfg.tz, cfg.th));
}

double quant_step(const PreprocConfig& cfg) {
  if (cfg.qm == 0) throw std::invalid_argument("M = 0 has no quantization step");
  return std::ldexp(1.0, static_cast<int>(cfg.qsh) - param::X_FRAC) / static_cast<double>(cfg.qm);
}

int padded_cols(int k) {
  if (k < 0) throw std::invalid_argument("negative column count");
  return (k + B - 1) / B * B;
}

int64_t quant_round(int32_t dx, uint32_t qm, uint32_t qsh) {
  const int64_t p = static_cast<int64_t>(dx) * static_cast<int64_t>(qm);  // s17 * u16 -> s34
  if (qsh == 0) return p;
  const int64_t half = int64_t{1} << (qsh - 1);
  // >> on a negative int64 is an arithmetic shift (floor) in C++20 and on every
  // supported compiler before; the static_assert pins it.
  static_assert((-3 >> 1) == -2, "arithmetic right shift required");
  return (p + half) >> qsh;
}

BlockClass classify(uint32_t sum, uint32_t tz, uint32_t th) {
  if (sum < tz) return BlockClass::Zero;
  if (sum > th) return BlockClass::High;
  return BlockClass::Low;
}

QuantizedResidual quantize_residual(const FeatMat& cur, const FeatMat& prev, const PreprocConfig& cfg) {
  if (cur.rows() != prev.rows() || cur.cols() != prev.cols())
    throw std::invalid_argument(fmt::format("frame shapes differ: {}x{} vs {}x{}", cur.rows(), cur.cols(),
                                            prev.rows(), prev.cols()));
  check_config(cfg, false);
  QuantizedResidual qr;
  qr.rows = static_cast<int>(cur.rows());
  qr.cols = padded_cols(static_cast<int>(cur.cols()));
  const int nb = qr.cols / B;
  if (nb > (1 << param::BIDX_W))
    throw std::invalid_argument(fmt::format("{} blocks per row exceed the {}-bit block index", nb, param::BIDX_W));
  qr.q.setZero(qr.rows, qr.cols);
  qr.cls.setZero(qr.rows, nb);
  qr.sum.setZero(qr.rows, nb);
  const int k = static_cast<int>(cur.cols());
  std::array<int32_t, B> dx{};
  for (int n = 0; n < qr.rows; ++n) {
    for (int b = 0; b < nb; ++b) {
      uint32_t s = 0;
      for (int e = 0; e < B; ++e) {
        const int c = b * B + e;
        dx[e] = c < k ? static_cast<int32_t>(cur(n, c)) - static_cast<int32_t>(prev(n, c)) : 0;  // s17
        s += static_cast<uint32_t>(std::abs(dx[e]));  // u21, never overflows (§3)
      }
      const BlockClass cl = classify(s, cfg.tz, cfg.th);
      qr.sum(n, b) = s;
      qr.cls(n, b) = static_cast<uint8_t>(cl);
      if (cl == BlockClass::Zero) continue;
      const int64_t lo = cl == BlockClass::High ? param::HP_MIN : param::LP_MIN;
      const int64_t hi = cl == BlockClass::High ? param::HP_MAX : param::LP_MAX;
      for (int e = 0; e < B; ++e)
        qr.q(n, b * B + e) = static_cast<int32_t>(clampv<int64_t>(quant_round(dx[e], cfg.qm, cfg.qsh), lo, hi));
    }
  }
  return qr;
}

std::string to_string(const Beat& b) {
  std::string codes;
  for (int e = B - 1; e >= 0; --e) codes += fmt::format("{:x}", b.code[e] & 0xF);
  return fmt::format("{{label={} bidx={} row_last={} data(e{}..e0)={}}}", b.label, b.bidx, b.row_last ? 1 : 0,
                     B - 1, codes);
}

std::vector<std::vector<LaneBlock>> stripe(int rows, int blocks_per_row, int lanes) {
  if (lanes < 1) throw std::invalid_argument("lanes must be >= 1");
  std::vector<std::vector<LaneBlock>> out(lanes);
  for (int n = 0; n < rows; ++n)
    for (int b = 0; b < blocks_per_row; ++b) {
      const int l = b % lanes;
      out[l].push_back(LaneBlock{n, static_cast<uint32_t>(b), b + lanes >= blocks_per_row});
    }
  return out;
}

std::vector<std::vector<Beat>> condense(const QuantizedResidual& qr, int lanes) {
  const auto blocks = stripe(qr.rows, qr.blocks_per_row(), lanes);
  std::vector<std::vector<Beat>> out(lanes);
  for (int l = 0; l < lanes; ++l) {
    for (const LaneBlock& lb : blocks[l]) {
      const auto cl = static_cast<BlockClass>(qr.cls(lb.row, lb.bidx));
      Beat beat;
      beat.bidx = lb.bidx;
      if (cl == BlockClass::Zero) {
        if (!lb.row_last) continue;
        beat.label = LABEL_MARKER;
        beat.row_last = true;
        out[l].push_back(beat);
        continue;
      }
      for (int e = 0; e < B; ++e) beat.code[e] = static_cast<uint8_t>(qr.q(lb.row, lb.bidx * B + e) & 0xF);
      if (cl == BlockClass::Low) {
        beat.label = LABEL_LOW;
        beat.row_last = lb.row_last;
        out[l].push_back(beat);
        continue;
      }
      beat.label = LABEL_HI_LO;
      beat.row_last = false;
      out[l].push_back(beat);
      for (int e = 0; e < B; ++e) beat.code[e] = static_cast<uint8_t>((qr.q(lb.row, lb.bidx * B + e) >> 4) & 0xF);
      beat.label = LABEL_HI_HI;
      beat.row_last = lb.row_last;
      out[l].push_back(beat);
    }
  }
  return out;
}

QuantizedResidual decode(const std::vector<std::vector<Beat>>& lanes, int rows, int cols) {
  if (cols % B != 0) throw std::invalid_argument("decode: cols must be a multiple of BLOCK");
  const int nl = static_cast<int>(lanes.size());
  if (nl < 1) throw std::invalid_argument("decode: no lanes");
  QuantizedResidual qr;
  qr.rows = rows;
  qr.cols = cols;
  const int nb = cols / B;
  qr.q.setZero(rows, cols);
  qr.cls.setZero(rows, nb);
  qr.sum.setZero(rows, nb);
  auto fail = [](int l, size_t i, const std::string& why) {
    throw std::invalid_argument(fmt::format("decode: lane {} beat {}: {}", l, i, why));
  };
  for (int l = 0; l < nl; ++l) {
    const auto& s = lanes[l];
    size_t i = 0;
    const bool lane_used = l < nb;
    for (int n = 0; n < rows && lane_used; ++n) {
      int64_t last_b = -1;
      for (;;) {
        if (i >= s.size()) fail(l, i, fmt::format("stream ends inside row {}", n));
        const Beat& bt = s[i];
        if (static_cast<int>(bt.bidx) >= nb || static_cast<int>(bt.bidx) % nl != l)
          fail(l, i, fmt::format("block index {} does not belong to this lane", bt.bidx));
        if (static_cast<int64_t>(bt.bidx) <= last_b) fail(l, i, fmt::format("block index {} out of order", bt.bidx));
        last_b = bt.bidx;
        const int c0 = static_cast<int>(bt.bidx) * B;
        bool closes = bt.row_last;
        switch (bt.label) {
          case LABEL_LOW:
            qr.cls(n, bt.bidx) = static_cast<uint8_t>(BlockClass::Low);
            for (int e = 0; e < B; ++e) qr.q(n, c0 + e) = (bt.code[e] & 0x8) ? bt.code[e] - 16 : bt.code[e];
            ++i;
            break;
          case LABEL_HI_LO: {
            if (bt.row_last) fail(l, i, "label 1 carries row_last");
            if (i + 1 >= s.size() || s[i + 1].label != LABEL_HI_HI || s[i + 1].bidx != bt.bidx)
              fail(l, i, "label 1 not followed by its label 2");
            const Beat& h = s[i + 1];
            qr.cls(n, bt.bidx) = static_cast<uint8_t>(BlockClass::High);
            for (int e = 0; e < B; ++e) {
              const int hi = (h.code[e] & 0x8) ? h.code[e] - 16 : h.code[e];
              qr.q(n, c0 + e) = 16 * hi + (bt.code[e] & 0xF);
            }
            closes = h.row_last;
            i += 2;
            break;
          }
          case LABEL_MARKER:
            if (!bt.row_last) fail(l, i, "row marker without row_last");
            for (int e = 0; e < B; ++e)
              if (bt.code[e] != 0) fail(l, i, "row marker with non-zero data");
            ++i;
            break;
          default:
            fail(l, i, fmt::format("unexpected label {}", bt.label));
        }
        if (closes) break;
      }
    }
    if (i != s.size()) fail(l, i, fmt::format("{} beats left over after {} rows", s.size() - i, rows));
  }
  return qr;
}

FloatResidual float_reference(const RealMat& cur, const RealMat& prev, double t_z, double t_h, double step) {
  if (cur.rows() != prev.rows() || cur.cols() != prev.cols())
    throw std::invalid_argument("float_reference: frame shapes differ");
  if (!(std::isfinite(t_z) && std::isfinite(t_h) && t_z >= 0 && t_h >= 0))
    throw std::invalid_argument("float_reference: thresholds must be finite and >= 0");
  if (!(std::isfinite(step) && step > 0)) throw std::invalid_argument("float_reference: step must be > 0");
  FloatResidual f;
  const int rows = static_cast<int>(cur.rows());
  const int k = static_cast<int>(cur.cols());
  const int cols = padded_cols(k);
  const int nb = cols / B;
  f.dx.setZero(rows, cols);
  f.dx.leftCols(k) = cur - prev;
  f.sum.setZero(rows, nb);
  f.cls.setZero(rows, nb);
  f.rec.setZero(rows, cols);
  for (int n = 0; n < rows; ++n)
    for (int b = 0; b < nb; ++b) {
      const double s = f.dx.row(n).segment(b * B, B).cwiseAbs().sum();
      f.sum(n, b) = s;
      BlockClass cl = BlockClass::Low;
      if (s < t_z)
        cl = BlockClass::Zero;
      else if (s > t_h)
        cl = BlockClass::High;
      f.cls(n, b) = static_cast<uint8_t>(cl);
      if (cl == BlockClass::Zero) continue;
      const double lim_lo = cl == BlockClass::High ? param::HP_MIN : param::LP_MIN;
      const double lim_hi = cl == BlockClass::High ? param::HP_MAX : param::LP_MAX;
      for (int e = 0; e < B; ++e) {
        const double c = clampv(std::floor(f.dx(n, b * B + e) / step + 0.5), lim_lo, lim_hi);
        f.rec(n, b * B + e) = c * step;
      }
    }
  return f;
}

RealMat dequantize(const QuantizedResidual& qr, const PreprocConfig& cfg) {
  if (cfg.qm == 0) return RealMat::Zero(qr.rows, qr.cols);
  return qr.q.cast<double>() * quant_step(cfg);
}

PreprocStats stats(const QuantizedResidual& qr, const PreprocConfig& cfg, const RealMat& cur_f,
                   const RealMat& prev_f, double t_z, double t_h, double step) {
  if (cur_f.rows() != qr.rows || padded_cols(static_cast<int>(cur_f.cols())) != qr.cols)
    throw std::invalid_argument("stats: real frames do not match the quantized residual's shape");
  PreprocStats st;
  for (int n = 0; n < qr.rows; ++n)
    for (int b = 0; b < qr.blocks_per_row(); ++b) switch (static_cast<BlockClass>(qr.cls(n, b))) {
        case BlockClass::Zero: ++st.zero; break;
        case BlockClass::Low: ++st.low; break;
        default: ++st.high; break;
      }
  const FloatResidual f = float_reference(cur_f, prev_f, t_z, t_h, step);
  const RealMat err = (dequantize(qr, cfg) - f.dx).cwiseAbs();
  const RealMat ferr = (f.rec - f.dx).cwiseAbs();
  const double n_el = static_cast<double>(std::max<Eigen::Index>(1, err.size()));
  st.max_abs_err = err.size() ? err.maxCoeff() : 0.0;
  st.rms_err = std::sqrt(err.array().square().sum() / n_el);
  st.float_max_abs_err = ferr.size() ? ferr.maxCoeff() : 0.0;
  st.float_rms_err = std::sqrt(ferr.array().square().sum() / n_el);
  st.class_disagree = (f.cls.array() != qr.cls.array()).count();
  return st;
}

}  // namespace specvla
