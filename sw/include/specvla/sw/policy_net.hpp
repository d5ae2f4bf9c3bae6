// The learned policy (docs/sw.md "Learned policy"): one small network that is
// the VLA stand-in (float forward pass, a chunk of L actions from one frame)
// and, with the same weights on the differential block-quantized datapath of
// model/ (quantize_residual + the PE array's integer product, accumulated onto
// the previous frame's output), the sVLA.
//
//   frame X (rows x cols, the patch features)  --t1--> ReLU --t2--> ReLU --mean over rows--> p (tok)
//   [p, s] (s = TaskEnv::policy_state, POLICY_STATE_DIMS)  --h1--> ReLU --h2--> ReLU --out--> L x 7
//
// Outputs are normalized actions (a - mid) / half range of the suite's bounds.
// Weights are s16 with a per-layer number of fraction bits, exactly what the PE
// array multiplies; the float pass uses the same values in double.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "specvla/preproc.hpp"
#include "specvla/sw/gpu_model.hpp"
#include "specvla/sw/interfaces.hpp"

namespace specvla::sw {

struct PolicyShape {
  int rows = 64, cols = 256;  // frame (EnvOptions::features defaults)
  int tok = 16;               // token trunk width (t1, t2)
  int state = 48;             // POLICY_STATE_DIMS
  int hidden = 128;           // head width (h1, h2)
  int L = 14;                 // actions per chunk of the head (the L sweep's maximum)
  int head_in() const { return tok + state; }
  void validate() const;      // throws std::invalid_argument
};

using PolicyWeightMat = Eigen::Matrix<int16_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One linear layer y = x W + b (W: in x out).
struct PolicyLayer {
  PolicyWeightMat w;   // s16, real = w / 2^frac
  int frac = 0;
  Eigen::MatrixXd wr;  // the same weights in double
  Eigen::RowVectorXd b;
  // Quantizes a float matrix to s16 with the largest fraction that fits.
  static PolicyLayer from_float(const Eigen::MatrixXf& w, const Eigen::RowVectorXf& b);
};

inline constexpr int POLICY_LAYERS = 5;  // t1, t2, h1, h2, out
const std::array<const char*, POLICY_LAYERS>& policy_layer_names();
// The layers the sVLA (DiffPolicy) computes per frame, as the accelerator runs them
// (rows x K inputs -> M outputs): t1, t2 over the frame's tokens, then h1, h2 and
// the head's first action only (7 of out's 7 L outputs) on the pooled row.
std::vector<LinearShape> svla_policy_layers(const PolicyShape& s);

struct PolicyWeights {
  std::string suite;
  PolicyShape shape;
  ActionBounds bounds;
  std::array<PolicyLayer, POLICY_LAYERS> layers;
  nlohmann::json info;  // training record (seed, samples, loss, closed-loop success, ...)
};

// Float forward pass (the VLA): the first L (<= shape.L) actions of the chunk,
// de-normalized and clamped to the bounds. Throws std::invalid_argument on a
// frame or state of the wrong size.
std::vector<Action> policy_chunk(const PolicyWeights& w, const FeatureFrame& f, const std::vector<double>& state,
                                 int L);

// ---- Weights file ----------------------------------------------------------------
// One file holds the weights of any number of suites: a text line
// "SPECVLA_POLICY 1", one line of JSON (shapes, fraction bits, training record,
// the command that made it, payload size and its FNV-1a 64 hash) and the
// payload (little-endian s16 weights, then float64 biases, per suite and layer).
struct PolicyFile {
  std::string command;  // how it was made (printed in every error about the file)
  std::string hash;     // FNV-1a 64 of the payload, 16 hex digits (checked on load)
  std::map<std::string, std::shared_ptr<const PolicyWeights>> suites;
};
// The command that regenerates the shipped file (docs/sw.md).
std::string policy_regen_command();
// The shipped weights: $SPECVLA_POLICY if set, else the repository's data file.
std::string default_policy_path();
void save_policy_file(const std::string& path, const PolicyFile& f);
// Throws PolicyFileError naming the file and the command that regenerates it on
// a missing file, a bad header, a hash mismatch, a wrong size or shape.
PolicyFile load_policy_file(const std::string& path);
struct PolicyFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
uint64_t fnv1a64(const void* data, size_t n, uint64_t h = 0xcbf29ce484222325ull);

// ---- Differential block-quantized path (the sVLA) --------------------------------
struct DiffConfig {
  double t_z = 0.2, t_h = 2.0;   // paper's thresholds (feature units)
  double quant_step = 1.0 / 32;  // residual quantization step, feature units (assumption, as SvlaConfig)
};
// Blocks per layer of the last frame (zero / low / high).
struct DiffFrameStats {
  bool dense = false;
  std::array<int64_t, POLICY_LAYERS> zero{}, low{}, high{};
  double frac(const std::array<int64_t, POLICY_LAYERS>& part) const;  // over all layers
};

// Every linear layer computes Y_t = Y_{t-1} + W Q(X_t - Xhat_{t-1}) with the
// bit-exact quantize_residual and the PE array's integer product; Xhat is the
// input the accumulated output stands for (Xhat_t = Xhat_{t-1} + dequantized
// codes), so dropped zero blocks and clipped codes are carried to the next frame
// instead of being lost. The first frame (and after reset()) is dense. Only the
// head's first action is computed (the sVLA's expected action).
class DiffPolicy {
 public:
  DiffPolicy(std::shared_ptr<const PolicyWeights> w, const DiffConfig& cfg);
  void reset();
  Action first_action(const FeatureFrame& f, const std::vector<double>& state, DiffFrameStats* st = nullptr);
  const PolicyWeights& weights() const { return *w_; }
  const PreprocConfig& preproc() const { return pcfg_; }

 private:
  struct LayerState {
    FeatMat xhat;           // input the output stands for (Q7.8)
    Eigen::MatrixXd y;      // accumulated output (rows x out)
  };
  void layer(int idx, const FeatMat& x, bool dense, int out_cols, DiffFrameStats* st);
  std::shared_ptr<const PolicyWeights> w_;
  DiffConfig cfg_;
  PreprocConfig pcfg_;
  bool have_prev_ = false;
  std::array<LayerState, POLICY_LAYERS> ls_;
};

// ---- Training: behaviour cloning with DAgger from the scripted expert ------------
struct TrainConfig {
  PolicyShape shape;
  int demo_episodes = 20;      // round 0: expert rollouts
  int dagger_rounds = 3;       // rounds of policy rollouts labelled by the expert
  int dagger_episodes = 12;    // episodes per round
  int epochs = 20;             // passes over the aggregate after each round
  int batch = 64;
  double lr = 2e-3;            // Adam
  double lr_final = 1.0;       // learning rate at the last epoch of a round, as a fraction of lr (linear decay; 1 = constant)
  int max_samples = 9000;      // cap of the aggregate (oldest policy samples dropped first)
  int perturb = 2;             // perturbations per training episode (as the evaluation's default)
  int eval_episodes = 20;      // closed-loop success after training (seeds disjoint from training and evaluation)
  int eval_cap = 0;            // step cap of those episodes (0: the environment's own cap)
  uint64_t seed = 20261215;
  // Targets of the head's later chunk entries (issue 23 part 7). false: the expert's open-loop plan
  // from the sample's state (plan[k] after k expert steps). true ("visited"): entry k is the expert's
  // label at the state the rollout actually reached k steps later (what the first entry is trained
  // to output there, so what a fresh prediction at that step gives: the chunk agrees with the
  // policy's own later actions); the plan where the episode ended before.
  bool visited_targets = false;
  // Open-loop chunk length of the odd DAgger episodes (the even ones re-plan every step). 8: half the
  // policy states are a chunked VLA's; 1: every policy episode visits one-action-per-inference (v1's)
  // states, where that schedule's own drift is what the expert has to correct.
  int dagger_replan = 8;
  // Loss weight of the head's first action, x its 1 / (1 + k / 2) schedule weight (1 at k = 0): the
  // entry a one-action-per-inference policy executes every step.
  double first_weight = 1.0;
  // Half-width of uniform noise added to the head's and trunk's layer inputs (ReLU(t1), the head input,
  // ReLU(h1), ReLU(h2)) during training, feature units; 0 = none. The sVLA's differential path drops
  // residuals below T_z (0.2), so each of its layer inputs can stand up to T_z off the float pass's:
  // training under such errors keeps the quantized path's actions close to the float ones.
  double quant_noise = 0.0;
  void validate() const;
};
struct TrainReport {
  std::vector<double> loss;     // mean training loss per epoch
  int samples = 0;
  double seconds = 0;
  double success = 0;           // closed-loop success, %, float pass, one action per inference
  double success_chunk8 = 0;    // the same executing open-loop chunks of 8 (v2's schedule)
  int eval_episodes = 0;
};
using TrainLog = std::function<void(const std::string&)>;
std::shared_ptr<PolicyWeights> train_policy(const std::string& suite, const TrainConfig& cfg, TrainReport* rep = nullptr,
                                            const TrainLog& log = {});
// Closed-loop success (%) of the float pass re-predicted every `replan` steps
// (1 = one action per inference) over `episodes` seeds from `seed`; `cap` > 0
// replaces the environment's step cap.
double policy_success(const PolicyWeights& w, int episodes, uint64_t seed, int perturb, int replan = 1, int cap = 0);
// The settings the shipped weights were trained with for `suite` (docs/sw.md
// "Learned policy"): specvla_train's defaults, any option given overrides them.
TrainConfig train_defaults(const std::string& suite);

// ---- The VLA and sVLA behind the dataflow's interfaces ----------------------------
class LearnedVla final : public Vla {
 public:
  explicit LearnedVla(std::shared_ptr<const PolicyWeights> w) : w_(std::move(w)) {}
  std::vector<Action> predict_chunk(const TaskEnv& env, int L) override;
  // The float pass's first action on the current frame (the reference of the
  // per-verification log: what a fresh VLA call would do now).
  Action fresh_action(const TaskEnv& env) const;

 private:
  std::shared_ptr<const PolicyWeights> w_;
};

class LearnedSVla final : public SVla {
 public:
  LearnedSVla(std::shared_ptr<const PolicyWeights> w, const DiffConfig& cfg) : net_(std::move(w), cfg) {}
  Action expected_action(const TaskEnv& env) override;
  const DiffFrameStats& last_stats() const { return stats_; }

 private:
  DiffPolicy net_;
  int64_t last_step_ = -1;
  Action last_{};
  DiffFrameStats stats_;
};

}  // namespace specvla::sw
