#include "state_predictor_harness.hpp"

#include <algorithm>
#include <deque>

#include <fmt/format.h>

#include "Vstate_predictor.h"
#include "tb_common.hpp"

namespace specvla::tb::sp {

namespace p = specvla::param;

std::string to_string(const Result& r) {
  if (!r.state) return fmt::format("verify{{accept={}, dist={}}}", r.accept, r.dist);
  return fmt::format("state{{active={}, count={}, min_dist={}}}", r.active, r.count, r.dist);
}

Result expected(const m::Config& cfg, const Txn& t) {
  Result r;
  r.state = t.state;
  if (!t.state) {
    const auto v = m::verify_raw(cfg, t.a, t.b);
    r.accept = v.accept;
    r.dist = v.dist_raw;
  } else {
    const auto e = m::predict_state_raw(cfg, t.closed, t.g, t.objs);
    r.active = e.active;
    r.count = e.near_count;
    r.dist = e.min_dist_raw;
  }
  return r;
}

void beats_of(const Txn& t, std::vector<Beat>& out) {
  out.clear();
  if (!t.state) {
    Beat b;
    b.a = t.a;
    b.b = t.b;
    b.last = true;
    out.push_back(b);
    return;
  }
  Beat h;
  h.mode = h.hdr = true;
  h.gs = t.closed;
  std::copy(t.g.begin(), t.g.end(), h.a.begin());
  h.last = t.objs.empty();
  out.push_back(h);
  for (size_t i = 0; i < t.objs.size(); ++i) {
    Beat o;
    o.mode = true;
    std::copy(t.objs[i].begin(), t.objs[i].end(), o.a.begin());
    // Don't-care lanes carry noise: the RTL must ignore them in state mode.
    for (int k = 3; k < m::DIMS; ++k) o.a[k] = static_cast<int16_t>(0x5a5a + 977 * k + i);
    for (int k = 0; k < m::DIMS; ++k) o.b[k] = static_cast<int16_t>(0x1234 * (k + 1) + 31 * i);
    o.last = i + 1 == t.objs.size();
    out.push_back(o);
  }
}

namespace {

// Writes `width` bits of `v` at bit offset `lsb` of a Verilator wide signal.
template <class Wide>
void put_bits(Wide& w, int lsb, int width, uint64_t v) {
  for (int i = 0; i < width; ++i) {
    const int bit = lsb + i;
    const uint32_t mask = 1u << (bit % 32);
    if ((v >> i) & 1u)
      w[bit / 32] |= mask;
    else
      w[bit / 32] &= ~mask;
  }
}


}  // namespace

struct Harness::Impl {
  Dut<Vstate_predictor> dut;
  Impl(const std::string& name, bool trace) : dut(name, trace) {}

  void drive(const Beat* b, bool valid, bool out_ready) {
    auto& v = dut.m();
    v.in_valid_i = valid;
    v.out_ready_i = out_ready;
    if (!b) return;
    v.in_mode_i = b->mode;
    v.in_hdr_i = b->hdr;
    v.in_last_i = b->last;
    v.in_gs_i = b->gs;
    for (int k = 0; k < m::DIMS; ++k) {
      put_bits(v.in_a_i, p::SP_IN_W * k, p::SP_IN_W, static_cast<uint16_t>(b->a[k]));
      put_bits(v.in_b_i, p::SP_IN_W * k, p::SP_IN_W, static_cast<uint16_t>(b->b[k]));
    }
  }
};

Harness::Harness(const std::string& name, bool trace) : impl_(std::make_unique<Impl>(name, trace)) {
  auto& v = impl_->dut.m();
  v.clk_i = 0;
  v.in_valid_i = 0;
  v.out_ready_i = 0;
  impl_->dut.reset();
}

Harness::~Harness() = default;

std::string Harness::keep_wave() { return impl_->dut.keep(); }

void Harness::send_raw(const Beat& b) {
  auto& dut = impl_->dut;
  for (int i = 0; i < 100; ++i) {
    impl_->drive(&b, true, true);
    dut.eval();
    const bool fire = dut->in_ready_o;
    dut.tick();
    if (fire) break;
  }
  impl_->drive(nullptr, false, true);
  dut.eval();
}

void Harness::set_config(const m::Config& cfg) {
  auto& v = impl_->dut.m();
  for (int k = 0; k < m::DIMS; ++k) put_bits(v.cfg_coef_i, p::SP_COEF_W * k, p::SP_COEF_W, cfg.coef[k]);
  v.cfg_ts_i = cfg.ts;
  v.cfg_td_i = cfg.td;
  cur_cfg_ = cfg;
}

RunReport Harness::run(const std::vector<Txn>& txns, const RunOpts& o) {
  auto& dut = impl_->dut;
  auto& v = dut.m();
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RunReport rep;
  const uint64_t c0 = dut.cycle();

  std::deque<std::pair<size_t, Result>> exp;  // (txn index, result) in issue order
  std::vector<Beat> beats;
  size_t ti = 0, bi = 0;
  bool presenting = false;
  bool prev_valid = false, prev_fire = false;  // for the terminate-pulse check
  uint64_t idle = 0;
  if (!txns.empty()) beats_of(txns[0], beats);

  auto fail = [&](const std::string& what) {
    rep.ok = false;
    rep.message = fmt::format("cycle {} (seed {}): {}; waveform: {}", dut.cycle(), o.seed, what, keep_wave());
    return rep;
  };

  while (ti < txns.size() || !exp.empty()) {
    if (o.reset_rate > 0.0 && u(rng) < o.reset_rate) {
      // Asynchronous reset mid-stream: everything in flight is lost, the
      // transaction being sent is abandoned, stimulus resumes with the next one.
      rep.dropped += exp.size();
      exp.clear();
      v.in_valid_i = 0;
      dut.reset(1 + static_cast<int>(u(rng) * 3));
      ++rep.resets;
      if (ti < txns.size() && bi > 0) {
        ++rep.dropped;
        if (++ti < txns.size()) beats_of(txns[ti], beats);
        bi = 0;
      }
      presenting = false;
      prev_valid = prev_fire = false;
    }
    if (!presenting && ti < txns.size() && u(rng) >= o.bubble) presenting = true;
    const bool out_ready = u(rng) >= o.stall;
    impl_->drive(presenting ? &beats[bi] : nullptr, presenting, out_ready);
    dut.eval();

    // Sample the handshakes before the clock edge.
    const bool in_fire = presenting && v.in_ready_o;
    const bool out_valid = v.out_valid_o;
    const bool out_fire = out_valid && out_ready;
    if (presenting && !v.in_ready_o) ++rep.in_stall_cycles;
    Result got;
    if (out_valid) {
      got.state = v.out_mode_o;
      got.accept = v.out_accept_o;
      got.active = v.out_active_o;
      got.count = v.out_count_o;
      got.dist = v.out_dist_o;
    }
    // terminate_o: exactly the first cycle of an accepting verification result.
    const bool first = out_valid && (!prev_valid || prev_fire);
    const bool want_term = first && !got.state && got.accept;
    if (static_cast<bool>(v.terminate_o) != want_term)
      return fail(fmt::format("terminate_o = {} but expected {} (out_valid {}, result {})", int(v.terminate_o),
                              int(want_term), int(out_valid), out_valid ? to_string(got) : "-"));
    if (v.terminate_o) ++rep.terminate_pulses;
    if (out_fire) {
      if (exp.empty()) return fail(fmt::format("unexpected result {}", to_string(got)));
      const auto [idx, want] = exp.front();
      exp.pop_front();
      if (!(got == want))
        return fail(fmt::format("first mismatch at transaction {}: RTL {} model {}", idx, to_string(got),
                                to_string(want)));
      ++rep.results;
    }
    if (in_fire) {
      if (beats[bi].last) exp.emplace_back(ti, expected(cur_cfg_, txns[ti]));
      if (++bi == beats.size()) {
        bi = 0;
        if (++ti < txns.size()) beats_of(txns[ti], beats);
      }
      presenting = false;
    }
    idle = (in_fire || out_fire) ? 0 : idle + 1;
    if (idle > o.max_idle) return fail(fmt::format("hang: no handshake for {} cycles", idle));
    prev_valid = out_valid;
    prev_fire = out_fire;
    dut.tick();
  }
  v.in_valid_i = 0;
  dut.eval();
  if (v.busy_o) {
    // Let the last cycle's state settle: busy must drop once everything is out.
    dut.tick();
    if (v.busy_o) return fail("busy_o still high after the last result");
  }
  rep.cycles = dut.cycle() - c0;
  return rep;
}

m::Config random_config(std::mt19937_64& rng) {
  std::uniform_int_distribution<uint32_t> coef(0, m::COEF_MAX), small(0, 1u << 14), pick(0, 9);
  m::Config cfg;
  for (int k = 0; k < m::DIMS; ++k) {
    const uint32_t c = pick(rng);
    cfg.coef[k] = c == 0 ? 0 : (c == 1 ? m::COEF_MAX : (c < 6 ? small(rng) : coef(rng)));
  }
  cfg.ts = std::uniform_int_distribution<uint64_t>(0, m::THR_MAX)(rng);
  cfg.td = std::uniform_int_distribution<uint64_t>(0, uint64_t{1} << 30)(rng);
  return cfg;
}

namespace {
int16_t rand_s16(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> full(m::IN_MIN, m::IN_MAX), pick(0, 9);
  const int c = pick(rng);
  return static_cast<int16_t>(c == 0 ? m::IN_MIN : (c == 1 ? m::IN_MAX : full(rng)));
}
int16_t near_s16(std::mt19937_64& rng, int16_t base, int spread) {
  const int d = std::uniform_int_distribution<int>(-spread, spread)(rng);
  return static_cast<int16_t>(std::clamp(base + d, m::IN_MIN, m::IN_MAX));
}
}  // namespace

std::vector<Txn> random_txns(std::mt19937_64& rng, int n) {
  std::uniform_int_distribution<int> pick(0, 9), nobj_small(1, 5), nobj_big(6, 24);
  std::vector<Txn> out(n);
  for (auto& t : out) {
    t.state = pick(rng) < 5;
    const int spread = pick(rng) < 7 ? 2000 : 65535;
    if (!t.state) {
      for (int k = 0; k < m::DIMS; ++k) {
        t.a[k] = rand_s16(rng);
        t.b[k] = pick(rng) == 0 ? t.a[k] : near_s16(rng, t.a[k], spread);
      }
      continue;
    }
    t.closed = pick(rng) < 3;
    for (auto& c : t.g) c = rand_s16(rng);
    const int c = pick(rng);
    const int nobj = c < 2 ? 0 : (c < 7 ? nobj_small(rng) : nobj_big(rng));
    t.objs.resize(nobj);
    for (auto& obj : t.objs)
      for (int k = 0; k < 3; ++k) obj[k] = pick(rng) == 0 ? rand_s16(rng) : near_s16(rng, t.g[k], spread);
  }
  return out;
}

void thresholds_on_data(std::mt19937_64& rng, m::Config& cfg, const std::vector<Txn>& txns) {
  std::vector<uint64_t> vd, sd;
  for (const auto& t : txns) {
    if (!t.state) vd.push_back(m::verify_dist_raw(cfg, t.a, t.b));
    for (const auto& o : t.objs) sd.push_back(m::sq_dist_raw(t.g, o));
  }
  std::uniform_int_distribution<int> off(0, 1);
  if (!vd.empty()) cfg.ts = vd[std::uniform_int_distribution<size_t>(0, vd.size() - 1)(rng)] + off(rng);
  if (!sd.empty()) cfg.td = sd[std::uniform_int_distribution<size_t>(0, sd.size() - 1)(rng)] + off(rng);
}

}  // namespace specvla::tb::sp
