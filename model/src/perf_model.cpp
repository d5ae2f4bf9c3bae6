#include "specvla/perf_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace specvla::perf {
namespace {
constexpr int WORD_BYTES = param::MEM_W / 8;

// The per-(group, tile) part of the model, from per-row per-lane beats.
// beats[r][l], last_high[r]. Returns the COMP cycles and fills `pop` timing.
int64_t comp_cycles(const std::vector<std::vector<double>>& beats, const top::TopConfig& c,
                    const DramConfig& d, bool refresh) {
  const int rows = static_cast<int>(beats.size());
  const int lanes = c.lanes, wpt = c.words_per_tile();
  const int64_t P = c.pe_per_line;
  // Lane l's last accepted beat so far; the first beat is accepted in cycle 1.
  std::vector<double> t(lanes, 0.0);
  std::vector<double> pop(rows, 0.0), wlast(rows, 0.0);
  // Y_{t-1} words: word i may be requested once the prefetch FIFO has a free
  // slot (a slot is held from the request until the word is written: the
  // RTL issues while outstanding + FIFO count < yf_depth), at most one per
  // bandwidth interval; it is usable the cycle after its response.
  const int yslots = std::min(c.yf_depth, c.max_out);
  const double bw_iv = std::max(1.0, static_cast<double>(WORD_BYTES) / d.bytes_per_cycle);
  std::vector<double> yreq, wtime;
  auto y_avail = [&](int64_t i) -> double {
    if (refresh) return 0;
    double q = i == 0 ? 1.0 : yreq[static_cast<size_t>(i - 1)] + bw_iv;
    if (i >= yslots) q = std::max(q, wtime[static_cast<size_t>(i - yslots)] + 1);
    yreq.push_back(q);
    return q + d.latency + 1;
  };
  double w_prev = 0;
  for (int r = 0; r < rows; ++r) {
    double arrive = 0;
    for (int l = 0; l < lanes; ++l) {
      if (beats[r][l] <= 0) continue;
      t[l] += beats[r][l];
      if (r >= c.res_depth) t[l] = std::max(t[l], pop[r - c.res_depth] + 1);
      arrive = std::max(arrive, t[l]);
    }
    // Row leaves the last PE P cycles after its last beat entered, is
    // reduced across lines one cycle later (pe_array.v), and the output
    // register must be free (previous row's last word written).
    double p = arrive + static_cast<double>(P) + 2;
    if (r > 0) p = std::max(p, std::max(pop[r - 1] + 1, wlast[r - 1]));
    pop[r] = p;
    double w = 0;
    for (int j = 0; j < wpt; ++j) {
      w = std::max({p + 1 + j, w_prev + 1, y_avail(int64_t{r} * wpt + j)});
      w_prev = w;
      wtime.push_back(w);
    }
    wlast[r] = w;
  }
  return static_cast<int64_t>(std::ceil(wlast.back())) + 1;
}

int64_t pre_cycles(int64_t words, double p_last_high, const DramConfig& d, int max_out) {
  // Last response at R; the pair enters the preprocessing at R + 1, its last
  // beat leaves 4 (5 for a high block) cycles later, the row count is
  // updated on that edge and PRE ends one cycle after.
  return stream_end(words, d, max_out) + 7 + static_cast<int64_t>(std::lround(p_last_high));
}

int64_t wload_cycles(int64_t words, const DramConfig& d, int max_out) {
  return stream_end(words, d, max_out) + 2;
}

struct Plan {
  int64_t groups, tiles, grp_rows, kb;
  bool tile_outer;
  top::LayerRegs regs;
};

Plan plan_of(const top::LayerRegs& r) {
  Plan p;
  p.regs = r;
  p.kb = r.k_blocks;
  p.tiles = r.tiles;
  p.grp_rows = r.grp_rows;
  p.groups = (r.rows + r.grp_rows - 1) / r.grp_rows;
  p.tile_outer = r.tile_outer;
  return p;
}

// Sums the phases in the RTL's loop order. comp(g) gives COMP cycles of
// group g (identical for every tile of the group: the same beats replay).
template <class Comp, class Pre>
void sum_phases(const Plan& p, const top::TopConfig& c, const DramConfig& d, LayerTiming& lt,
                Comp comp, Pre pre) {
  const int64_t wl = wload_cycles(p.kb * c.pe_per_line, d, c.max_out);
  for (int64_t g = 0; g < p.groups; ++g) {
    const int64_t cg = comp(g);
    lt.comp_cycles += cg * p.tiles;
    if (p.tile_outer) {
      lt.pre_cycles += pre(g) * (p.groups == 1 ? 1 : p.tiles);
    } else {
      lt.pre_cycles += pre(g);
      lt.wload_cycles += (p.tiles == 1 && g > 0) ? 0 : wl * p.tiles;
    }
  }
  if (p.tile_outer) lt.wload_cycles = wl * p.tiles;
  lt.cycles = lt.pre_cycles + lt.wload_cycles + lt.comp_cycles;
}

void finish(LayerTiming& lt, const top::LayerRegs& r, const top::TopConfig& c, int64_t real_cols,
            double nonzero_blocks, double payload_beats, double freq) {
  const top::Traffic tr = top::traffic(r, c);
  lt.dram_read_bytes = tr.read_words() * WORD_BYTES;
  lt.dram_write_bytes = tr.y_words * WORD_BYTES;
  lt.tiles = r.tiles;
  lt.grp_rows = r.grp_rows;
  lt.groups = (r.rows + r.grp_rows - 1) / r.grp_rows;
  lt.tile_outer = r.tile_outer;
  lt.pe_beats *= r.tiles;
  lt.useful_macs = payload_beats * param::BLOCK * static_cast<double>(real_cols);
  const double mults = static_cast<double>(c.lanes) * c.pe_per_line * param::PE_G;
  lt.pe_util = lt.cycles > 0 ? lt.useful_macs / (mults * static_cast<double>(lt.cycles)) : 0;
  lt.flops_svla = 2.0 * param::BLOCK * static_cast<double>(real_cols) * nonzero_blocks;
  lt.seconds = static_cast<double>(lt.cycles) / freq;
}

}  // namespace

void DramConfig::check() const {
  if (!(bytes_per_cycle > 0) || latency < 1 || burst_bytes < 1)
    throw std::invalid_argument(fmt::format("dram '{}': bandwidth, latency and burst must be positive", name));
}

void BlockMix::check() const {
  for (double f : {zero, low, high})
    if (!(f >= 0 && f <= 1)) throw std::invalid_argument("block mix: fractions must lie in [0, 1]");
  if (std::abs(zero + low + high - 1.0) > 1e-6)
    throw std::invalid_argument(fmt::format("block mix: zero + low + high = {} != 1", zero + low + high));
}

std::vector<std::string> dram_presets() { return {"ideal", "ddr4-3200", "lpddr4-4266", "lpddr5-6400"}; }

DramConfig dram_preset(const std::string& name, double f) {
  DramConfig d;
  d.name = name;
  auto ns = [&](double v) { return static_cast<int>(std::lround(v * 1e-9 * f)); };
  if (name == "ideal") return d;
  if (name == "ddr4-3200") {
    // One 64-bit DDR4-3200 channel: 3200 MT/s x 8 B = 25.6 GB/s peak (JEDEC
    // JESD79-4). Sustained efficiency 70 % and 60 ns request-to-data latency
    // are ASSUMPTIONS (typical controller figures, not measured here).
    d.bytes_per_cycle = 25.6e9 * 0.70 / f;
    d.latency = ns(60);
    d.source = "JESD79-4 peak 25.6 GB/s x 0.70 efficiency (assumed), 60 ns latency (assumed)";
  } else if (name == "lpddr4-4266") {
    // 64-bit LPDDR4X-4266 (4 x16 channels, as on Jetson AGX Xavier/Orin-class
    // SoCs): 4266 MT/s x 8 B = 34.1 GB/s peak (JEDEC JESD209-4). 70 % and
    // 80 ns are ASSUMPTIONS.
    d.bytes_per_cycle = 34.1e9 * 0.70 / f;
    d.latency = ns(80);
    d.source = "JESD209-4 peak 34.1 GB/s (x64) x 0.70 (assumed), 80 ns latency (assumed)";
  } else if (name == "lpddr5-6400") {
    // 128-bit LPDDR5-6400: 6400 MT/s x 16 B = 102.4 GB/s peak (JEDEC
    // JESD209-5; Jetson AGX Orin quotes 204.8 GB/s for 256 bits). 70 % and
    // 90 ns are ASSUMPTIONS.
    d.bytes_per_cycle = 102.4e9 * 0.70 / f;
    d.latency = ns(90);
    d.source = "JESD209-5 peak 102.4 GB/s (x128) x 0.70 (assumed), 90 ns latency (assumed)";
  } else {
    throw std::invalid_argument(fmt::format("unknown DRAM preset '{}' (known: ideal, ddr4-3200, lpddr4-4266, lpddr5-6400)", name));
  }
  return d;
}

int64_t stream_end(int64_t n, const DramConfig& d, int max_out) {
  if (n <= 0) return 0;
  const double bw_iv = std::max(1.0, static_cast<double>(WORD_BYTES) / d.bytes_per_cycle);
  const double os_iv = static_cast<double>(d.latency + 1) / max_out;
  if (os_iv > bw_iv) {
    // Outstanding-limited: bursts of max_out requests, one per latency + 1.
    const int64_t last_req = 1 + ((n - 1) / max_out) * (d.latency + 1) + (n - 1) % max_out;
    return last_req + d.latency;
  }
  return 1 + static_cast<int64_t>(std::ceil(static_cast<double>(n - 1) * bw_iv)) + d.latency;
}

namespace {
LayerTiming layer_timing_one(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh) {
  hw.dram.check();
  hw.top.check();
  if (s.rows <= 0 || s.k <= 0 || s.m <= 0) throw std::invalid_argument("layer_timing: empty shape");
  const top::TopConfig& c = hw.top;
  if (s.rows >= (1 << param::BIDX_W)) throw std::invalid_argument("layer_timing: too many rows for ROWS");
  const int kb = static_cast<int>((s.k + param::BLOCK - 1) / param::BLOCK);
  if (kb > c.max_k_blocks())
    throw std::invalid_argument(fmt::format("layer_timing: K = {} ({} blocks) exceeds the weight buffer ({} blocks)", s.k, kb, c.max_k_blocks()));
  const top::LayerRegs r = top::make_regs(static_cast<int>(s.rows), kb, static_cast<int>(s.m), PreprocConfig{}, 0, refresh, c);
  if (!top::regs_valid(r, c)) throw std::invalid_argument("layer_timing: the block buffer cannot hold one row");
  const Plan p = plan_of(r);
  // Expected beats per (row, lane): lane l holds ceil or floor of kb / lanes blocks.
  const double per_block = mix.low + 2 * mix.high;
  std::vector<double> lane_beats(c.lanes, 0.0);
  for (int l = 0; l < c.lanes; ++l) {
    const int nb = kb / c.lanes + (l < kb % c.lanes ? 1 : 0);
    lane_beats[l] = nb > 0 ? nb * per_block + mix.zero : 0;  // + marker when the last block is zero
  }
  const int wpb = refresh ? 1 : 2;
  auto comp = [&](int64_t g) {
    const int64_t gn = std::min<int64_t>(p.grp_rows, s.rows - g * p.grp_rows);
    std::vector<std::vector<double>> b(static_cast<size_t>(gn), lane_beats);
    return comp_cycles(b, c, hw.dram, refresh);
  };
  auto pre = [&](int64_t g) {
    const int64_t gn = std::min<int64_t>(p.grp_rows, s.rows - g * p.grp_rows);
    return pre_cycles(gn * kb * wpb, mix.high, hw.dram, c.max_out);
  };
  // Groups of equal size have equal timing: evaluate a full one and the last one only.
  const int64_t full = s.rows / p.grp_rows, rest = s.rows % p.grp_rows;
  LayerTiming total;
  if (p.tile_outer) {
    // Tile outer: per tile WLOAD + for each group PRE (unless one group) + COMP.
    const int64_t wl = wload_cycles(int64_t{kb} * c.pe_per_line, hw.dram, c.max_out);
    total.wload_cycles = wl * p.tiles;
    const int64_t pre_reps = p.groups == 1 ? 1 : p.tiles;
    total.pre_cycles = (full * pre(0) + (rest ? pre(full) : 0)) * pre_reps;
    total.comp_cycles = (full * comp(0) + (rest ? comp(full) : 0)) * p.tiles;
  } else {
    const int64_t wl = wload_cycles(int64_t{kb} * c.pe_per_line, hw.dram, c.max_out);
    total.pre_cycles = full * pre(0) + (rest ? pre(full) : 0);
    total.comp_cycles = (full * comp(0) + (rest ? comp(full) : 0)) * p.tiles;
    total.wload_cycles = (p.tiles == 1) ? wl : wl * p.tiles * p.groups;
  }
  total.cycles = total.pre_cycles + total.wload_cycles + total.comp_cycles;
  double lanes_sum = 0;
  for (double v : lane_beats) lanes_sum += v;
  total.pe_beats = lanes_sum * static_cast<double>(s.rows);
  const double blocks = static_cast<double>(s.rows) * kb;
  finish(total, r, c, s.m, blocks * (mix.low + mix.high), blocks * per_block, hw.freq_hz);
  total.flops_full = 2.0 * static_cast<double>(s.rows) * static_cast<double>(s.k) * static_cast<double>(s.m);
  return total;
}
}  // namespace

LayerTiming layer_timing(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh) {
  mix.check();
  hw.top.check();
  if (s.rows <= 0 || s.k <= 0 || s.m <= 0) throw std::invalid_argument("layer_timing: empty shape");
  const int64_t kb = (s.k + param::BLOCK - 1) / param::BLOCK;
  if (top::max_group_rows(static_cast<int>(std::min<int64_t>(kb, 1 << 20)), hw.top) > 0 || kb > hw.top.max_k_blocks())
    return layer_timing_one(s, mix, hw, refresh);
  // K split (host): the block buffer cannot hold one worst-case row, so the
  // host runs the layer as `parts` passes over K slices; each pass adds its
  // dY to Y (pass 0 may be a refresh; later passes read the partial Y back,
  // with X_{t-1} pointed at a zero buffer in a refresh frame).
  const int64_t kb_max = static_cast<int64_t>(hw.top.lanes) * (hw.top.bb_depth / 2);
  if (kb_max < 1) throw std::invalid_argument("layer_timing: the block buffer cannot hold one block per lane");
  const int64_t parts = (kb + kb_max - 1) / kb_max;
  LayerTiming t;
  int64_t k_left = s.k;
  for (int64_t i = 0; i < parts; ++i) {
    const int64_t kbi = kb / parts + (i < kb % parts ? 1 : 0);
    const int64_t ki = std::min(k_left, kbi * param::BLOCK);
    k_left -= ki;
    const LayerTiming p = layer_timing_one({s.rows, ki, s.m}, mix, hw, refresh && i == 0);
    t.cycles += p.cycles;
    t.pre_cycles += p.pre_cycles;
    t.wload_cycles += p.wload_cycles;
    t.comp_cycles += p.comp_cycles;
    t.dram_read_bytes += p.dram_read_bytes;
    t.dram_write_bytes += p.dram_write_bytes;
    t.pe_beats += p.pe_beats;
    t.useful_macs += p.useful_macs;
    t.flops_full += p.flops_full;
    t.flops_svla += p.flops_svla;
    t.groups += p.groups;
    t.tiles = p.tiles;
    t.grp_rows = p.grp_rows;
    t.tile_outer = p.tile_outer;
  }
  t.k_parts = parts;
  const double mults = static_cast<double>(hw.top.lanes) * hw.top.pe_per_line * param::PE_G;
  t.pe_util = t.useful_macs / (mults * static_cast<double>(t.cycles));
  t.seconds = static_cast<double>(t.cycles) / hw.freq_hz;
  return t;
}

BeatCounts beat_counts(const pe::Streams& streams, const QuantizedResidual& qr, int lanes) {
  BeatCounts bc;
  bc.rows = qr.rows;
  bc.lanes = lanes;
  bc.beats.assign(static_cast<size_t>(qr.rows) * lanes, 0);
  bc.last_high.assign(static_cast<size_t>(qr.rows), 0);
  for (int l = 0; l < lanes && l < static_cast<int>(streams.size()); ++l) {
    int row = 0;
    for (const Beat& b : streams[l]) {
      if (row >= qr.rows) throw std::invalid_argument("beat_counts: beats after the last row");
      ++bc.beats[static_cast<size_t>(row) * lanes + l];
      if (b.label != LABEL_MARKER) ++bc.payload;
      if (b.row_last) ++row;
    }
  }
  const int kb = qr.blocks_per_row();
  for (int n = 0; n < qr.rows; ++n) {
    for (int b = 0; b < kb; ++b) {
      const auto cls = static_cast<BlockClass>(qr.cls(n, b));
      if (cls == BlockClass::Zero) ++bc.zero;
      else if (cls == BlockClass::Low) ++bc.low;
      else ++bc.high;
    }
    bc.last_high[static_cast<size_t>(n)] = static_cast<BlockClass>(qr.cls(n, kb - 1)) == BlockClass::High;
  }
  return bc;
}

LayerTiming layer_timing(const top::LayerRegs& r, int64_t real_cols, const BeatCounts& bc, const HwConfig& hw) {
  hw.dram.check();
  const top::TopConfig& c = hw.top;
  c.check();
  if (!top::regs_valid(r, c)) throw std::invalid_argument("layer_timing: registers rejected by the RTL");
  if (bc.rows != r.rows || bc.lanes != c.lanes) throw std::invalid_argument("layer_timing: beat counts do not match the layer");
  const Plan p = plan_of(r);
  const int wpb = r.refresh ? 1 : 2;
  LayerTiming lt;
  auto rows_of = [&](int64_t g) {
    const int64_t g0 = g * p.grp_rows;
    return std::make_pair(g0, std::min<int64_t>(p.grp_rows, r.rows - g0));
  };
  auto comp = [&](int64_t g) {
    const auto [g0, gn] = rows_of(g);
    std::vector<std::vector<double>> b(static_cast<size_t>(gn), std::vector<double>(c.lanes));
    for (int64_t n = 0; n < gn; ++n)
      for (int l = 0; l < c.lanes; ++l) b[n][l] = static_cast<double>(bc.at(static_cast<int>(g0 + n), l));
    return comp_cycles(b, c, hw.dram, r.refresh);
  };
  auto pre = [&](int64_t g) {
    const auto [g0, gn] = rows_of(g);
    return pre_cycles(gn * p.kb * wpb, bc.last_high[static_cast<size_t>(g0 + gn - 1)], hw.dram, c.max_out);
  };
  sum_phases(p, c, hw.dram, lt, comp, pre);
  for (int64_t v : bc.beats) lt.pe_beats += static_cast<double>(v);
  finish(lt, r, c, real_cols, static_cast<double>(bc.low + bc.high), static_cast<double>(bc.payload), hw.freq_hz);
  lt.flops_full = 2.0 * r.rows * static_cast<double>(real_cols) * p.kb * param::BLOCK;
  return lt;
}

}  // namespace specvla::perf
