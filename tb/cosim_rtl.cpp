// The Verilated accelerator top of the co-simulation (cosim_rtl.hpp).
#include "cosim_rtl.hpp"

#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "Vtop_l2p4.h"
#include "specvla/perf_model.hpp"
#include "tb_common.hpp"
#include "top_configs.hpp"
#include "top_harness.hpp"

namespace specvla::cosim {

namespace p = specvla::param;
namespace ttb = specvla::top::tb;
static_assert(std::tuple_size_v<decltype(TopRun::cnt)> == ttb::NCOUNTERS, "TopRun holds every counter");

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

top::TopConfig top_config() { return ttb::l2p4_config(); }

DramModel dram_model(const std::string& preset) {
  const perf::DramConfig d = perf::dram_preset(preset);
  DramModel m;
  m.preset = preset;
  m.preset_bytes_per_cycle = d.bytes_per_cycle;
  m.timing.latency = d.latency;
  const double port = p::MEM_W / 8.0;  // one word per cycle
  m.clipped = d.bytes_per_cycle > port;
  m.timing.bytes_per_cycle = m.clipped ? port : d.bytes_per_cycle;
  return m;
}

// Verilator 5.006 erases a model's scopes through the *thread's* current
// context (Verilated::threadContextp(), set by the last model constructed),
// not the model's own one: destroying models in any other order than the
// reverse of construction makes it lock a freed context (a hang). Every unit
// therefore points the thread at a context that lives for the whole process,
// holding no scopes, before its model is destroyed.
void safe_teardown() {
  static VerilatedContext* const anchor = new VerilatedContext;  // never destroyed on purpose
  Verilated::threadContextp(anchor);
}

struct TopUnit::Impl {
  ttb::TopHarness<Vtop_l2p4> h;
  ttb::Memory mem;
  Impl(const std::string& name, bool trace, const DramModel& d) : h(name, top_config(), trace), mem(d.timing) {}
};

TopUnit::TopUnit(const std::string& name, bool trace, const DramModel& dram)
    : impl_(std::make_unique<Impl>(name, trace, dram)) {}
TopUnit::~TopUnit() {
  safe_teardown();
  impl_.reset();
}
std::string TopUnit::keep_wave() { return impl_->h.dut().keep(); }
uint64_t TopUnit::sim_cycles() const { return impl_->h.dut().cycle(); }
top::tb::Memory& TopUnit::dram() { return impl_->mem; }

void TopUnit::set_sp_config(const sp::Config& c) { ttb::program_sp(impl_->h, c); }

SpResult TopUnit::verify(const sp::ActionRaw& predicted, const sp::ActionRaw& expected) {
  ttb::SpBeat b;
  b.a = predicted;
  b.b = expected;
  b.last = true;
  return ttb::run_sp(impl_->h, {b});
}

SpResult TopUnit::state(bool closed, const sp::CoordRaw& g, const std::vector<sp::CoordRaw>& objs) {
  std::vector<ttb::SpBeat> beats;
  ttb::SpBeat hd;
  hd.mode = hd.hdr = true;
  hd.gs = closed;
  for (int k = 0; k < 3; ++k) hd.a[k] = g[k];
  hd.last = objs.empty();
  beats.push_back(hd);
  for (size_t i = 0; i < objs.size(); ++i) {
    ttb::SpBeat o;
    o.mode = true;
    for (int k = 0; k < 3; ++k) o.a[k] = objs[i][k];
    o.last = i + 1 == objs.size();
    beats.push_back(o);
  }
  return ttb::run_sp(impl_->h, beats);
}

TopRun TopUnit::run_layer(const top::LayerRegs& r, const top::tb::Bases& b, uint64_t max_cycles) {
  auto& h = impl_->h;
  h.program(r, b);
  ttb::RunResult res;
  TopRun out;
  out.timeout = !h.start_and_run(impl_->mem, res, max_cycles);
  out.err = res.err;
  out.err_code = res.err_code;
  for (int k = 0; k < ttb::NCOUNTERS; ++k) out.cnt[k] = res.cnt[k];
  return out;
}

}  // namespace specvla::cosim
