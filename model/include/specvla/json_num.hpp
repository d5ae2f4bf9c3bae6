// Range-checked numbers from nlohmann::json values. nlohmann's get<int>() on a
// float converts with static_cast (undefined behaviour beyond int's range) and
// on a large integer silently wraps; the parsers of the kit (workload JSON,
// --config file, trace header) take integers only through json_int, so a bad
// value is a clear error, never a wrapped or undefined one.
#pragma once
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace specvla {

// v as a T if v is a JSON integer (not a float, not a bool) inside T's range.
template <class T>
std::optional<T> json_int(const nlohmann::json& v) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  if (!v.is_number_integer()) return std::nullopt;
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(std::numeric_limits<T>::max())) return std::nullopt;
    return static_cast<T>(u);
  }
  const auto s = v.get<int64_t>();
  if constexpr (std::is_unsigned_v<T>) {
    if (s < 0 || static_cast<uint64_t>(s) > static_cast<uint64_t>(std::numeric_limits<T>::max())) return std::nullopt;
  } else {
    if (s < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
        s > static_cast<int64_t>(std::numeric_limits<T>::max()))
      return std::nullopt;
  }
  return static_cast<T>(s);
}

// v as T: integers through json_int, floating point from any JSON number,
// strings and bools only from their own JSON type; nullopt otherwise.
template <class T>
std::optional<T> json_value(const nlohmann::json& v) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) return std::nullopt;
    return v.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    return json_int<T>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) return std::nullopt;
    return v.get<T>();
  } else {
    try {
      return v.get<T>();
    } catch (const nlohmann::json::exception&) {
      return std::nullopt;
    }
  }
}

}  // namespace specvla
