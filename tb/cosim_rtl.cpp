// The Verilated accelerator tops of the co-simulation (cosim_rtl.hpp).
#include "cosim_rtl.hpp"

#include <optional>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include <fmt/format.h>

#include "specvla/perf_model.hpp"
#include "tb_common.hpp"
#include "top_harness.hpp"
#include "top_vtops.hpp"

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

// Every configuration of rtl/specvla_top_spec.toml this build links (tb/top_vtops.hpp:
// the long ones only in a SPECVLA_LONG build).
using Tops = ttb::AllTops<ttb::TopList>;

std::vector<std::string> top_names() {
  std::vector<std::string> n;
  Tops::each([&](auto* v) { n.emplace_back(ttb::VTop<std::remove_pointer_t<decltype(v)>>::name); });
  return n;
}

namespace {
std::string top_label(const std::string& name, const top::TopConfig& c) {
  std::string ch = c.channels > 1 ? fmt::format(" x {} channels", c.channels) : "";
  return fmt::format("{} lanes x {} PEs, {}-word port{} (Vtop_{})", c.lanes, c.pe_per_line, c.port_words, ch, name);
}

// Whether `name` is a configuration of the spec (built here or not).
bool in_spec(const std::string& name) {
  for (const char* n : ttb::CONFIG_NAMES)
    if (name == n) return true;
  return false;
}
}  // namespace

TopChoice top_choice(const std::string& name) {
  std::optional<TopChoice> hit;
  Tops::each([&](auto* v) {
    using V = ttb::VTop<std::remove_pointer_t<decltype(v)>>;
    if (name == V::name) hit = TopChoice{name, top_label(name, V::config()), V::config()};
  });
  if (hit) return *hit;
  std::string known;
  for (const auto& n : top_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("unknown top configuration '{}' (built here: {}{})", name, known,
                                          in_spec(name) ? fmt::format("; '{}' needs a -DSPECVLA_LONG=ON build", name)
                                                        : ""));
}

DramModel dram_model(const std::string& preset, const top::TopConfig& c) {
  const perf::DramConfig d = perf::dram_preset(preset);
  DramModel m;
  m.preset = preset;
  m.preset_bytes_per_cycle = d.bytes_per_cycle;
  m.timing.latency = d.latency;
  m.port_bytes_per_cycle = c.port_words * c.channels * (p::MEM_W / 8.0);  // PortWords words per cycle per channel
  m.clipped = d.bytes_per_cycle > m.port_bytes_per_cycle;
  m.timing.bytes_per_cycle = m.clipped ? m.port_bytes_per_cycle : d.bytes_per_cycle;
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

// The unit behind one Verilated class (the harness templates are per class).
struct TopUnit::Impl {
  ttb::Memory mem;
  explicit Impl(const DramModel& d) : mem(d.timing) {}
  virtual ~Impl() = default;
  virtual void program_sp(const sp::Config& c) = 0;
  virtual SpResult run_sp(const std::vector<ttb::SpBeat>& beats) = 0;
  virtual TopRun run_layer(const top::LayerRegs& r, const top::tb::Bases& b, uint64_t max_cycles) = 0;
  virtual std::string keep() = 0;
  virtual uint64_t cycle() = 0;
};

template <class V>
struct TopUnit::ImplOf final : TopUnit::Impl {
  ttb::TopHarness<V> h;
  ImplOf(const std::string& name, const top::TopConfig& c, bool trace, const DramModel& d)
      : Impl(d), h(name, c, trace) {}
  void program_sp(const sp::Config& c) override { ttb::program_sp(h, c); }
  SpResult run_sp(const std::vector<ttb::SpBeat>& beats) override { return ttb::run_sp(h, beats); }
  TopRun run_layer(const top::LayerRegs& r, const top::tb::Bases& b, uint64_t max_cycles) override {
    h.program(r, b);
    ttb::RunResult res;
    TopRun out;
    out.timeout = !h.start_and_run(mem, res, max_cycles);
    out.err = res.err;
    out.err_code = res.err_code;
    for (int k = 0; k < ttb::NCOUNTERS; ++k) out.cnt[k] = res.cnt[k];
    return out;
  }
  std::string keep() override { return h.dut().keep(); }
  uint64_t cycle() override { return h.dut().cycle(); }
};

TopUnit::TopUnit(const TopChoice& top, const std::string& name, bool trace, const DramModel& dram) {
  Tops::each([&](auto* v) {
    using V = std::remove_pointer_t<decltype(v)>;
    if (top.name == ttb::VTop<V>::name) impl_ = std::make_unique<ImplOf<V>>(name, top.config, trace, dram);
  });
  if (!impl_) throw std::invalid_argument(fmt::format("co-simulation: no Verilated top '{}'", top.name));
}
TopUnit::~TopUnit() {
  safe_teardown();
  impl_.reset();
}
std::string TopUnit::keep_wave() { return impl_->keep(); }
uint64_t TopUnit::sim_cycles() const { return impl_->cycle(); }
top::tb::Memory& TopUnit::dram() { return impl_->mem; }

void TopUnit::set_sp_config(const sp::Config& c) { impl_->program_sp(c); }

SpResult TopUnit::verify(const sp::ActionRaw& predicted, const sp::ActionRaw& expected) {
  ttb::SpBeat b;
  b.a = predicted;
  b.b = expected;
  b.last = true;
  return impl_->run_sp({b});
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
  return impl_->run_sp(beats);
}

TopRun TopUnit::run_layer(const top::LayerRegs& r, const top::tb::Bases& b, uint64_t max_cycles) {
  return impl_->run_layer(r, b, max_cycles);
}

}  // namespace specvla::cosim
