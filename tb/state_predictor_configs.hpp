// Example real configuration shared by the state predictor tests.
#pragma once
#include "specvla/state_predictor.hpp"

namespace specvla::tb::sp {

// Assumed robot bounds (+-5 cm and +-0.25 rad per step, gripper in [-1, 1]) and
// assumed sigmas 0.10 .. 0.28 of the normalized dimensions (the paper gives no
// values); the paper's thresholds T_s = 5 and T_d = 0.2 m.
inline specvla::sp::RealConfig example_config() {
  specvla::sp::RealConfig rc;
  for (int k = 0; k < specvla::sp::DIMS; ++k) {
    const double r = k < 3 ? 0.05 : (k < 6 ? 0.25 : 1.0);
    rc.a_low[k] = -r;
    rc.a_high[k] = r;
    rc.sigma[k] = 0.1 + 0.03 * k;
  }
  rc.t_s = 5.0;
  rc.t_d = 0.2;
  return rc;
}

}  // namespace specvla::tb::sp
