// Reconfigurable state predictor: bit-accurate model of rtl/state_predictor.v
// and float references of the paper's formulas (docs/numerics.md §9).
//
// Two modes share one subtract -> |.| -> multiply -> adder tree -> compare path:
//   verification: dist = sum_k C[k] * |A[k] - A'[k]|, accept iff dist < T_s
//   state:        D_i  = sum_{x,y,z} (G - O_i)^2,     near  iff D_i <= T_d^2
//                 active iff gripper closed or at least one object is near.
// The host software makes its decisions through predict_state() and verify(),
// so the RTL, this model and sw/ agree on every decision.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "specvla/params.hpp"

namespace specvla::sp {

inline constexpr int DIMS = param::SP_DIMS;
inline constexpr int COORDS = param::SP_COORDS;
inline constexpr int IN_MIN = -(1 << (param::SP_IN_W - 1));
inline constexpr int IN_MAX = (1 << (param::SP_IN_W - 1)) - 1;
inline constexpr uint32_t COEF_MAX = (uint32_t{1} << param::SP_COEF_W) - 1;
inline constexpr uint64_t DIST_MAX = (uint64_t{1} << param::SP_DIST_W) - 1;
inline constexpr uint64_t THR_MAX = (uint64_t{1} << param::SP_THR_W) - 1;
inline constexpr int CNT_MAX = (1 << param::SP_CNT_W) - 1;
// Real value of one LSB of dist_raw in verification mode (2^-(A_FRAC+COEF_FRAC)).
inline constexpr int VERIFY_DIST_FRAC = param::SP_A_FRAC + param::SP_COEF_FRAC;
// Real value of one LSB of the squared distance in state mode, m^2 (2^-2*C_FRAC).
inline constexpr int STATE_DIST_FRAC = 2 * param::SP_C_FRAC;

static_assert(COORDS <= DIMS, "coordinate lanes are a subset of the action lanes");
static_assert(DIMS <= (1 << param::SP_TREE_LVLS), "adder tree too small for DIMS");
static_assert(param::SP_PROD_W == param::SP_IN_W + param::SP_COEF_W, "product width");
static_assert(param::SP_COEF_W >= param::SP_IN_W, "a square must fit the shared multiplier");
static_assert(param::SP_DIST_W == param::SP_PROD_W + param::SP_TREE_LVLS, "tree sum width");
static_assert(param::SP_THR_W == param::SP_DIST_W + 1, "thresholds are one bit above the sum");
static_assert(param::SP_THR_W <= 63, "model holds thresholds in uint64");

using ActionRaw = std::array<int16_t, DIMS>;  // s16 Q1.14 per component
using CoordRaw = std::array<int16_t, 3>;      // s16 Q2.13 metres

// Real configuration of the host software. validate() (called by from_real)
// requires: sigma > 0, a_high > a_low, both bounds inside the action format
// [-2, 2 - 2^-14], t_s >= 0, t_d >= 0, all finite, and every folded coefficient
// c[k] = 1 / (sigma[k] * (a_high[k] - a_low[k])) representable in UQ12.12.
// Anything else: std::invalid_argument naming the field.
struct RealConfig {
  std::array<double, DIMS> a_low{}, a_high{}, sigma{};
  double t_s = 0.0;  // verification threshold (normalized, weighted L1 units)
  double t_d = 0.0;  // proximity threshold on the Euclidean distance, metres
};
void validate(const RealConfig& rc);
double folded_coef(const RealConfig& rc, int k);  // c[k], unrounded

// Raw register values (what the RTL's cfg_* inputs carry) plus the host-side
// clamp bounds used when converting actions.
struct Config {
  std::array<uint32_t, DIMS> coef{};  // u24 UQ12.12: round(c[k] * 2^12)
  uint64_t ts = 0;                    // u44: accept iff dist_raw <  ts
  uint64_t td = 0;                    // u44: near   iff dist_raw <  td
  // Host side only (not RTL registers): actions are clamped to [a_lo, a_hi]
  // (raw Q1.14) before they are sent. Defaults: the whole s16 range.
  std::array<int16_t, DIMS> a_lo = filled(IN_MIN);
  std::array<int16_t, DIMS> a_hi = filled(IN_MAX);
  static Config from_real(const RealConfig& rc);

 private:
  static std::array<int16_t, DIMS> filled(int v) {
    std::array<int16_t, DIMS> a{};
    a.fill(static_cast<int16_t>(v));
    return a;
  }
};

// Threshold and coefficient encodings (numerics.md §9.3). Throw on NaN/negative.
uint64_t encode_ts(double t_s);  // ceil(t_s * 2^26), clamped to THR_MAX
uint64_t encode_td(double t_d);  // floor((t_d * 2^13)^2) + 1 (exact), clamped
uint32_t encode_coef(double c);  // round_half_away(c * 2^12); throws above COEF_MAX

// Input conversions (numerics.md §9.1). Throw on NaN/inf; saturate otherwise.
int16_t action_to_fixed(double a, int16_t lo, int16_t hi);  // round, then clamp to [lo, hi]
int16_t coord_to_fixed(double x);                           // round, saturate to s16
ActionRaw actions_to_fixed(const Config& cfg, const std::array<double, DIMS>& a);
CoordRaw coords_to_fixed(const std::array<double, 3>& x);

struct EnvResult {
  bool active = false;
  int near_count = 0;         // saturates at CNT_MAX
  uint64_t min_dist_raw = 0;  // smallest squared distance, 2^-26 m^2; DIST_MAX if no objects
};
struct VerifyResult {
  bool accept = false;
  bool terminate = false;  // the RTL's termination pulse: equals accept
  uint64_t dist_raw = 0;   // 2^-26 units
  double dist = 0.0;       // dist_raw * 2^-26
};

// Bit-accurate datapath on raw values (what the RTL computes).
uint64_t verify_dist_raw(const Config& cfg, const ActionRaw& predicted, const ActionRaw& expected);
VerifyResult verify_raw(const Config& cfg, const ActionRaw& predicted, const ActionRaw& expected);
uint64_t sq_dist_raw(const CoordRaw& g, const CoordRaw& o);
EnvResult predict_state_raw(const Config& cfg, bool gripper_closed, const CoordRaw& gripper,
                            const std::vector<CoordRaw>& objects);

// Host entry points: convert (clamp/round/saturate), then the raw datapath.
// gripper_state must be -1 (open) or +1 (closed); NaN inputs throw.
EnvResult predict_state(const Config& cfg, int gripper_state, const std::array<double, 3>& gripper,
                        const std::vector<std::array<double, 3>>& objects);
VerifyResult verify(const Config& cfg, const std::array<double, DIMS>& predicted,
                    const std::array<double, DIMS>& expected);

// Float references of the paper's formulas (Algorithm 1; weighted L1 of
// min-max normalized actions, each action first clipped to [A_low, A_high]).
bool predict_state_float(const RealConfig& rc, int gripper_state, const std::array<double, 3>& gripper,
                         const std::vector<std::array<double, 3>>& objects);
double state_distance_float(const std::array<double, 3>& g, const std::array<double, 3>& o);  // metres
double verify_distance_float(const RealConfig& rc, const std::array<double, DIMS>& predicted,
                             const std::array<double, DIMS>& expected);
bool verify_accept_float(const RealConfig& rc, const std::array<double, DIMS>& predicted,
                         const std::array<double, DIMS>& expected);

// Decision-difference bounds (numerics.md §9.6). The fixed-point and float
// decisions can differ only when the float distance lies within epsilon of the
// threshold: |dist_float - t_s| <= verify_epsilon(rc) for verification,
// |distance_float - t_d| <= state_epsilon() (metres) for each object, provided
// every coordinate lies inside the Q2.13 range.
double verify_epsilon(const RealConfig& rc);
double state_epsilon();

}  // namespace specvla::sp
