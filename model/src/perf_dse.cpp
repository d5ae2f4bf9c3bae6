// The physical limits of a layer (layer_bounds) and the design-space sweep
// (dse_*): what it takes to reach a target latency, from the bounds or timed
// on the RTL's dataflow (layer_timing); docs/perf_model.md "Bounds" and
// "Design space".
#include "specvla/perf_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

namespace specvla::perf {
namespace {
constexpr int WORD_BYTES = param::MEM_W / 8;
}  // namespace

Bounds& Bounds::operator+=(const Bounds& o) {
  compute_s += o.compute_s;
  dram_s += o.dram_s;
  read_once_bytes += o.read_once_bytes;
  write_once_bytes += o.write_once_bytes;
  passes_4bit += o.passes_4bit;
  return *this;
}

namespace {
// The physical limits of n rows x k inputs (kp = k padded to whole blocks) ->
// m_cols computed columns with y_bytes of Y_{t-1} / Y_t (docs/perf_model.md,
// "Bounds"); bpc = read bandwidth in bytes per cycle.
Bounds bounds_of(double n, double k, double kp, double m, double m_cols, double y_bytes, const BlockMix& mix,
                 double mults, double freq, double bpc, int weight_bits, bool refresh) {
  if (weight_bits != 8 && weight_bits != 16) throw std::invalid_argument("bounds: weight_bits must be 8 or 16");
  Bounds b;
  b.passes_4bit = n * kp * m_cols * (mix.low + 2 * mix.high);
  b.compute_s = b.passes_4bit / (mults * freq);
  const double feat = n * k * 2.0 * (refresh ? 1 : 2);  // s16 X_t (and X_{t-1})
  b.read_once_bytes = k * m * weight_bits / 8.0 + feat + (refresh ? 0 : y_bytes);
  b.write_once_bytes = y_bytes;
  b.dram_s = b.read_once_bytes / (bpc * freq);
  return b;
}
}  // namespace

Bounds layer_bounds(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh, int weight_bits) {
  mix.check();
  const DramConfig d = hw.effective_dram();
  if (s.rows <= 0 || s.k <= 0 || s.m <= 0) throw std::invalid_argument("layer_bounds: empty shape");
  const top::TopConfig& c = hw.top;
  const double n = static_cast<double>(s.rows);
  const double kb = static_cast<double>((s.k + param::BLOCK - 1) / param::BLOCK);
  const double tiles = static_cast<double>((s.m + c.pe_per_line - 1) / c.pe_per_line);
  const double mults = static_cast<double>(c.lanes) * c.pe_per_line * param::PE_G;
  const double y_bytes = n * tiles * c.words_per_tile() * WORD_BYTES;  // 64-bit slots, whole words per tile
  return bounds_of(n, static_cast<double>(s.k), kb * param::BLOCK, static_cast<double>(s.m), tiles * c.pe_per_line,
                   y_bytes, mix, mults, hw.freq_hz, d.bytes_per_cycle, weight_bits, refresh);
}

const char* dse_timing_name(DseTiming t) { return t == DseTiming::kRtl ? "rtl" : "bound"; }

top::TopConfig dse_array(int64_t multipliers, const top::TopConfig& base) {
  if (multipliers < param::PE_G || multipliers % param::PE_G != 0)
    throw std::invalid_argument(fmt::format("dse: {} multipliers are not a whole number of {}-multiplier PEs", multipliers, param::PE_G));
  const int64_t pes = multipliers / param::PE_G;
  int64_t lanes = param::LANES;
  while (pes / lanes > 255 && lanes < pes) lanes *= 2;  // pe_per_line <= 255 (TopConfig::check)
  if (pes % lanes != 0 || pes / lanes > 255)
    throw std::invalid_argument(fmt::format("dse: {} PEs do not split into {} lanes of at most 255 PEs (lanes: {} doubled until "
                                            "PEs / lanes <= 255)", pes, lanes, param::LANES));
  top::TopConfig c = base;
  c.lanes = static_cast<int>(lanes);
  c.pe_per_line = static_cast<int>(pes / lanes);
  c.port_words = std::min(c.port_words, c.lanes);
  // A longer line needs more rows in flight (a row leaves a line of P PEs P + 3
  // cycles after its last beat; the PE result FIFOs hold ResDepth rows) and a
  // row has more Y words to prefetch (WPT = P / 8): both FIFOs grow with the
  // PEs per line from the base array's, never shrink (docs/perf_model.md,
  // "RTL-timed mode"). The Y_{t-1} FIFO keeps the base's rows: a row takes
  // y_chunks entries of y_chunk_words words (two 16-word entries for 24 words
  // at PortWords 16), so it is sized in rows, not scaled in words.
  if (c.pe_per_line > base.pe_per_line) {
    const auto scale = [&](int v) {
      return static_cast<int>((int64_t{v} * c.pe_per_line + base.pe_per_line - 1) / base.pe_per_line);
    };
    c.res_depth = scale(base.res_depth);
    c.yf_depth = std::max(base.yf_depth, dse_yf_depth(c, dse_yf_rows(base)));
  }
  c.check();
  return c;
}

int dse_yf_rows(const top::TopConfig& c) { return std::max(1, c.yf_entries() / c.y_chunks()); }
int dse_yf_depth(const top::TopConfig& c, int rows) { return rows * c.y_chunks() * c.y_chunk_words(); }
int64_t read_bus_bits(const top::TopConfig& c) { return int64_t{c.port_words} * param::MEM_W * c.channels; }

std::vector<top::TopConfig> dse_port_candidates(const DramConfig& d, int64_t multipliers, const top::TopConfig& base,
                                                bool sweep) {
  std::vector<top::TopConfig> v;
  top::TopConfig b = base;
  for (b.port_words = base.port_words;; b.port_words *= 2) {
    top::TopConfig c = dse_array(multipliers, b);
    c.channels = dse_channels(d, c);
    const int rows = dse_yf_rows(c);
    v.push_back(c);
    if (!sweep) break;
    c.yf_depth = dse_yf_depth(c, 2 * rows);
    v.push_back(c);
    if (c.port_words >= c.lanes) break;
  }
  return v;
}

int dse_channels(const DramConfig& d, const top::TopConfig& c) {
  const double per = static_cast<double>(WORD_BYTES) * c.port_words;
  const int need = std::max(1, static_cast<int>(std::ceil(d.bytes_per_cycle / per - 1e-9)));
  int ch = 1;
  while (ch < need) ch *= 2;
  return std::max(1, std::min({ch, d.channels, c.pe_per_line, DSE_MAX_CHANNELS}));
}

namespace {
// The bounds of a point (DsePoint's bound fields, seconds = bound_s).
DsePoint dse_bound_point(const std::vector<LayerShape>& layers, int64_t multipliers, double zero, int64_t tokens,
                         const std::string& dram, int weight_bits, double target_s, const DseAxes& axes) {
  if (layers.empty()) throw std::invalid_argument("dse: no layers");
  if (multipliers < 1 || tokens < 1 || axes.steps < 1 || !(axes.freq_hz > 0))
    throw std::invalid_argument("dse: multipliers, tokens, steps and the clock must be positive");
  if (!(zero >= 0 && zero <= 1)) throw std::invalid_argument(fmt::format("dse: zero-block share {} outside [0, 1]", zero));
  axes.base.check();
  const double nz = axes.base.low + axes.base.high;
  if (!(nz > 0)) throw std::invalid_argument("dse: the base mix has no non-zero blocks");
  DsePoint p;
  p.multipliers = multipliers;
  p.zero = zero;
  p.mix = BlockMix{zero, (1 - zero) * axes.base.low / nz, (1 - zero) * axes.base.high / nz};
  p.tokens = tokens;
  p.dram = dram;
  p.weight_bits = weight_bits;
  const DramConfig d = dram_preset(dram, axes.freq_hz);
  p.dram_gbps = d.bytes_per_cycle * axes.freq_hz / 1e9;
  p.ports = static_cast<int>(std::ceil(d.bytes_per_cycle / WORD_BYTES - 1e-9));
  const double n = static_cast<double>(tokens);
  for (const LayerShape& l : layers) {
    if (l.k <= 0 || l.m <= 0) throw std::invalid_argument("dse: empty layer shape");
    const double kp = static_cast<double>((l.k + param::BLOCK - 1) / param::BLOCK * param::BLOCK);
    const double m = static_cast<double>(l.m);
    const double y_bytes = n * m * param::Y_SLOT_W / 8.0;
    const Bounds b = bounds_of(n, static_cast<double>(l.k), kp, m, m, y_bytes, p.mix, static_cast<double>(multipliers),
                               axes.freq_hz, d.bytes_per_cycle, weight_bits, false);
    p.compute_s += b.compute_s * axes.steps;
    p.dram_s += b.dram_s * axes.steps;
    p.bound_s += b.bound_s() * axes.steps;
    p.once_bytes += b.once_bytes() * axes.steps;
  }
  p.seconds = p.bound_s;
  p.meets = p.seconds <= target_s;
  // The array and the configuration kRtl would time (informative in kBound;
  // 0 x 0 if the multipliers do not map: dse_time_rtl then says why).
  try {
    p.hw.top = dse_array(multipliers, axes.top);
    p.hw.top.channels = dse_channels(d, p.hw.top);
    p.lanes = p.hw.top.lanes;
    p.pe_per_line = p.hw.top.pe_per_line;
  } catch (const std::invalid_argument&) {
    p.hw.top = axes.top;
  }
  p.hw.freq_hz = axes.freq_hz;
  p.hw.dram = d;
  p.hw.port.count = p.hw.ports_needed();
  return p;
}

// Times p on p.hw with layer_timing: each distinct (k, m) once, the phases
// and traffic summed over layers and steps. What the RTL cannot run goes to
// p.skip.
void dse_time_one(DsePoint& p, const std::vector<LayerShape>& layers, const DseAxes& axes) {
  p.seconds = p.pre_s = p.wload_s = p.comp_s = p.dram_bytes = 0;
  p.max_k_parts = 0;
  try {
    p.hw.check();
    std::map<std::pair<int64_t, int64_t>, LayerTiming> seen;
    for (const LayerShape& l : layers) {
      auto it = seen.find({l.k, l.m});
      if (it == seen.end()) it = seen.emplace(std::make_pair(l.k, l.m), layer_timing({p.tokens, l.k, l.m}, p.mix, p.hw)).first;
      const LayerTiming& t = it->second;
      const double f = axes.steps / p.hw.freq_hz;
      p.seconds += static_cast<double>(t.cycles) * f;
      p.pre_s += static_cast<double>(t.pre_cycles) * f;
      p.wload_s += static_cast<double>(t.wload_cycles) * f;
      p.comp_s += static_cast<double>(t.comp_cycles) * f;
      p.dram_bytes += static_cast<double>(t.dram_read_bytes + t.dram_write_bytes) * axes.steps;
      p.max_k_parts = std::max(p.max_k_parts, t.k_parts);
    }
  } catch (const std::invalid_argument& e) {
    p.skip = e.what();
    p.seconds = p.pre_s = p.wload_s = p.comp_s = p.dram_bytes = 0;
  }
}

// Times p (a bound point) on every read port of dse_port_candidates and
// keeps the fastest; p.port_sweep lists them all.
void dse_time_rtl(DsePoint& p, const std::vector<LayerShape>& layers, double target_s, const DseAxes& axes) {
  p.timing = DseTiming::kRtl;
  p.seconds = 0;
  p.meets = false;
  if (p.weight_bits != param::W_W) {
    p.skip = fmt::format("the RTL's weights are W_W = {} bits (no {}-bit weight path)", param::W_W, p.weight_bits);
    return;
  }
  std::vector<top::TopConfig> cands;
  try {
    cands = dse_port_candidates(p.hw.dram, p.multipliers, axes.top, axes.sweep_port);
  } catch (const std::invalid_argument& e) {
    p.skip = e.what();
    return;
  }
  // Each candidate timed; the fastest kept (ties: the narrower bus, fewer
  // channels, the smaller FIFO). A point is skipped only if none runs.
  std::optional<DsePoint> best;
  for (const top::TopConfig& c : cands) {
    DsePoint q = p;
    q.port_sweep.clear();
    q.hw.top = c;
    q.hw.port.count = q.hw.ports_needed();
    dse_time_one(q, layers, axes);
    DsePort r{c.port_words, c.channels, c.yf_depth, read_bus_bits(c), int64_t{c.yf_depth} * param::MEM_W,
              q.seconds, q.pre_s, q.wload_s, q.comp_s, q.skip};
    p.port_sweep.push_back(r);
    if (q.skipped()) continue;
    const auto key = [](const DsePoint& x) {
      return std::make_tuple(x.seconds, read_bus_bits(x.hw.top), x.hw.top.channels, x.hw.top.yf_depth);
    };
    if (!best || key(q) < key(*best)) best = std::move(q);
  }
  if (!best) {
    p.skip = p.port_sweep.front().skip;
    return;
  }
  std::vector<DsePort> ports = std::move(p.port_sweep);
  p = std::move(*best);
  p.port_sweep = std::move(ports);
  p.meets = p.seconds <= target_s;
}

// A point as axes.timing times it. kRtl: a point whose bound misses the
// target is not timed (the RTL is never faster than the bound) unless
// `always`; it is returned with its bound as seconds and meets = false.
DsePoint dse_eval(const std::vector<LayerShape>& layers, int64_t multipliers, double zero, int64_t tokens,
                  const std::string& dram, int weight_bits, double target_s, const DseAxes& axes, bool always,
                  DseLog* log) {
  DsePoint p = dse_bound_point(layers, multipliers, zero, tokens, dram, weight_bits, target_s, axes);
  if (axes.timing == DseTiming::kBound) return p;
  if (!always && !p.meets) {
    p.timing = DseTiming::kRtl;
    if (log) ++log->ruled_out;
    return p;
  }
  dse_time_rtl(p, layers, target_s, axes);
  if (log) {
    if (p.skipped()) log->skipped.push_back(p);
    else ++log->timed;
  }
  return p;
}

void check_axes(const DseAxes& axes) {
  if (axes.multipliers.empty() || axes.zero.empty() || axes.tokens.empty() || axes.drams.empty() || axes.weight_bits.empty())
    throw std::invalid_argument("dse: every axis needs at least one value");
  if (axes.timing != DseTiming::kBound && axes.timing != DseTiming::kRtl) throw std::invalid_argument("dse: unknown timing mode");
  if (axes.timing == DseTiming::kRtl) axes.top.check();
}
}  // namespace

DsePoint dse_point(const std::vector<LayerShape>& layers, int64_t multipliers, double zero, int64_t tokens,
                   const std::string& dram, int weight_bits, double target_s, const DseAxes& axes) {
  if (axes.timing == DseTiming::kRtl) axes.top.check();
  return dse_eval(layers, multipliers, zero, tokens, dram, weight_bits, target_s, axes, true, nullptr);
}

std::vector<DsePoint> dse_table(const std::vector<LayerShape>& layers, double target_s, const DseAxes& axes, DseLog* log) {
  check_axes(axes);
  std::vector<int64_t> mults = axes.multipliers;
  std::sort(mults.begin(), mults.end());
  std::vector<DsePoint> rows;
  for (int64_t t : axes.tokens)
    for (double z : axes.zero)
      for (const std::string& d : axes.drams)
        for (int wb : axes.weight_bits) {
          DsePoint best;
          for (size_t i = 0; i < mults.size(); ++i) {
            best = dse_eval(layers, mults[i], z, t, d, wb, target_s, axes, i + 1 == mults.size(), log);
            if (best.meets) break;
          }
          rows.push_back(best);
        }
  return rows;
}

std::optional<DsePoint> dse_smallest(const std::vector<LayerShape>& layers, double target_s, const DseAxes& axes,
                                     DseLog* log) {
  check_axes(axes);
  std::optional<DsePoint> best;
  auto dram_rank = [&](const std::string& name) {
    return dram_preset(name, axes.freq_hz).bytes_per_cycle;
  };
  // Lexicographic: fewer multipliers, more tokens, lower zero share, wider
  // weights, slower DRAM (the least change from the paper's operating point).
  auto better = [&](const DsePoint& a, const DsePoint& b) {
    if (a.multipliers != b.multipliers) return a.multipliers < b.multipliers;
    if (a.tokens != b.tokens) return a.tokens > b.tokens;
    if (a.zero != b.zero) return a.zero < b.zero;
    if (a.weight_bits != b.weight_bits) return a.weight_bits > b.weight_bits;
    return dram_rank(a.dram) < dram_rank(b.dram);
  };
  if (axes.timing == DseTiming::kBound) {
    for (const DsePoint& p : dse_table(layers, target_s, axes))
      if (p.meets && (!best || better(p, *best))) best = p;
    return best;
  }
  // kRtl: every combination at each multiplier count, in increasing order;
  // the first count at which any meets gives the answer.
  std::vector<int64_t> mults = axes.multipliers;
  std::sort(mults.begin(), mults.end());
  for (int64_t m : mults) {
    for (int64_t t : axes.tokens)
      for (double z : axes.zero)
        for (const std::string& d : axes.drams)
          for (int wb : axes.weight_bits) {
            const DsePoint p = dse_eval(layers, m, z, t, d, wb, target_s, axes, false, log);
            if (p.meets && (!best || better(p, *best))) best = p;
          }
    if (best) break;
  }
  return best;
}

}  // namespace specvla::perf
