// The co-simulation engine (docs/cosim.md): every state prediction,
// verification and sVLA layer of an episode goes to the Verilated accelerator
// top (cosim_rtl.hpp), programmed through its registers with the layer images
// in its DRAM model as a driver would; every result, output tensor, counter
// and cycle count is compared with the golden model and the performance model
// as it happens. The first difference throws Mismatch (step, unit, layer,
// where, expected vs got, FST waveform path).
//
// Adapters put the engine behind the host software's interfaces:
//   RtlStatePredictor  the controller's StatePredictorAdapter (decisions from the RTL)
//   RtlSVla            the sVLA (its layer products checked against the RTL's)
//   RtlHwTiming        the dataflow's HwTiming (the RTL's cycle counts)
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cosim_rtl.hpp"
#include "specvla/sw/controller.hpp"
#include "specvla/sw/hw_timing.hpp"
#include "specvla/sw/policy.hpp"

namespace specvla::cosim {

// Everything the hardware needs, from the host software or from a trace header.
struct Setup {
  sp::Config sp_cfg;  // encoded by the host's StatePredictorAdapter
  PreprocConfig pre;
  int rows = 0, cols = 0, hidden = 0;  // layer 1: rows x cols -> hidden; layer 2: rows x hidden -> hidden
  std::array<pe::WeightMat, 2> w;      // cols x hidden, hidden x hidden (s16)
  std::array<int, 2> w_frac{};         // real weight = int / 2^frac
  double clock_hz = 500e6;             // paper: 500 MHz (for the dataflow's seconds)
  // Throws std::invalid_argument on sizes the layer path cannot run.
  void check() const;
};

// The analytic stand-in configured like the co-simulated RTL (2 lanes, 2 x 4
// PEs): the state predictor's modeled cycles and the pooled readout layer.
sw::AnalyticHwParams modeled_params(double clock_hz);

// One sVLA layer of a frame on the top, summed over its K passes.
struct LayerLog {
  bool ran = false;
  int k_parts = 0;           // passes of the host's K split (top::k_slices)
  int64_t cycles = 0;        // RTL: CNT0 (cycles busy, START .. done) over the passes
  int64_t pre_cycles = 0, wload_cycles = 0, comp_cycles = 0;  // RTL: CNT7..9
  double modeled_cycles = 0; // performance model (perf::layer_timing, exact beat counts); checked equal
  int64_t dram_bytes = 0;    // words the top read and wrote x 64 (perf model's count, RTL-checked cycles)
  int64_t zero = 0, low = 0, high = 0;  // block classes
  int64_t rtl_cycles() const { return cycles; }
};

struct StepLog {
  int64_t step = 0;
  bool has_state = false, active = false;
  int objects = 0;
  int64_t sp_cycles = 0;
  double sp_modeled = 0;
  bool verified = false, accept = false, terminate = false;
  uint64_t dist_raw = 0;
  int64_t verify_cycles = 0;
  double verify_modeled = 0;
  bool svla = false, refresh = false;
  std::array<LayerLog, 2> layer{};
  int64_t rtl_cycles() const;
  double modeled_cycles() const;
};

class Mismatch : public std::runtime_error {
 public:
  Mismatch(int64_t step, std::string unit, int layer, std::string where, std::string expected, std::string got,
           std::string wave);
  int64_t step;
  std::string unit, where, expected, got, wave;
  int layer;  // 1, 2 or 0 (not a layer)
};

struct EngineOptions {
  Fault fault;
  std::string dram = "ddr4-3200";  // perf::dram_preset of the memory model (latency, bandwidth)
  bool waves = false;  // trace every unit for the whole run (slower); else only re-simulated failures
  std::string wave_prefix = "cosim";
};

// The host's operations between the layers (outside the hardware, as the sVLA
// does them): H = X W_real on a refresh frame, else H += dY * s * 2^-frac; the
// next layer's input is ReLU(H1) in Q7.8.
class HostLayers {
 public:
  explicit HostLayers(const Setup& s);
  void apply(int layer, const FeatMat& x, bool refresh, const pe::OutMat& dy);
  FeatMat layer2_input() const;
  const Eigen::MatrixXd& h(int layer) const { return h_[layer]; }

 private:
  std::array<Eigen::MatrixXd, 2> wr_, h_;
  std::array<double, 2> scale_{};
};

class Engine {
 public:
  Engine(const Setup& s, const EngineOptions& o);
  ~Engine();
  const Setup& setup() const { return s_; }

  // Environmental state of an observation (Algorithm 1) by the RTL.
  sp::EnvResult state(const sw::Observation& obs);
  // Verification of predicted vs expected at the step of the last state() call.
  sp::VerifyResult verify(const sw::Action& predicted, const sw::Action& expected);
  // The sVLA's hardware work on one frame: layer 1 on x1 (residual against the
  // previous frame, or X_{t-1} = 0 on refresh), layer 2 on ReLU(H1) computed
  // by `host`, which is updated with the RTL's outputs (dY = Y_t - Y_{t-1}).
  void svla_frame(int64_t step, const FeatMat& x1, bool refresh, HostLayers& host);
  const DramModel& dram() const { return dram_; }

  const std::vector<StepLog>& log() const { return log_; }
  const StepLog& last() const { return log_.back(); }
  int64_t current_step() const { return cur_step_; }
  // Replay: the step the next verification belongs to (live runs take it from state()).
  void begin_step(int64_t step) { cur_step_ = step; }
  uint64_t simulated_cycles() const;  // clock cycles of all RTL units so far

  // For RtlHwTiming: the cycles of the last state / verify transaction, each
  // handed out once (a second request without a new transaction throws).
  int64_t take_state_cycles();
  int64_t take_verify_cycles();

 private:
  // The driver's DRAM buffers of one sVLA layer (word addresses).
  struct LayerBufs {
    std::vector<top::KSlice> slices;
    std::vector<pe::WeightMat> wp;                // padded weights of each slice
    std::vector<uint32_t> w_base, zero_base;      // per slice
    std::vector<std::array<uint32_t, 2>> x_base;  // per slice and frame parity
    std::array<uint32_t, 2> y_base{};             // Y ping-pong
    int y_cur = 0;                                // the buffer that holds Y_{t-1}
    int tiles = 0;
    top::YMat y;                                  // Y_{t-1} (golden model; the RTL's is checked equal)
  };
  struct Pass;
  StepLog& entry(int64_t step);
  bool fault_now(FaultKind k);
  uint32_t alloc(int64_t words);
  void setup_buffers();
  void run_layer(int64_t step, int l, const FeatMat& x, const FeatMat& prev, bool refresh, LayerLog& ll,
                 pe::OutMat& dy);
  Setup s_;
  EngineOptions o_;
  DramModel dram_;
  top::TopConfig tc_;
  std::unique_ptr<TopUnit> top_;
  sw::AnalyticHwTiming modeled_;
  std::vector<StepLog> log_;
  int64_t cur_step_ = -1;
  bool fault_done_ = false;
  bool state_fresh_ = false, verify_fresh_ = false;
  std::array<FeatMat, 2> prev_;
  bool have_prev_ = false;
  std::array<LayerBufs, 2> bufs_;
  uint32_t next_addr_ = 0x1000;
  int64_t frame_ = 0;  // frames run (the X buffer parity)
};

// The controller's decisions made by the RTL.
class RtlStatePredictor final : public sw::StatePredictorAdapter {
 public:
  RtlStatePredictor(const sw::SpSettings& s, Engine& e);  // checks that both encode the same registers
  bool active(const sw::Observation& obs) const override;
  Verdict verify(const sw::Action& predicted, const sw::Action& expected) const override;

 private:
  Engine& e_;
};

// The quantized sVLA with its layer products computed by the RTL as well: after
// each frame the sVLA's accumulated layer outputs must equal H_prev + RTL dY * s
// bit for bit (a difference is a Mismatch).
class RtlSVla final : public sw::SVla {
 public:
  RtlSVla(std::shared_ptr<const sw::SvlaWeights> w, const sw::SvlaConfig& c, Engine& e);
  sw::Action expected_action(const sw::TaskEnv& env) override;  // once per step, cached

 private:
  sw::QuantSVla inner_;
  Engine& e_;
  HostLayers host_;
  int64_t last_step_ = -1;
  sw::Action last_{};
};

// The dataflow's hardware timing from the RTL's cycle counts: state prediction
// and verification = the last transaction's cycles; the sVLA = the RTL cycles
// of layers 1 and 2 on the current frame (running the sVLA on it if it has not
// run yet) plus the analytic estimate of the pooled readout layer, which the
// hardware path of this kit does not run. Plus the host link of the stand-in.
class RtlHwTiming final : public sw::HwTiming {
 public:
  RtlHwTiming(Engine& e, RtlSVla& svla, const sw::TaskEnv& env);
  std::string name() const override { return "Verilated RTL (co-simulation)"; }
  double svla_seconds(const std::vector<sw::LinearShape>& layers, const sw::BlockStats& stats) const override;
  double svla_seconds(const std::vector<sw::LinearShape>& layers,
                      const std::vector<sw::BlockStats>& per_layer) const override;
  double state_predict_seconds(int n_objects) const override;
  double verify_seconds() const override;
  double busy_power_w() const override { return model_.busy_power_w(); }
  double idle_power_w() const override { return model_.idle_power_w(); }

 private:
  Engine& e_;
  RtlSVla& svla_;
  const sw::TaskEnv& env_;
  sw::AnalyticHwTiming model_;
};

}  // namespace specvla::cosim
