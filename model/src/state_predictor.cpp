#include "specvla/state_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "specvla/wide_mul.hpp"

namespace specvla::sp {

namespace {

constexpr double A_LSB = 1.0 / (1 << param::SP_A_FRAC);  // 2^-14
constexpr double C_LSB = 1.0 / (1 << param::SP_C_FRAC);  // 2^-13
constexpr double A_REAL_MIN = IN_MIN * A_LSB;
constexpr double A_REAL_MAX = IN_MAX * A_LSB;

void check_finite(double v, const char* what, int k) {
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("state predictor: {}[{}] = {} is not finite", what, k, v));
}

// Scale by 2^frac, round half away from zero, saturate to s16. NaN/inf throw.
// Called per control step, so no libm: the scaling is an exact multiplication
// by a power of two, and |s| < 2^15 makes the truncation and the fraction exact
// (same result as std::llround, checked by the model tests).
int32_t scale_round_sat(double v, int frac, const char* what, int k) {
  check_finite(v, what, k);
  const double s = v * static_cast<double>(1 << frac);
  if (s >= IN_MAX) return IN_MAX;
  if (s <= IN_MIN) return IN_MIN;
  const auto t = static_cast<int32_t>(s);  // toward zero
  const double f = s - t;                   // exact, in (-1, 1)
  return t + (f >= 0.5) - (f <= -0.5);
}

double clip(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

}  // namespace

double folded_coef(const RealConfig& rc, int k) { return 1.0 / (rc.sigma.at(k) * (rc.a_high.at(k) - rc.a_low.at(k))); }

void validate(const RealConfig& rc) {
  for (int k = 0; k < DIMS; ++k) {
    const double lo = rc.a_low[k], hi = rc.a_high[k], s = rc.sigma[k];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(s))
      throw std::invalid_argument(fmt::format(
          "state predictor config: dimension {} has a non-finite value (a_low {}, a_high {}, sigma {})", k, lo, hi, s));
    if (!(s > 0.0)) throw std::invalid_argument(fmt::format("state predictor config: sigma[{}] = {} must be > 0", k, s));
    if (!(hi > lo))
      throw std::invalid_argument(
          fmt::format("state predictor config: a_high[{}] = {} must exceed a_low[{}] = {}", k, hi, k, lo));
    if (lo < A_REAL_MIN || hi > A_REAL_MAX)
      throw std::invalid_argument(fmt::format(
          "state predictor config: bounds [{}, {}] of dimension {} leave the Q1.14 action range [{}, {}]", lo, hi, k,
          A_REAL_MIN, A_REAL_MAX));
    const double c = folded_coef(rc, k);
    if (!std::isfinite(c) || std::llround(std::ldexp(c, param::SP_COEF_FRAC)) > static_cast<int64_t>(COEF_MAX))
      throw std::invalid_argument(fmt::format(
          "state predictor config: coefficient 1/(sigma*(a_high-a_low)) = {} of dimension {} exceeds the UQ12.12 "
          "maximum {}",
          c, k, std::ldexp(static_cast<double>(COEF_MAX), -param::SP_COEF_FRAC)));
  }
  if (!std::isfinite(rc.t_s) || rc.t_s < 0.0)
    throw std::invalid_argument(fmt::format("state predictor config: t_s = {} must be finite and >= 0", rc.t_s));
  if (!std::isfinite(rc.t_d) || rc.t_d < 0.0)
    throw std::invalid_argument(fmt::format("state predictor config: t_d = {} must be finite and >= 0 (metres)", rc.t_d));
}

uint64_t encode_ts(double t_s) {
  if (!std::isfinite(t_s) || t_s < 0.0) throw std::invalid_argument(fmt::format("T_s = {} must be finite and >= 0", t_s));
  const double v = std::ceil(std::ldexp(t_s, VERIFY_DIST_FRAC));  // exact: power-of-two scaling
  return v >= static_cast<double>(THR_MAX) ? THR_MAX : static_cast<uint64_t>(v);
}

uint64_t encode_td(double t_d) {
  if (!std::isfinite(t_d) || t_d < 0.0) throw std::invalid_argument(fmt::format("T_d = {} must be finite and >= 0", t_d));
  const double x = std::ldexp(t_d, param::SP_C_FRAC);  // exact
  if (x >= std::ldexp(1.0, (param::SP_THR_W + 1) / 2)) return THR_MAX;  // x^2 >= 2^44 > THR_MAX
  if (x == 0.0) return 1;
  // x = M * 2^E with M a 53-bit integer; floor(x^2) = (M^2) >> -2E, exact in 128 bits
  // (portable product, specvla/wide_mul.hpp).
  int e = 0;
  const double m = std::frexp(x, &e);
  const auto mant = static_cast<uint64_t>(std::ldexp(m, 53));
  const int shift = -2 * (e - 53);  // > 0 because x < 2^22
  const uint64_t fl = shr_low64(mul_64x64(mant, mant), shift);  // < 2^44: the high bits are zero
  return std::min<uint64_t>(fl + 1, THR_MAX);
}

uint32_t encode_coef(double c) {
  if (!std::isfinite(c) || c < 0.0) throw std::invalid_argument(fmt::format("coefficient {} must be finite and >= 0", c));
  const double v = std::ldexp(c, param::SP_COEF_FRAC);
  if (v >= static_cast<double>(COEF_MAX) + 0.5)
    throw std::invalid_argument(fmt::format("coefficient {} exceeds the UQ12.12 maximum", c));
  return static_cast<uint32_t>(std::llround(v));
}

Config Config::from_real(const RealConfig& rc) {
  validate(rc);
  Config cfg;
  for (int k = 0; k < DIMS; ++k) {
    cfg.coef[k] = encode_coef(folded_coef(rc, k));
    cfg.a_lo[k] = static_cast<int16_t>(scale_round_sat(rc.a_low[k], param::SP_A_FRAC, "a_low", k));
    cfg.a_hi[k] = static_cast<int16_t>(scale_round_sat(rc.a_high[k], param::SP_A_FRAC, "a_high", k));
  }
  cfg.ts = encode_ts(rc.t_s);
  cfg.td = encode_td(rc.t_d);
  return cfg;
}

int16_t action_to_fixed(double a, int16_t lo, int16_t hi) {
  const int32_t v = scale_round_sat(a, param::SP_A_FRAC, "action", 0);
  return static_cast<int16_t>(std::min<int32_t>(std::max<int32_t>(v, lo), hi));
}

int16_t coord_to_fixed(double x) { return static_cast<int16_t>(scale_round_sat(x, param::SP_C_FRAC, "coordinate", 0)); }

ActionRaw actions_to_fixed(const Config& cfg, const std::array<double, DIMS>& a) {
  ActionRaw r{};
  for (int k = 0; k < DIMS; ++k) {
    check_finite(a[k], "action", k);
    r[k] = action_to_fixed(a[k], cfg.a_lo[k], cfg.a_hi[k]);
  }
  return r;
}

CoordRaw coords_to_fixed(const std::array<double, 3>& x) {
  CoordRaw r{};
  for (int k = 0; k < 3; ++k) {
    check_finite(x[k], "coordinate", k);
    r[k] = coord_to_fixed(x[k]);
  }
  return r;
}

uint64_t verify_dist_raw(const Config& cfg, const ActionRaw& p, const ActionRaw& e) {
  uint64_t sum = 0;  // < 7 * 2^16 * 2^24 < 2^43: cannot overflow (numerics.md §9.5)
  for (int k = 0; k < DIMS; ++k) {
    const int32_t d = int32_t{p[k]} - int32_t{e[k]};
    const auto mag = static_cast<uint64_t>(d < 0 ? -d : d);
    sum += mag * cfg.coef[k];
  }
  return sum;
}

VerifyResult verify_raw(const Config& cfg, const ActionRaw& p, const ActionRaw& e) {
  VerifyResult r;
  r.dist_raw = verify_dist_raw(cfg, p, e);
  r.accept = r.dist_raw < cfg.ts;
  r.terminate = r.accept;
  r.dist = static_cast<double>(r.dist_raw) / static_cast<double>(uint64_t{1} << VERIFY_DIST_FRAC);  // exact
  return r;
}

uint64_t sq_dist_raw(const CoordRaw& g, const CoordRaw& o) {
  uint64_t sum = 0;
  for (int k = 0; k < 3; ++k) {
    const int64_t d = int64_t{o[k]} - int64_t{g[k]};
    sum += static_cast<uint64_t>(d * d);
  }
  return sum;
}

namespace {
// One object beat of the state transaction: comparator, saturating counter, min.
void add_object(EnvResult& r, const Config& cfg, uint64_t d) {
  if (d < cfg.td && r.near_count < CNT_MAX) ++r.near_count;
  r.min_dist_raw = std::min(r.min_dist_raw, d);
}
EnvResult empty_env() {
  EnvResult r;
  r.min_dist_raw = DIST_MAX;
  return r;
}
}  // namespace

EnvResult predict_state_raw(const Config& cfg, bool gripper_closed, const CoordRaw& g,
                            const std::vector<CoordRaw>& objects) {
  EnvResult r = empty_env();
  for (const auto& o : objects) add_object(r, cfg, sq_dist_raw(g, o));
  r.active = gripper_closed || r.near_count > 0;  // the OR gate
  return r;
}

namespace {
bool gripper_closed_of(int gripper_state) {
  if (gripper_state != -1 && gripper_state != 1)
    throw std::invalid_argument(
        fmt::format("state predictor: gripper_state = {} must be -1 (open) or +1 (closed)", gripper_state));
  return gripper_state == 1;
}
}  // namespace

EnvResult predict_state(const Config& cfg, int gripper_state, const std::array<double, 3>& gripper,
                        const std::vector<std::array<double, 3>>& objects) {
  const bool closed = gripper_closed_of(gripper_state);
  const CoordRaw g = coords_to_fixed(gripper);
  EnvResult r = empty_env();  // as predict_state_raw, converting on the fly (no vector copy)
  for (const auto& obj : objects) add_object(r, cfg, sq_dist_raw(g, coords_to_fixed(obj)));
  r.active = closed || r.near_count > 0;
  return r;
}

VerifyResult verify(const Config& cfg, const std::array<double, DIMS>& predicted,
                    const std::array<double, DIMS>& expected) {
  return verify_raw(cfg, actions_to_fixed(cfg, predicted), actions_to_fixed(cfg, expected));
}

double state_distance_float(const std::array<double, 3>& g, const std::array<double, 3>& o) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) s += (g[k] - o[k]) * (g[k] - o[k]);
  return std::sqrt(s);
}

bool predict_state_float(const RealConfig& rc, int gripper_state, const std::array<double, 3>& gripper,
                         const std::vector<std::array<double, 3>>& objects) {
  const bool closed = gripper_closed_of(gripper_state);
  int n = 0;
  for (const auto& o : objects) {
    double d2 = 0.0;  // the paper's D_i = sum (G_c - O_c)^2, compared with T_d^2
    for (int k = 0; k < 3; ++k) d2 += (gripper[k] - o[k]) * (gripper[k] - o[k]);
    if (d2 <= rc.t_d * rc.t_d) ++n;
  }
  return !(!closed && n < 1);
}

double verify_distance_float(const RealConfig& rc, const std::array<double, DIMS>& p,
                             const std::array<double, DIMS>& e) {
  double d = 0.0;
  for (int k = 0; k < DIMS; ++k) {
    check_finite(p[k], "predicted", k);
    check_finite(e[k], "expected", k);
    const double lo = rc.a_low[k], hi = rc.a_high[k];
    const double np = (clip(p[k], lo, hi) - lo) / (hi - lo);
    const double ne = (clip(e[k], lo, hi) - lo) / (hi - lo);
    d += (1.0 / rc.sigma[k]) * std::fabs(np - ne);
  }
  return d;
}

bool verify_accept_float(const RealConfig& rc, const std::array<double, DIMS>& p, const std::array<double, DIMS>& e) {
  return verify_distance_float(rc, p, e) < rc.t_s;
}

double verify_epsilon(const RealConfig& rc) {
  // Per dimension: |C D - c d| <= |C - c| |D| + c |D - d|
  //   |C - c| <= 2^-13 (coefficient rounding), |D| <= range + 2^-14,
  //   |D - d| <= 2^-14 (two input roundings of half an LSB each).
  double eps = 0.0;
  for (int k = 0; k < DIMS; ++k) {
    const double range = rc.a_high[k] - rc.a_low[k];
    eps += std::ldexp(range + A_LSB, -(param::SP_COEF_FRAC + 1)) + folded_coef(rc, k) * A_LSB;
  }
  return eps;
}

double state_epsilon() {
  // Each coordinate rounds by <= half an LSB, so each difference is off by <= one
  // LSB and the difference vector by <= sqrt(3) LSB (triangle inequality).
  return std::sqrt(3.0) * C_LSB;
}

}  // namespace specvla::sp
