// Co-simulation engine: RTL in the loop, golden model as the checker (cosim_engine.hpp).
#include "cosim_engine.hpp"

#include <cmath>
#include <functional>
#include <utility>

#include <fmt/format.h>

#include "preproc_harness.hpp"  // compare_streams
#include "specvla/fixed.hpp"
#include "specvla/params.hpp"

namespace specvla::cosim {

namespace p = specvla::param;

// ---- setup ------------------------------------------------------------------------

void Setup::check() const {
  if (rows < 1 || cols < 1 || hidden < 1 || cols % p::BLOCK != 0 || hidden % p::BLOCK != 0)
    throw std::invalid_argument(fmt::format(
        "co-simulation: layer sizes rows={} cols={} hidden={} (cols and hidden must be positive multiples of {})",
        rows, cols, hidden, p::BLOCK));
  if (w[0].rows() != cols || w[0].cols() != hidden || w[1].rows() != hidden || w[1].cols() != hidden)
    throw std::invalid_argument(fmt::format("co-simulation: weights {}x{} and {}x{} do not fit {} -> {} -> {}",
                                            w[0].rows(), w[0].cols(), w[1].rows(), w[1].cols(), cols, hidden,
                                            hidden));
  check_config(pre, true);
}

sw::AnalyticHwParams modeled_params(double clock_hz) {
  sw::AnalyticHwParams hp;
  hp.clock_hz = clock_hz;
  hp.lanes = LAYER_LANES;
  hp.pe_lines = LAYER_LANES;
  hp.pe_per_line = LAYER_PE_PER_LINE;
  return hp;
}

int64_t StepLog::rtl_cycles() const {
  return sp_cycles + verify_cycles + layer[0].rtl_cycles() + layer[1].rtl_cycles();
}
double StepLog::modeled_cycles() const {
  return sp_modeled + verify_modeled + layer[0].modeled_cycles + layer[1].modeled_cycles;
}

Mismatch::Mismatch(int64_t step_, std::string unit_, int layer_, std::string where_, std::string expected_,
                   std::string got_, std::string wave_)
    : std::runtime_error(fmt::format("co-simulation mismatch at step {}, {}{}: {}\n  expected: {}\n  got:      {}\n"
                                     "  waveform: {}",
                                     step_, unit_, layer_ > 0 ? fmt::format(", layer {}", layer_) : "", where_,
                                     expected_, got_, wave_)),
      step(step_),
      unit(std::move(unit_)),
      where(std::move(where_)),
      expected(std::move(expected_)),
      got(std::move(got_)),
      wave(std::move(wave_)),
      layer(layer_) {}

// ---- host layers ----------------------------------------------------------------------

HostLayers::HostLayers(const Setup& s) {
  for (int l = 0; l < 2; ++l) {
    wr_[l] = Eigen::MatrixXd(s.w[l].rows(), s.w[l].cols());
    for (int i = 0; i < s.w[l].rows(); ++i)
      for (int j = 0; j < s.w[l].cols(); ++j) wr_[l](i, j) = std::ldexp(static_cast<double>(s.w[l](i, j)), -s.w_frac[l]);
    scale_[l] = quant_step(s.pre) * std::ldexp(1.0, -s.w_frac[l]);
    h_[l] = Eigen::MatrixXd::Zero(s.rows, s.hidden);
  }
}

void HostLayers::apply(int l, const FeatMat& x, bool refresh, const pe::OutMat& dy) {
  if (refresh) {  // dense frame on the host, as the sVLA computes it (sw/src/policy.cpp)
    const Eigen::MatrixXd xr = x.cast<double>() / 256.0;
    h_[l] = xr * wr_[l];
    return;
  }
  for (int n = 0; n < h_[l].rows(); ++n)
    for (int m = 0; m < h_[l].cols(); ++m) h_[l](n, m) += static_cast<double>(dy(n, m)) * scale_[l];
}

FeatMat HostLayers::layer2_input() const {
  FeatMat a(h_[0].rows(), h_[0].cols());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) a(i, j) = feature_to_fixed(std::max(h_[0](i, j), 0.0));
  return a;
}

// ---- engine -------------------------------------------------------------------------------

Engine::Engine(const Setup& s, const EngineOptions& o)
    : s_(s), o_(o), modeled_(modeled_params(s.clock_hz)) {
  s_.check();
  sp_ = std::make_unique<SpUnit>(o_.wave_prefix + "_state_predictor", o_.waves);
  sp_->set_config(s_.sp_cfg);
  layer_ = std::make_unique<LayerUnit>(o_.wave_prefix + "_layer", o_.waves);
}
Engine::~Engine() = default;

uint64_t Engine::simulated_cycles() const { return sp_->sim_cycles() + layer_->sim_cycles(); }

StepLog& Engine::entry(int64_t step) {
  if (!log_.empty() && step < log_.back().step)
    throw std::logic_error(fmt::format("co-simulation: step {} after step {}", step, log_.back().step));
  if (log_.empty() || log_.back().step != step) {
    log_.emplace_back();
    log_.back().step = step;
  }
  return log_.back();
}

bool Engine::fault_now(FaultKind k) {
  if (o_.fault.kind != k || fault_done_ || cur_step_ < o_.fault.step) return false;
  fault_done_ = true;
  return true;
}

int64_t Engine::take_state_cycles() {
  if (!state_fresh_) throw std::logic_error("co-simulation timing: state-prediction time asked without a new RTL transaction");
  state_fresh_ = false;
  return log_.back().sp_cycles;
}
int64_t Engine::take_verify_cycles() {
  if (!verify_fresh_) throw std::logic_error("co-simulation timing: verification time asked without a new RTL transaction");
  verify_fresh_ = false;
  return log_.back().verify_cycles;
}

namespace {
std::string sp_str(const SpResult& r) {
  if (r.state) return fmt::format("state{{active={}, count={}, min_dist={}}}", int(r.active), r.count, r.dist);
  return fmt::format("verify{{accept={}, dist={}}}", int(r.accept), r.dist);
}
// Re-runs a state predictor transaction on a fresh traced unit and keeps its waveform.
std::string sp_wave(const std::string& name, const sp::Config& cfg, const std::function<SpResult(SpUnit&)>& txn,
                    const SpResult& first) {
  SpUnit u(name, true);
  u.set_config(cfg);
  const SpResult r = txn(u);
  const bool same = sp_str(r) == sp_str(first) && r.cycles == first.cycles && r.terminate_pulses == first.terminate_pulses;
  return u.keep_wave() + (same ? " (re-simulated from reset; same result)" : " (re-simulated from reset: the result differs, history-dependent fault)");
}
}  // namespace

sp::EnvResult Engine::state(const sw::Observation& obs) {
  cur_step_ = obs.step;
  if (obs.gripper_state != 1 && obs.gripper_state != -1)
    throw std::invalid_argument(fmt::format("step {}: gripper state {} (expected -1 or +1)", obs.step, obs.gripper_state));
  StepLog& L = entry(obs.step);
  const bool closed = obs.gripper_state == 1;
  const sp::CoordRaw g = sp::coords_to_fixed(obs.gripper_pos);
  std::vector<sp::CoordRaw> objs;
  for (const auto& o : obs.objects) objs.push_back(sp::coords_to_fixed(o.pos));
  const sp::EnvResult want = sp::predict_state_raw(s_.sp_cfg, closed, g, objs);
  const auto txn = [&](SpUnit& u) { return u.state(closed, g, objs); };
  const SpResult r = txn(*sp_);
  auto fail = [&](const std::string& where, const std::string& exp) {
    const std::string wave = o_.waves ? sp_->keep_wave() : sp_wave(fmt::format("{}_step{}_state", o_.wave_prefix, obs.step), s_.sp_cfg, txn, r);
    throw Mismatch(obs.step, "state predictor (environmental state)", 0, where, exp, sp_str(r), wave);
  };
  const std::string exp = fmt::format("state{{active={}, count={}, min_dist={}}} (specvla::sp::predict_state_raw)",
                                      int(want.active), want.near_count, want.min_dist_raw);
  if (!r.state || r.active != want.active || r.count != want.near_count || r.dist != want.min_dist_raw)
    fail(fmt::format("result of the transaction ({} objects)", objs.size()), exp);
  if (r.terminate_pulses != 0 || r.terminate_outside) fail("terminate_o pulsed on a state transaction", "no pulse");
  if (r.cycles != r.beats + 3)
    fail("cycle count (docs/arch.md: last beat + 3 cycles)", fmt::format("{} cycles", r.beats + 3));
  if (L.has_state) throw std::logic_error(fmt::format("co-simulation: two state predictions at step {}", obs.step));
  L.has_state = true;
  L.active = r.active;
  L.objects = static_cast<int>(objs.size());
  L.sp_cycles = r.cycles;
  const auto& hp = modeled_.params();
  L.sp_modeled = hp.sp_fixed_cycles + hp.sp_cycles_per_object * static_cast<double>(objs.size());
  state_fresh_ = true;
  return sp::EnvResult{r.active, r.count, r.dist};
}

sp::VerifyResult Engine::verify(const sw::Action& predicted, const sw::Action& expected) {
  if (cur_step_ < 0) throw std::logic_error("co-simulation: verification before any state prediction");
  StepLog& L = entry(cur_step_);
  const sp::ActionRaw a = sp::actions_to_fixed(s_.sp_cfg, predicted.v);
  const sp::ActionRaw b = sp::actions_to_fixed(s_.sp_cfg, expected.v);
  const sp::VerifyResult want = sp::verify(s_.sp_cfg, predicted.v, expected.v);
  sp::Config cfg = s_.sp_cfg;
  const bool fault = fault_now(FaultKind::SpThreshold);
  if (fault) {  // the RTL gets the opposite threshold: its decision must flip
    cfg.ts = want.accept ? 0 : sp::THR_MAX;
    sp_->set_config(cfg);
  }
  const auto txn = [&](SpUnit& u) { return u.verify(a, b); };
  const SpResult r = txn(*sp_);
  if (fault) sp_->set_config(s_.sp_cfg);
  auto fail = [&](const std::string& where, const std::string& exp) {
    const std::string wave = o_.waves ? sp_->keep_wave() : sp_wave(fmt::format("{}_step{}_verify", o_.wave_prefix, cur_step_), cfg, txn, r);
    throw Mismatch(cur_step_, "state predictor (verification)", 0, where, exp, sp_str(r) + (fault ? " [injected fault: T_s register]" : ""), wave);
  };
  const std::string exp = fmt::format("verify{{accept={}, dist={}}} (specvla::sp::verify)", int(want.accept), want.dist_raw);
  if (r.state || r.accept != want.accept || r.dist != want.dist_raw) fail("accept / reject decision and distance", exp);
  if (r.terminate_outside || r.terminate_pulses != (want.terminate ? 1 : 0))
    fail("termination signal terminate_o", fmt::format("{} pulse(s)", want.terminate ? 1 : 0));
  if (r.cycles != r.beats + 3) fail("cycle count (docs/arch.md: beat + 3 cycles)", fmt::format("{} cycles", r.beats + 3));
  if (L.verified) throw std::logic_error(fmt::format("co-simulation: two verifications at step {}", cur_step_));
  L.verified = true;
  L.accept = r.accept;
  L.terminate = r.terminate_pulses == 1;
  L.dist_raw = r.dist;
  L.verify_cycles = r.cycles;
  L.verify_modeled = modeled_.params().verify_cycles;
  verify_fresh_ = true;
  sp::VerifyResult out = want;  // equal to the RTL's in every field (checked above)
  out.accept = r.accept;
  out.terminate = L.terminate;
  return out;
}

namespace {
std::string beat_str(const std::vector<std::vector<Beat>>& s, int lane, size_t i) {
  if (lane >= static_cast<int>(s.size()) || i >= s[lane].size()) return "(no beat)";
  return to_string(s[lane][i]);
}
// Row of beat i of a lane stream: row_last beats before it.
int row_of(const std::vector<Beat>& lane, size_t i) {
  int r = 0;
  for (size_t j = 0; j < i && j < lane.size(); ++j) r += lane[j].row_last;
  return r;
}
bool same_result(const LayerResult& a, const LayerResult& b) {
  return a.streams == b.streams && a.out.rows() == b.out.rows() && a.out.cols() == b.out.cols() &&
         (a.out.size() == 0 || a.out == b.out) && a.pre_cycles == b.pre_cycles && a.pe_cycles == b.pe_cycles;
}
}  // namespace

void Engine::svla_frame(int64_t step, const FeatMat& x1, bool refresh, HostLayers& host) {
  cur_step_ = std::max(cur_step_, step);
  StepLog& L = entry(step);
  if (L.svla) throw std::logic_error(fmt::format("co-simulation: two sVLA frames at step {}", step));
  if (!refresh && !have_prev_)
    throw std::invalid_argument(fmt::format("step {}: residual frame without a previous frame (the first frame must be a refresh)", step));
  if (x1.rows() != s_.rows || x1.cols() != s_.cols)
    throw std::invalid_argument(fmt::format("step {}: frame {}x{}, the layer is {}x{}", step, x1.rows(), x1.cols(), s_.rows, s_.cols));
  L.svla = true;
  L.refresh = refresh;
  std::array<FeatMat, 2> x;
  x[0] = x1;
  for (int l = 0; l < 2; ++l) {
    if (l == 1) x[1] = host.layer2_input();
    const FeatMat prev = refresh ? FeatMat(FeatMat::Zero(x[l].rows(), x[l].cols())) : prev_[l];
    const pe::WeightMat& W = s_.w[l];
    PreprocConfig cfg = s_.pre;
    pe::WeightMat wr;
    const pe::WeightMat* w_rtl = &W;
    std::string fault;
    if (fault_now(FaultKind::PreThreshold)) {
      cfg.tz = cfg.th = 0;
      fault = " [injected fault: T_z = T_h = 0 programmed]";
    }
    if (fault_now(FaultKind::PeWeight)) {
      wr = W;
      for (int k = 0; k < wr.rows(); ++k) wr(k, 0) = static_cast<int16_t>(wr(k, 0) ^ 0x8);
      w_rtl = &wr;
      fault = " [injected fault: weight bit 3 of column 0 flipped]";
    }
    const LayerResult res = layer_->run(x[l], prev, cfg, *w_rtl);
    const auto fail = [&](const std::string& where, const std::string& exp, const std::string& got) {
      std::string wave;
      if (o_.waves) {
        wave = layer_->keep_wave();
      } else {
        LayerUnit u(fmt::format("{}_step{}_layer{}", o_.wave_prefix, step, l + 1), true);
        const LayerResult again = u.run(x[l], prev, cfg, *w_rtl);
        wave = u.keep_wave() + (same_result(res, again) ? " (layer re-simulated from reset; same result)"
                                                         : " (layer re-simulated from reset: the result differs)");
      }
      throw Mismatch(step, "sVLA layer on preprocessing + PE array", l + 1, where, exp, got + fault, wave);
    };
    const QuantizedResidual qr = quantize_residual(x[l], prev, s_.pre);
    const auto want = condense(qr, LAYER_LANES);
    if (!res.protocol.empty()) fail("preprocessing output handshake", "valid/ready rules of numerics.md §6", res.protocol.front());
    if (res.pre_timeout) fail("preprocessing module", "all blocks processed", "timeout");
    if (const auto mm = specvla::tb::compare_streams(want, res.streams)) {
      const auto& lane = mm->index < want[mm->lane].size() ? want[mm->lane] : res.streams[mm->lane];
      const uint32_t bidx = mm->index < lane.size() ? lane[mm->index].bidx : 0;
      fail(fmt::format("condensed stream: row {}, block {} (lane {}, beat {})", row_of(lane, mm->index), bidx, mm->lane,
                       mm->index),
           beat_str(want, mm->lane, mm->index) + " (specvla::condense)", beat_str(res.streams, mm->lane, mm->index));
    }
    const pe::ArrayConfig ac = layer_array_config();
    const pe::LayerShape shape{static_cast<int>(x[l].rows()), static_cast<int>(x[l].cols() / p::BLOCK),
                               static_cast<int>(W.cols())};
    const pe::OutMat gold = pe::layer_output(want, W, shape, ac);
    if (res.pe_timeout || res.out.rows() != gold.rows() || res.out.cols() != gold.cols() ||
        res.pe_outputs != int64_t{pe::tiles(shape, ac)} * shape.rows)
      fail("PE array", fmt::format("{} row results", int64_t{pe::tiles(shape, ac)} * shape.rows), fmt::format("{} row results{}", res.pe_outputs, res.pe_timeout ? " (timeout)" : ""));
    for (int n = 0; n < gold.rows(); ++n)
      for (int m = 0; m < gold.cols(); ++m)
        if (res.out(n, m) != gold(n, m))
          fail(fmt::format("output dY row {}, column {} (tile {})", n, m, m / ac.pe_per_line),
               fmt::format("{} (specvla::pe::layer_output)", gold(n, m)), fmt::format("{}", res.out(n, m)));
    const pe::OutMat plain = qr.q.cast<int64_t>() * W.cast<int64_t>();
    if (plain != gold) fail("golden model vs plain int64 product q * W", "equal", "different (model bug)");
    const pe::CycleReport cr = pe::cycles(want, shape, ac);
    if (res.pe_cycles != cr.cycles)
      fail("PE array cycle count", fmt::format("{} cycles (specvla::pe::cycles)", cr.cycles), fmt::format("{} cycles", res.pe_cycles));
    LayerLog& ll = L.layer[l];
    ll.ran = true;
    ll.pre_cycles = res.pre_cycles;
    ll.pe_cycles = res.pe_cycles;
    for (int i = 0; i < qr.cls.size(); ++i) {
      const auto c = static_cast<BlockClass>(qr.cls.data()[i]);
      (c == BlockClass::Zero ? ll.zero : c == BlockClass::Low ? ll.low : ll.high) += 1;
    }
    const double nb = static_cast<double>(ll.zero + ll.low + ll.high);
    ll.modeled_cycles = modeled_.layer_cycles(sw::LinearShape{shape.rows, static_cast<int>(W.rows()), shape.cols},
                                              sw::BlockStats{ll.zero / nb, ll.low / nb, ll.high / nb});
    host.apply(l, x[l], refresh, res.out);
  }
  prev_ = {x[0], x[1]};
  have_prev_ = true;
}

// ---- adapters ---------------------------------------------------------------------------------

RtlStatePredictor::RtlStatePredictor(const sw::SpSettings& s, Engine& e) : StatePredictorAdapter(s), e_(e) {
  const sp::Config& a = config();
  const sp::Config& b = e.setup().sp_cfg;
  if (a.coef != b.coef || a.ts != b.ts || a.td != b.td || a.a_lo != b.a_lo || a.a_hi != b.a_hi)
    throw std::logic_error("co-simulation: the controller and the engine encode different state predictor registers");
}

bool RtlStatePredictor::active(const sw::Observation& obs) const { return e_.state(obs).active; }

sw::StatePredictorAdapter::Verdict RtlStatePredictor::verify(const sw::Action& predicted,
                                                             const sw::Action& expected) const {
  const sp::VerifyResult r = e_.verify(predicted, expected);
  return {r.accept, r.terminate, r.dist};
}

RtlSVla::RtlSVla(std::shared_ptr<const sw::SvlaWeights> w, const sw::SvlaConfig& c, Engine& e)
    : inner_(std::move(w), c), e_(e), host_(e.setup()) {}

sw::Action RtlSVla::expected_action(const sw::TaskEnv& env) {
  const int64_t step = env.observe_true().step;
  if (step == last_step_) return last_;
  const sw::Action a = inner_.expected_action(env);
  const bool refresh = inner_.last_stats().refresh;
  e_.svla_frame(step, inner_.net().last_input(), refresh, host_);
  const std::array<const Eigen::MatrixXd*, 2> hs{&inner_.net().h1(), &inner_.net().h2()};
  for (int l = 0; l < 2; ++l) {
    const Eigen::MatrixXd& want = *hs[l];
    const Eigen::MatrixXd& got = host_.h(l);
    for (int n = 0; n < want.rows(); ++n)
      for (int m = 0; m < want.cols(); ++m)
        if (!(want(n, m) == got(n, m)))
          throw Mismatch(step, "host sVLA vs RTL layer output", l + 1,
                         fmt::format("accumulated H[{}][{}] ({} frame)", n, m, refresh ? "refresh" : "residual"),
                         fmt::format("{:.17g} (the sVLA's own quantized path)", want(n, m)),
                         fmt::format("{:.17g} (H_prev + RTL dY * s * 2^-frac)", got(n, m)),
                         "(host-side comparison; the RTL layer itself matched the golden model)");
  }
  last_ = a;
  last_step_ = step;
  return a;
}

RtlHwTiming::RtlHwTiming(Engine& e, RtlSVla& svla, const sw::TaskEnv& env)
    : e_(e), svla_(svla), env_(env), model_(modeled_params(e.setup().clock_hz)) {}

double RtlHwTiming::svla_seconds(const std::vector<sw::LinearShape>& layers, const sw::BlockStats& stats) const {
  return svla_seconds(layers, std::vector<sw::BlockStats>(layers.size(), stats));
}

double RtlHwTiming::svla_seconds(const std::vector<sw::LinearShape>& layers,
                                 const std::vector<sw::BlockStats>& per_layer) const {
  svla_.expected_action(env_);  // the frame the dataflow times now (cached for the verification)
  const StepLog& L = e_.last();
  if (!L.svla || L.step != env_.observe_true().step)
    throw std::logic_error("co-simulation timing: no RTL sVLA frame for the current step");
  double cyc = static_cast<double>(L.layer[0].rtl_cycles() + L.layer[1].rtl_cycles());
  for (size_t i = 2; i < layers.size(); ++i)  // pooled readout: modeled (all low blocks unless given, as AnalyticHwTiming)
    cyc += model_.layer_cycles(layers[i], i < per_layer.size() ? per_layer[i] : sw::BlockStats{0, 1, 0});
  return cyc / model_.params().clock_hz + model_.params().host_link_us * 1e-6;
}

double RtlHwTiming::state_predict_seconds(int n_objects) const {
  const int64_t c = e_.take_state_cycles();
  if (e_.last().objects != n_objects)
    throw std::logic_error(fmt::format("co-simulation timing: state time for {} objects, the RTL saw {}", n_objects,
                                       e_.last().objects));
  return static_cast<double>(c) / model_.params().clock_hz + model_.params().host_link_us * 1e-6;
}

double RtlHwTiming::verify_seconds() const {
  return static_cast<double>(e_.take_verify_cycles()) / model_.params().clock_hz + model_.params().host_link_us * 1e-6;
}

}  // namespace specvla::cosim
