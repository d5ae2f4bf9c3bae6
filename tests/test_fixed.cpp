// Host-side conversions of docs/numerics.md §1, §3, §4.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "specvla/fixed.hpp"
#include "specvla/params.hpp"

using namespace specvla;

TEST(Fixed, FeatureRoundsHalfAwayAndSaturates) {
  EXPECT_EQ(feature_to_fixed(1.0), 256);
  EXPECT_EQ(feature_to_fixed(1.5 / 256), 2);     // 1.5 LSB -> 2
  EXPECT_EQ(feature_to_fixed(-1.5 / 256), -2);   // -1.5 LSB -> -2
  EXPECT_EQ(feature_to_fixed(1e9), 32767);
  EXPECT_EQ(feature_to_fixed(-1e9), -32768);
  EXPECT_THROW(feature_to_fixed(std::nan("")), std::invalid_argument);
  EXPECT_THROW(feature_to_fixed(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(Fixed, ThresholdEncodingMatchesRealComparison) {
  // For every integer sum S near the threshold the integer comparison must equal
  // the real comparison S/256 < t (zero) and S/256 > t (high).
  for (double t : {0.0, 0.2, 0.5, 2.0, 1.0 / 256, 3.14159, 100.0}) {
    const uint32_t tz = encode_tz(t), th = encode_th(t);
    const int64_t c = static_cast<int64_t>(t * 256);
    for (int64_t s = std::max<int64_t>(0, c - 3); s <= c + 3; ++s) {
      EXPECT_EQ(s < tz, s / 256.0 < t) << "t=" << t << " S=" << s;
      EXPECT_EQ(s > th, s / 256.0 > t) << "t=" << t << " S=" << s;
    }
  }
  EXPECT_EQ(encode_th(1e12), static_cast<uint32_t>(param::THR_MAX));
  EXPECT_THROW(encode_tz(-0.1), std::invalid_argument);
  EXPECT_THROW(encode_th(std::nan("")), std::invalid_argument);
}

TEST(Fixed, QuantStepIsClosestAndInRange) {
  for (double s : {1.0 / 256, 0.01, 0.05, 0.1, 0.25, 1.0, 7.3}) {
    const QuantStep q = choose_quant_step(s);
    EXPECT_GE(q.m, 1u);
    EXPECT_LE(q.m, static_cast<uint32_t>(param::QM_MAX));
    EXPECT_LE(q.sh, static_cast<uint32_t>(param::QSH_MAX));
    EXPECT_NEAR(q.step(), s, s * 1e-4) << "s=" << s;
    // SH is the largest that fits: doubling M would overflow u16 (or SH is max).
    if (q.sh < static_cast<uint32_t>(param::QSH_MAX)) {
      EXPECT_GE(q.m, 32767u) << "s=" << s;
    }
  }
  EXPECT_THROW(choose_quant_step(0.0), std::invalid_argument);
  EXPECT_THROW(choose_quant_step(-1.0), std::invalid_argument);
  EXPECT_THROW(choose_quant_step(std::nan("")), std::invalid_argument);
  EXPECT_THROW(choose_quant_step(1e-12), std::invalid_argument);
}
