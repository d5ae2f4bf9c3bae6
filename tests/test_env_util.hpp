// Helpers of the host-software tests; seeds from tb/tb_seeds.hpp
// (SPECVLA_SEED=<n> runs exactly that seed, SPECVLA_SEEDS=<k> sets the count).
#pragma once
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "specvla/sw/env.hpp"
#include "tb_seeds.hpp"

namespace specvla::sw::test {

using specvla::tb::seeds;

// A small feature size so that the quick tests stay fast.
inline EnvOptions small_opts(int patch_px = 6) {
  EnvOptions o;
  o.features.rows = 16;
  o.features.cols = 64;
  o.features.patch_px = patch_px;
  return o;
}

}  // namespace specvla::sw::test
