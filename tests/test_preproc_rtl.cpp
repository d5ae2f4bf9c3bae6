// rtl/preproc.v (Verilated) against the golden model's condensed stream
// (model condense(quantize_residual(...))), beat by beat, per lane.
//
//   SPECVLA_SEED=<n>   replay one seed of the randomized tests (seed is printed)
//   SPECVLA_SEEDS=<k>  number of seeds
//   SPECVLA_BLOCKS_PER_SEED=<n>  blocks per seed of the random runs (scripts/regress shards)
// A mismatch prints seed, lane, beat index, expected and received beats, and
// the path of an FST waveform of the failing run (random runs go without trace
// and are replayed with trace on failure).
//
// Built twice: test_preproc_rtl (quick: LANES = 2 plus a short LANES = 8 run)
// and, with -DSPECVLA_LONG=ON, test_preproc_rtl_long (SPECVLA_PREPROC_LONG:
// LANES = 8, 20 seeds x 10^5 blocks).
#include <algorithm>
#include <optional>
#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "Vpreproc_l2.h"
#include "Vpreproc_l8.h"
#include "preproc_harness.hpp"
#include "preproc_stim.hpp"
#include "specvla/preproc.hpp"

using namespace specvla;
using namespace specvla::tb;

namespace {
constexpr int B = param::BLOCK;

struct Case {
  std::string name;
  FeatMat cur, prev;
  PreprocConfig cfg;
};

// Runs one frame pair through a DUT under the given traffic and compares with
// the model. Returns a failure description (empty if exact).
template <class V>
std::string check_frame(PreprocHarness<V>& h, const FeatMat& cur, const FeatMat& prev, const PreprocConfig& cfg,
                        const Traffic& tr, std::mt19937_64& rng, const std::string& tag, int64_t* blocks = nullptr) {
  const auto qr = quantize_residual(cur, prev, cfg);
  const auto exp = condense(qr, h.lanes());
  const auto in = lane_inputs(cur, prev, h.lanes());
  size_t n_in = 0, n_out = 0;
  for (auto& l : in) n_in += l.size();
  for (auto& l : exp) n_out += l.size();
  h.set_config(cfg);
  // generous bound for the slowest traffic (bubble 0.7, stall 0.8): a hang, not a slow lane
  const uint64_t max_cycles = 200 + 40 * (n_in + n_out);
  const RunResult r = h.run(in, tr, rng, max_cycles);
  if (blocks) *blocks += static_cast<int64_t>(n_in);
  std::string msg;
  if (r.timeout) msg += fmt::format("{}: timeout after {} cycles ({} of {} blocks accepted)\n", tag, r.cycles, r.in_blocks, n_in);
  for (const auto& p : r.protocol) msg += fmt::format("{}: protocol: {}\n", tag, p);
  if (auto mm = compare_streams(exp, r.got))
    msg += fmt::format("{}: lane {} beat {}: {}\n", tag, mm->lane, mm->index, mm->what);
  else if (r.in_blocks != static_cast<int64_t>(n_in))
    msg += fmt::format("{}: {} of {} blocks accepted\n", tag, r.in_blocks, n_in);
  if (msg.empty()) {
    // Belt and braces: the received stream decodes back to the model's codes.
    const auto d = decode(r.got, qr.rows, qr.cols);
    if (d.q != qr.q || d.cls != qr.cls) msg = fmt::format("{}: decoded stream differs from the model\n", tag);
  }
  return msg;
}

const Traffic kTraffic[] = {{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.6}, {0.3, 0.3}, {0.7, 0.8}};

std::vector<Case> directed_cases() {
  std::vector<Case> cs;
  std::mt19937_64 rng(42);
  auto blank = [](int rows, int cols) { return std::make_pair(FeatMat(FeatMat::Zero(rows, cols)), FeatMat(FeatMat::Zero(rows, cols))); };
  {  // block sums exactly at T_z, T_z - 1, T_h, T_h + 1 (and 0), several rows
    const PreprocConfig c{1000, 5000, 40000, 12};
    FramePair fp{FeatMat::Zero(5, 4 * B), FeatMat::Zero(5, 4 * B)};
    const uint32_t sums[] = {1000, 999, 5000, 5001, 0};
    for (int n = 0; n < 5; ++n)
      for (int b = 0; b < 4; ++b) write_block_with_sum(rng, fp, n, b * B, B, sums[(n + b) % 5]);
    cs.push_back({"sums_at_thresholds", fp.cur, fp.prev, c});
  }
  {  // T_z = T_h = T
    const PreprocConfig c{3000, 3000, 1, 6};
    FramePair fp{FeatMat::Zero(3, 3 * B), FeatMat::Zero(3, 3 * B)};
    for (int n = 0; n < 3; ++n)
      for (int b = 0; b < 3; ++b) write_block_with_sum(rng, fp, n, b * B, B, 2999 + static_cast<uint32_t>((n + b) % 3));
    cs.push_back({"tz_equals_th", fp.cur, fp.prev, c});
  }
  {  // T_z > T_h: the zero test keeps priority
    const PreprocConfig c{4000, 2000, 1, 6};
    FramePair fp{FeatMat::Zero(2, 4 * B), FeatMat::Zero(2, 4 * B)};
    const uint32_t sums[] = {1999, 2000, 3999, 4000, 4001};
    for (int n = 0; n < 2; ++n)
      for (int b = 0; b < 4; ++b) write_block_with_sum(rng, fp, n, b * B, B, sums[(n * 4 + b) % 5]);
    cs.push_back({"tz_above_th", fp.cur, fp.prev, c});
  }
  {  // all-zero input: every row is one marker per lane
    auto [c0, p0] = blank(7, 5 * B);
    cs.push_back({"all_zero", c0, p0, PreprocConfig{1, 100, 1, 0}});
  }
  // maximum-magnitude residuals: +32767 vs -32768 (dX = +-65535), saturating
  for (uint32_t sh : {0u, 31u}) {
    FeatMat c0(4, 2 * B), p0(4, 2 * B);
    for (int n = 0; n < 4; ++n)
      for (int k = 0; k < 2 * B; ++k) {
        const bool pos = ((n + k) % 3) != 0;
        c0(n, k) = pos ? 32767 : -32768;
        p0(n, k) = pos ? -32768 : 32767;
      }
    cs.push_back({fmt::format("max_magnitude_high_sh{}", sh), c0, p0, PreprocConfig{0, 0, 65535, sh}});
    cs.push_back({fmt::format("max_magnitude_low_sh{}", sh), c0, p0,
                  PreprocConfig{0, static_cast<uint32_t>(param::THR_MAX), 65535, sh}});
  }
  {  // every label in one row per lane: high, zero, low, zero closing the row
    FeatMat c0 = FeatMat::Zero(3, 8 * B), p0 = FeatMat::Zero(3, 8 * B);
    for (int n = 0; n < 3; ++n)
      for (int e = 0; e < B; ++e) {
        c0(n, 0 * B + e) = static_cast<int16_t>(300 * (e - 16));  // high
        c0(n, 1 * B + e) = static_cast<int16_t>(-250 * (e % 5));  // high
        c0(n, 4 * B + e) = static_cast<int16_t>(e % 4);           // low
        c0(n, 5 * B + e) = static_cast<int16_t>(-(e % 3));        // low
      }
    cs.push_back({"every_label", c0, p0, PreprocConfig{8, 400, 1, 5}});
  }
  {  // a single block
    FeatMat c0 = FeatMat::Zero(1, B), p0 = FeatMat::Zero(1, B);
    for (int e = 0; e < B; ++e) c0(0, e) = static_cast<int16_t>(e * 37 - 500);
    cs.push_back({"single_block", c0, p0, PreprocConfig{10, 100000, 3, 7}});
    cs.push_back({"single_block_high", c0, p0, PreprocConfig{10, 100, 3, 7}});
  }
  {  // many rows, a K that is not a multiple of BLOCK, some rows all zero
    FramePair fp{FeatMat::Zero(400, 3 * B + 5), FeatMat::Zero(400, 3 * B + 5)};
    const PreprocConfig c{500, 20000, 9000, 14};
    for (int n = 0; n < 400; ++n) {
      if (n % 7 == 3) continue;  // all-zero row -> row markers
      for (int b = 0; b < 4; ++b)
        write_block_with_sum(rng, fp, n, b * B, std::min(B, 3 * B + 5 - b * B), static_cast<uint32_t>(rng() % 40000));
    }
    cs.push_back({"many_rows_padded", fp.cur, fp.prev, c});
  }
  {  // M = 0: every code is 0, classes still from the sums
    FramePair fp{FeatMat::Zero(6, 4 * B), FeatMat::Zero(6, 4 * B)};
    for (int n = 0; n < 6; ++n)
      for (int b = 0; b < 4; ++b) write_block_with_sum(rng, fp, n, b * B, B, static_cast<uint32_t>(rng() % 8000));
    cs.push_back({"m_zero", fp.cur, fp.prev, PreprocConfig{1000, 4000, 0, 3}});
    cs.push_back({"sh_zero", fp.cur, fp.prev, PreprocConfig{1000, 4000, 1, 0}});
    cs.push_back({"sh_31", fp.cur, fp.prev, PreprocConfig{1000, 4000, 65535, 31}});
    cs.push_back({"no_zero_no_high", fp.cur, fp.prev, PreprocConfig{0, static_cast<uint32_t>(param::THR_MAX), 700, 9}});
  }
  {  // first frame of a sequence: prev = 0, dX = X_t
    std::mt19937_64 r2(5);
    FeatMat c0(16, 2 * B);
    for (int n = 0; n < 16; ++n)
      for (int k = 0; k < 2 * B; ++k) c0(n, k) = static_cast<int16_t>(static_cast<int32_t>(r2() % 2001) - 1000);
    cs.push_back({"first_frame_prev_zero", c0, FeatMat::Zero(16, 2 * B), PreprocConfig{2000, 16000, 1, 6}});
  }
  return cs;
}

template <class V>
void run_directed(int lanes) {
  PreprocHarness<V> h(fmt::format("preproc_l{}_directed", lanes), lanes, true);
  std::mt19937_64 rng(1);
  std::string fails;
  for (const Case& c : directed_cases())
    for (size_t t = 0; t < std::size(kTraffic); ++t)
      fails += check_frame(h, c.cur, c.prev, c.cfg, kTraffic[t], rng,
                           fmt::format("{} traffic(bubble={},stall={})", c.name, kTraffic[t].in_bubble, kTraffic[t].out_stall));
  if (!fails.empty()) ADD_FAILURE() << fails << "waveform: " << h.dut().keep();
}

// One seed of the constrained-random regression: frames with random shapes and
// configurations until at least min_blocks blocks went through, each under
// random traffic. Deterministic in the seed.
template <class V>
std::string random_seed(uint64_t seed, int lanes, int64_t min_blocks, bool trace, int64_t* blocks, uint64_t* cycles) {
  PreprocHarness<V> h(fmt::format("preproc_l{}_random_seed{}", lanes, seed), lanes, trace);
  std::mt19937_64 rng(seed);
  int64_t done = 0;
  for (int f = 0; done < min_blocks; ++f) {
    const PreprocConfig cfg = random_config(rng);
    const int nb = 1 + static_cast<int>(rng() % (3 * lanes + 2));
    const int cols = std::max(1, nb * B - static_cast<int>(rng() % 2 ? rng() % B : 0));
    const int rows = 1 + static_cast<int>(rng() % std::max<int64_t>(1, std::min<int64_t>(4000 / nb, min_blocks / nb + 1)));
    const FramePair fp = random_frames(rng, rows, cols, cfg);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Traffic tr{u(rng) < 0.3 ? 0.0 : 0.6 * u(rng), u(rng) < 0.3 ? 0.0 : 0.8 * u(rng)};
    const std::string m = check_frame(h, fp.cur, fp.prev, cfg, tr, rng,
                                      fmt::format("seed {} frame {} ({}x{}, tz={} th={} M={} SH={}, bubble={:.2f} stall={:.2f})",
                                                  seed, f, rows, cols, cfg.tz, cfg.th, cfg.qm, cfg.qsh, tr.in_bubble, tr.out_stall),
                                      &done);
    if (!m.empty()) {
      if (trace) return m + "waveform: " + h.dut().keep() + "\n";
      return m;
    }
  }
  *blocks += done;
  *cycles += h.dut().cycle();
  return {};
}

template <class V>
void run_random(int lanes, uint64_t base, uint64_t n_seeds, int64_t blocks_per_seed, int64_t min_total) {
  const auto seeds = tb::seeds(base, n_seeds);
  // SPECVLA_BLOCKS_PER_SEED: shard size of scripts/regress (one seed per shard).
  const int64_t per_seed = static_cast<int64_t>(
      parse_u64(env_or("SPECVLA_BLOCKS_PER_SEED", std::to_string(blocks_per_seed)), "SPECVLA_BLOCKS_PER_SEED"));
  int64_t blocks = 0;
  uint64_t cycles = 0;
  for (uint64_t s : seeds) {
    const std::string m = random_seed<V>(s, lanes, per_seed, false, &blocks, &cycles);
    if (!m.empty()) {
      // Replay the same (deterministic) seed with a waveform.
      int64_t b2 = 0;
      uint64_t c2 = 0;
      const std::string m2 = random_seed<V>(s, lanes, per_seed, true, &b2, &c2);
      ADD_FAILURE() << "replay: SPECVLA_SEED=" << s << "\n" << m << (m2.empty() ? "(replay passed?!)\n" : m2);
      return;
    }
  }
  fmt::print("[preproc_rtl] lanes={} seeds={} (first {}): {} blocks, {} cycles, all bit-exact\n", lanes, seeds.size(),
             seeds.front(), blocks, cycles);
  if (seeds.size() == n_seeds && per_seed == blocks_per_seed) {
    EXPECT_GE(blocks, min_total);
  }
}

// Reset in mid-stream: a stream is cut off after a random number of cycles
// (with beats in flight), the DUT is reset, and a fresh stream must be exact.
template <class V>
void run_reset(int lanes, uint64_t base, uint64_t n_seeds) {
  for (uint64_t seed : tb::seeds(base, n_seeds)) {
    PreprocHarness<V> h(fmt::format("preproc_l{}_reset_seed{}", lanes, seed), lanes, true);
    std::mt19937_64 rng(seed);
    std::string fails;
    for (int k = 0; k < 6; ++k) {
      PreprocConfig cfg = random_config(rng);
      FramePair fp = random_frames(rng, 20 + static_cast<int>(rng() % 30), lanes * B * 2, cfg);
      h.set_config(cfg);
      const auto in = lane_inputs(fp.cur, fp.prev, lanes);
      const RunResult cut = h.run(in, Traffic{0.2, 0.5}, rng, 1u << 20, 1 + rng() % 60);
      if (!cut.stopped) fails += fmt::format("seed {} k {}: stream finished before the cut\n", seed, k);
      h.reset();
      cfg = random_config(rng);
      fp = random_frames(rng, 10 + static_cast<int>(rng() % 20), 1 + static_cast<int>(rng() % (lanes * B * 3)), cfg);
      fails += check_frame(h, fp.cur, fp.prev, cfg, Traffic{0.3, 0.4}, rng, fmt::format("seed {} after reset {}", seed, k));
    }
    if (!fails.empty()) {
      ADD_FAILURE() << "replay: SPECVLA_SEED=" << seed << "\n" << fails << "waveform: " << h.dut().keep();
      return;
    }
  }
}

// Full rate: with the output always ready the lane accepts a block per cycle;
// a run of high blocks halves the input rate (numerics §6, throughput).
template <class V>
void run_throughput(int lanes) {
  PreprocHarness<V> h(fmt::format("preproc_l{}_throughput", lanes), lanes, true);
  std::mt19937_64 rng(9);
  const int rows = 200, nb = lanes * 4;
  FramePair fp{FeatMat::Zero(rows, nb * B), FeatMat::Zero(rows, nb * B)};
  for (int n = 0; n < rows; ++n)
    for (int b = 0; b < nb; ++b) write_block_with_sum(rng, fp, n, b * B, B, 2000);
  const int64_t per_lane = int64_t{rows} * nb / lanes;
  std::string fails;
  for (auto [th, factor] : {std::pair<uint32_t, int64_t>{100000, 1}, {1000, 2}}) {
    const PreprocConfig cfg{100, th, 1, 8};
    const auto in = lane_inputs(fp.cur, fp.prev, lanes);
    h.set_config(cfg);
    const RunResult r = h.run(in, Traffic{}, rng, 1u << 22, std::nullopt, 1);
    const int64_t ideal = factor * per_lane;
    // + pipeline latency (4) + the kMinDrain (4) quiet cycles that end the run + slack
    if (static_cast<int64_t>(r.cycles) > ideal + 10)
      fails += fmt::format("factor {}: {} cycles for {} blocks per lane (ideal {})\n", factor, r.cycles, per_lane, ideal);
    if (auto mm = compare_streams(condense(quantize_residual(fp.cur, fp.prev, cfg), lanes), r.got))
      fails += fmt::format("lane {} beat {}: {}\n", mm->lane, mm->index, mm->what);
  }
  if (!fails.empty()) ADD_FAILURE() << fails << "waveform: " << h.dut().keep();
}

}  // namespace

#ifndef SPECVLA_PREPROC_LONG
TEST(PreprocRtlL2, Directed) { run_directed<Vpreproc_l2>(2); }
TEST(PreprocRtlL2, Throughput) { run_throughput<Vpreproc_l2>(2); }
TEST(PreprocRtlL2, ResetMidStream) { run_reset<Vpreproc_l2>(2, 300, 8); }
// >= 10^6 random blocks over >= 20 seeds (quick suite: LANES = 2).
TEST(PreprocRtlL2, RandomMillionBlocks) { run_random<Vpreproc_l2>(2, 100, 20, 50000, 1000000); }
// The paper's configuration, a short run in the quick suite.
TEST(PreprocRtlL8, Directed) { run_directed<Vpreproc_l8>(8); }
TEST(PreprocRtlL8, Throughput) { run_throughput<Vpreproc_l8>(8); }
TEST(PreprocRtlL8, ResetMidStream) { run_reset<Vpreproc_l8>(8, 400, 2); }
TEST(PreprocRtlL8, RandomShort) { run_random<Vpreproc_l8>(8, 500, 3, 10000, 30000); }
#else
TEST(PreprocRtlL8Long, RandomTwoMillionBlocks) { run_random<Vpreproc_l8>(8, 10000, 20, 100000, 2000000); }
TEST(PreprocRtlL8Long, ResetMidStream) { run_reset<Vpreproc_l8>(8, 20000, 20); }
#endif
