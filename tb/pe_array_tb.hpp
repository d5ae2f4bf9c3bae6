// Verilator harness of rtl/pe_array.v, templated on the Verilated class so one
// harness serves every configuration (tb/pe.cmake). It drives the lines'
// streams (one replay per tile, tile index attached; with cfg.rotate line l
// replays lane (l + tile) mod active lines), serves the weight bank
// read ports (1-cycle synchronous read straight from W; garbage when a PE does
// not request, except with row accumulators (cfg.row_accs > 1), where a PE
// reuses the word of its previous read and the bank's output holds it, as
// top_weight_buffer's rdata_q does), applies random input bubbles and output
// backpressure, and collects the row results (cfg.row_accs > 1: the beat's
// row tag rides above bidx in in_bidx_i; rows past the layer's end in a last,
// partial group are dropped and must be 0).
#pragma once
#include <algorithm>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "specvla/pe_array.hpp"
#include "tb_common.hpp"

namespace specvla::pe::tb {

// Port bit access: specvla::tb::set_bits / get_bits (tb_bits.hpp,
// generic over plain integers and VlWide).
using specvla::tb::get_bits;
using specvla::tb::set_bits;

struct RunOptions {
  double bubble = 0.0;        // probability a line with a beat left offers nothing this cycle
  double backpressure = 0.0;  // probability out_ready is low
  int64_t reset_after = -1;   // >= 0: run this many cycles, reset, then run the layer from the start
  int64_t max_cycles = 0;     // 0: automatic bound
  uint64_t seed = 1;
};

struct RunResult {
  OutMat out;            // rows x cols (the harness drops columns of a partial tile beyond cols)
  int64_t outputs = 0;   // row results received (more than expected is an error)
  int64_t cycles = 0;    // first cycle after reset .. last output handshake, inclusive
  int64_t weight_reads = 0;  // w_req_o asserted (PE-cycles), counted from the last reset
  int64_t pad_nonzero = 0;   // padding row results (row_accs > 1) that were not 0
  bool timeout = false;
};

template <class V>
class PeArrayTb {
 public:
  PeArrayTb(const std::string& name, const ArrayConfig& cfg, bool trace)
      : cfg_(cfg), dut_(name, trace) {}

  std::string keep_wave() { return dut_.keep(); }
  uint64_t sim_cycles() const { return dut_.cycle(); }

  RunResult run(const Streams& st, const WeightMat& w, const LayerShape& s, const RunOptions& o) {
    std::mt19937_64 rng(o.seed);
    init_ports();
    dut_.reset(2);
    if (o.reset_after >= 0) {
      drive(st, w, s, o, rng, o.reset_after);  // partial run, result discarded
      init_ports();
      dut_.reset(3);
    }
    return drive(st, w, s, o, rng, -1);
  }

 private:
  struct Item {
    const Beat* beat;
    int tile;
  };

  void init_ports() {
    auto& m = dut_.m();
    m.clk_i = 0;
    m.in_valid_i = 0;
    m.in_last_i = 0;
    m.out_ready_i = 0;
    m.line_en_i = 0;
  }

  RunResult drive(const Streams& st, const WeightMat& w, const LayerShape& s, const RunOptions& o,
                  std::mt19937_64& rng, int64_t stop_after) {
    auto& m = dut_.m();
    constexpr int B = param::BLOCK;
    const int L = cfg_.lines, P = cfg_.pe_per_line, nt = tiles(s, cfg_);
    const int addr_w = cfg_.tile_w + param::BIDX_W;
    int tag_w = 0;  // row tag bits above bidx in in_bidx_i
    while ((1 << tag_w) < cfg_.row_accs) ++tag_w;
    const int in_bw = param::BIDX_W + tag_w;
    const bool hold = cfg_.row_accs > 1;
    const int64_t per_tile = int64_t{groups(s, cfg_)} * cfg_.row_accs;  // row results per tile
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int act = active_lines(s, cfg_);

    std::vector<std::deque<Item>> q(L);
    for (int l = 0; l < act; ++l)
      for (int t = 0; t < nt; ++t)
        for (const Beat& b : st[lane_of(l, t, s, cfg_)]) q[l].push_back({&b, t});
    size_t longest = 0;
    for (auto& d : q) longest = std::max(longest, d.size());

    m.line_en_i = 0;
    for (int l = 0; l < act; ++l) set_bits(m.line_en_i, l, 1, 1);

    RunResult r;
    r.out = OutMat::Zero(s.rows, s.cols);
    const int64_t expect = result_rows(s, cfg_);
    // Generous bound: a hang (lost row, dead handshake) shows up as a timeout.
    const int64_t limit =
        o.max_cycles ? o.max_cycles
                     : static_cast<int64_t>((4 * (static_cast<double>(longest) + expect) + 4 * P + 1000) *
                                            (1.0 + 20.0 * (o.bubble + o.backpressure)));
    int64_t drain_left = 2 * P + 8;
    std::vector<bool> presenting(L, false);
    std::vector<uint64_t> req_addr(size_t(L) * P);
    std::vector<bool> req(size_t(L) * P);
    // Weight words by (column, block) as 32-bit words of the bus, so a read is
    // one copy (columns past s.cols and rows past K are 0, like padding).
    constexpr int WordsPerW = B * 16 / 32;
    const int ncol = nt * P;
    std::vector<uint32_t> wtab(size_t(ncol) * s.k_blocks * WordsPerW, 0);
    for (int col = 0; col < std::min(ncol, s.cols); ++col)
      for (int b = 0; b < s.k_blocks; ++b)
        for (int e = 0; e < B; ++e) {
          const int64_t k = int64_t{b} * B + e;
          const uint32_t v = k < w.rows() ? static_cast<uint16_t>(w(k, col)) : 0;
          wtab[(size_t(col) * s.k_blocks + b) * WordsPerW + e / 2] |= v << (16 * (e % 2));
        }
    uint64_t garbage = o.seed * 0x9E3779B97F4A7C15ull + 1;  // xorshift state for unrequested reads
    for (int64_t cyc = 0;; ++cyc) {
      if (stop_after >= 0 && cyc >= stop_after) return r;
      // After the last expected row, keep clocking for a while: a spurious
      // extra row result would show up as outputs > expected.
      if (r.outputs >= expect && drain_left-- == 0) return r;
      if (cyc > limit) {
        r.timeout = true;
        return r;
      }
      // Inputs.
      for (int l = 0; l < L; ++l) {
        if (!presenting[l] && !q[l].empty() && !(o.bubble > 0 && u(rng) < o.bubble)) presenting[l] = true;
        set_bits(m.in_valid_i, l, 1, presenting[l]);
        if (presenting[l]) {
          const Item& it = q[l].front();
          set_bits(m.in_label_i, l * 2, 2, it.beat->label);
          set_bits(m.in_bidx_i, l * in_bw, in_bw, it.beat->bidx | (uint64_t{it.beat->row} << param::BIDX_W));
          set_bits(m.in_tile_i, l * cfg_.tile_w, cfg_.tile_w, static_cast<uint64_t>(it.tile));
          set_bits(m.in_last_i, l, 1, it.beat->row_last);
          for (int wd = 0; wd < B / 8; ++wd) {  // 8 four-bit codes per bus word
            uint32_t v = 0;
            for (int j = 0; j < 8; ++j) v |= static_cast<uint32_t>(it.beat->code[wd * 8 + j] & 0xF) << (4 * j);
            set_bits(m.in_code_i, (l * B + wd * 8) * 4, 32, v);
          }
        } else {
          set_bits(m.in_last_i, l, 1, rng() & 1);  // garbage while not valid
          set_bits(m.in_label_i, l * 2, 2, rng() & 3);
        }
      }
      const bool ready = !(o.backpressure > 0 && u(rng) < o.backpressure);
      m.out_ready_i = ready;
      dut_.eval();
      // Handshakes and weight requests of this cycle.
      for (int l = 0; l < L; ++l)
        if (presenting[l] && get_bits(m.in_ready_o, l, 1)) {
          q[l].pop_front();
          presenting[l] = false;
        }
      if (m.out_valid_o && ready) {
        const int64_t k = r.outputs++;
        if (k < expect) {
          const int t = static_cast<int>(k / per_tile), n = static_cast<int>(k % per_tile);
          for (int p = 0; p < P; ++p) {
            const int col = t * P + p;
            const int64_t v = wrap(static_cast<int64_t>(get_bits(m.out_data_o, p * cfg_.acc_w, cfg_.acc_w)), cfg_.acc_w);
            if (n >= s.rows) r.pad_nonzero += v != 0;
            else if (col < s.cols) r.out(n, col) = v;
          }
        }
        r.cycles = cyc + 1;
      }
      for (int i = 0; i < L * P; ++i) {
        req[i] = get_bits(m.w_req_o, i, 1);
        r.weight_reads += req[i];
        if (req[i]) req_addr[i] = get_bits(m.w_addr_o, i * addr_w, addr_w);
      }
      dut_.tick();
      // Synchronous read data for the beats now in the stage registers
      // (garbage where nothing was requested: the PE must not use it).
      uint32_t* wbus = &m.w_data_i[0];
      for (int i = 0; i < L * P; ++i) {
        uint32_t* dst = wbus + size_t(i) * WordsPerW;
        if (!req[i]) {
          if (hold) continue;  // the bank's output register keeps the last word
          for (int j = 0; j < WordsPerW; ++j) {
            garbage ^= garbage << 13;
            garbage ^= garbage >> 7;
            garbage ^= garbage << 17;
            dst[j] = static_cast<uint32_t>(garbage);
          }
          continue;
        }
        const uint64_t bidx = req_addr[i] & ((uint64_t{1} << param::BIDX_W) - 1);
        const int t = static_cast<int>(req_addr[i] >> param::BIDX_W);
        const int col = t * P + i % P;
        if (t >= nt || bidx >= static_cast<uint64_t>(s.k_blocks)) {
          std::fill(dst, dst + WordsPerW, 0u);  // out of range: the checks against the model will fail
          continue;
        }
        std::copy_n(&wtab[(size_t(col) * s.k_blocks + bidx) * WordsPerW], WordsPerW, dst);
      }
    }
  }

  ArrayConfig cfg_;
  specvla::tb::Dut<V> dut_;
};

}  // namespace specvla::pe::tb
