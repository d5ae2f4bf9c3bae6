// Small helpers shared by the bench/*.cpp benchmarks.
#pragma once
#include <algorithm>
#include <chrono>
#include <vector>

namespace specvla::bench {

// Median of a non-empty sample (mean of the two middle values for even sizes).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace specvla::bench
