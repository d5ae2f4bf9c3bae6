// specvla_buffer_access: on-chip buffer reads and writes of one steady frame of
// a workload, from the performance model (docs/synth.md "Buffers: CACTI";
// docs/perf_model.md). Prints one JSON object; synth/cacti.py turns it into
// energy per frame with CACTI's energies per access.
//
// Counts per layer (the host's plan, top::plan_layer, as specvla_workload uses it):
//   weight buffer writes = weight words read from DRAM (every word of a weight
//     load, re-loads per group included, is written into one bank);
//   weight buffer reads  = payload PE beats x PePerLine (every PE of a line reads
//     its bank once per low beat or high half that passes it; a row marker reads
//     nothing: rtl/pe_unit.v w_req_o, 0 reads in synth/energy.py's marker stream);
//   block buffer reads   = PE beats (each beat leaves its lane once per tile);
//   block buffer writes  = PE beats / tiles (group outer: a group is written once
//     and replayed per tile) or PE beats (tile outer: re-preprocessed per tile);
//   Y_{t-1} FIFO writes = reads = Y_{t-1} words read from DRAM.
// For synth/energy.py ("pe" and "dram_traffic" objects): the PE beats by label (low,
// high halves, row markers = the rest), the beats every PE sees (x PePerLine),
// the 4-bit MAC passes, the COMP cycles and the DRAM bytes read and written.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>
#include <string>

#include "specvla/params.hpp"
#include "specvla/perf_model.hpp"
#include "specvla/top_plan.hpp"
#include "specvla/workload.hpp"

namespace {

using namespace specvla;

struct Counts {
  double wb_reads = 0, wb_writes = 0, bb_reads = 0, bb_writes = 0, yf_reads = 0, yf_writes = 0;
  double cycles = 0, comp_cycles = 0;
  double beats_low = 0, beats_high = 0;  // lane beats by label (high: both halves), all tiles
  double beats = 0, useful_macs = 0, dram_read = 0, dram_write = 0, feat_read = 0;
};

void add_layer(Counts& c, const perf::LayerTiming& t, const top::TopConfig& tc, double times, int64_t tokens,
               int64_t k, const perf::BlockMix& mix) {
  const double word = 64.0;  // bytes per 512-bit memory word
  // blocks x tiles: every lane beat passes once per tile (perf_model.cpp: lane beats =
  // blocks x (low + 2 high) + the zero-row markers; pe_beats counts all tiles)
  const double blocks = static_cast<double>(tokens) * static_cast<double>((k + param::BLOCK - 1) / param::BLOCK) *
                        static_cast<double>(t.tiles);
  c.beats_low += times * blocks * mix.low;
  c.beats_high += times * blocks * 2.0 * mix.high;
  c.beats += times * t.pe_beats;
  c.useful_macs += times * t.useful_macs;
  c.comp_cycles += times * static_cast<double>(t.comp_cycles);
  c.dram_read += times * static_cast<double>(t.dram_read_bytes);
  c.dram_write += times * static_cast<double>(t.dram_write_bytes);
  c.feat_read += times * static_cast<double>(t.feat_read_bytes);
  c.wb_writes += times * static_cast<double>(t.weight_read_bytes) / word;
  c.wb_reads += times * blocks * (mix.low + 2.0 * mix.high) * tc.pe_per_line;
  c.bb_reads += times * t.pe_beats;
  c.bb_writes += times * (t.tile_outer ? t.pe_beats : t.pe_beats / static_cast<double>(t.tiles));
  c.yf_writes += times * static_cast<double>(t.yprev_read_bytes) / word;
  c.yf_reads += times * static_cast<double>(t.yprev_read_bytes) / word;
  c.cycles += times * static_cast<double>(t.cycles);
}

nlohmann::json buffer(const char* name, int banks, int rows, int bits, double reads, double writes, const char* ports) {
  return {{"name", name},
          {"banks", banks},
          {"rows", rows},
          {"width_bits", bits},
          {"ports", ports},
          {"reads_per_frame", reads},
          {"writes_per_frame", writes}};
}

// The smallest design the RTL reaches target_ms at the workload's operating point: what
// `specvla_workload <workload> --dse` prints as "smallest design the RTL reaches ... at the
// operating point" (tb/specvla_workload.cpp print_dse_rtl: perf::dse_smallest, kRtl, the
// workload's buffers, tokens, block mix and steps, 16-bit weights; docs/synth.md "Design points").
perf::DsePoint dse_answer(const wl::Workload& w, double target_ms) {
  std::vector<perf::LayerShape> layers;
  for (const auto& l : w.layers) layers.push_back({w.tokens, l.k, l.m});
  perf::DseAxes ax;
  ax.freq_hz = w.hw.freq_hz;
  ax.steps = w.steps;
  ax.base = w.mix;
  ax.timing = perf::DseTiming::kRtl;
  ax.top = w.hw.top;
  ax.tokens = {w.tokens};
  ax.zero = {ax.base.zero};
  ax.weight_bits = {16};
  const auto at = perf::dse_smallest(layers, target_ms * 1e-3, ax);
  if (!at)
    throw std::invalid_argument(
        fmt::format("--dse: no design of the sweep reaches {} ms on the RTL (workload '{}')", target_ms, w.name));
  return *at;
}

// Fills `out`; returns -1, or the exit status of a --help or usage error.
int run(int argc, char** argv, nlohmann::json& out) {
  CLI::App app{"on-chip buffer reads and writes per frame from the performance model (JSON on stdout)"};
  std::string name, dir = "workloads", dram;
  int lanes = 0, pe_per_line = 0, bb_depth = 0, wb_depth = 0, yf_depth = 0, port_words = 0, channels = 0;
  bool dse = false;
  double dse_ms = perf::PAPER_SVLA_CALL_S * 1e3;
  app.add_option("workload", name, "workload name (workloads/<name>.json) or a .json path")->required();
  app.add_option("--dir", dir, "workload directory");
  app.add_option("--dram", dram, "DRAM preset (default: the workload's)");
  app.add_option("--lanes", lanes, "override hw.lanes")->check(CLI::Range(1, 1 << 20));
  app.add_option("--pe-per-line", pe_per_line, "override hw.pe_per_line")->check(CLI::Range(1, 1 << 20));
  app.add_option("--bb-depth", bb_depth, "override hw.bb_depth")->check(CLI::Range(1, 1 << 20));
  app.add_option("--wb-depth", wb_depth, "override hw.wb_depth")->check(CLI::Range(1, 1 << 20));
  app.add_option("--yf-depth", yf_depth, "override hw.yf_depth")->check(CLI::Range(1, 1 << 20));
  app.add_option("--port-words", port_words, "override hw.port_words")->check(CLI::Range(1, 1 << 20));
  app.add_option("--channels", channels, "override hw.channels (memory channels)")->check(CLI::Range(1, 1 << 20));
  app.add_flag("--dse", dse,
               "count at the smallest design the RTL reaches --target-ms at the workload's operating point "
               "(specvla_workload --dse's answer); the other overrides apply after it");
  app.add_option("--target-ms", dse_ms, "--dse target latency in ms (default: the paper's sVLA call, 0.24 s / 8.78)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  wl::Workload w = wl::load_workload(name, dir);
  if (!w.has_mix)
    throw std::invalid_argument(fmt::format("workload '{}' has no fixed block mix (perf-only workloads only)", w.name));
  if (!dram.empty()) w.hw.dram = perf::dram_preset(dram, w.hw.freq_hz);
  nlohmann::json answer;
  if (dse) {
    if (!(std::isfinite(dse_ms) && dse_ms > 0))
      throw std::invalid_argument(fmt::format("--target-ms {} must be a positive latency in ms", dse_ms));
    const perf::DsePoint at = dse_answer(w, dse_ms);
    w.hw = at.hw;  // its array, buffers, channels, DRAM and ports
    answer = {{"target_ms", dse_ms},        {"multipliers", at.multipliers}, {"lanes", at.lanes},
              {"pe_per_line", at.pe_per_line}, {"channels", at.hw.top.channels}, {"port_words", at.hw.top.port_words},
              {"dram", at.dram},            {"rtl_ms", at.seconds * 1e3},   {"bound_ms", at.bound_s * 1e3},
              {"source", "perf::dse_smallest (DseTiming::kRtl) at the workload's operating point, as "
                         "specvla_workload --dse"}};
  }
  top::TopConfig& tc = w.hw.top;
  if (lanes) tc.lanes = lanes;
  if (pe_per_line) tc.pe_per_line = pe_per_line;
  if (bb_depth) tc.bb_depth = bb_depth;
  if (wb_depth) tc.wb_depth = wb_depth;
  if (yf_depth) tc.yf_depth = yf_depth;
  if (port_words) tc.port_words = port_words;
  if (channels) tc.channels = channels;
  w.hw.port.clip = true;  // as specvla_workload's default
  w.hw.check();
  const wl::NamedMix& mix = w.mixes.front();  // the headline mix
  Counts c;
  for (const auto& l : w.layers)
    add_layer(c, top::plan_layer({w.tokens, l.k, l.m}, mix.mix, w.hw).timing, tc, w.steps, w.tokens, l.k, mix.mix);
  const int bb_bits = 1 + param::BIDX_W + param::LABEL_W + param::BLOCK * param::LP_W;  // docs/arch.md: 147
  out = {{"workload", w.name},
         {"mix", mix.name},
         {"mix_source", mix.source},
         {"dram", w.hw.dram.name},
         {"freq_hz", w.hw.freq_hz},
         {"cycles_per_frame", c.cycles},
         {"frame_seconds", c.cycles / w.hw.freq_hz},
         {"hw",
          {{"lanes", tc.lanes},
           {"pe_per_line", tc.pe_per_line},
           {"wb_depth", tc.wb_depth},
           {"bb_depth", tc.bb_depth},
           {"yf_depth", tc.yf_depth},
           {"port_words", tc.port_words},
           {"channels", tc.channels}}},
         {"pe",
          {{"pes", tc.lanes * tc.pe_per_line},
           {"g", param::PE_G},
           {"lane_beats", c.beats},
           {"lane_beats_low", c.beats_low},
           {"lane_beats_high", c.beats_high},
           {"lane_beats_marker", c.beats - c.beats_low - c.beats_high},
           {"pe_beats", c.beats * tc.pe_per_line},
           {"pe_beats_low", c.beats_low * tc.pe_per_line},
           {"pe_beats_high", c.beats_high * tc.pe_per_line},
           {"pe_beats_marker", (c.beats - c.beats_low - c.beats_high) * tc.pe_per_line},
           {"useful_macs_4bit", c.useful_macs},
           {"comp_cycles", c.comp_cycles},
           {"block_mix", {{"zero", mix.mix.zero}, {"low", mix.mix.low}, {"high", mix.mix.high}}}}},
         {"dram_traffic", {{"read_bytes", c.dram_read}, {"write_bytes", c.dram_write}, {"feat_read_bytes", c.feat_read}}},
         {"buffers",
          {buffer("weight_buffer", tc.lanes * tc.pe_per_line, tc.wb_depth, param::PE_G * param::W_W, c.wb_reads,
                  c.wb_writes, "1r1w"),
           buffer("block_buffer", tc.lanes, tc.bb_depth, bb_bits, c.bb_reads, c.bb_writes, "1r1w"),
           buffer("y_fifo", 1, tc.yf_depth, param::MEM_W, c.yf_reads, c.yf_writes, "1r1w")}}};
  if (dse) out["dse_answer"] = answer;
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  nlohmann::json out;
  int rc = 0;
  try {
    rc = run(argc, argv, out);
  } catch (const std::exception& e) {
    fmt::print(stderr, "specvla_buffer_access: error: {}\n", e.what());
    return 2;  // bad workload, unknown preset, a configuration the RTL cannot run
  }
  if (rc >= 0) return rc;
  fmt::print("{}\n", out.dump(2));
  return 0;
}
