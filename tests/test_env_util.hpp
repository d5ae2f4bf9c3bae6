// Seeds for the host-software tests (same convention as tb/tb_common.hpp, without Verilator):
//   SPECVLA_SEED=<n>   run exactly this seed;  SPECVLA_SEEDS=<k>  number of seeds.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "specvla/sw/env.hpp"

namespace specvla::sw::test {

inline std::vector<uint64_t> seeds(uint64_t base, uint64_t count) {
  if (const char* s = std::getenv("SPECVLA_SEED"); s && *s) return {std::stoull(s, nullptr, 0)};
  if (const char* c = std::getenv("SPECVLA_SEEDS"); c && *c) count = std::stoull(c, nullptr, 0);
  std::vector<uint64_t> out;
  for (uint64_t i = 0; i < count; ++i) out.push_back(base + i);
  return out;
}

// A small feature size so that the quick tests stay fast.
inline EnvOptions small_opts(int patch_px = 6) {
  EnvOptions o;
  o.features.rows = 16;
  o.features.cols = 64;
  o.features.patch_px = patch_px;
  return o;
}

}  // namespace specvla::sw::test
