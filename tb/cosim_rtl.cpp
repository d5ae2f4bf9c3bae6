// Verilated units of the co-simulation (cosim_rtl.hpp).
#include "cosim_rtl.hpp"

#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "Vpe_array_l2p4.h"
#include "Vpreproc_l2.h"
#include "Vstate_predictor.h"
#include "pe_array_tb.hpp"
#include "preproc_harness.hpp"
#include "tb_common.hpp"

namespace specvla::cosim {

namespace p = specvla::param;
using specvla::tb::get_bits;
using specvla::tb::set_bits;

FaultKind parse_fault(const std::string& s) {
  if (s == "none") return FaultKind::None;
  if (s == "sp") return FaultKind::SpThreshold;
  if (s == "pre") return FaultKind::PreThreshold;
  if (s == "pe") return FaultKind::PeWeight;
  throw std::invalid_argument(fmt::format("unknown fault '{}' (known: none, sp, pre, pe)", s));
}

std::string to_string(FaultKind k) {
  switch (k) {
    case FaultKind::None: return "none";
    case FaultKind::SpThreshold: return "sp";
    case FaultKind::PreThreshold: return "pre";
    case FaultKind::PeWeight: return "pe";
  }
  return "?";
}

// Verilator 5.006 erases a model's scopes through the *thread's* current
// context (Verilated::threadContextp(), set by the last model constructed),
// not the model's own one: destroying models in any other order than the
// reverse of construction makes it lock a freed context (a hang). Every unit
// therefore points the thread at a context that lives for the whole process,
// holding no scopes, before its models are destroyed.
void safe_teardown() {
  static VerilatedContext* const anchor = new VerilatedContext;  // never destroyed on purpose
  Verilated::threadContextp(anchor);
}

// ---- state predictor -------------------------------------------------------------

namespace {
struct SpBeat {
  bool mode = false, hdr = false, last = false, gs = false;
  sp::ActionRaw a{}, b{};
};
}  // namespace

struct SpUnit::Impl {
  specvla::tb::Dut<Vstate_predictor> dut;
  Impl(const std::string& name, bool trace) : dut(name, trace) {
    auto& v = dut.m();
    v.clk_i = 0;
    v.in_valid_i = 0;
    v.out_ready_i = 1;
    dut.reset();
  }
  void drive(const SpBeat& b) {
    auto& v = dut.m();
    v.in_mode_i = b.mode;
    v.in_hdr_i = b.hdr;
    v.in_last_i = b.last;
    v.in_gs_i = b.gs;
    for (int k = 0; k < sp::DIMS; ++k) {
      set_bits(v.in_a_i, p::SP_IN_W * k, p::SP_IN_W, static_cast<uint16_t>(b.a[k]));
      set_bits(v.in_b_i, p::SP_IN_W * k, p::SP_IN_W, static_cast<uint16_t>(b.b[k]));
    }
  }
  // Presents the beats back to back with the output always ready, until the
  // transaction's one result has been taken.
  SpResult run(const std::vector<SpBeat>& beats) {
    auto& v = dut.m();
    SpResult r;
    r.beats = static_cast<int>(beats.size());
    size_t bi = 0;
    bool got = false;
    for (int64_t cyc = 0; cyc < 100000 && !got; ++cyc) {
      const bool valid = bi < beats.size();
      if (valid) drive(beats[bi]);
      v.in_valid_i = valid;
      v.out_ready_i = 1;
      dut.eval();
      const bool fire = valid && v.in_ready_o;
      if (v.terminate_o) {
        ++r.terminate_pulses;
        if (!v.out_valid_o) r.terminate_outside = true;
      }
      if (v.out_valid_o) {
        r.state = v.out_mode_o;
        r.accept = v.out_accept_o;
        r.active = v.out_active_o;
        r.count = v.out_count_o;
        r.dist = v.out_dist_o;
        r.cycles = cyc + 1;
        got = true;
      }
      dut.tick();
      if (fire) ++bi;
    }
    v.in_valid_i = 0;
    dut.eval();
    if (!got) throw std::runtime_error("state predictor RTL: no result within 100000 cycles (hang)");
    return r;
  }
};

SpUnit::SpUnit(const std::string& name, bool trace) : impl_(std::make_unique<Impl>(name, trace)) {}
SpUnit::~SpUnit() {
  safe_teardown();
  impl_.reset();
}
std::string SpUnit::keep_wave() { return impl_->dut.keep(); }
uint64_t SpUnit::sim_cycles() const { return impl_->dut.cycle(); }

void SpUnit::set_config(const sp::Config& c) {
  auto& v = impl_->dut.m();
  for (int k = 0; k < sp::DIMS; ++k) set_bits(v.cfg_coef_i, p::SP_COEF_W * k, p::SP_COEF_W, c.coef[k]);
  v.cfg_ts_i = c.ts;
  v.cfg_td_i = c.td;
  impl_->dut.eval();
}

SpResult SpUnit::verify(const sp::ActionRaw& predicted, const sp::ActionRaw& expected) {
  SpBeat b;
  b.a = predicted;
  b.b = expected;
  b.last = true;
  return impl_->run({b});
}

SpResult SpUnit::state(bool closed, const sp::CoordRaw& g, const std::vector<sp::CoordRaw>& objs) {
  std::vector<SpBeat> beats;
  SpBeat h;
  h.mode = h.hdr = true;
  h.gs = closed;
  for (int k = 0; k < 3; ++k) h.a[k] = g[k];
  h.last = objs.empty();
  beats.push_back(h);
  for (size_t i = 0; i < objs.size(); ++i) {
    SpBeat o;
    o.mode = true;
    for (int k = 0; k < 3; ++k) o.a[k] = objs[i][k];
    o.last = i + 1 == objs.size();
    beats.push_back(o);
  }
  return impl_->run(beats);
}

// ---- layer path ---------------------------------------------------------------------

pe::ArrayConfig layer_array_config() {
  pe::ArrayConfig c;
  c.lines = LAYER_LANES;
  c.pe_per_line = LAYER_PE_PER_LINE;
  c.res_depth = 16;  // rtl/pe_array.v default ResDepth (tb/pe.cmake: vpe_array_l2p4)
  return c;
}

struct LayerUnit::Impl {
  specvla::tb::PreprocHarness<Vpreproc_l2> pre;
  pe::tb::PeArrayTb<Vpe_array_l2p4> pe;
  Impl(const std::string& name, bool trace)
      : pre(name + "_preproc", LAYER_LANES, trace), pe(name + "_pe", layer_array_config(), trace) {}
};

LayerUnit::LayerUnit(const std::string& name, bool trace) : impl_(std::make_unique<Impl>(name, trace)) {}
LayerUnit::~LayerUnit() {
  safe_teardown();
  impl_.reset();
}

std::string LayerUnit::keep_wave() {
  const std::string a = impl_->pre.dut().keep();
  const std::string b = impl_->pe.keep_wave();
  return a + " and " + b;
}
uint64_t LayerUnit::sim_cycles() const { return impl_->pre.dut().cycle() + impl_->pe.sim_cycles(); }

LayerResult LayerUnit::run(const FeatMat& cur, const FeatMat& prev, const PreprocConfig& cfg,
                           const pe::WeightMat& w) {
  if (cur.rows() != prev.rows() || cur.cols() != prev.cols() || cur.cols() % p::BLOCK != 0 ||
      w.rows() != cur.cols())
    throw std::invalid_argument(fmt::format("layer unit: frames {}x{} / {}x{}, weights {}x{} do not fit", cur.rows(),
                                            cur.cols(), prev.rows(), prev.cols(), w.rows(), w.cols()));
  LayerResult r;
  auto& pre = impl_->pre;
  pre.reset();
  pre.set_config(cfg);
  std::mt19937_64 rng(1);  // no bubbles/stalls: the generator is never consulted
  const auto in = specvla::tb::lane_inputs(cur, prev, LAYER_LANES);
  size_t blocks = 0;
  for (const auto& l : in) blocks += l.size();
  const int drain = specvla::tb::PreprocHarness<Vpreproc_l2>::kMinDrain + 8;
  const auto pr = pre.run(in, specvla::tb::Traffic{}, rng, 64 * blocks + 1000, std::nullopt, drain);
  r.streams = pr.got;
  r.pre_cycles = static_cast<int64_t>(pr.cycles) - drain;
  r.pre_timeout = pr.timeout;
  r.protocol = pr.protocol;
  if (r.pre_timeout) return r;

  const pe::LayerShape shape{static_cast<int>(cur.rows()), static_cast<int>(cur.cols() / p::BLOCK),
                             static_cast<int>(w.cols())};
  // The PE array needs every active line to close every row; a malformed
  // stream from the preprocessing RTL would hang it, so check that first (the
  // caller's stream comparison reports the actual difference).
  const int act = pe::active_lines(shape, layer_array_config());
  for (int l = 0; l < LAYER_LANES; ++l) {
    int rows = 0;
    for (const Beat& b : r.streams[l]) rows += b.row_last;
    if ((l < act && rows != shape.rows) || (l >= act && !r.streams[l].empty())) return r;
  }
  pe::tb::RunOptions o;
  const auto pr2 = impl_->pe.run(r.streams, w, shape, o);
  r.out = pr2.out;
  r.pe_cycles = pr2.cycles;
  r.pe_outputs = pr2.outputs;
  r.pe_timeout = pr2.timeout;
  return r;
}

}  // namespace specvla::cosim
