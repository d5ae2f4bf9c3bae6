// Verilator harness of rtl/preproc.v: driver (per-lane input streams with random
// bubbles), monitor (per-lane output capture under random backpressure, with a
// valid/ready protocol check) and scoreboard (beat-by-beat comparison with the
// golden model's condense()). Works with any Verilated configuration of the
// top (Vpreproc_l2, Vpreproc_l8, ...): the lane count is a template-independent
// runtime value checked against the port widths.
#pragma once
#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "preproc_stim.hpp"
#include "specvla/preproc.hpp"
#include "tb_common.hpp"

namespace specvla::tb {

struct Traffic {
  double in_bubble = 0.0;  // probability that a lane's source idles in a cycle
  double out_stall = 0.0;  // probability that a lane's sink deasserts ready
};

struct RunResult {
  std::vector<std::vector<Beat>> got;  // per lane, in arrival order
  uint64_t cycles = 0;                 // clock cycles of this run
  bool timeout = false;                // did not finish within max_cycles
  bool stopped = false;                // stopped early at stop_after (reset test)
  std::vector<std::string> protocol;   // valid/ready rule violations seen
  int64_t in_blocks = 0, out_beats = 0;
};

// Drives one Verilated preproc configuration.
template <class V>
class PreprocHarness {
 public:
  PreprocHarness(const std::string& name, int lanes, bool trace) : dut_(name, trace), lanes_(lanes) {
    // Port widths must match the lane count this configuration was built with.
    constexpr int in_bits = static_cast<int>(sizeof(dut_.m().in_cur_i) * 8);
    if (in_bits < lanes * param::BLOCK * param::X_W)
      throw std::invalid_argument(fmt::format("harness: model has fewer than {} lanes", lanes));
    dut_->clk_i = 0;
    idle_inputs();
    dut_.reset();
  }
  Dut<V>& dut() { return dut_; }
  int lanes() const { return lanes_; }

  void set_config(const PreprocConfig& c) {
    dut_->cfg_tz_i = c.tz;
    dut_->cfg_th_i = c.th;
    dut_->cfg_qm_i = c.qm;
    dut_->cfg_qsh_i = c.qsh;
  }
  void reset() {
    idle_inputs();
    dut_.reset();
  }

  // A block accepted in cycle t has its first beat out in cycle t+4 unless the
  // output is stalled; with no out_valid for this many cycles the lane is empty.
  static constexpr int kMinDrain = 4;

  // Streams every lane's input to the DUT and captures its output until all
  // input is accepted and the outputs have been quiet for `drain` cycles (at
  // least kMinDrain, so nothing is left in flight). With stop_after, stops
  // (mid-stream) after that many cycles instead.
  RunResult run(const std::vector<std::vector<LaneIn>>& in, const Traffic& tr, std::mt19937_64& rng,
                uint64_t max_cycles, std::optional<uint64_t> stop_after = std::nullopt, int drain = 12) {
    drain = std::max(drain, kMinDrain);
    RunResult res;
    res.got.assign(lanes_, {});
    std::vector<size_t> next(lanes_, 0);
    std::vector<bool> presenting(lanes_, false);
    std::vector<bool> held(lanes_, false);  // out_valid & !out_ready last cycle
    std::vector<Beat> held_beat(lanes_);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int quiet = 0;
    const uint64_t start = dut_.cycle();
    for (;;) {
      const uint64_t cyc = dut_.cycle() - start;
      if (stop_after && cyc >= *stop_after) {
        res.stopped = true;
        break;
      }
      if (cyc >= max_cycles) {
        res.timeout = true;
        break;
      }
      bool inputs_left = false;
      uint64_t valid = 0, ready = 0;
      for (int l = 0; l < lanes_; ++l) {
        if (!presenting[l] && next[l] < in[l].size() && !(tr.in_bubble > 0 && u(rng) < tr.in_bubble)) {
          load(l, in[l][next[l]]);
          presenting[l] = true;
        }
        if (presenting[l]) valid |= uint64_t{1} << l;
        if (next[l] < in[l].size()) inputs_left = true;
        if (!(tr.out_stall > 0 && u(rng) < tr.out_stall)) ready |= uint64_t{1} << l;
      }
      set_bits(dut_->in_valid_i, 0, lanes_, valid);
      set_bits(dut_->out_ready_i, 0, lanes_, ready);
      dut_.eval();
      bool any_out = false;
      for (int l = 0; l < lanes_; ++l) {
        const bool ov = get_bits(dut_->out_valid_o, l, 1);
        const bool orr = (ready >> l) & 1;
        if (held[l]) {
          if (!ov) {
            res.protocol.push_back(fmt::format("cycle {} lane {}: out_valid dropped before ready", cyc, l));
          } else if (sample(l) != held_beat[l]) {
            res.protocol.push_back(fmt::format("cycle {} lane {}: beat changed while stalled", cyc, l));
          }
        }
        if (ov) any_out = true;
        if (ov && orr) {
          res.got[l].push_back(sample(l));
          ++res.out_beats;
        }
        held[l] = ov && !orr;
        if (held[l]) held_beat[l] = sample(l);
        if (presenting[l] && get_bits(dut_->in_ready_o, l, 1)) {
          presenting[l] = false;
          ++next[l];
          ++res.in_blocks;
        }
      }
      dut_.tick();
      if (!inputs_left && !any_out) {
        if (++quiet >= drain) break;
      } else {
        quiet = 0;
      }
    }
    set_bits(dut_->in_valid_i, 0, lanes_, 0);
    res.cycles = dut_.cycle() - start;
    return res;
  }

 private:
  void idle_inputs() {
    set_bits(dut_->in_valid_i, 0, lanes_, 0);
    set_bits(dut_->out_ready_i, 0, lanes_, 0);
    dut_->eval();
  }
  void load(int l, const LaneIn& b) {
    const int base = l * param::BLOCK * param::X_W;
    for (int e = 0; e < param::BLOCK; ++e) {
      set16(dut_->in_cur_i, base + e * param::X_W, static_cast<uint16_t>(b.cur[e]));
      set16(dut_->in_prev_i, base + e * param::X_W, static_cast<uint16_t>(b.prev[e]));
    }
    set_bits(dut_->in_bidx_i, l * param::BIDX_W, param::BIDX_W, b.bidx);
    set_bits(dut_->in_row_last_i, l, 1, b.row_last ? 1 : 0);
  }
  Beat sample(int l) {
    Beat b;
    const int base = l * param::BLOCK * param::LP_W;
    for (int e = 0; e < param::BLOCK; ++e)
      b.code[e] = static_cast<uint8_t>(get_bits(dut_->out_data_o, base + e * param::LP_W, param::LP_W));
    b.label = static_cast<uint8_t>(get_bits(dut_->out_label_o, l * param::LABEL_W, param::LABEL_W));
    b.bidx = static_cast<uint32_t>(get_bits(dut_->out_bidx_o, l * param::BIDX_W, param::BIDX_W));
    b.row_last = get_bits(dut_->out_row_last_o, l, 1) != 0;
    return b;
  }
  Dut<V> dut_;
  int lanes_;
};

// Scoreboard: the first difference between expected and received streams, or
// nullopt if they are identical (same beats, same order, same counts).
struct Mismatch {
  int lane = 0;
  size_t index = 0;
  std::string what;
};
inline std::optional<Mismatch> compare_streams(const std::vector<std::vector<Beat>>& exp,
                                               const std::vector<std::vector<Beat>>& got) {
  for (size_t l = 0; l < exp.size(); ++l) {
    const auto& e = exp[l];
    const auto& g = l < got.size() ? got[l] : std::vector<Beat>{};
    const size_t n = std::min(e.size(), g.size());
    for (size_t i = 0; i < n; ++i)
      if (e[i] != g[i])
        return Mismatch{static_cast<int>(l), i,
                        fmt::format("expected {}\n  got      {}", to_string(e[i]), to_string(g[i]))};
    if (e.size() != g.size())
      return Mismatch{static_cast<int>(l), n,
                      fmt::format("expected {} beats, got {} ({})", e.size(), g.size(),
                                  e.size() > g.size() ? "beats lost" : "extra beats")};
  }
  return std::nullopt;
}

}  // namespace specvla::tb
