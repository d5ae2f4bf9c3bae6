// Bit-field access on Verilated ports, shared by the harnesses: scalars up to
// 64 bits or VlWide arrays of 32-bit words (anything indexable as uint32_t).
#pragma once
#include <cstdint>
#include <type_traits>

namespace specvla::tb {

template <class T>
void set_bits(T& sig, int off, int width, uint64_t val) {
  if constexpr (std::is_integral_v<T>) {
    const uint64_t mask = (width >= 64 ? ~uint64_t{0} : ((uint64_t{1} << width) - 1)) << off;
    sig = static_cast<T>((static_cast<uint64_t>(sig) & ~mask) | ((val << off) & mask));
  } else {
    for (int i = 0; i < width; ++i) {
      const int b = off + i;
      const uint32_t m = uint32_t{1} << (b % 32);
      if ((val >> i) & 1)
        sig[b / 32] |= m;
      else
        sig[b / 32] &= ~m;
    }
  }
}
template <class T>
uint64_t get_bits(const T& sig, int off, int width) {
  if constexpr (std::is_integral_v<T>) {
    const uint64_t v = static_cast<uint64_t>(sig) >> off;
    return width >= 64 ? v : (v & ((uint64_t{1} << width) - 1));
  } else {
    uint64_t v = 0;
    for (int i = 0; i < width; ++i) {
      const int b = off + i;
      v |= static_cast<uint64_t>((sig[b / 32] >> (b % 32)) & 1u) << i;
    }
    return v;
  }
}
// Fast path for 16-bit aligned fields of wide buses.
template <class T>
void set16(T& sig, int off, uint16_t v) {
  if constexpr (std::is_integral_v<T>) {
    set_bits(sig, off, 16, v);
  } else {
    uint32_t& w = sig[off / 32];
    const int sh = off % 32;  // 0 or 16
    w = (w & ~(uint32_t{0xFFFF} << sh)) | (static_cast<uint32_t>(v) << sh);
  }
}

}  // namespace specvla::tb
