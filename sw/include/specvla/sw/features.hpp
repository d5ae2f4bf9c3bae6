// The sVLA's layer input per frame, produced from the scene (docs/sw.md,
// "Environment" / features): a coarse rendering of the world through a fixed
// top-down projection into gh x gw image patches of p x p pixels and 3
// channels (albedo, height, gripper), each patch mapped by a fixed random patch
// embedding (as a ViT's first layer) plus a fixed positional embedding to one
// row of `cols` real features. Static background gives identical rows in
// consecutive frames (zero residual blocks); the moving gripper changes its
// patches' rows (high-precision blocks); sub-pixel motion gives small changes.
#pragma once
#include <cstdint>

#include "specvla/sw/interfaces.hpp"
#include "specvla/sw/tasks.hpp"

namespace specvla::sw {

enum class SensorNoise : uint8_t { None, LowLight, Fog };

// Image degradation applied to the rendered pixels before the embedding
// (assumed parameters, documented in docs/sw.md):
//   LowLight: I' = gain * I + N(0, read^2 + shot^2 * gain * I)     (photon + read noise)
//   Fog:      I' = I * t + airlight * (1 - t) + N(0, read^2), t = exp(-beta * d),
//             d = camera distance = camera_height - z                (Koschmieder model)
struct NoiseParams {
  double gain = 0.3, shot = 0.05, read = 0.02;            // low light
  double beta = 1.5, airlight = 0.8, camera_height = 1.0;  // fog (read noise shared)
};

struct FeatureConfig {
  int rows = 64;      // patches (tokens); factored into gh x gw, gh the largest divisor <= sqrt(rows)
  int cols = 256;     // features per patch; must be a positive multiple of BLOCK (32)
  int patch_px = 8;   // pixels per patch side
  double extent = 0.36;  // the image covers x, y in [-extent, extent] metres
  double embed_gain = 2.0;  // std of a feature of a unit-norm patch (assumption)
  uint64_t embed_seed = 0x5EC71A;  // the fixed random embedding (same for every episode)
  // Throws std::invalid_argument on a non-positive size, cols % 32 != 0, etc.
  void validate() const;
};

// Renders worlds into feature frames with one fixed embedding (built once).
class FeatureRenderer {
 public:
  explicit FeatureRenderer(const FeatureConfig& cfg);
  const FeatureConfig& config() const { return cfg_; }
  int grid_h() const { return gh_; }
  int grid_w() const { return gw_; }
  // The 3-channel image (H x W x 3, row-major, channel fastest). noise_seed
  // makes the sensor noise a pure function of (seed, w.step).
  std::vector<double> image(const World& w, SensorNoise noise, const NoiseParams& np, uint64_t noise_seed) const;
  // rows x cols features of the image: row r = patch r (row-major over the grid).
  FeatureFrame render(const World& w, SensorNoise noise, const NoiseParams& np, uint64_t noise_seed) const;

 private:
  FeatureConfig cfg_;
  int gh_ = 0, gw_ = 0, raw_ = 0;
  std::vector<double> embed_;  // raw_ x cols, row-major
  std::vector<double> pos_;    // rows x cols
};

}  // namespace specvla::sw
