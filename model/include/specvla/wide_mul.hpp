// Exact 64 x 64 -> 128-bit unsigned product in standard C++ (no compiler
// extension such as unsigned __int128). Used where the model needs an exact
// square of a 53-bit double mantissa (state predictor T_d encoding,
// docs/numerics.md §9.3).
#pragma once
#include <cstdint>

namespace specvla {

struct U128 {
  uint64_t hi = 0;
  uint64_t lo = 0;
};

// Schoolbook product on 32-bit limbs; every partial product and sum fits 64 bits.
constexpr U128 mul_64x64(uint64_t a, uint64_t b) {
  constexpr uint64_t MASK = 0xffffffffu;
  const uint64_t a0 = a & MASK, a1 = a >> 32, b0 = b & MASK, b1 = b >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  // middle column: (p00 >> 32) + low halves of p01 and p10 < 3 * 2^32
  const uint64_t mid = (p00 >> 32) + (p01 & MASK) + (p10 & MASK);
  U128 r;
  r.lo = (mid << 32) | (p00 & MASK);
  r.hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  return r;
}

// (v >> shift) truncated to its low 64 bits; shift >= 128 gives 0.
constexpr uint64_t shr_low64(U128 v, int shift) {
  if (shift <= 0) return v.lo;
  if (shift >= 128) return 0;
  if (shift >= 64) return v.hi >> (shift - 64);
  return (v.lo >> shift) | (v.hi << (64 - shift));
}

}  // namespace specvla
