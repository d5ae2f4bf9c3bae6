// Behaviour models of the two policies (docs/sw.md "VLA and sVLA").
//
// ChunkVla: the big model. It perceives the scene once at the start of its
// inference (TaskEnv::observe(), with sensor noise) and returns the scripted
// expert's plan of L actions from that perception (TaskEnv::expert_plan) plus a
// per-step error growing with the chunk index. The chunk is executed open loop,
// so it goes stale when the world changes (perturbations) or the perception was
// off (noise). Not a neural network: an assumption-labelled stand-in for
// OpenVLA/RDT's action quality.
//
// QuantSVla: the small verification model, an actual (tiny) network run on the
// frame's features: layer 1 (cols -> hidden) and layer 2 (hidden -> hidden),
// fixed random weights, each computed by the differential block-quantized path
// of model/ (quantize_residual, the integer product q * W the PE array computes,
// accumulated onto the previous frame's output), ReLU after each, mean pooling
// over the tokens, and a linear readout to the 7-D action fitted by ridge least
// squares on expert demonstrations. The readout also gets the robot's
// proprioceptive state of the frame (gripper position, yaw, open/closed), as
// RDT conditions on proprioception (OpenVLA does not; without it the pooled
// image features alone predict the gripper command poorly, see docs/sw.md). Its float twin (FloatSVla, same weights,
// plain double products on every frame) is the reference. The layer shapes match
// flow's svla_layers(rows, cols, hidden) timing model.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "specvla/preproc.hpp"
#include "specvla/sw/interfaces.hpp"

namespace specvla::sw {

// ---- VLA ----------------------------------------------------------------------

// Error of the VLA's k-th chunk action (k = 0 .. L-1) per continuous dimension d
// (0..5): N(0, (sigma0 * (1 + growth * k) * (A_high[d] - A_low[d]) / 2)^2).
// The gripper dimension is taken from the plan unchanged. Both numbers are
// assumptions (no published per-step error of OpenVLA/RDT chunks exists to copy):
// 5% of the half range for the first action, growing 15% per chunk index.
// `rot_scale` multiplies the std of the three rotation dimensions (default 1:
// the same relative error everywhere). With LIBERO's +-0.5 rad rotation range
// and an expert that hardly rotates, the rotation noise dominates the weighted
// L1 of the verification (weights 1/sigma of the expert's actions); see docs/sw.md.
struct VlaErrorModel {
  double sigma0 = 0.05;
  double growth = 0.15;
  double rot_scale = 1.0;
  void validate() const;  // finite and >= 0, else std::invalid_argument
};

class ChunkVla final : public Vla {
 public:
  explicit ChunkVla(uint64_t seed, const VlaErrorModel& err = {});
  // L >= 1, else std::invalid_argument. Deterministic for a given seed and call sequence.
  std::vector<Action> predict_chunk(const TaskEnv& env, int L) override;
  const VlaErrorModel& error_model() const { return err_; }

 private:
  uint64_t seed_;
  VlaErrorModel err_;
  uint64_t calls_ = 0;
};

// ---- sVLA ---------------------------------------------------------------------

struct SvlaConfig {
  int hidden = 256;            // width of both hidden layers (flow's EvalSettings::svla_hidden default)
  double t_z = 0.2, t_h = 2.0;  // block thresholds, feature units (paper: T_z = 0.2, T_h = 2)
  // Quantization step of the residuals, feature units per code (assumption):
  // 1/32, so that a low block at the T_h boundary (mean |dx| = 1/16) has codes of
  // magnitude ~2 and 8-bit codes span +-4 feature units.
  double quant_step = 1.0 / 32;
  double ridge = 1e-3;         // ridge lambda relative to the mean diagonal of Z^T Z (assumption)
  uint64_t weight_seed = 0x5A11;  // fixed random layer weights
  // Re-run a dense (non-differential) frame every `refresh_period` frames to stop
  // the accumulated quantization error from drifting; 0 = only at episode start.
  int refresh_period = 0;
  // The readout pools ReLU(H2) over `pool_bands` horizontal bands of the patch
  // grid (contiguous row groups) and concatenates them: bands * hidden inputs.
  int pool_bands = 1;
  void validate() const;       // throws std::invalid_argument
};

using SvlaWeightMat = Eigen::Matrix<int16_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The fixed random layers and the fitted readout.
struct SvlaWeights {
  int rows = 0, cols = 0, hidden = 0;
  // Layer weights as the PE array holds them: s16 with w_frac fraction bits (real = int / 2^w_frac).
  SvlaWeightMat w1, w2;  // cols x hidden, hidden x hidden
  int w1_frac = 0, w2_frac = 0;
  Eigen::MatrixXd w1_real, w2_real;  // the same weights in double (= int / 2^frac exactly)
  Eigen::MatrixXd readout;          // (hidden + PROPRIO + 1) x 7: [pooled, proprio, 1] -> normalized action
  ActionBounds bounds;              // action = mid + half * normalized, clamped to the bounds
};

// Per-frame statistics of the quantized path (for the metrics).
struct SvlaFrameStats {
  bool refresh = false;          // dense frame (no residual)
  std::array<int64_t, 2> zero{}, low{}, high{};  // blocks per layer
  double frac_zero() const;      // over both layers
  double frac_low() const;
  double frac_high() const;
};

// Fit report: errors of the fitted readout against the expert, in units of the
// half range (A_high - A_low) / 2 per dimension, on training and held-out demos.
struct SvlaFitReport {
  int train_samples = 0, val_samples = 0;
  std::array<double, ACTION_DIMS> train_rmse{}, val_rmse{};
  double val_mean_l1 = 0;        // mean over samples of sum_d |a - a*| / half range
  double val_quant_vs_float_l1 = 0;  // same between quantized and float twin on the held-out demos
};

// Proprioceptive readout inputs: gripper x, y, z (metres), yaw (radians), gripper state (-1/+1).
inline constexpr int SVLA_PROPRIO = 5;
Eigen::VectorXd svla_proprio(const Observation& o);

// One forward pass state: previous layer inputs (fixed point) and accumulated outputs.
class SvlaNet {
 public:
  SvlaNet(std::shared_ptr<const SvlaWeights> w, const SvlaConfig& cfg);
  void reset();
  // Quantized path: layer 1 on the Q7.8 frame (rows x cols), layer 2 on ReLU(H1) in Q7.8.
  Action forward_quantized(const FeatureFrame& f, const Observation& o, SvlaFrameStats* stats = nullptr);
  // Float twin: double products on this frame alone (stateless).
  Action forward_float(const FeatureFrame& f, const Observation& o) const;
  // Pooled hidden activations of either path (the readout input without the bias).
  Eigen::VectorXd pooled_float(const FeatureFrame& f) const;
  const SvlaWeights& weights() const { return *w_; }
  const PreprocConfig& preproc() const { return pcfg_; }
  // The Q7.8 layer-1 input of the last quantized frame and the one before it (what the hardware sees).
  const FeatMat& last_input() const { return x1_prev_; }
  // Accumulated layer outputs of the quantized path after the last frame (rows x hidden).
  const Eigen::MatrixXd& h1() const { return h1_; }
  const Eigen::MatrixXd& h2() const { return h2_; }
  int64_t frames() const { return frames_; }

 private:
  Action readout(const Eigen::VectorXd& pooled, const Observation& o) const;
  std::shared_ptr<const SvlaWeights> w_;
  SvlaConfig cfg_;
  PreprocConfig pcfg_;
  bool have_prev_ = false;
  int64_t frames_ = 0, since_refresh_ = 0;
  FeatMat x1_prev_, x2_prev_;
  Eigen::MatrixXd h1_, h2_;  // accumulated layer outputs (rows x hidden)
};

// Builds the random layers for frames of rows x cols, then fits the readout on
// `episodes` expert episodes of env (seeds demo_seed, demo_seed + 1, ...), and
// reports the error on `val_episodes` further episodes. env is reset and stepped;
// reset it again afterwards. Throws std::invalid_argument on bad sizes.
std::shared_ptr<SvlaWeights> fit_svla(TaskEnv& env, const SvlaConfig& cfg, int episodes, int val_episodes,
                                      uint64_t demo_seed, SvlaFitReport* report = nullptr);

// The quantized sVLA behind the SVla interface. It keeps the previous frame it
// processed; a new episode (observation step not after the last one) starts with a
// dense frame. Calling it twice on the same step returns the same action.
class QuantSVla final : public SVla {
 public:
  QuantSVla(std::shared_ptr<const SvlaWeights> w, const SvlaConfig& cfg);
  Action expected_action(const TaskEnv& env) override;
  const SvlaFrameStats& last_stats() const { return stats_; }
  const SvlaNet& net() const { return net_; }
  void reset();

 private:
  SvlaNet net_;
  int64_t last_step_ = -1;
  Action last_{};
  SvlaFrameStats stats_;
};

// The float twin behind the SVla interface (reference / ablation).
class FloatSVla final : public SVla {
 public:
  FloatSVla(std::shared_ptr<const SvlaWeights> w, const SvlaConfig& cfg) : net_(std::move(w), cfg) {}
  Action expected_action(const TaskEnv& env) override { return net_.forward_float(env.features(), env.observe()); }

 private:
  SvlaNet net_;
};

// Converts a frame to Q7.8 (throws std::invalid_argument on NaN/inf or a size mismatch).
FeatMat frame_to_fixed(const FeatureFrame& f);

// ---- Shared by both sVLA models (policy.cpp, policy_net.cpp) ----------------------
// s16 weights with the largest fraction f <= 15 that fits max|w| (round half away);
// wr = the same values in double. Returns f.
int quantize_weights(const Eigen::MatrixXd& w, SvlaWeightMat& wi, Eigen::MatrixXd& wr);
// ReLU, then Q7.8 (feature_to_fixed): a layer's output as the next layer's input.
FeatMat relu_fixed(const Eigen::MatrixXd& h);
// h(:, 0..out_cols) += (q * W) * scale with the integer product exact in int64, as the
// PE array computes it (numerics.md §7); rows whose blocks are all zero are skipped.
// With xhat, each non-zero code also moves the reconstruction: xhat += round(q * xhat_step)
// (Q7.8 units, saturated). Returns the {zero, low, high} block counts.
std::array<int64_t, 3> accumulate_residual(const QuantizedResidual& qr, const SvlaWeightMat& w, int out_cols,
                                           double scale, Eigen::MatrixXd& h, FeatMat* xhat = nullptr,
                                           double xhat_step = 0);

}  // namespace specvla::sw
