// Bit-field access on Verilated ports, shared by the harnesses: scalars up to
// 64 bits or VlWide arrays of 32-bit words (anything indexable as uint32_t).
#pragma once
#include <algorithm>
#include <cstdint>
#include <type_traits>

namespace specvla::tb {

// Wide buses are accessed a 32-bit word at a time (a field spans at most
// three words); the harnesses call these for every port on every cycle.
template <class T>
void set_bits(T& sig, int off, int width, uint64_t val) {
  if constexpr (std::is_integral_v<T>) {
    const uint64_t mask = (width >= 64 ? ~uint64_t{0} : ((uint64_t{1} << width) - 1)) << off;
    sig = static_cast<T>((static_cast<uint64_t>(sig) & ~mask) | ((val << off) & mask));
  } else {
    while (width > 0) {
      const int sh = off % 32, n = std::min(32 - sh, width);
      const uint32_t mask = (n == 32 ? ~uint32_t{0} : ((uint32_t{1} << n) - 1)) << sh;
      uint32_t& w = sig[off / 32];
      w = (w & ~mask) | ((static_cast<uint32_t>(val) << sh) & mask);
      val >>= n;
      off += n;
      width -= n;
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
    for (int done = 0; done < width;) {
      const int sh = off % 32, n = std::min(32 - sh, width - done);
      const uint32_t part = static_cast<uint32_t>(sig[off / 32]) >> sh;
      const uint64_t bits = n == 32 ? part : (part & ((uint32_t{1} << n) - 1));
      v |= bits << done;
      off += n;
      done += n;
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
