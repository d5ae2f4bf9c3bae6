// VLA and sVLA behaviour models (policy.hpp).
#include "specvla/sw/policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "specvla/fixed.hpp"
#include "specvla/params.hpp"
#include "specvla/sw/rng.hpp"

namespace specvla::sw {
namespace {

void finite_nonneg(double v, const char* what) {
  if (!std::isfinite(v) || v < 0) throw std::invalid_argument(fmt::format("{} = {} must be finite and >= 0", what, v));
}

double half_range(const ActionBounds& b, int d) { return 0.5 * (b.high[d] - b.low[d]); }
double mid_range(const ActionBounds& b, int d) { return 0.5 * (b.high[d] + b.low[d]); }

Action clamp_to(Action a, const ActionBounds& b) {
  for (int d = 0; d < ACTION_DIMS; ++d) a.v[d] = std::clamp(a.v[d], b.low[d], b.high[d]);
  return a;
}

Eigen::MatrixXd to_real(const FeatMat& x) { return x.cast<double>() / 256.0; }

// Mean of the rows of a (rows x hidden) in `bands` contiguous groups of rows
// (horizontal bands of the patch grid), concatenated: bands * hidden values.
Eigen::VectorXd band_pool(const Eigen::MatrixXd& a, int bands) {
  const int R = static_cast<int>(a.rows()), M = static_cast<int>(a.cols());
  Eigen::VectorXd p(static_cast<Eigen::Index>(bands) * M);
  for (int b = 0; b < bands; ++b) {
    const int r0 = b * R / bands, r1 = (b + 1) * R / bands;
    p.segment(static_cast<Eigen::Index>(b) * M, M) = a.middleRows(r0, r1 - r0).colwise().mean().transpose();
  }
  return p;
}

}  // namespace

// ---- Shared by both sVLA models (policy.hpp) ---------------------------------------

int quantize_weights(const Eigen::MatrixXd& w, SvlaWeightMat& wi, Eigen::MatrixXd& wr) {
  const double mx = std::max(w.cwiseAbs().maxCoeff(), 1e-300);
  int f = 15;
  while (f > -16 && mx * std::ldexp(1.0, f) > 32767.0) --f;
  wi.resize(w.rows(), w.cols());
  wr.resize(w.rows(), w.cols());
  for (int i = 0; i < w.rows(); ++i)
    for (int j = 0; j < w.cols(); ++j) {
      const int64_t q = round_half_away(w(i, j) * std::ldexp(1.0, f));
      wi(i, j) = static_cast<int16_t>(std::clamp<int64_t>(q, -32768, 32767));
      wr(i, j) = std::ldexp(static_cast<double>(wi(i, j)), -f);
    }
  return f;
}

FeatMat relu_fixed(const Eigen::MatrixXd& h) {
  FeatMat a(h.rows(), h.cols());
  for (int i = 0; i < h.rows(); ++i)
    for (int j = 0; j < h.cols(); ++j) a(i, j) = feature_to_fixed(std::max(h(i, j), 0.0));
  return a;
}

std::array<int64_t, 3> accumulate_residual(const QuantizedResidual& qr, const SvlaWeightMat& w, int out_cols,
                                           double scale, Eigen::MatrixXd& h, FeatMat* xhat, double xhat_step) {
  const int K = static_cast<int>(w.rows()), M = out_cols;
  const size_t stride = static_cast<size_t>(w.cols());
  std::array<int64_t, 3> tally{};
  std::vector<int64_t> acc(static_cast<size_t>(M));
  for (int n = 0; n < qr.rows; ++n) {
    bool any = false;
    for (int b = 0; b < qr.blocks_per_row(); ++b) {
      const auto c = static_cast<BlockClass>(qr.cls(n, b));
      ++tally[c == BlockClass::Zero ? 0 : c == BlockClass::Low ? 1 : 2];
      any |= c != BlockClass::Zero;
    }
    if (!any) continue;
    std::fill(acc.begin(), acc.end(), 0);
    for (int k = 0; k < K; ++k) {
      const int64_t q = qr.q(n, k);
      if (q == 0) continue;
      // The PE array's product (numerics.md §7): integer codes times s16 weights, exact in int64.
      const int16_t* wr = w.data() + static_cast<size_t>(k) * stride;
      for (int m = 0; m < M; ++m) acc[m] += q * wr[m];
      if (xhat) {
        const double xh = (*xhat)(n, k) + std::round(static_cast<double>(q) * xhat_step);
        (*xhat)(n, k) = static_cast<int16_t>(std::clamp(xh, -32768.0, 32767.0));
      }
    }
    for (int m = 0; m < M; ++m) h(n, m) += static_cast<double>(acc[m]) * scale;
  }
  return tally;
}

// ---- VLA ------------------------------------------------------------------------

void VlaErrorModel::validate() const {
  finite_nonneg(sigma0, "VLA sigma0");
  finite_nonneg(growth, "VLA error growth");
  finite_nonneg(rot_scale, "VLA rotation error scale");
}

ChunkVla::ChunkVla(uint64_t seed, const VlaErrorModel& err) : seed_(seed), err_(err) { err_.validate(); }

std::vector<Action> ChunkVla::predict_chunk(const TaskEnv& env, int L) {
  if (L < 1) throw std::invalid_argument(fmt::format("predict_chunk: L = {} must be >= 1", L));
  const Observation obs = env.observe();
  std::vector<Action> plan = env.expert_plan(obs, L);
  const ActionBounds b = env.bounds();
  Rng r(hash_seed(seed_, calls_++, static_cast<uint64_t>(obs.step)));
  for (int k = 0; k < L; ++k) {
    const double s = err_.sigma0 * (1.0 + err_.growth * k);
    for (int d = 0; d < 6; ++d) plan[k].v[d] += r.normal(0.0, s * (d >= 3 ? err_.rot_scale : 1.0) * half_range(b, d));
    plan[k] = clamp_to(plan[k], b);
  }
  return plan;
}

// ---- sVLA -----------------------------------------------------------------------

void SvlaConfig::validate() const {
  if (hidden < 1 || hidden > 8192) throw std::invalid_argument(fmt::format("sVLA hidden = {} not in 1..8192", hidden));
  finite_nonneg(t_z, "T_z");
  finite_nonneg(t_h, "T_h");
  if (t_z > t_h) throw std::invalid_argument(fmt::format("T_z = {} must not exceed T_h = {}", t_z, t_h));
  if (!std::isfinite(quant_step) || quant_step <= 0)
    throw std::invalid_argument(fmt::format("quant_step = {} must be positive", quant_step));
  finite_nonneg(ridge, "ridge");
  if (refresh_period < 0) throw std::invalid_argument("refresh_period must be >= 0");
  if (pool_bands < 1 || pool_bands > 64) throw std::invalid_argument(fmt::format("pool_bands = {} not in 1..64", pool_bands));
}

namespace {
double frac_of(const SvlaFrameStats& s, const std::array<int64_t, 2>& part) {
  const double n = static_cast<double>(s.zero[0] + s.zero[1] + s.low[0] + s.low[1] + s.high[0] + s.high[1]);
  return n > 0 ? static_cast<double>(part[0] + part[1]) / n : 0.0;
}
}  // namespace
double SvlaFrameStats::frac_zero() const { return frac_of(*this, zero); }
double SvlaFrameStats::frac_low() const { return frac_of(*this, low); }
double SvlaFrameStats::frac_high() const { return frac_of(*this, high); }

FeatMat frame_to_fixed(const FeatureFrame& f) {
  if (f.rows < 1 || f.cols < 1 || f.data.size() != static_cast<size_t>(f.rows) * f.cols)
    throw std::invalid_argument(
        fmt::format("feature frame {}x{} with {} values is malformed", f.rows, f.cols, f.data.size()));
  FeatMat m(f.rows, f.cols);
  for (int i = 0; i < f.rows * f.cols; ++i) m.data()[i] = feature_to_fixed(f.data[static_cast<size_t>(i)]);
  return m;
}

SvlaNet::SvlaNet(std::shared_ptr<const SvlaWeights> w, const SvlaConfig& cfg) : w_(std::move(w)), cfg_(cfg) {
  if (!w_) throw std::invalid_argument("SvlaNet: no weights");
  cfg_.validate();
  const QuantStep qs = choose_quant_step(cfg_.quant_step);
  pcfg_ = PreprocConfig{encode_tz(cfg_.t_z), encode_th(cfg_.t_h), qs.m, qs.sh};
  check_config(pcfg_, true);
  reset();
}

void SvlaNet::reset() {
  have_prev_ = false;
  since_refresh_ = 0;
}

Eigen::VectorXd svla_proprio(const Observation& o) {
  Eigen::VectorXd p(SVLA_PROPRIO);
  p << o.gripper_pos[0], o.gripper_pos[1], o.gripper_pos[2], o.gripper_rpy[2], static_cast<double>(o.gripper_state);
  return p;
}

Action SvlaNet::readout(const Eigen::VectorXd& pooled, const Observation& o) const {
  const SvlaWeights& w = *w_;
  Eigen::VectorXd z(pooled.size() + SVLA_PROPRIO + 1);
  z << pooled, svla_proprio(o), 1.0;
  const Eigen::VectorXd y = w.readout.transpose() * z;
  Action a;
  for (int d = 0; d < ACTION_DIMS; ++d) a.v[d] = mid_range(w.bounds, d) + half_range(w.bounds, d) * y(d);
  return clamp_to(a, w.bounds);
}

Eigen::VectorXd SvlaNet::pooled_float(const FeatureFrame& f) const {
  const SvlaWeights& w = *w_;
  if (f.rows != w.rows || f.cols != w.cols)
    throw std::invalid_argument(fmt::format("sVLA built for {}x{} frames got {}x{}", w.rows, w.cols, f.rows, f.cols));
  for (double v : f.data)
    if (!std::isfinite(v)) throw std::invalid_argument("sVLA: feature frame contains NaN/inf");
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> x(f.data.data(), f.rows,
                                                                                                    f.cols);
  const Eigen::MatrixXd a1 = (x * w.w1_real).cwiseMax(0.0);
  const Eigen::MatrixXd a2 = (a1 * w.w2_real).cwiseMax(0.0);
  return band_pool(a2, cfg_.pool_bands);
}

Action SvlaNet::forward_float(const FeatureFrame& f, const Observation& o) const {
  return readout(pooled_float(f), o);
}

Action SvlaNet::forward_quantized(const FeatureFrame& f, const Observation& o, SvlaFrameStats* st) {
  const SvlaWeights& w = *w_;
  if (f.rows != w.rows || f.cols != w.cols)
    throw std::invalid_argument(fmt::format("sVLA built for {}x{} frames got {}x{}", w.rows, w.cols, f.rows, f.cols));
  const FeatMat x1 = frame_to_fixed(f);
  const bool dense = !have_prev_ || (cfg_.refresh_period > 0 && since_refresh_ >= cfg_.refresh_period);
  if (st) *st = SvlaFrameStats{};
  if (st) st->refresh = dense;
  // One layer: dense product on a refresh frame, else the residual path onto the previous output.
  auto layer = [&](const FeatMat& x, const FeatMat& x_prev, const SvlaWeightMat& wi, const Eigen::MatrixXd& wr,
                   int frac, Eigen::MatrixXd& h, int idx) {
    if (dense) {
      h = to_real(x) * wr;
      return;
    }
    const QuantizedResidual q = quantize_residual(x, x_prev, pcfg_);
    const auto t = accumulate_residual(q, wi, static_cast<int>(wi.cols()), quant_step(pcfg_) * std::ldexp(1.0, -frac), h);
    if (st) st->zero[idx] += t[0], st->low[idx] += t[1], st->high[idx] += t[2];
  };
  layer(x1, x1_prev_, w.w1, w.w1_real, w.w1_frac, h1_, 0);
  const FeatMat x2 = relu_fixed(h1_);
  layer(x2, x2_prev_, w.w2, w.w2_real, w.w2_frac, h2_, 1);
  x1_prev_ = x1;
  x2_prev_ = x2;
  have_prev_ = true;
  since_refresh_ = dense ? 1 : since_refresh_ + 1;
  ++frames_;
  return readout(band_pool(h2_.cwiseMax(0.0), cfg_.pool_bands), o);
}

std::shared_ptr<SvlaWeights> fit_svla(TaskEnv& env, const SvlaConfig& cfg, int episodes, int val_episodes,
                                      uint64_t demo_seed, SvlaFitReport* report) {
  cfg.validate();
  if (episodes < 1 || val_episodes < 0)
    throw std::invalid_argument(fmt::format("fit_svla: episodes = {} must be >= 1, val_episodes = {} >= 0", episodes,
                                            val_episodes));
  env.reset(demo_seed);
  const FeatureFrame f0 = env.features();
  auto w = std::make_shared<SvlaWeights>();
  w->rows = f0.rows, w->cols = f0.cols, w->hidden = cfg.hidden;
  w->bounds = env.bounds();
  if (f0.cols % param::BLOCK != 0)
    throw std::invalid_argument(fmt::format("fit_svla: {} feature columns are not a multiple of {}", f0.cols,
                                            param::BLOCK));
  // Fixed random layers: N(0, 1/cols) keeps H1 at the scale of the features; He init (2/hidden) for layer 2.
  Rng r(hash_seed(cfg.weight_seed, static_cast<uint64_t>(f0.cols), static_cast<uint64_t>(cfg.hidden)));
  Eigen::MatrixXd w1(f0.cols, cfg.hidden), w2(cfg.hidden, cfg.hidden);
  for (int i = 0; i < w1.size(); ++i) w1.data()[i] = r.normal(0.0, 1.0 / std::sqrt(static_cast<double>(f0.cols)));
  for (int i = 0; i < w2.size(); ++i) w2.data()[i] = r.normal(0.0, std::sqrt(2.0 / cfg.hidden));
  w->w1_frac = quantize_weights(w1, w->w1, w->w1_real);
  w->w2_frac = quantize_weights(w2, w->w2, w->w2_real);
  if (cfg.pool_bands > f0.rows)
    throw std::invalid_argument(fmt::format("fit_svla: {} pooling bands for {} rows", cfg.pool_bands, f0.rows));
  const int D = cfg.pool_bands * cfg.hidden + SVLA_PROPRIO + 1;
  w->readout = Eigen::MatrixXd::Zero(D, ACTION_DIMS);

  const ActionBounds& b = w->bounds;
  auto normalized = [&](const Action& a) {
    Eigen::VectorXd y(ACTION_DIMS);
    for (int d = 0; d < ACTION_DIMS; ++d) y(d) = (a.v[d] - mid_range(b, d)) / half_range(b, d);
    return y;
  };
  SvlaNet probe(w, cfg);
  std::vector<Eigen::VectorXd> zs, ys;
  for (int e = 0; e < episodes; ++e) {
    env.reset(demo_seed + static_cast<uint64_t>(e));
    while (!env.done()) {
      Eigen::VectorXd z(D);
      z << probe.pooled_float(env.features()), svla_proprio(env.observe()), 1.0;
      const Action a = env.expert_action();
      zs.push_back(z);
      ys.push_back(normalized(a));
      env.step(a);
    }
  }
  const int n = static_cast<int>(zs.size());
  Eigen::MatrixXd Z(n, D), Y(n, ACTION_DIMS);
  for (int i = 0; i < n; ++i) Z.row(i) = zs[i].transpose(), Y.row(i) = ys[i].transpose();
  Eigen::MatrixXd G = Z.transpose() * Z;
  const double lam = cfg.ridge * std::max(G.diagonal().mean(), 1e-12);
  G.diagonal().array() += lam;
  w->readout = G.ldlt().solve(Z.transpose() * Y);

  if (report) {
    *report = SvlaFitReport{};
    report->train_samples = n;
    const Eigen::MatrixXd E = Z * w->readout - Y;
    for (int d = 0; d < ACTION_DIMS; ++d) report->train_rmse[d] = std::sqrt(E.col(d).squaredNorm() / n);
    std::array<double, ACTION_DIMS> sq{};
    double l1 = 0, qf = 0;
    int m = 0;
    SvlaNet net(w, cfg);
    for (int e = 0; e < val_episodes; ++e) {
      env.reset(demo_seed + static_cast<uint64_t>(episodes + e));
      net.reset();
      while (!env.done()) {
        const FeatureFrame f = env.features();
        const Action a = env.expert_action();
        const Observation o = env.observe();
        const Action pf = net.forward_float(f, o), pq = net.forward_quantized(f, o);
        for (int d = 0; d < ACTION_DIMS; ++d) {
          const double h = half_range(b, d);
          sq[d] += std::pow((pf.v[d] - a.v[d]) / h, 2);
          l1 += std::abs(pf.v[d] - a.v[d]) / h;
          qf += std::abs(pq.v[d] - pf.v[d]) / h;
        }
        ++m;
        env.step(a);
      }
    }
    report->val_samples = m;
    if (m > 0) {
      for (int d = 0; d < ACTION_DIMS; ++d) report->val_rmse[d] = std::sqrt(sq[d] / m);
      report->val_mean_l1 = l1 / m;
      report->val_quant_vs_float_l1 = qf / m;
    }
  }
  return w;
}

QuantSVla::QuantSVla(std::shared_ptr<const SvlaWeights> w, const SvlaConfig& cfg) : net_(std::move(w), cfg) {}

void QuantSVla::reset() {
  net_.reset();
  last_step_ = -1;
}

Action QuantSVla::expected_action(const TaskEnv& env) {
  const int64_t step = env.observe_true().step;
  if (step == last_step_) return last_;
  if (last_step_ < 0 || step < last_step_ || step == 0) net_.reset();
  last_ = net_.forward_quantized(env.features(), env.observe(), &stats_);
  last_step_ = step;
  return last_;
}

}  // namespace specvla::sw
