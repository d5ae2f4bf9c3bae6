#include "specvla/fixed.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "specvla/params.hpp"

namespace specvla {

int64_t round_half_away(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("non-finite value {}", v));
  if (std::fabs(v) > 9.0e18) throw std::invalid_argument(fmt::format("value {} out of int64 range", v));
  return std::llround(v);
}

int16_t feature_to_fixed(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument(fmt::format("feature is {} (not finite)", x));
  const double scaled = std::ldexp(x, param::X_FRAC);
  if (scaled >= static_cast<double>(param::X_MAX)) return static_cast<int16_t>(param::X_MAX);
  if (scaled <= static_cast<double>(param::X_MIN)) return static_cast<int16_t>(param::X_MIN);
  return static_cast<int16_t>(std::llround(scaled));
}

double fixed_to_feature(int64_t x) { return std::ldexp(static_cast<double>(x), -param::X_FRAC); }

namespace {
double checked_threshold(double t, const char* name) {
  if (!std::isfinite(t) || t < 0.0)
    throw std::invalid_argument(fmt::format("threshold {} = {} must be finite and >= 0", name, t));
  return std::ldexp(t, param::X_FRAC);
}
uint32_t clamp_thr(double v) {
  if (v >= static_cast<double>(param::THR_MAX)) return static_cast<uint32_t>(param::THR_MAX);
  return static_cast<uint32_t>(v);
}
}  // namespace

uint32_t encode_tz(double t_z) { return clamp_thr(std::ceil(checked_threshold(t_z, "T_z"))); }
uint32_t encode_th(double t_h) { return clamp_thr(std::floor(checked_threshold(t_h, "T_h"))); }

double QuantStep::step() const {
  return std::ldexp(1.0, static_cast<int>(sh) - param::X_FRAC) / static_cast<double>(m);
}

QuantStep choose_quant_step(double s_want) {
  if (!std::isfinite(s_want) || s_want <= 0.0)
    throw std::invalid_argument(fmt::format("quantization step {} must be finite and > 0", s_want));
  const double base = 1.0 / std::ldexp(s_want, param::X_FRAC);  // M / 2^SH
  for (int sh = param::QSH_MAX; sh >= 0; --sh) {
    const double m = std::round(std::ldexp(base, sh));
    if (m <= static_cast<double>(param::QM_MAX)) {
      if (m < 1.0)
        throw std::invalid_argument(fmt::format("quantization step {} too large (M would be 0)", s_want));
      return QuantStep{static_cast<uint32_t>(m), static_cast<uint32_t>(sh)};
    }
  }
  throw std::invalid_argument(fmt::format("quantization step {} too small for a u16 multiplier", s_want));
}

}  // namespace specvla
