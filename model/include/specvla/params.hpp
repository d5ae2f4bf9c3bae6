// Parameters shared with the RTL (generated from rtl/specvla_params.vh) plus the
// few values derived from them. See docs/numerics.md.
#pragma once
#include <cstdint>

#include "specvla/params_gen.hpp"

namespace specvla::param {
inline constexpr int64_t X_MIN = -(int64_t{1} << (X_W - 1));
inline constexpr int64_t X_MAX = (int64_t{1} << (X_W - 1)) - 1;
inline constexpr int64_t THR_MAX = (int64_t{1} << THR_W) - 1;
inline constexpr int64_t QM_MAX = (int64_t{1} << QM_W) - 1;
inline constexpr int QSH_MAX = (1 << QSH_W) - 1;
inline constexpr int LP_MIN = -(1 << (LP_W - 1));
inline constexpr int LP_MAX = (1 << (LP_W - 1)) - 1;
inline constexpr int HP_MIN = -(1 << (HP_W - 1));
inline constexpr int HP_MAX = (1 << (HP_W - 1)) - 1;
static_assert(BLOCK == (1 << LOG2_BLOCK), "BLOCK must be 2^LOG2_BLOCK");
static_assert(D_W == X_W + 1, "residual is one bit wider than the feature");
static_assert(SUM_W == D_W - 1 + LOG2_BLOCK, "block sum width");
static_assert(THR_W == SUM_W + 1, "thresholds are one bit wider than the sum");
static_assert(HP_W == 2 * LP_W, "a high code splits into two low-width parts");
}  // namespace specvla::param
