// The break-even answer (breakeven.hpp, docs/sw.md "Break-even").
#include "specvla/sw/breakeven.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace specvla::sw {

const Summary* SvlaSweep::ref(const std::string& mode) const {
  for (const auto& s : refs)
    if (s.mode == mode) return &s;
  return nullptr;
}

SvlaSweep sweep_svla(const std::string& suite, const std::string& regime, const EvalSettings& base,
                     const std::vector<double>& svla_ms, const EnvFactory& envs, const PolicyFactory& policies) {
  SvlaSweep out;
  out.suite = suite;
  out.regime = regime;
  EvalSettings es = base;
  es.hw_variants.clear();
  es.modes = {Mode::V2, Mode::V4, Mode::Corki};
  out.refs = evaluate_suite(suite, es, envs, policies).summaries;
  std::vector<double> xs = svla_ms;
  std::sort(xs.begin(), xs.end());
  for (double x : xs) {
    const FixedSvlaHwTiming hw(*base.hw, 1e-3 * x);
    es.hw = &hw;
    es.modes = {Mode::V5};
    out.rows.push_back({x, evaluate_suite(suite, es, envs, policies).summaries.at(0)});
  }
  return out;
}

const SynthDesigns::Point* SynthDesigns::find(int lanes, int pe_per_line, int channels) const {
  for (const auto& p : points)
    if (p.lanes == lanes && p.pe_per_line == pe_per_line && p.channels == channels) return &p;
  return nullptr;
}

namespace {

// One total figure: a number (one library), {low, high} (the two-library range) or
// null (not costed: returns false).
bool read_figure(const nlohmann::json& v, double& lo, double& hi) {
  if (v.is_null()) return false;
  if (v.is_number()) {
    lo = hi = v.get<double>();
    return true;
  }
  lo = v.at("low").get<double>();
  hi = v.at("high").get<double>();
  return true;
}

std::string library_names(const nlohmann::json& j) {
  if (j.contains("libraries") && j["libraries"].is_array()) {
    std::string s;
    for (const auto& l : j["libraries"]) s += (s.empty() ? "" : " .. ") + l.value("name", std::string("?"));
    return s;
  }
  if (j.contains("library") && j["library"].is_object()) return j["library"].value("name", "");
  if (j.contains("library") && j["library"].is_string()) return j["library"].get<std::string>();
  return "";
}

SynthDesigns::Point read_point(const nlohmann::json& e) {
  SynthDesigns::Point p;
  p.lanes = e.at("lanes").get<int>();
  p.pe_per_line = e.at("pe_per_line").get<int>();
  if (e.contains("channels") && !e["channels"].is_null()) p.channels = e["channels"].get<int>();
  const auto& tot = e.at("total");
  const bool a = read_figure(tot.at("area28_mm2"), p.area_lo, p.area_hi);
  const bool w = read_figure(tot.at("power28_mw"), p.power_lo, p.power_hi);
  p.costed = a && w && !tot.value("incomplete", false);
  p.note = e.value("label", std::string());
  if (tot.value("incomplete", false)) p.note += std::string(p.note.empty() ? "" : ", ") + "INCOMPLETE: a part not costed";
  return p;
}

}  // namespace

SynthDesigns read_synth_designs(const std::string& path) {
  SynthDesigns t;
  t.path = path;
  std::ifstream in(path);
  if (!in) return t;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    t.library = library_names(j);
    t.range = j.value("range", false);
    t.smoke_only = j.value("liberty_is_default", false);
    if (j.contains("design_points"))
      for (const auto& e : j.at("design_points")) t.points.push_back(read_point(e));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("synthesis report '{}': malformed design_points (lanes, pe_per_line, "
                                         "total.area28_mm2, total.power28_mw): {}",
                                         path, e.what()));
  }
  t.present = true;
  return t;
}

std::string area_power(const SynthDesigns& syn, int lanes, int pe_per_line, int channels) {
  if (!syn.present) return fmt::format("area / power: not synthesized: run make synth (no {})", syn.path);
  const auto* p = syn.find(lanes, pe_per_line, channels);
  if (!p)
    return fmt::format("area / power: not synthesized: run make synth SYNTH_DSE_ARGS='--lanes {} --pe-per-line {}' "
                       "(no design_points entry for {} x {} on {} channel{} in {})",
                       lanes, pe_per_line, lanes, pe_per_line, channels, channels == 1 ? "" : "s", syn.path);
  const std::string src = fmt::format("synthesis flow's {}{}{}{}; {}", p->note.empty() ? "design point" : p->note,
                                      syn.library.empty() ? "" : ", " + syn.library,
                                      syn.range ? ", 28 nm range between the two libraries" : "",
                                      syn.smoke_only ? ", SHIPPED GENERIC LIBRARY: a smoke test, not a power claim" : "",
                                      syn.path);
  if (!p->costed) return fmt::format("area / power: listed, not costed ({})", src);
  auto fig = [](double lo, double hi, const char* f) {
    return lo == hi ? fmt::format(fmt::runtime(f), lo) : fmt::format(fmt::runtime(f), lo) + " .. " + fmt::format(fmt::runtime(f), hi);
  };
  return fmt::format("area / power {} mm^2 / {} mW at 28 nm ({})", fig(p->area_lo, p->area_hi, "{:.2f}"),
                     fig(p->power_lo, p->power_hi, "{:.0f}"), src);
}

std::vector<BreakEven> break_evens(const SvlaSweep& s) {
  std::vector<BreakEven> out;
  auto add = [&](const std::string& name, const Summary* r, double factor) {
    if (!r || !(r->per_action_ms > 0)) return;
    BreakEven b;
    b.name = name;
    b.target_ms = r->per_action_ms / factor;
    const auto& rows = s.rows;
    if (rows.empty()) return;
    if (rows.front().v5.per_action_ms > b.target_ms) {
      b.how = fmt::format("not reachable: v5 at the sweep's smallest {:.1f} ms is {:.1f} ms/action", rows.front().svla_ms,
                          rows.front().v5.per_action_ms);
    } else {
      b.reachable = true;
      size_t i = 0;
      while (i + 1 < rows.size() && rows[i + 1].v5.per_action_ms <= b.target_ms) ++i;
      if (i + 1 == rows.size()) {
        b.beyond_sweep = true;
        b.svla_ms = rows.back().svla_ms;
        b.how = fmt::format(">= {:.1f} ms: v5 meets it at every swept latency", rows.back().svla_ms);
      } else {
        const auto &a = rows[i], &c = rows[i + 1];
        const double f = (b.target_ms - a.v5.per_action_ms) / (c.v5.per_action_ms - a.v5.per_action_ms);
        b.svla_ms = a.svla_ms + f * (c.svla_ms - a.svla_ms);
        b.how = fmt::format("interpolated between the sweep points {:.1f} and {:.1f} ms", a.svla_ms, c.svla_ms);
      }
    }
    out.push_back(b);
  };
  add("v5 = v4", s.ref("v4"), 1.0);
  add("v5 = corki", s.ref("corki"), 1.0);
  add("v5 = 1.9x corki", s.ref("corki"), 1.9);
  return out;
}

void attach_designs(std::vector<BreakEven>& b, const std::vector<LinearShape>& layers) {
  for (auto& x : b)
    if (x.reachable) x.design = design_for_target(layers, 1e-3 * x.svla_ms);
}

namespace {
std::string ratio(const Summary* r, const Summary& v5) {
  return r && v5.per_action_ms > 0 ? fmt::format("{:.2f}x", r->per_action_ms / v5.per_action_ms) : "-";
}
}  // namespace

void print_svla_sweep(std::ostream& os, const SvlaSweep& s, const std::vector<BreakEven>& b, const SynthDesigns& syn) {
  const Summary *v4 = s.ref("v4"), *v2 = s.ref("v2"), *ck = s.ref("corki");
  auto ms = [](const Summary* r) { return r ? fmt::format("{:.1f}", r->per_action_ms) : std::string("-"); };
  fmt::print(os,
             "\nsVLA latency sweep [WHAT-IF: every v5 sVLA call timed at the given latency, not modelled] {} "
             "(regime {}): v4 {} ms/action, v2 {}, corki {} ({} episodes each; ratio = reference / v5)\n",
             s.suite, s.regime, ms(v4), ms(v2), ms(ck), v4 ? v4->episodes : 0);
  fmt::print(os, "{:>9} {:>11} {:>7} {:>7} {:>7} {:>9} {:>7}\n", "sVLA ms", "v5 ms/act", "succ%", "v4/v5", "v2/v5",
             "corki/v5", "effL");
  for (const auto& r : s.rows)
    fmt::print(os, "{:>9.1f} {:>11.1f} {:>7.1f} {:>7} {:>7} {:>9} {:>7.2f}\n", r.svla_ms, r.v5.per_action_ms,
               r.v5.success_rate, ratio(v4, r.v5), ratio(v2, r.v5), ratio(ck, r.v5), r.v5.eff_action_len);
  fmt::print(os, "Break-even sVLA latencies {} (regime {}; linear interpolation between sweep points):\n", s.suite,
             s.regime);
  for (const auto& x : b) {
    fmt::print(os, "  {:<16} v5 <= {:.1f} ms/action: ", x.name, x.target_ms);
    if (!x.reachable) {
      fmt::print(os, "{}\n", x.how);
      continue;
    }
    fmt::print(os, "sVLA <= {:.1f} ms ({})\n", x.svla_ms, x.how);
    if (!x.design) continue;
    const HwScenario& d = *x.design;
    fmt::print(os, "    smallest design {}: {} multipliers ({} lanes x {} PEs) + {}, {} memory channel{} of {} words; bound {:.1f} ms "
                   "({:.2f}x the target); RTL-timed call {:.1f} ms = {:.2f}x its bound, {:.2f}x the target{}; {}\n",
               d.met ? "" : "(none meets it; the largest)", d.multipliers, d.params.hw.top.lanes,
               d.params.hw.top.pe_per_line, d.params.dram, d.params.hw.top.channels,
               d.params.hw.top.channels == 1 ? "" : "s", d.params.hw.top.port_words, 1e3 * d.bound_s, d.bound_s / d.target_s,
               1e3 * d.svla_call_s, d.bound_s > 0 ? d.svla_call_s / d.bound_s : 0.0, d.svla_call_s / d.target_s,
               d.svla_call_s <= d.target_s ? "" : " (the RTL's dataflow misses the target)",
               area_power(syn, d.params.hw.top.lanes, d.params.hw.top.pe_per_line, d.params.hw.top.channels));
  }
  fmt::print(os, "  (designs: perf::dse_smallest, RTL-timed (DseTiming::kRtl), at 256 tokens, the paper's block mix, "
                 "16-bit weights, multipliers 8192 x 1..32, DRAM ddr4-3200 / lpddr5-6400 / hbm2e)\n");
}

nlohmann::json svla_sweep_json(const SvlaSweep& s, const std::vector<BreakEven>& b, const SynthDesigns& syn) {
  nlohmann::json j = {{"suite", s.suite}, {"regime", s.regime}, {"what_if", true}};
  for (const auto& r : s.refs) j["refs"][r.mode] = {{"per_action_ms", r.per_action_ms}, {"success_pct", r.success_rate}};
  j["rows"] = nlohmann::json::array();
  for (const auto& r : s.rows)
    j["rows"].push_back({{"svla_ms", r.svla_ms}, {"v5_ms", r.v5.per_action_ms}, {"v5_success_pct", r.v5.success_rate},
                         {"eff_len", r.v5.eff_action_len}});
  j["break_even"] = nlohmann::json::array();
  for (const auto& x : b) {
    nlohmann::json e = {{"name", x.name}, {"target_ms", x.target_ms}, {"reachable", x.reachable},
                        {"beyond_sweep", x.beyond_sweep}, {"how", x.how}};
    if (x.reachable) e["svla_ms"] = x.svla_ms;
    if (x.design) {
      const HwScenario& d = *x.design;
      e["design"] = {{"multipliers", d.multipliers}, {"lanes", d.params.hw.top.lanes},
                     {"pe_per_line", d.params.hw.top.pe_per_line}, {"channels", d.params.hw.top.channels},
                     {"port_words", d.params.hw.top.port_words},
                     {"dram", d.params.dram}, {"met", d.met},
                     {"bound_ms", 1e3 * d.bound_s}, {"rtl_ms", 1e3 * d.svla_call_s}, {"search", "rtl"},
                     {"area_power", area_power(syn, d.params.hw.top.lanes, d.params.hw.top.pe_per_line, d.params.hw.top.channels)}};
      const auto* p = syn.find(d.params.hw.top.lanes, d.params.hw.top.pe_per_line, d.params.hw.top.channels);
      e["design"]["synthesized"] = p != nullptr && p->costed;
      if (p && p->costed) {
        e["design"]["area28_mm2"] = {{"low", p->area_lo}, {"high", p->area_hi}};
        e["design"]["power28_mw"] = {{"low", p->power_lo}, {"high", p->power_hi}};
        e["design"]["synth_smoke_only"] = syn.smoke_only;
      }
    }
    j["break_even"].push_back(e);
  }
  return j;
}

std::string svla_sweep_csv(const std::vector<SvlaSweep>& v) {
  std::string out = "regime,suite,svla_ms,v5_ms,v4_ms,v2_ms,corki_ms,v5_success_pct\n";
  for (const auto& s : v) {
    auto ms = [&](const char* m) { return s.ref(m) ? s.ref(m)->per_action_ms : 0.0; };
    for (const auto& r : s.rows)
      out += fmt::format("{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.1f}\n", s.regime, s.suite, r.svla_ms,
                         r.v5.per_action_ms, ms("v4"), ms("v2"), ms("corki"), r.v5.success_rate);
  }
  return out;
}

}  // namespace specvla::sw
