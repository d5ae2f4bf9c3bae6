// Float <-> fixed-point conversions the host performs before the hardware sees
// anything (docs/numerics.md §1, §3, §4). All of them reject NaN/inf and
// out-of-range values with std::invalid_argument: never a silent wrong result.
#pragma once
#include <cstdint>

namespace specvla {

// Round half away from zero, as std::llround does, with a NaN/inf check.
int64_t round_half_away(double v);

// §1: real feature -> s16 Q7.8, saturating. Throws on NaN/inf.
int16_t feature_to_fixed(double x);
double fixed_to_feature(int64_t x);

// §3: real thresholds -> u22 integers such that the integer comparison on the
// fixed-point block sum equals the real comparison. Throws on negative/NaN.
uint32_t encode_tz(double t_z);
uint32_t encode_th(double t_h);

// §4: one quantization step s = 2^SH / (M * 2^X_FRAC).
struct QuantStep {
  uint32_t m = 1;   // u16
  uint32_t sh = 0;  // u5
  double step() const;  // feature units per code step
};
// Largest SH with M <= 65535. Throws std::invalid_argument if s_want is not
// positive and finite or is out of the representable range.
QuantStep choose_quant_step(double s_want);

}  // namespace specvla
