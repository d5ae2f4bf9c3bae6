// Golden model of the preprocessing module (model/src/preproc.cpp) against an
// independent plain reference written here from docs/numerics.md §2-6, plus the
// condensed-stream round trip and the double reference / statistics of §8.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "preproc_stim.hpp"
#include "specvla/fixed.hpp"
#include "specvla/preproc.hpp"
#include "tb_seeds.hpp"

using namespace specvla;

namespace {
constexpr int B = param::BLOCK;
static_assert(std::numeric_limits<long double>::digits >= 64, "plain reference needs 64-bit long double");

// Plain reference of §2-4 for one element: round half up of dX*M / 2^SH in long
// double (exact: |dX*M| < 2^32 and the quotient needs at most 32+31 bits), then
// clamp by class. Deliberately written without the shift-and-add of the model.
int64_t plain_code(int64_t dx, uint32_t m, uint32_t sh, int cls) {
  const long double v = static_cast<long double>(dx) * m / std::ldexp(1.0L, static_cast<int>(sh));
  int64_t r = static_cast<int64_t>(std::floor(v + 0.5L));
  const int64_t lo = cls == 2 ? -128 : -8, hi = cls == 2 ? 127 : 7;
  return r < lo ? lo : (r > hi ? hi : r);
}

// Plain reference of a whole frame: classes and codes, no padding tricks (the
// padded columns are treated as explicit zeros).
void plain_reference(const FeatMat& cur, const FeatMat& prev, const PreprocConfig& c, Eigen::MatrixXi& q,
                     Eigen::MatrixXi& cls) {
  const int rows = static_cast<int>(cur.rows()), k = static_cast<int>(cur.cols());
  const int nb = (k + B - 1) / B;
  q.setZero(rows, nb * B);
  cls.setZero(rows, nb);
  for (int n = 0; n < rows; ++n)
    for (int b = 0; b < nb; ++b) {
      int64_t s = 0;
      int64_t d[B];
      for (int e = 0; e < B; ++e) {
        const int col = b * B + e;
        d[e] = col < k ? int64_t{cur(n, col)} - int64_t{prev(n, col)} : 0;
        s += d[e] < 0 ? -d[e] : d[e];
      }
      int cl;
      if (s < int64_t{c.tz})
        cl = 0;
      else if (s > int64_t{c.th})
        cl = 2;
      else
        cl = 1;
      cls(n, b) = cl;
      if (cl == 0) continue;
      for (int e = 0; e < B; ++e) q(n, b * B + e) = static_cast<int>(plain_code(d[e], c.qm, c.qsh, cl));
    }
}

void expect_matches_plain(const FeatMat& cur, const FeatMat& prev, const PreprocConfig& c, const std::string& tag) {
  const QuantizedResidual qr = quantize_residual(cur, prev, c);
  Eigen::MatrixXi q, cls;
  plain_reference(cur, prev, c, q, cls);
  ASSERT_EQ(qr.cols, q.cols()) << tag;
  for (int n = 0; n < qr.rows; ++n) {
    for (int b = 0; b < qr.blocks_per_row(); ++b) {
      ASSERT_EQ(int{qr.cls(n, b)}, cls(n, b)) << tag << " row " << n << " block " << b << " S=" << qr.sum(n, b);
      for (int e = 0; e < B; ++e)
        ASSERT_EQ(qr.q(n, b * B + e), q(n, b * B + e)) << tag << " row " << n << " col " << b * B + e;
    }
  }
}

FeatMat filled(int rows, int cols, int16_t v) { return FeatMat::Constant(rows, cols, v); }

}  // namespace

TEST(PreprocModel, RandomFramesMatchPlainReference) {
  for (uint64_t seed : tb::seeds(1000, 40)) {
    SCOPED_TRACE(fmt::format("seed {} (replay: SPECVLA_SEED={})", seed, seed));
    std::mt19937_64 rng(seed);
    for (int f = 0; f < 4; ++f) {
      const PreprocConfig c = tb::random_config(rng);
      const int rows = 1 + static_cast<int>(rng() % 40), cols = 1 + static_cast<int>(rng() % 300);
      const tb::FramePair fp = tb::random_frames(rng, rows, cols, c);
      expect_matches_plain(fp.cur, fp.prev, c,
                           fmt::format("seed {} frame {} tz={} th={} M={} SH={}", seed, f, c.tz, c.th, c.qm, c.qsh));
    }
  }
}

TEST(PreprocModel, SumsAtThresholds) {
  std::mt19937_64 rng(7);
  const PreprocConfig c{1000, 5000, 1, 4};
  const std::pair<uint32_t, BlockClass> cases[] = {
      {999, BlockClass::Zero}, {1000, BlockClass::Low},  {1001, BlockClass::Low},
      {5000, BlockClass::Low}, {5001, BlockClass::High}, {0, BlockClass::Zero}};
  for (auto [s, want] : cases) {
    tb::FramePair fp{FeatMat::Zero(1, B), FeatMat::Zero(1, B)};
    tb::write_block_with_sum(rng, fp, 0, 0, B, s);
    const QuantizedResidual qr = quantize_residual(fp.cur, fp.prev, c);
    EXPECT_EQ(qr.sum(0, 0), s);
    EXPECT_EQ(qr.cls(0, 0), static_cast<uint8_t>(want)) << "S=" << s;
  }
  // T_z = T_h = T: S < T zero, S = T low, S > T high.
  EXPECT_EQ(classify(99, 100, 100), BlockClass::Zero);
  EXPECT_EQ(classify(100, 100, 100), BlockClass::Low);
  EXPECT_EQ(classify(101, 100, 100), BlockClass::High);
  // T_z > T_h (rejected by the host, accepted by the datapath): zero keeps priority.
  EXPECT_EQ(classify(150, 200, 100), BlockClass::Zero);
  EXPECT_EQ(classify(200, 200, 100), BlockClass::High);
  // T_z = 0 disables zero blocks; T_h = 2^21 - 1 disables high blocks.
  EXPECT_EQ(classify(0, 0, 10), BlockClass::Low);
  EXPECT_EQ(classify(B * 65535u, 0, (1u << 21) - 1), BlockClass::Low);
}

TEST(PreprocModel, ExtremesSaturate) {
  // dX = +65535 everywhere (X_t = 32767, X_{t-1} = -32768) and its negation.
  const FeatMat hi = filled(1, B, 32767), lo = filled(1, B, -32768);
  PreprocConfig c{0, 0, 65535, 0};  // every non-zero block is high, huge products
  auto qr = quantize_residual(hi, lo, c);
  EXPECT_EQ(qr.sum(0, 0), static_cast<uint32_t>(B) * 65535u);  // the largest sum, < 2^21
  EXPECT_EQ(qr.cls(0, 0), static_cast<uint8_t>(BlockClass::High));
  for (int e = 0; e < B; ++e) EXPECT_EQ(qr.q(0, e), 127);
  qr = quantize_residual(lo, hi, c);
  for (int e = 0; e < B; ++e) EXPECT_EQ(qr.q(0, e), -128);
  c.th = static_cast<uint32_t>(param::THR_MAX);  // low instead
  qr = quantize_residual(lo, hi, c);
  EXPECT_EQ(qr.cls(0, 0), static_cast<uint8_t>(BlockClass::Low));
  for (int e = 0; e < B; ++e) EXPECT_EQ(qr.q(0, e), -8);
  // SH = 31 with the largest product: (65535*65535 + 2^30) >> 31 = 2.
  EXPECT_EQ(quant_round(65535, 65535, 31), 2);
  EXPECT_EQ(quant_round(-65535, 65535, 31), -2);
  EXPECT_EQ(quant_round(65535, 65535, 0), int64_t{65535} * 65535);
}

TEST(PreprocModel, RoundHalfUp) {
  // M = 1, SH = 1: x/2 rounded half towards +inf.
  EXPECT_EQ(quant_round(1, 1, 1), 1);    // 0.5 -> 1
  EXPECT_EQ(quant_round(-1, 1, 1), 0);   // -0.5 -> 0
  EXPECT_EQ(quant_round(3, 1, 1), 2);    // 1.5 -> 2
  EXPECT_EQ(quant_round(-3, 1, 1), -1);  // -1.5 -> -1
  EXPECT_EQ(quant_round(-5, 1, 2), -1);  // -1.25 -> -1
  EXPECT_EQ(quant_round(-6, 1, 2), -1);  // -1.5 -> -1
  EXPECT_EQ(quant_round(-7, 1, 2), -2);  // -1.75 -> -2
  EXPECT_EQ(quant_round(12345, 0, 7), 0);  // M = 0
  for (int sh = 0; sh <= 31; ++sh)
    for (int32_t d : {-65535, -4097, -3, -1, 0, 1, 2, 3, 4096, 65535})
      for (uint32_t m : {0u, 1u, 3u, 255u, 40000u, 65535u})
        EXPECT_EQ(std::clamp<int64_t>(quant_round(d, m, static_cast<uint32_t>(sh)), -128, 127),
                  plain_code(d, m, static_cast<uint32_t>(sh), 2))
            << d << " " << m << " " << sh;
}

TEST(PreprocModel, MZeroQuantizesEverythingToZero) {
  std::mt19937_64 rng(3);
  PreprocConfig c{10, 2000, 0, 5};
  const tb::FramePair fp = tb::random_frames(rng, 20, 200, c);
  const auto qr = quantize_residual(fp.cur, fp.prev, c);
  EXPECT_EQ(qr.q.cwiseAbs().maxCoeff(), 0);
  EXPECT_GT((qr.cls.array() != 0).count(), 0);  // classes still come from the sums
}

TEST(PreprocModel, AllZeroInputAndPadding) {
  const PreprocConfig c{1, 100, 1, 0};
  const auto qr = quantize_residual(FeatMat::Zero(3, 33), FeatMat::Zero(3, 33), c);
  EXPECT_EQ(qr.cols, 64);
  EXPECT_EQ((qr.cls.array() == 0).count(), 3 * 2);
  // Padding columns never contribute: a frame of K = 33 equals K = 64 with zeros.
  FeatMat a = filled(2, 33, 100), b = FeatMat::Zero(2, 33);
  FeatMat a64 = FeatMat::Zero(2, 64), b64 = FeatMat::Zero(2, 64);
  a64.leftCols(33) = a;
  const auto q1 = quantize_residual(a, b, c), q2 = quantize_residual(a64, b64, c);
  EXPECT_EQ(q1.q, q2.q);
  EXPECT_EQ(q1.cls, q2.cls);
  EXPECT_EQ(q1.sum, q2.sum);
  EXPECT_EQ(q1.sum(0, 1), 100u);
}

TEST(PreprocModel, HighBlockDecompositionCoversEveryCode) {
  // condense() splits each q8 of a high block into a label-1 beat (q8[3:0],
  // unsigned) and a label-2 beat (q8[7:4], signed): numerics §5. Every q8 in
  // [-128, 127] goes through it (8 high blocks of one row, one lane), and the
  // beats must carry exactly those fields and decode() back to q8.
  constexpr int kCodes = 256, kBlocks = kCodes / B;
  QuantizedResidual qr;
  qr.rows = 1;
  qr.cols = kBlocks * B;
  qr.q.setZero(1, qr.cols);
  qr.cls.setConstant(1, kBlocks, static_cast<uint8_t>(BlockClass::High));
  qr.sum.setZero(1, kBlocks);
  for (int i = 0; i < kCodes; ++i) qr.q(0, i) = i - 128;
  const auto lanes = condense(qr, 1);
  ASSERT_EQ(lanes.size(), 1u);
  ASSERT_EQ(lanes[0].size(), static_cast<size_t>(2 * kBlocks));
  for (int b = 0; b < kBlocks; ++b) {
    const Beat& lo = lanes[0][2 * b];
    const Beat& hi = lanes[0][2 * b + 1];
    ASSERT_EQ(lo.label, LABEL_HI_LO);
    ASSERT_EQ(hi.label, LABEL_HI_HI);
    EXPECT_EQ(lo.bidx, static_cast<uint32_t>(b));
    EXPECT_EQ(hi.bidx, static_cast<uint32_t>(b));
    EXPECT_FALSE(lo.row_last);
    EXPECT_EQ(hi.row_last, b == kBlocks - 1);
    for (int e = 0; e < B; ++e) {
      const int q8 = b * B + e - 128;
      const auto bits = static_cast<uint8_t>(q8);  // two's complement byte
      EXPECT_EQ(lo.code[e], bits & 0xF) << "q8 " << q8;
      EXPECT_EQ(hi.code[e], bits >> 4) << "q8 " << q8;
    }
  }
  const auto d = decode(lanes, qr.rows, qr.cols);
  EXPECT_EQ(d.q, qr.q);
  EXPECT_EQ(d.cls, qr.cls);
}

TEST(PreprocModel, CondenseLabelsAndRowMarkers) {
  // One row of 4 blocks: high, zero, low, zero(row_last for lane 1 with 2 lanes).
  FeatMat cur = FeatMat::Zero(2, 4 * B), prev = FeatMat::Zero(2, 4 * B);
  for (int e = 0; e < B; ++e) {
    cur(0, e) = static_cast<int16_t>(100 * (e - 16));  // block 0: large -> high
    cur(0, 2 * B + e) = static_cast<int16_t>(e % 3);   // block 2: small -> low
  }
  const PreprocConfig c{5, 200, 1, 4};  // step 2^4/256
  const auto qr = quantize_residual(cur, prev, c);
  ASSERT_EQ(qr.cls(0, 0), static_cast<uint8_t>(BlockClass::High));
  ASSERT_EQ(qr.cls(0, 1), static_cast<uint8_t>(BlockClass::Zero));
  ASSERT_EQ(qr.cls(0, 2), static_cast<uint8_t>(BlockClass::Low));
  ASSERT_EQ(qr.cls(0, 3), static_cast<uint8_t>(BlockClass::Zero));
  const auto lanes = condense(qr, 2);
  // lane 0: blocks 0, 2 of row 0 -> [1, 2, 0(row_last)]; row 1 all zero -> [3]
  ASSERT_EQ(lanes[0].size(), 4u);
  EXPECT_EQ(lanes[0][0].label, LABEL_HI_LO);
  EXPECT_FALSE(lanes[0][0].row_last);
  EXPECT_EQ(lanes[0][1].label, LABEL_HI_HI);
  EXPECT_EQ(lanes[0][1].bidx, 0u);
  EXPECT_FALSE(lanes[0][1].row_last);
  EXPECT_EQ(lanes[0][2].label, LABEL_LOW);
  EXPECT_TRUE(lanes[0][2].row_last);
  EXPECT_EQ(lanes[0][3].label, LABEL_MARKER);
  EXPECT_EQ(lanes[0][3].bidx, 2u);
  // lane 1: blocks 1, 3 both zero in both rows -> one marker per row (bidx 3)
  ASSERT_EQ(lanes[1].size(), 2u);
  for (const Beat& b : lanes[1]) {
    EXPECT_EQ(b.label, LABEL_MARKER);
    EXPECT_EQ(b.bidx, 3u);
    EXPECT_TRUE(b.row_last);
    for (auto x : b.code) EXPECT_EQ(x, 0);
  }
  // codes of the high block: element e has q8 = clamp(round(100 (e - 16) / 16))
  for (int e = 0; e < B; ++e) {
    const int q8 = static_cast<int>(plain_code(100 * (e - 16), 1, 4, 2));
    EXPECT_EQ(lanes[0][0].code[e], q8 & 0xF);
    EXPECT_EQ(lanes[0][1].code[e], (q8 >> 4) & 0xF);
  }
  // More lanes than blocks: the unused lanes stay empty.
  const auto wide = condense(qr, 6);
  EXPECT_TRUE(wide[4].empty());
  EXPECT_TRUE(wide[5].empty());
  EXPECT_EQ(wide[1].size(), 2u);  // block 1 is its lane's row_last -> markers
}

TEST(PreprocModel, DecodeInvertsCondense) {
  for (uint64_t seed : tb::seeds(2000, 20)) {
    SCOPED_TRACE(fmt::format("seed {}", seed));
    std::mt19937_64 rng(seed);
    const PreprocConfig c = tb::random_config(rng);
    const int rows = 1 + static_cast<int>(rng() % 30), cols = 1 + static_cast<int>(rng() % 400);
    const tb::FramePair fp = tb::random_frames(rng, rows, cols, c);
    const auto qr = quantize_residual(fp.cur, fp.prev, c);
    for (int lanes : {1, 2, 3, 8, 13}) {
      const auto d = decode(condense(qr, lanes), qr.rows, qr.cols);
      ASSERT_EQ(d.q, qr.q) << "lanes " << lanes;
      ASSERT_EQ(d.cls, qr.cls) << "lanes " << lanes;
    }
  }
}

TEST(PreprocModel, DecodeRejectsMalformedStreams) {
  FeatMat cur = FeatMat::Zero(1, 2 * B), prev = FeatMat::Zero(1, 2 * B);
  for (int e = 0; e < B; ++e) cur(0, e) = 2000;  // block 0 high, block 1 zero
  const auto qr = quantize_residual(cur, prev, PreprocConfig{1, 100, 1, 0});
  const auto good = condense(qr, 1);  // [1, 2, 3]
  ASSERT_EQ(good[0].size(), 3u);
  EXPECT_NO_THROW(decode(good, 1, 2 * B));
  auto bad = good;
  bad[0].erase(bad[0].begin());  // label 2 without label 1
  EXPECT_THROW(decode(bad, 1, 2 * B), std::invalid_argument);
  bad = good;
  bad[0].push_back(good[0][2]);  // duplicated beat
  EXPECT_THROW(decode(bad, 1, 2 * B), std::invalid_argument);
  bad = good;
  bad[0].pop_back();  // row never closed
  EXPECT_THROW(decode(bad, 1, 2 * B), std::invalid_argument);
  bad = good;
  std::swap(bad[0][1], bad[0][2]);  // reordered
  EXPECT_THROW(decode(bad, 1, 2 * B), std::invalid_argument);
}

TEST(PreprocModel, RejectsBadInput) {
  EXPECT_THROW(quantize_residual(FeatMat::Zero(2, 32), FeatMat::Zero(3, 32), {}), std::invalid_argument);
  EXPECT_THROW(check_config(PreprocConfig{1u << 22, 0, 1, 0}, false), std::invalid_argument);
  EXPECT_THROW(check_config(PreprocConfig{0, 0, 65536, 0}, false), std::invalid_argument);
  EXPECT_THROW(check_config(PreprocConfig{0, 0, 1, 32}, false), std::invalid_argument);
  EXPECT_NO_THROW(check_config(PreprocConfig{5, 4, 1, 0}, false));
  EXPECT_THROW(check_config(PreprocConfig{5, 4, 1, 0}, true), std::invalid_argument);
  const RealMat z = RealMat::Zero(1, 32);
  EXPECT_THROW(float_reference(z, z, -1.0, 2.0, 0.1), std::invalid_argument);
  EXPECT_THROW(float_reference(z, z, std::nan(""), 2.0, 0.1), std::invalid_argument);
  EXPECT_THROW(float_reference(z, z, 0.2, 2.0, 0.0), std::invalid_argument);
}

TEST(PreprocModel, FloatReferenceAndStats) {
  // Small smooth residuals with a step that keeps every code in range: the
  // reconstruction error of a non-zero block is at most s/2 plus the feature
  // conversion error (1/512 per frame), and zero blocks lose at most their sum.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const int rows = 64, cols = 96;
  RealMat a(rows, cols), b(rows, cols);
  for (int n = 0; n < rows; ++n)
    for (int k = 0; k < cols; ++k) {
      a(n, k) = u(rng);
      b(n, k) = a(n, k) + ((n % 4 == 0) ? 0.0 : 0.1 * u(rng) * (n % 3));
    }
  const double t_z = 0.2, t_h = 2.0, step = 0.2 / 8;  // |dX| <= 0.1 -> |code| <= 4 in low blocks
  const QuantStep qs = choose_quant_step(step);
  const PreprocConfig c{encode_tz(t_z), encode_th(t_h), qs.m, qs.sh};
  const auto qr = quantize_residual(tb::to_fixed(b), tb::to_fixed(a), c);
  const PreprocStats st = stats(qr, c, b, a, t_z, t_h, step);
  EXPECT_EQ(st.blocks(), int64_t{rows} * 3);
  EXPECT_GT(st.zero, 0);
  EXPECT_GT(st.low, 0);
  const double s = quant_step(c);
  EXPECT_NEAR(s, step, step * 1e-4);
  const auto f = float_reference(b, a, t_z, t_h, step);
  const RealMat rec = dequantize(qr, c);
  double bound_max = 0;
  for (int n = 0; n < rows; ++n)
    for (int blk = 0; blk < 3; ++blk) {
      const double bound = qr.cls(n, blk) == 0 ? f.sum(n, blk) + 1e-12 : s / 2 + 1.0 / 256 + 1e-12;
      bound_max = std::max(bound_max, bound);
      for (int e = 0; e < B; ++e) {
        const double err = std::fabs(rec(n, blk * B + e) - f.dx(n, blk * B + e));
        EXPECT_LE(err, bound) << n << " " << blk << " " << e;
      }
    }
  EXPECT_LE(st.max_abs_err, bound_max);
  EXPECT_GT(st.rms_err, 0.0);
  EXPECT_LE(st.rms_err, st.max_abs_err);
  EXPECT_LE(st.float_max_abs_err, std::max(s / 2, f.sum.maxCoeff()) + 1e-12);
  // Disagreement with the double reference can only come from sums within the
  // conversion error of a threshold; here it is a small fraction.
  EXPECT_LE(st.class_disagree, st.blocks() / 10);
}
