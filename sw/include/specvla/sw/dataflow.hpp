// Discrete-event simulation of GPU(s), hardware module and robot arm running one
// episode under a dataflow configuration (docs/sw.md "Dataflow"):
//   v1     traditional VLA on one GPU, one action per inference, sequential
//   v2     sequential SpecVLA: L-action chunks executed open loop, no verification
//   v3     v2 + state prediction and sVLA verification on the same GPU, sequential
//   v4     speculative dataflow on two GPUs (VLA on GPU1, sVLA on GPU2, robot in parallel;
//          the next chunk's inference streamed during the chunk's last action)
//   v5     speculative dataflow on GPU + robotic-specific hardware module
//   corki  Dadu-Corki-ADAP: the chunk is executed up to its first waypoint within a
//          bounded error; the next inference runs on the frame after the segment,
//          as the Corki release's rollout does (DataflowParams::corki_stream: streamed
//          during the motion instead, aligned by the actions executed since its frame)
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "specvla/preproc.hpp"
#include "specvla/sw/controller.hpp"
#include "specvla/sw/gpu_model.hpp"
#include "specvla/sw/hw_timing.hpp"
#include "specvla/sw/interfaces.hpp"

namespace specvla::sw {

enum class Mode { V1, V2, V3, V4, V5, Corki };
std::string mode_name(Mode m);
Mode parse_mode(const std::string& s);  // throws std::invalid_argument
const std::vector<Mode>& all_modes();

enum Resource { GPU1 = 0, GPU2 = 1, HWM = 2, ROBOT = 3, NUM_RESOURCES = 4 };
std::string resource_name(int r);

struct Interval {
  double t0 = 0, t1 = 0;
  bool wasted = false;  // aborted speculative work
  std::string what;
};

// Busy / wasted time per resource; the intervals themselves only while `keep`.
struct Timeline {
  bool keep = false;
  size_t max_intervals = 4000;
  std::array<std::vector<Interval>, NUM_RESOURCES> iv;
  std::array<double, NUM_RESOURCES> busy{};    // includes wasted
  std::array<double, NUM_RESOURCES> wasted{};
  void add(int r, double t0, double t1, const std::string& what, bool wasted_work = false);
};

// What a configuration runs on and how long each piece takes.
struct Platform {
  const GpuModel* gpu = nullptr;
  const HwTiming* hw = nullptr;
  GpuWorkload vla_chunk;             // one VLA inference predicting L actions
  GpuWorkload vla_single;            // one VLA inference predicting 1 action (v1)
  int hidden = 256;                  // sVLA hidden width (see svla_layers)
  bool svla_openvla = false;         // time the sVLA as OpenVLA-7B's decoder (openvla_svla_layers)
  // Otherwise the layers the sVLA itself computes (svla_stats reports one mix per
  // entry); empty: svla_layers(rows, cols, hidden), the expert_noise sVLA's shapes.
  std::vector<LinearShape> svla_shapes;
  // Per-layer block statistics of the sVLA's last frame, from the sVLA itself
  // (called right after expected_action); false = not available (e.g. a dense
  // refresh frame), then the frame's own statistics are used for every layer.
  std::function<bool(std::vector<BlockStats>& per_layer)> svla_stats;
  double t_z = 0.2, t_h = 2.0;       // block thresholds (feature units) for the block statistics
  // Optional: the VLA's float pass on the current frame (first action), for the
  // per-verification log (staleness, quantization error, truly bad actions).
  std::function<Action(const TaskEnv&)> fresh_action;
};

// One verification as logged (docs/sw.md "Verification log"). Distances are the
// verifier's weighted L1 (sp::verify), so they compare directly with T_s.
struct VerifyRecord {
  int64_t step = 0;
  int chunk_index = 0;     // index of the verified action in its chunk
  double staleness = 0;    // stale predicted action vs the float VLA on the current frame
  double quant_error = 0;  // float VLA vs the quantized sVLA, same frame
  double dist = 0;         // predicted vs sVLA: what the decision used
  bool accept = false;
  bool bad = false;        // truly bad: the verifier rejects it against the float VLA on the current frame (staleness >= T_s)
  std::array<double, ACTION_DIMS> terms{};  // dist split by dimension (StatePredictorAdapter::terms, float)
};

// sVLA layer shapes for a frame of rows x cols features (docs/sw.md): rows x cols
// -> hidden, rows x hidden -> hidden, pooled 1 x hidden -> 7.
std::vector<LinearShape> svla_layers(int rows, int cols, int hidden);

// The paper-scale reading of the sVLA ("constructed from OpenVLA", ~10 % of its
// FLOPs through zero blocks): the 7 linear layers of each of Llama-2-7B's 32
// decoder layers over OpenVLA's 256 patch tokens, with the frame's block statistics.
std::vector<LinearShape> openvla_svla_layers();

struct DataflowParams {
  int L = 8;
  double period_s = 0.05;        // robot control period (LIBERO / ManiSkill run at 20 Hz)
  // Corki-ADAP waypoint tolerance: the tube radius around a segment's chord, metres
  // (assumption: 5 mm, the order of the position error budget of waypoint
  // extraction in AWE, Shi et al. 2023; Dadu-Corki's own is not in our sources).
  double corki_tol_m = 0.005;
  // false (default): corki infers each chunk on the frame after the segment, as the
  // Corki release's rollout does (robot_flamingo/eval/eval_utils.py, rollout: a new
  // inference when planned_actions is empty). true: the next inference is streamed
  // from the frame before the segment's last action and aligned by that action
  // (our model of Dadu-Corki's pipeline); it stalls the learned policy one step from
  // the end of a sub-task (docs/sw.md "Dataflow"), so it is no baseline.
  bool corki_stream = false;
  // > 0: the episode also ends after this many committed actions (rollbacks not
  // counted); the environment's own step cap (which counts every robot step)
  // should then be larger. EpisodeStats::success_past_cap says whether the success
  // needed more than `action_cap` robot steps including reverse motions.
  int action_cap = 0;
};

struct EpisodeStats {
  bool success = false;
  int committed = 0;        // forward actions executed and kept
  int verified = 0, accepted = 0, rejected = 0, rollbacks = 0;
  int active = 0, inactive = 0;  // environmental state at each committed action
  int vla_calls = 0;        // completed VLA inferences whose chunk was used
  int spec_launched = 0, spec_terminated = 0;
  int streamed = 0;         // next-chunk inferences streamed during the motion and used (corki, v4, v5)
  int env_steps = 0;        // robot steps including reverse motions
  int stages = 1;           // sub-tasks of the episode (TaskEnv::stages())
  double wall_s = 0;
  double path_m = 0;
  std::array<double, NUM_RESOURCES> busy{}, wasted{};
  std::array<bool, NUM_RESOURCES> present{};
  double energy_j = 0;
  double block_zero = 0, block_low = 0, block_high = 0;  // mean fractions over sVLA frames
  int svla_frames = 0;
  // The episode succeeded within action_cap committed actions but needed more than
  // action_cap robot steps including reverse motions (a failure when rollbacks count).
  bool success_past_cap = false;
  std::vector<VerifyRecord> verifications;  // with Platform::fresh_action
};

// One robot step as the controller saw it (for co-simulation traces): emitted
// just before env.step() with the observation of that step.
struct StepEvent {
  Observation observed, truth;
  std::optional<Action> predicted, expected;
  Action executed;
  bool active = false;      // environmental state of the step (modes with state prediction)
  bool has_state = false;
  bool verified = false, accept = false;
  bool rollback = false;    // executed is a compensating reverse motion
  double l1 = 0;            // weighted L1 distance (when verified)
  bool refresh = false;     // the sVLA processed this frame without a previous one
  const FeatureFrame* features = nullptr;  // the frame the sVLA processed at this step, if any
};
using StepHook = std::function<void(const StepEvent&)>;

// Runs one episode from env's current (reset) state until env.done().
EpisodeStats run_episode(Mode mode, TaskEnv& env, Vla& vla, SVla& svla, const StatePredictorAdapter& sp,
                         const Platform& pf, const DataflowParams& dp, Timeline* tl = nullptr,
                         const StepHook& hook = {});

// Block statistics of a frame against the previous one, through the bit-exact
// preprocessing model (quantize_residual) with the encoded thresholds.
BlockStats frame_block_stats(const FeatureFrame& cur, const FeatureFrame* prev, double t_z, double t_h);

}  // namespace specvla::sw
