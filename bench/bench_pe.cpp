// bench_pe: PE array utilization (useful MACs / (multipliers x cycles)),
// cycles vs the analytic lower bound and weight bits read per PE per cycle, on
// long condensed streams with the paper's block mix (35.8 % zero, 59.3 % low,
// 4.9 % high), 60 % and 90 % zero mixes and all-low / all-high, for the full
// configuration (8 lines x 32 PEs x 32), with three feeds (§6 row markers or
// ridden row ends; fixed or rotating lanes), a ResDepth sweep beside the
// synthesized area of one PE line, row accumulators per PE (R = 1 / 2 / 4 / 8 /
// 16: utilization and weight bits read per PE per cycle) and OpenVLA-7B layer
// shapes. Cycles come from specvla::pe::cycles(), which the RTL tests
// check to be cycle-exact against rtl/pe_array.v. Then the Verilator speed of
// the RTL (median of --rtl-reps runs, CPU time). Prints figures, asserts nothing.
#include <algorithm>
#include <ctime>
#include <random>
#include <string>
#include <utility>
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

// Area of one paper-size PE line (32 x pe_unit at G = 32 + the line's head),
// from the synthesis flow: `python3 synth/flow.py --config
// synth/config/pe_line_sweep.json --out BUILD/synth-sweep --no-power-sim`
// (shipped library specvla_generic45, 45 nm, abc -fast, hierarchical; run on
// 2026-12-20 at the RTL with row accumulators; Rows 1 at depths 8/24/32/48 at
// the commit before them, whose Rows-1 line maps to the same cells: 684103
// cells, 868840.9 um^2 at depth 16 in both). 0: not synthesized.
struct LineArea {
  int rows, depth;
  double um2;
};
constexpr LineArea kLineArea[] = {{1, 8, 782846.8},   {1, 16, 868840.9},  {1, 24, 954714.2},  {1, 32, 1039950.4},
                                  {1, 48, 1210596.6}, {2, 16, 891666.6},  {2, 32, 1062315.2}, {4, 16, 946633.9},
                                  {4, 32, 1116972.0}, {8, 16, 1056389.7}, {8, 32, 1226282.6}, {8, 64, 1565769.4},
                                  {16, 32, 1435773.8}, {16, 64, 1774324.3}};
double line_area(int rows, int depth) {
  for (const LineArea& a : kLineArea)
    if (a.rows == rows && a.depth == depth) return a.um2;
  return 0;
}
std::string area_str(int rows, int depth) {
  const double a = line_area(rows, depth), ref = line_area(1, 16);
  if (a <= 0) return "-";
  return fmt::format("{:.3f} mm2 ({:+.1f} %)", a * 1e-6, 100 * (a / ref - 1));
}

// One issue-12 line for the array configuration `c` (ride + rotate feed,
// grouped for c.row_accs > 1): utilization beside its bound and the target,
// the weight bits read per PE per cycle beside the <= 128 target.
std::string verdict(const Mix& m, const Streams& ridden, const LayerShape& shape, const ArrayConfig& c) {
  const Streams st = c.row_accs > 1 ? group_rows(ridden, c.row_accs) : ridden;
  const CycleReport r = cycles(st, shape, c);
  const double u = r.utilization(c);
  const double bound = u * static_cast<double>(r.cycles) / static_cast<double>(r.lower_bound());
  const double wb = r.weight_bits_per_pe_cycle(c);
  constexpr double kWbitsTarget = 128;
  return fmt::format("{:<20} utilization {:6.2f} % (bound {:6.2f} %; target >= {:.0f} %: {:.3f}x, {}); "
                     "weight bits per PE per cycle {:.0f} (target <= {:.0f}: {:.2f}x, {})",
                     m.name, 100 * u, 100 * bound, 100 * m.target, u / m.target, u >= m.target ? "met" : "NOT met",
                     wb, kWbitsTarget, wb / kWbitsTarget, wb <= kWbitsTarget ? "met" : "NOT met");
}

// ResDepth sweep (Rows 1, ride + rotate) beside the synthesized line area.
void depth_table(const std::vector<Streams>& ridden, const LayerShape& shape, const ArrayConfig& base) {
  fmt::print("\nResult storage sweep (Rows 1, ride + rotate): utilization per stream beside the area of one PE line "
             "(synthesis, shipped 45 nm library; vs ResDepth 16) and the array's result registers:\n");
  fmt::print("{:>8} {:>10} {:>22} {:>10} {:>10} {:>10}\n", "ResDepth", "storage", "PE line area", "paper", "60 % zero",
             "90 % zero");
  for (int d : {2, 4, 8, 16, 24, 32, 48, 64}) {
    ArrayConfig c = base;
    c.res_depth = d;
    c.rotate = true;
    fmt::print("{:>8} {:>6} KiB {:>22}", d, int64_t{c.lines} * c.pe_per_line * d * c.acc_w / 8192, area_str(1, d));
    for (int i = 0; i < 3; ++i) fmt::print(" {:>9.2f}%", 100 * cycles(ridden[i], shape, c).utilization(c));
    fmt::print("\n");
  }
}

// The same sweep on the feed specvla_top gives the array today (numerics §6
// markers, fixed lanes): what the top's own ResDepth buys with it.
void depth_table_markers(const Mix* mixes, int rows, int nb, const LayerShape& shape, const ArrayConfig& base) {
  fmt::print("\nThe same with §6 markers on fixed lanes (the feed of specvla_top today):\n");
  fmt::print("{:>8} {:>10} {:>10} {:>10}\n", "ResDepth", "paper", "60 % zero", "90 % zero");
  std::vector<Streams> marked;
  for (int i = 0; i < 3; ++i) marked.push_back(mix_streams(mixes[i], rows, nb, base.lines, 1, RowEnd::Marker));
  for (int d : {4, 8, 16, 32}) {
    ArrayConfig c = base;
    c.res_depth = d;
    fmt::print("{:>8}", d);
    for (int i = 0; i < 3; ++i) fmt::print(" {:>9.2f}%", 100 * cycles(marked[i], shape, c).utilization(c));
    fmt::print("\n");
  }
}

// Row accumulators per PE (RTL parameter Rows), grouped block-major feed (ride
// + rotate): utilization and weight bits read per PE per cycle, exact model.
void rows_table(const Mix* mixes, const std::vector<Streams>& ridden, const LayerShape& shape,
                const ArrayConfig& base) {
  fmt::print("\nRow accumulators per PE (Rows = R; rows grouped R at a time, block-major; ride + rotate): utilization "
             "/ weight bits read per PE per cycle (target <= 128), exact cycle model:\n");
  fmt::print("{:>3} {:>8} {:>22}", "R", "ResDepth", "PE line area");
  for (int i = 0; i < 3; ++i) fmt::print(" {:>20}", mixes[i].name);
  fmt::print("\n");
  for (const auto& [r, d] : {std::pair{1, 16}, std::pair{1, 32}, std::pair{2, 16}, std::pair{2, 32},
                             std::pair{4, 16}, std::pair{4, 32}, std::pair{8, 16}, std::pair{8, 32},
                             std::pair{8, 64}, std::pair{16, 32}, std::pair{16, 64}}) {
    ArrayConfig c = base;
    c.row_accs = r;
    c.res_depth = d;
    c.rotate = true;
    fmt::print("{:>3} {:>8} {:>22}", r, d, area_str(r, d));
    for (int i = 0; i < 3; ++i) {
      const CycleReport cr = cycles(r > 1 ? group_rows(ridden[i], r) : ridden[i], shape, c);
      fmt::print(" {:>11.2f}% / {:>4.0f}", 100 * cr.utilization(c), cr.weight_bits_per_pe_cycle(c));
    }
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
  for (const Mix& m : mixes) {
    for (const Feed& f : kFeeds) {
      ArrayConfig c = full;
      c.rotate = f.rotate;
      row(fmt::format("{} | {}", m.name, f.name), mix_streams(m, rows, nb, full.lines, 1, f.re), shape, c);
    }
  }
  std::vector<Streams> ridden;  // paper, 60 % zero, 90 % zero; ride
  for (int i = 0; i < 3; ++i) ridden.push_back(mix_streams(mixes[i], rows, nb, full.lines, 1, RowEnd::Ride));
  ArrayConfig rot = full;
  rot.rotate = true;
  ArrayConfig grp = rot;  // the row-group configuration the issue-12 lines report beside the default
  grp.row_accs = 8;
  grp.res_depth = 32;
  fmt::print("\nissue-12 figures (ride + rotate, the feed the array reaches its bound with):\n"
             "  bound = utilization if the cycles were the lower bound (busiest line's beats + P + 3)\n");
  for (const ArrayConfig& c : {rot, grp}) {
    fmt::print("  Rows {}, ResDepth {}{}:\n", c.row_accs, c.res_depth, c.row_accs == 1 ? " (RTL default)" : "");
    for (int i = 0; i < 3; ++i) fmt::print("    {}\n", verdict(mixes[i], ridden[i], shape, c));
  }
  depth_table(ridden, shape, full);
  depth_table_markers(mixes, rows, nb, shape, full);
  rows_table(mixes, ridden, shape, full);

  fmt::print("\nLayer shapes, paper mix, ride + rotate (OpenVLA-7B: hidden 4096, MLP 11008):\n");
  header();
  for (const auto& [kk, mm, nn] : {std::tuple{4096, 4096, 256}, std::tuple{4096, 11008, 256},
                                   std::tuple{11008, 4096, 256}, std::tuple{4096, 4096, 8},
                                   std::tuple{4096, 32, 256}}) {
    const LayerShape s{nn, kk / param::BLOCK, mm};
    row(fmt::format("K{} M{} N{}", kk, mm, nn), mix_streams(mixes[0], nn, s.k_blocks, full.lines, 2, RowEnd::Ride),
        s, rot);
  }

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
