// Fuzz target: the workload JSON parser (model/src/workload.cpp,
// parse_workload). Contract (model/include/specvla/workload.hpp): every input
// either parses into a workload within the documented ranges or throws
// std::runtime_error naming the origin and the field; any other exception, a
// crash, a sanitizer report or a leak is a bug. A parsed workload must also
// pass the checks its users rely on (layer shapes, hardware configuration).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "specvla/workload.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  specvla::wl::Workload w;
  try {
    w = specvla::wl::parse_workload(text, "<fuzz>");
  } catch (const std::runtime_error&) {
    return 0;  // rejected with a message
  }
  // Accepted: the invariants parse_workload promises.
  if (w.name.empty() || w.tokens < 1 || w.tokens > 65535 || w.layers.empty()) std::abort();
  for (const auto& l : w.layers)
    if (l.k < 1 || l.k > specvla::top::K_MAX || l.m < 1 || l.m > (1 << 20)) std::abort();
  w.hw.top.check();  // throws std::invalid_argument (a bug here) if parse let a bad configuration through
  return 0;
}
