#include "specvla/workload.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "specvla/json_num.hpp"
#include "specvla/top_plan.hpp"

namespace specvla::wl {
namespace {
using nlohmann::json;

[[noreturn]] void fail(const std::string& origin, const std::string& msg) {
  throw std::runtime_error(fmt::format("{}: {}", origin, msg));
}

template <class T>
T get(const json& j, const char* key, const T& dflt, const std::string& origin) {
  if (!j.contains(key)) return dflt;
  if (auto v = json_value<T>(j.at(key))) return *v;
  fail(origin, fmt::format("field '{}' has the wrong type or is out of range ({})", key, j.at(key).dump()));
}

void check_keys(const json& j, std::initializer_list<const char*> known, const std::string& origin,
                const char* where) {
  if (!j.is_object()) fail(origin, fmt::format("{} must be an object", where));
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) fail(origin, fmt::format("unknown key '{}' in {}", it.key(), where));
  }
}

double finite_pos(double v, const std::string& origin, const char* what, bool allow_zero) {
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    fail(origin, fmt::format("{} = {} must be finite and {}", what, v, allow_zero ? ">= 0" : "> 0"));
  return v;
}

double max_abs(const RealMat& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

FeatMat to_fixed(const RealMat& x) {
  FeatMat f(x.rows(), x.cols());
  for (int n = 0; n < x.rows(); ++n)
    for (int k = 0; k < x.cols(); ++k) f(n, k) = feature_to_fixed(x(n, k));
  return f;
}
}  // namespace

Workload parse_workload(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number too large for a double
    fail(origin, fmt::format("malformed JSON: {}", e.what()));
  }
  check_keys(j, {"name", "tokens", "layers", "repeat", "chain", "thresholds", "step", "refresh_period",
                 "frames", "mix", "mixes", "steps", "hw", "comment"}, origin, "the workload");
  Workload w;
  w.name = get<std::string>(j, "name", "", origin);
  if (w.name.empty()) fail(origin, "missing 'name'");
  w.tokens = get<int64_t>(j, "tokens", 0, origin);
  if (w.tokens < 1 || w.tokens >= 65536) fail(origin, fmt::format("tokens = {} must be in [1, 65535]", w.tokens));
  if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].empty())
    fail(origin, "'layers' must be a non-empty array");
  const int64_t repeat = get<int64_t>(j, "repeat", 1, origin);
  if (repeat < 1 || repeat > 1000) fail(origin, fmt::format("repeat = {} must be in [1, 1000]", repeat));
  std::vector<LayerSpec> one;
  for (const json& l : j["layers"]) {
    check_keys(l, {"name", "k", "m", "relu"}, origin, "a layer");
    LayerSpec s;
    s.name = get<std::string>(l, "name", fmt::format("layer{}", one.size()), origin);
    s.k = get<int64_t>(l, "k", 0, origin);
    s.m = get<int64_t>(l, "m", 0, origin);
    s.relu = get<bool>(l, "relu", false, origin);
    if (s.k < 1 || s.k > top::K_MAX || s.m < 1 || s.m > 1 << 20)
      fail(origin, fmt::format("layer '{}': k = {}, m = {} out of range (1..{}, 1..2^20)", s.name, s.k, s.m, top::K_MAX));
    one.push_back(s);
  }
  for (int64_t r = 0; r < repeat; ++r)
    for (const auto& s : one) {
      LayerSpec t = s;
      if (repeat > 1) t.name = fmt::format("{}.{}", r, s.name);
      w.layers.push_back(t);
    }
  w.chain = get<bool>(j, "chain", true, origin);
  if (w.chain)
    for (size_t i = 1; i < w.layers.size(); ++i)
      if (w.layers[i].k != w.layers[i - 1].m)
        fail(origin, fmt::format("chain: layer '{}' has k = {} but the previous layer has m = {} (set \"chain\": false for a perf-only list)",
                                 w.layers[i].name, w.layers[i].k, w.layers[i - 1].m));
  if (j.contains("thresholds")) {
    const json& t = j["thresholds"];
    check_keys(t, {"t_z", "t_h"}, origin, "thresholds");
    w.t_z = finite_pos(get<double>(t, "t_z", w.t_z, origin), origin, "t_z", true);
    w.t_h = finite_pos(get<double>(t, "t_h", w.t_h, origin), origin, "t_h", true);
    if (w.t_z > w.t_h) fail(origin, fmt::format("t_z = {} > t_h = {}", w.t_z, w.t_h));
  }
  w.step = finite_pos(get<double>(j, "step", 0.0, origin), origin, "step", true);
  w.refresh_period = get<int>(j, "refresh_period", 0, origin);
  if (w.refresh_period < 0) fail(origin, "refresh_period must be >= 0");
  if (j.contains("frames")) {
    const json& f = j["frames"];
    check_keys(f, {"generator", "file"}, origin, "frames");
    if (f.contains("file")) w.frames_file = get<std::string>(f, "file", "", origin);
    if (f.contains("generator")) {
      const json& g = f["generator"];
      check_keys(g, {"count", "seed", "amplitude", "drift", "sparse", "jump"}, origin, "frames.generator");
      w.gen.count = get<int>(g, "count", w.gen.count, origin);
      w.gen.seed = get<uint64_t>(g, "seed", w.gen.seed, origin);
      w.gen.amplitude = finite_pos(get<double>(g, "amplitude", w.gen.amplitude, origin), origin, "amplitude", true);
      w.gen.drift = finite_pos(get<double>(g, "drift", w.gen.drift, origin), origin, "drift", true);
      w.gen.sparse = finite_pos(get<double>(g, "sparse", w.gen.sparse, origin), origin, "sparse", true);
      w.gen.jump = finite_pos(get<double>(g, "jump", w.gen.jump, origin), origin, "jump", true);
      if (w.gen.count < 1 || w.gen.count > 10000) fail(origin, "frames.generator.count must be in [1, 10000]");
      if (w.gen.sparse > 1) fail(origin, "frames.generator.sparse must be <= 1");
    }
  }
  w.steps = get<int>(j, "steps", 1, origin);
  if (w.steps < 1 || w.steps > 1000) fail(origin, fmt::format("steps = {} must be in [1, 1000]", w.steps));
  if (j.contains("mix") && j.contains("mixes")) fail(origin, "give either 'mix' or 'mixes', not both");
  auto parse_mix = [&](const json& m, const char* where, const std::string& dflt_name) {
    check_keys(m, {"name", "zero", "low", "high", "source"}, origin, where);
    NamedMix nm;
    nm.name = get<std::string>(m, "name", dflt_name, origin);
    nm.source = get<std::string>(m, "source", "", origin);
    nm.mix.zero = get<double>(m, "zero", 0.0, origin);
    nm.mix.low = get<double>(m, "low", 0.0, origin);
    nm.mix.high = get<double>(m, "high", 0.0, origin);
    try {
      nm.mix.check();
    } catch (const std::invalid_argument& e) {
      fail(origin, fmt::format("{} '{}': {}", where, nm.name, e.what()));
    }
    w.mixes.push_back(nm);
  };
  if (j.contains("mix")) parse_mix(j["mix"], "mix", "fixed");
  if (j.contains("mixes")) {
    if (!j["mixes"].is_array() || j["mixes"].empty()) fail(origin, "'mixes' must be a non-empty array");
    for (const json& m : j["mixes"]) parse_mix(m, "mixes", fmt::format("mix{}", w.mixes.size()));
  }
  if (!w.mixes.empty()) {
    w.has_mix = true;
    w.mix = w.mixes.front().mix;
  }
  w.hw.dram = perf::dram_preset("ddr4-3200");
  if (j.contains("hw")) {
    const json& h = j["hw"];
    check_keys(h, {"lanes", "pe_per_line", "bb_depth", "wb_depth", "max_out", "yf_depth", "port_words", "dram", "freq_mhz",
                   "ports", "port_bytes", "clip"}, origin, "hw");
    w.hw.top.lanes = get<int>(h, "lanes", w.hw.top.lanes, origin);
    w.hw.top.pe_per_line = get<int>(h, "pe_per_line", w.hw.top.pe_per_line, origin);
    w.hw.top.bb_depth = get<int>(h, "bb_depth", w.hw.top.bb_depth, origin);
    w.hw.top.wb_depth = get<int>(h, "wb_depth", w.hw.top.wb_depth, origin);
    w.hw.top.max_out = get<int>(h, "max_out", w.hw.top.max_out, origin);
    w.hw.top.yf_depth = get<int>(h, "yf_depth", w.hw.top.yf_depth, origin);
    w.hw.freq_hz = finite_pos(get<double>(h, "freq_mhz", 500.0, origin), origin, "freq_mhz", false) * 1e6;
    w.hw.top.port_words = get<int>(h, "port_words", w.hw.top.port_words, origin);
    w.hw.port.count = get<int>(h, "ports", w.hw.port.count, origin);
    w.hw.port.width_bytes = get<int>(h, "port_bytes", w.hw.port.width_bytes, origin);
    w.hw.port.clip = get<bool>(h, "clip", false, origin);
    try {
      w.hw.top.check();
      w.hw.dram = perf::dram_preset(get<std::string>(h, "dram", "ddr4-3200", origin), w.hw.freq_hz);
      w.hw.check();
    } catch (const std::invalid_argument& e) {
      fail(origin, e.what());
    }
  }
  return w;
}

Workload load_workload(const std::string& name, const std::string& dir) {
  const bool is_path = name.size() > 5 && name.substr(name.size() - 5) == ".json";
  const std::string path = is_path ? name : dir + "/" + name + ".json";
  std::ifstream f(path);
  if (!f) throw std::runtime_error(fmt::format("unknown workload '{}': cannot open {}", name, path));
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_workload(ss.str(), path);
}

Frames generate_frames(const FrameGen& g, int64_t tokens, int64_t k) {
  std::mt19937_64 rng(g.seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Frames f;
  RealMat x(tokens, k);
  for (int64_t n = 0; n < tokens; ++n)
    for (int64_t i = 0; i < k; ++i) x(n, i) = g.amplitude * nd(rng);
  f.push_back(x);
  for (int t = 1; t < g.count; ++t) {
    for (int64_t n = 0; n < tokens; ++n)
      for (int64_t b = 0; b * param::BLOCK < k; ++b) {
        const bool jump = u(rng) < g.sparse;
        for (int64_t e = 0; e < param::BLOCK && b * param::BLOCK + e < k; ++e) {
          double& v = x(n, b * param::BLOCK + e);
          v += g.drift * nd(rng) + (jump ? g.jump * nd(rng) : 0.0);
          v = std::max(-127.0, std::min(127.0, v));
        }
      }
    f.push_back(x);
  }
  return f;
}

Frames load_frames(const std::string& path, int64_t tokens, int64_t k) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot open frames file {}", path));
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw std::runtime_error(fmt::format("{}: malformed JSON: {}", path, e.what()));
  }
  if (!j.contains("frames") || !j["frames"].is_array() || j["frames"].empty())
    throw std::runtime_error(fmt::format("{}: 'frames' must be a non-empty array", path));
  Frames f;
  for (const json& fr : j["frames"]) {
    if (!fr.is_array() || static_cast<int64_t>(fr.size()) != tokens)
      throw std::runtime_error(fmt::format("{}: frame {} must have {} rows", path, f.size(), tokens));
    RealMat x(tokens, k);
    for (int64_t n = 0; n < tokens; ++n) {
      const json& row = fr[static_cast<size_t>(n)];
      if (!row.is_array() || static_cast<int64_t>(row.size()) != k)
        throw std::runtime_error(fmt::format("{}: frame {} row {} must have {} values", path, f.size(), n, k));
      for (int64_t i = 0; i < k; ++i) {
        const json& v = row[static_cast<size_t>(i)];
        if (!v.is_number()) throw std::runtime_error(fmt::format("{}: frame {} row {} col {} is not a number", path, f.size(), n, i));
        x(n, i) = v.get<double>();
        if (!std::isfinite(x(n, i))) throw std::runtime_error(fmt::format("{}: non-finite value", path));
      }
    }
    f.push_back(x);
  }
  return f;
}

std::vector<NetLayer> make_network(const Workload& w, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  const double step = w.step > 0 ? w.step : w.t_h / 128.0;
  std::vector<NetLayer> net;
  for (const auto& s : w.layers) {
    NetLayer l;
    l.spec = s;
    RealMat wr(s.k, s.m);
    for (int64_t i = 0; i < s.k; ++i)
      for (int64_t m = 0; m < s.m; ++m) wr(i, m) = nd(rng) / std::sqrt(static_cast<double>(s.k));
    const double mx = std::max(max_abs(wr), 1e-12);
    l.w_step = mx / 32767.0;
    l.w = pe::WeightMat(s.k, s.m);
    for (int64_t i = 0; i < s.k; ++i)
      for (int64_t m = 0; m < s.m; ++m) l.w(i, m) = static_cast<int16_t>(round_half_away(wr(i, m) / l.w_step));
    l.qs = choose_quant_step(step);
    l.pp.tz = encode_tz(w.t_z);
    l.pp.th = encode_th(w.t_h);
    l.pp.qm = l.qs.m;
    l.pp.qsh = l.qs.sh;
    l.k_blocks = static_cast<int>((s.k + param::BLOCK - 1) / param::BLOCK);
    net.push_back(std::move(l));
  }
  return net;
}

top::LayerRegs normal_regs(const NetLayer& l, int64_t rows, const top::TopConfig& c) {
  return top::make_regs(static_cast<int>(rows), l.k_blocks, static_cast<int>(l.spec.m), l.pp, 0, false, c);
}

top::LayerRegs refresh_regs(const NetLayer& l, int64_t rows, double xmax, const top::TopConfig& c) {
  for (int k = 0; k <= top::MAX_DY_SHIFT && l.qs.sh + k <= static_cast<uint32_t>(param::QSH_MAX); ++k) {
    QuantStep q = l.qs;
    q.sh += static_cast<uint32_t>(k);
    if (xmax <= param::HP_MAX * q.step()) {
      PreprocConfig pp = l.pp;
      pp.tz = 0;
      pp.th = 0;
      pp.qsh = q.sh;
      return top::make_regs(static_cast<int>(rows), l.k_blocks, static_cast<int>(l.spec.m), pp, k, true, c);
    }
  }
  throw std::runtime_error(fmt::format("layer '{}': no refresh shift <= {} covers |X| = {}", l.spec.name,
                                       top::MAX_DY_SHIFT, xmax));
}

namespace {
// One K slice of a layer, as the host hands it to the accelerator.
struct Pass {
  top::KSlice sl;
  pe::WeightMat wp;  // rows sl.k0 .. sl.k0 + sl.k of W, padded
};
std::vector<Pass> passes_of(const NetLayer& l, int parts, const top::TopConfig& c) {
  std::vector<Pass> v;
  const int tiles = top::tiles_for(static_cast<int>(l.spec.m), c);
  for (const top::KSlice& sl : top::k_slices(l.spec.k, parts, c)) {
    const pe::WeightMat w = l.w.middleRows(sl.k0, sl.k);
    v.push_back({sl, top::pad_weights(w, sl.k_blocks, tiles, c)});
  }
  return v;
}

// The inputs of pass i of a layer step: X_t's slice and the X_{t-1} the
// pass reads (a zero buffer after pass 0 of a refresh frame; X_t itself for
// the refresh pass, whose X_{t-1} the top ignores).
struct PassIn {
  FeatMat cur, prev;
  bool refresh = false;
};
PassIn pass_in(const FeatMat& x, const FeatMat& prev_x, const top::KSlice& sl, bool refresh_frame, bool first) {
  PassIn p;
  p.cur = x.middleCols(sl.k0, sl.k);
  p.refresh = refresh_frame && first;
  if (p.refresh) p.prev = p.cur;
  else if (refresh_frame) p.prev = FeatMat::Zero(p.cur.rows(), p.cur.cols());
  else p.prev = prev_x.middleCols(sl.k0, sl.k);
  return p;
}
}  // namespace

top::PlanChoice plan_step(const NetLayer& l, const FeatMat& x, const FeatMat& prev_x, const top::LayerRegs& r0,
                          bool refresh_frame, const perf::HwConfig& hw) {
  const top::TopConfig& c = hw.top;
  const int rows = static_cast<int>(x.rows()), cols = static_cast<int>(l.spec.m);
  perf::HwConfig det = hw;  // the host plans for the memory without wait states (deterministic, one draw)
  det.dram.req_stall = det.dram.rsp_gap = det.dram.wr_stall = 0;
  std::map<int, std::vector<perf::BeatCounts>> beats;  // per pass count: each pass's exact beat counts
  auto beats_of = [&](int parts) -> const std::vector<perf::BeatCounts>& {
    auto it = beats.find(parts);
    if (it != beats.end()) return it->second;
    std::vector<perf::BeatCounts> v;
    const std::vector<top::KSlice> sl = top::k_slices(l.spec.k, parts, c);
    for (size_t i = 0; i < sl.size(); ++i) {
      const PassIn in = pass_in(x, prev_x, sl[i], refresh_frame, i == 0);
      const FeatMat zero = FeatMat::Zero(in.cur.rows(), in.cur.cols());
      const QuantizedResidual qr = quantize_residual(in.cur, in.refresh ? zero : in.prev, r0.pp);
      v.push_back(perf::beat_counts(condense(qr, c.lanes), qr, c.lanes));
    }
    return beats.emplace(parts, std::move(v)).first->second;
  };
  auto time = [&](const top::LayerPlan& p) {
    const std::vector<top::KSlice> sl = top::k_slices(l.spec.k, p.k_parts, c);
    const std::vector<perf::BeatCounts>& bc = beats_of(p.k_parts);
    perf::LayerTiming t;
    for (size_t i = 0; i < sl.size(); ++i) {
      const top::LayerRegs r = top::plan_regs(p, rows, sl[i].k_blocks, cols, r0.pp, r0.dy_shift, refresh_frame && i == 0, c);
      perf::add_pass(t, perf::layer_timing(r, l.spec.m, bc[i], det), i == 0);
    }
    t.k_parts = p.k_parts;
    return t;
  };
  return top::choose_plan(top::plan_candidates(rows, l.spec.k, l.spec.m, c), time);
}

SequenceReport run_sequence(const Workload& w, const std::vector<NetLayer>& net, const Frames& frames,
                            const Engine* rtl) {
  if (!w.chain) throw std::invalid_argument("run_sequence: the workload is not a chain of layers");
  if (w.steps != 1) throw std::invalid_argument("run_sequence: workloads with steps > 1 are perf only");
  const top::TopConfig& c = w.hw.top;
  const size_t L = net.size();
  SequenceReport rep;
  std::vector<FeatMat> prev_in(L);
  std::vector<top::YMat> prev_y(L);
  std::map<std::pair<size_t, int>, std::vector<Pass>> passes;  // by (layer, pass count): the host's weight slices
  for (size_t t = 0; t < frames.size(); ++t) {
    const bool refresh = t == 0 || (w.refresh_period > 0 && t % static_cast<size_t>(w.refresh_period) == 0);
    RealMat xf = frames[t];
    FeatMat x = to_fixed(xf);
    for (size_t li = 0; li < L; ++li) {
      const NetLayer& l = net[li];
      const double xmax = x.size() ? static_cast<double>(x.cast<int>().cwiseAbs().maxCoeff()) / 256.0 : 0.0;
      const top::LayerRegs r0 = refresh ? refresh_regs(l, w.tokens, xmax, c) : normal_regs(l, w.tokens, c);
      // The host's plan for this step (exact form: the golden model's beat
      // counts of every candidate's passes, docs/perf_model.md "Host plan").
      const top::LayerPlan plan = plan_step(l, x, prev_in[li], r0, refresh, w.hw).plan;
      auto pit = passes.find({li, plan.k_parts});
      if (pit == passes.end()) pit = passes.emplace(std::make_pair(li, plan.k_parts), passes_of(l, plan.k_parts, c)).first;
      const std::vector<Pass>& lp = pit->second;
      StepReport sr;
      sr.frame = static_cast<int>(t);
      sr.layer = static_cast<int>(li);
      sr.refresh = refresh;
      sr.k_parts = plan.k_parts;
      sr.plan = plan;
      // The layer as the host runs it: one pass per K slice, each adding into
      // Y (numerics §10.3). In a refresh frame only pass 0 is a refresh; the
      // later ones read the partial Y back with X_{t-1} = 0 (a zero buffer).
      top::YMat y = refresh ? top::YMat() : prev_y[li];
      top::YMat y_rtl = y;
      double var = 0;
      for (size_t pi = 0; pi < lp.size() && rep.mismatch.empty(); ++pi) {
        const Pass& ps = lp[pi];
        const PassIn in = pass_in(x, prev_in[li], ps.sl, refresh, pi == 0);
        const top::LayerRegs r = top::plan_regs(plan, static_cast<int>(w.tokens), ps.sl.k_blocks, static_cast<int>(l.spec.m),
                                                r0.pp, r0.dy_shift, in.refresh, c);
        const FeatMat& xs = in.cur;
        const FeatMat& prev = in.prev;
        top::StepResult s = top::layer_step(xs, prev, ps.wp, y, r, c);
        const perf::BeatCounts bc = perf::beat_counts(s.streams, s.qr, c.lanes);
        sr.zero += bc.zero;
        sr.low += bc.low;
        sr.high += bc.high;
        const perf::LayerTiming lt = perf::layer_timing(r, l.spec.m, bc, w.hw);
        perf::add_pass(sr.timing, lt, pi == 0);
        var += lt.cycles_sd * lt.cycles_sd;
        if (rtl) {
          uint64_t cyc = 0;
          const top::YMat yr = (*rtl)(xs, prev, ps.wp, y_rtl, r, &cyc);
          sr.rtl_cycles += cyc;
          for (int n = 0; n < s.y.rows() && rep.mismatch.empty(); ++n)
            for (int m = 0; m < s.y.cols(); ++m)
              if (yr.rows() != s.y.rows() || yr.cols() != s.y.cols() || yr(n, m) != s.y(n, m)) {
                rep.mismatch = fmt::format("frame {} layer {} ('{}') pass {}/{} ({}): first mismatch Y[{}][{}] rtl {} model {}",
                                           t, li, l.spec.name, pi + 1, lp.size(), top::plan_text(plan), n, m,
                                           yr.rows() == s.y.rows() && yr.cols() == s.y.cols() ? yr(n, m) : 0, s.y(n, m));
                break;
              }
          y_rtl = yr;
        }
        y = s.y;
      }
      sr.timing.cycles_sd = std::sqrt(var);
      sr.timing.k_parts = sr.k_parts;
      const double mults = static_cast<double>(c.lanes) * c.pe_per_line * param::PE_G;
      sr.timing.pe_util = sr.timing.cycles > 0 ? sr.timing.useful_macs / (mults * static_cast<double>(sr.timing.cycles)) : 0;
      // Float reference of this layer on the float input chain.
      const RealMat wr = l.w.cast<double>() * l.w_step;
      const RealMat yf = xf * wr;
      double se = 0, sr2 = 0, mx = 0;
      for (int n = 0; n < yf.rows(); ++n)
        for (int m = 0; m < yf.cols(); ++m) {
          const double e = static_cast<double>(y(n, m)) * l.y_step() - yf(n, m);
          se += e * e;
          sr2 += yf(n, m) * yf(n, m);
          mx = std::max(mx, std::abs(e));
        }
      const double cnt = static_cast<double>(yf.size());
      sr.drift_rms = std::sqrt(se / cnt);
      sr.drift_max = mx;
      sr.ref_rms = std::sqrt(sr2 / cnt);
      rep.steps.push_back(sr);
      if (!rep.mismatch.empty()) return rep;
      prev_in[li] = x;
      prev_y[li] = y;
      // Host: next layer's input.
      x = top::requantize(y, static_cast<int>(l.spec.m), l.y_step(), l.spec.relu);
      xf = l.spec.relu ? RealMat(yf.cwiseMax(0.0)) : yf;
    }
  }
  return rep;
}

}  // namespace specvla::wl
