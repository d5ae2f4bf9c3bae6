// Scene rendering and patch embedding (features.hpp).
#include "specvla/sw/features.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "specvla/params.hpp"
#include "specvla/top.hpp"
#include "specvla/sw/rng.hpp"

namespace specvla::sw {
namespace {

double cover_disc(double px, double py, double cx, double cy, double r, double pix) {
  const double d = std::hypot(px - cx, py - cy);
  return std::clamp((r - d) / pix + 0.5, 0.0, 1.0);
}
double cover_box(double px, double py, const Body& b, double pix) {
  const double dx = px - b.pos[0], dy = py - b.pos[1];
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double sd = std::max(std::abs(lx) - b.half[0], std::abs(ly) - b.half[1]);
  return std::clamp(-sd / pix + 0.5, 0.0, 1.0);
}

constexpr double HEIGHT_SCALE = 0.3;  // height channel = z / 0.3 m
constexpr double GRIP_Z_SCALE = 0.5;  // gripper brightness falls with height over 0.5 m

}  // namespace

void FeatureConfig::validate() const {
  if (rows <= 0 || rows > 4096) throw std::invalid_argument(fmt::format("feature rows {} not in 1..4096", rows));
  // The features are a PE layer's K: the accumulator bound (numerics §7).
  if (cols <= 0 || cols % param::BLOCK != 0 || cols > top::K_MAX)
    throw std::invalid_argument(fmt::format("feature cols {} must be a positive multiple of {} and at most {}", cols,
                                            param::BLOCK, top::K_MAX));
  if (patch_px <= 0 || patch_px > 64) throw std::invalid_argument(fmt::format("patch_px {} not in 1..64", patch_px));
  if (!(extent > 0) || !std::isfinite(extent)) throw std::invalid_argument("feature extent must be positive");
  if (!(embed_gain > 0) || !std::isfinite(embed_gain)) throw std::invalid_argument("embed_gain must be positive");
}

FeatureRenderer::FeatureRenderer(const FeatureConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  gh_ = 1;
  for (int d = 1; d * d <= cfg_.rows; ++d)
    if (cfg_.rows % d == 0) gh_ = d;
  gw_ = cfg_.rows / gh_;
  raw_ = cfg_.patch_px * cfg_.patch_px * 3;
  Rng r(hash_seed(cfg_.embed_seed, static_cast<uint64_t>(raw_), static_cast<uint64_t>(cfg_.cols)));
  embed_.resize(static_cast<size_t>(raw_) * cfg_.cols);
  const double se = cfg_.embed_gain / std::sqrt(static_cast<double>(raw_));
  for (auto& e : embed_) e = r.normal(0.0, se);
  pos_.resize(static_cast<size_t>(cfg_.rows) * cfg_.cols);
  for (auto& e : pos_) e = r.normal(0.0, 0.5);  // fixed positional embedding (assumption: std 0.5)
}

std::vector<double> FeatureRenderer::image(const World& w, SensorNoise noise, const NoiseParams& np,
                                           uint64_t noise_seed) const {
  const int H = gh_ * cfg_.patch_px, W = gw_ * cfg_.patch_px;
  const double e = cfg_.extent, pix = 2 * e / std::max(H, W);
  std::vector<double> img(static_cast<size_t>(H) * W * 3);
  // Bodies drawn from low to high top so that higher surfaces cover lower ones.
  std::vector<const Body*> order;
  for (const auto& b : w.bodies) order.push_back(&b);
  std::stable_sort(order.begin(), order.end(),
                   [](const Body* a, const Body* b) { return a->pos[2] + a->half[2] < b->pos[2] + b->half[2]; });
  const double yaw = w.rpy[2];
  const double open = 0.01 + 0.035 * (1.0 - w.aperture);  // finger offset from the TCP axis
  const double fx = -std::sin(yaw) * open, fy = std::cos(yaw) * open;
  const double gbright = 0.5 + 0.5 * std::clamp(1.0 - w.grip[2] / GRIP_Z_SCALE, 0.0, 1.0);
  Rng rng(hash_seed(noise_seed, static_cast<uint64_t>(w.step), 0xF06));
  for (int i = 0; i < H; ++i) {
    const double x = e - (i + 0.5) * 2 * e / H;
    for (int j = 0; j < W; ++j) {
      const double y = -e + (j + 0.5) * 2 * e / W;
      double alb = 0.35 + 0.06 * std::sin(23 * x) * std::cos(17 * y) + 0.03 * std::sin(61 * x + 7 * y);  // table
      double z = 0;
      for (const Body* b : order) {
        const double a = b->shape == Shape::Cylinder ? cover_disc(x, y, b->pos[0], b->pos[1], b->half[0], pix)
                                                     : cover_box(x, y, *b, pix);
        if (a <= 0) continue;
        alb += a * (b->albedo - alb);
        z += a * (b->pos[2] + b->half[2] - z);
      }
      const double ga = std::max({cover_disc(x, y, w.grip[0], w.grip[1], 0.015, pix),
                                  cover_disc(x, y, w.grip[0] + fx, w.grip[1] + fy, 0.008, pix),
                                  cover_disc(x, y, w.grip[0] - fx, w.grip[1] - fy, 0.008, pix)});
      alb += 0.8 * ga * (0.1 - alb);  // the dark gripper occludes the scene from above
      z += ga * (w.grip[2] - z);
      double px[3] = {alb, z / HEIGHT_SCALE, ga * gbright};
      if (noise == SensorNoise::LowLight) {
        for (double& v : px) {
          const double s = np.gain * std::max(v, 0.0);
          v = np.gain * v + rng.normal(0.0, std::sqrt(np.read * np.read + np.shot * np.shot * s));
        }
      } else if (noise == SensorNoise::Fog) {
        const double t = std::exp(-np.beta * std::max(np.camera_height - z, 0.0));
        for (double& v : px) v = v * t + np.airlight * (1 - t) + rng.normal(0.0, np.read);
      }
      double* o = &img[(static_cast<size_t>(i) * W + j) * 3];
      o[0] = px[0], o[1] = px[1], o[2] = px[2];
    }
  }
  return img;
}

FeatureFrame FeatureRenderer::render(const World& w, SensorNoise noise, const NoiseParams& np,
                                     uint64_t noise_seed) const {
  const std::vector<double> img = image(w, noise, np, noise_seed);
  const int p = cfg_.patch_px, W = gw_ * p, K = cfg_.cols;
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMat raw(cfg_.rows, raw_);
  for (int r = 0; r < cfg_.rows; ++r) {
    const int pi = r / gw_, pj = r % gw_;
    int n = 0;
    for (int u = 0; u < p; ++u)
      for (int v = 0; v < p; ++v)
        for (int c = 0; c < 3; ++c) raw(r, n++) = img[(static_cast<size_t>(pi * p + u) * W + (pj * p + v)) * 3 + c];
  }
  FeatureFrame f;
  f.rows = cfg_.rows, f.cols = K;
  f.data.resize(pos_.size());
  Eigen::Map<RowMat> out(f.data.data(), cfg_.rows, K);
  out = raw * Eigen::Map<const RowMat>(embed_.data(), raw_, K) + Eigen::Map<const RowMat>(pos_.data(), cfg_.rows, K);
  return f;
}

}  // namespace specvla::sw
