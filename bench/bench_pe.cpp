// bench_pe: PE array utilization (useful MACs / (multipliers x cycles)),
// cycles vs the analytic lower bound and weight bits read per PE per cycle, on
// long condensed streams with the paper's block mix (35.8 % zero, 59.3 % low,
// 4.9 % high), 60 % and 90 % zero mixes and all-low / all-high, for the full
// configuration (8 lines x 32 PEs x 32), with three feeds (§6 row markers or
// ridden row ends; fixed or rotating lanes), a ResDepth sweep and OpenVLA-7B
// layer shapes. Cycles come from specvla::pe::cycles(), which the RTL tests
// check to be cycle-exact against rtl/pe_array.v. Then the Verilator speed of
// the RTL (median of --rtl-reps runs, CPU time). Prints figures, asserts nothing.
#include <algorithm>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "Vpe_array_l3p8.h"
#ifdef SPECVLA_BENCH_PE_FULL
#include "Vpe_array_full.h"
#endif
#include "pe_array_tb.hpp"
#include "pe_stream.hpp"

using namespace specvla;
using namespace specvla::pe;
using namespace specvla::pe::tb;

namespace {

struct Mix {
  const char* name;
  double zero, low;  // high = 1 - zero - low
  double target;     // utilization target (0: none)
};

// Streams of a layer whose blocks are drawn i.i.d. from the mix (no forced
// all-zero / all-high rows).
Streams mix_streams(const Mix& mix, int rows, int k_blocks, int lanes, uint64_t seed, RowEnd re) {
  std::mt19937_64 rng(seed);
  LayerGen g;
  g.rows = rows; g.k_blocks = k_blocks; g.cols = 1;
  g.zero = mix.zero; g.low = mix.low; g.zero_row = 0; g.high_row = 0;
  return streams_of(random_layer(rng, g), lanes, re);
}

// One stream format / feeder policy.
struct Feed {
  const char* name;
  RowEnd re;
  bool rotate;
};
constexpr Feed kFeeds[] = {{"markers, fixed", RowEnd::Marker, false},
                           {"ride, fixed", RowEnd::Ride, false},
                           {"ride, rotate", RowEnd::Ride, true}};

double row(const std::string& name, const Streams& st, const LayerShape& s, const ArrayConfig& c) {
  const CycleReport r = cycles(st, s, c);
  const int act = active_lines(s, c);
  const double mean = static_cast<double>(r.beats_total) / act;
  fmt::print("{:<34} {:>6.2f} {:>10} {:>10} {:>6.4f} {:>7.2f}% | {:>7.2f}% {:>7.2f}% {:>7.2f}% {:>7.2f}% | {:>5.0f}\n",
             name, mean / r.rows_out, r.cycles, r.lower_bound(), static_cast<double>(r.cycles) / r.lower_bound(),
             100 * r.utilization(c), 100.0 * r.payload_beats / r.beats_total, 100 * mean / r.beats_max,
             100.0 * r.beats_max / r.lower_bound(), 100.0 * r.lower_bound() / r.cycles,
             r.weight_bits_per_pe_cycle(c));
  return r.utilization(c);
}

void header() {
  fmt::print("{:<34} {:>6} {:>10} {:>10} {:>6} {:>8} | {:>8} {:>8} {:>8} {:>8} | {:>5}\n", "stream / feed", "b/l/r",
             "cycles", "lower bnd", "cyc/LB", "util", "payload", "balance", "fill", "coupling", "wbits");
}

// One issue-12 line: utilization beside its bound and the target, the weight
// bits read per PE per cycle beside the <= 128 target (ride + rotate feed);
// for a mix that misses its target at this depth, the depth that meets it.
std::string verdict(const Mix& m, int rows, int nb, const LayerShape& shape, const ArrayConfig& base) {
  ArrayConfig c = base;
  c.rotate = true;
  const Streams st = mix_streams(m, rows, nb, c.lines, 1, RowEnd::Ride);
  const CycleReport r = cycles(st, shape, c);
  const double u = r.utilization(c);
  const double bound = u * static_cast<double>(r.cycles) / static_cast<double>(r.lower_bound());
  const double wb = r.weight_bits_per_pe_cycle(c);
  constexpr double kWbitsTarget = 128;
  std::string s = fmt::format("{:<20} utilization {:6.2f} % (bound {:6.2f} %; target >= {:.0f} %: {:.3f}x, {}); "
                              "weight bits per PE per cycle {:.0f} (target <= {:.0f}: {:.2f}x, {})",
                              m.name, 100 * u, 100 * bound, 100 * m.target, u / m.target,
                              u >= m.target ? "met" : "NOT met", wb, kWbitsTarget, wb / kWbitsTarget,
                              wb <= kWbitsTarget ? "met" : "NOT met");
  if (u < m.target)
    for (int d = 2 * c.res_depth; d <= 256; d *= 2) {
      c.res_depth = d;
      const double ud = cycles(st, shape, c).utilization(c);
      if (ud >= m.target) {
        s += fmt::format("; ResDepth {} would give {:.2f} %", d, 100 * ud);
        break;
      }
    }
  return s;
}

// Weight words a line would read per tile replay if each PE kept R row
// accumulators and the feeder presented R rows block-major (the beats of one
// block index of the R rows back to back, one read for all of them; also the
// two beats of a high block): per lane and group of R rows, the distinct
// block indices with payload. A design estimate (docs/arch.md "Weight
// reads"): the stream order, cycles and utilization are taken as unchanged.
int64_t grouped_reads(const Streams& st, int r_rows) {
  int64_t reads = 0;
  for (const auto& lane : st) {
    std::vector<uint32_t> seen;
    int row = 0;
    for (const Beat& b : lane) {
      if (b.label != 3) seen.push_back(b.bidx);
      if (b.row_last && ++row % r_rows == 0) {
        std::sort(seen.begin(), seen.end());
        reads += std::unique(seen.begin(), seen.end()) - seen.begin();
        seen.clear();
      }
    }
    std::sort(seen.begin(), seen.end());
    reads += std::unique(seen.begin(), seen.end()) - seen.begin();
  }
  return reads;
}

void weight_read_table(const Mix* mixes, int n_mixes, int rows, int nb, const LayerShape& shape, const ArrayConfig& base) {
  ArrayConfig c = base;
  c.rotate = true;
  fmt::print("\nWeight bits read per PE per cycle with R row accumulators per PE and block-major row groups (design "
             "estimate, cycles as today; target <= 128):\n");
  fmt::print("{:<20} {:>8}", "stream", "today");
  const int rs[] = {1, 2, 4, 6, 8, 16, 32};
  for (int r : rs) fmt::print(" {:>7}", fmt::format("R={}", r));
  fmt::print("\n");
  for (int i = 0; i < n_mixes; ++i) {
    const Streams st = mix_streams(mixes[i], rows, nb, c.lines, 1, RowEnd::Ride);
    const CycleReport cr = cycles(st, shape, c);
    int64_t payload = 0;
    for (const auto& lane : st)
      for (const Beat& b : lane) payload += b.label != 3;
    const double now = cr.weight_bits_per_pe_cycle(c);
    fmt::print("{:<20} {:>8.0f}", mixes[i].name, now);
    for (int r : rs) fmt::print(" {:>7.0f}", now * static_cast<double>(grouped_reads(st, r)) / static_cast<double>(payload));
    fmt::print("\n");
  }
}

template <class V>
void rtl_speed(const char* name, const ArrayConfig& cfg, int rows, int k_blocks, int cols, int reps, double target) {
  std::mt19937_64 rng(9);
  LayerGen g;
  g.rows = rows; g.k_blocks = k_blocks; g.cols = cols;
  const Layer ly = random_layer(rng, g);
  const Streams st = streams_of(ly, cfg.lines);
  std::vector<double> cps;
  int64_t cyc = 0, bad = 0;
  const OutMat want = layer_output(st, ly.w, ly.shape, cfg);
  for (int i = 0; i < reps; ++i) {
    PeArrayTb<V> tb(fmt::format("bench_{}", name), cfg, false);
    RunOptions o;
    // Process CPU time, not wall time: the machine is shared.
    const std::clock_t t0 = std::clock();
    const RunResult r = tb.run(st, ly.w, ly.shape, o);
    const double sec = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    cyc = static_cast<int64_t>(tb.sim_cycles());
    cps.push_back(cyc / sec);
    bad += !(r.out == want);
  }
  std::sort(cps.begin(), cps.end());
  const double med = cps[cps.size() / 2];
  fmt::print("RTL {:<10} {} rows x {} blocks x {} cols: {} cycles, median {:.0f} cycles/s over {} runs "
             "(CPU time, harness included, no trace), result mismatches {}",
             name, rows, k_blocks, cols, cyc, med, reps, bad);
  if (target > 0) fmt::print("; target {:.0f}: {:.2f}x", target, med / target);
  fmt::print("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PE array utilization and cycle bound (figures only)"};
  int rows = 256, k = 4096, cols = 4096, rtl_reps = 9;
  app.add_option("--rows", rows, "rows (tokens) per layer")->check(CLI::Range(1, 1 << 16));
  app.add_option("--k", k, "input channels (multiple of 32)")->check(CLI::Range(32, 131040));
  app.add_option("--cols", cols, "output columns")->check(CLI::Range(1, 1 << 17));
  app.add_option("--rtl-reps", rtl_reps, "Verilator repetitions")->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);
  if (k % param::BLOCK) {
    fmt::print(stderr, "bench_pe: --k {} is not a multiple of {}\n", k, param::BLOCK);
    return 2;
  }
  const int nb = k / param::BLOCK;
  const ArrayConfig full;  // 8 x 32 x 32, ResDepth 16
  const LayerShape shape{rows, nb, cols};
  // The issue-12 targets (paper mix >= 98 %, 60 % zero >= 97 %, 90 % zero >=
  // 85 %); the 60 % and 90 % zero mixes are assumptions of this benchmark
  // (the paper's high share 4.9 % resp. no high blocks).
  const Mix mixes[] = {{"paper 35.8/59.3/4.9", 0.358, 0.593, 0.98}, {"zero 60/35.1/4.9", 0.60, 0.351, 0.97},
                       {"zero 90/10/0", 0.9, 0.1, 0.85}, {"all low", 0.0, 1.0, 0}, {"all high", 0.0, 0.0, 0}};

  fmt::print("PE array {} lines x {} PEs x {} multipliers, ResDepth {}; layer {} rows x K {} x {} cols ({} tiles)\n",
             full.lines, full.pe_per_line, full.g, full.res_depth, rows, k, cols, tiles(shape, full));
  fmt::print("cycles: exact RTL cycle model; lower bnd = busiest line's beats + fill/drain (P + 3)\n");
  fmt::print("util = useful MACs / (multipliers x cycles) = payload x balance x fill x coupling x column use\n");
  fmt::print("wbits = weight bank bits read per PE per cycle (issue-12 target <= 128; one {}-bit word per payload beat "
             "= {:.2f}x the target at one beat per cycle)\n",
             full.g * param::W_W, full.g * param::W_W / 128.0);
  fmt::print("feeds: markers = numerics §6 row markers; ride = row_last on the last payload beat;\n"
             "       fixed = line l gets lane l; rotate = line l gets lane (l + tile) mod lines\n");
  header();
  std::vector<std::string> verdicts;
  for (const Mix& m : mixes) {
    for (const Feed& f : kFeeds) {
      ArrayConfig c = full;
      c.rotate = f.rotate;
      row(fmt::format("{} | {}", m.name, f.name), mix_streams(m, rows, nb, full.lines, 1, f.re), shape, c);
    }
    if (m.target > 0) verdicts.push_back(verdict(m, rows, nb, shape, full));
  }
  fmt::print("\nissue-12 figures at the default ResDepth {} (ride + rotate, the feed the array reaches its bound with):\n"
             "  bound = utilization if the cycles were the lower bound (busiest line's beats + P + 3)\n",
             full.res_depth);
  for (const auto& v : verdicts) fmt::print("  {}\n", v);

  for (int mi : {0, 1, 2}) {
    fmt::print("\nResult-FIFO depth (ResDepth) sweep, {}, ride + rotate (storage = P x ResDepth x {} bit per line):\n",
               mixes[mi].name, full.acc_w);
    header();
    const Streams st = mix_streams(mixes[mi], rows, nb, full.lines, 1, RowEnd::Ride);
    for (int d : {2, 4, 8, 16, 32, 64}) {
      ArrayConfig c = full;
      c.res_depth = d;
      c.rotate = true;
      row(fmt::format("depth {} ({} KiB array)", d, int64_t{c.lines} * c.pe_per_line * d * c.acc_w / 8192), st, shape,
          c);
    }
  }

  fmt::print("\nLayer shapes, paper mix, ride + rotate (OpenVLA-7B: hidden 4096, MLP 11008):\n");
  header();
  ArrayConfig rot = full;
  rot.rotate = true;
  for (const auto& [kk, mm, nn] : {std::tuple{4096, 4096, 256}, std::tuple{4096, 11008, 256},
                                   std::tuple{11008, 4096, 256}, std::tuple{4096, 4096, 8},
                                   std::tuple{4096, 32, 256}}) {
    const LayerShape s{nn, kk / param::BLOCK, mm};
    row(fmt::format("K{} M{} N{}", kk, mm, nn), mix_streams(mixes[0], nn, s.k_blocks, full.lines, 2, RowEnd::Ride),
        s, rot);
  }

  weight_read_table(mixes, 3, rows, nb, shape, full);

  fmt::print("\n");
  ArrayConfig small;
  small.lines = 3;
  small.pe_per_line = 8;
  small.res_depth = 2;
  rtl_speed<Vpe_array_l3p8>("3x8x32", small, 64, 48, 24, rtl_reps, 250000);  // issue-12 target
#ifdef SPECVLA_BENCH_PE_FULL
  rtl_speed<Vpe_array_full>("8x32x32", full, 16, 128, 64, rtl_reps, 0);
#else
  fmt::print("(full-configuration Verilator speed: configure with -DSPECVLA_LONG=ON)\n");
#endif
  return 0;
}
