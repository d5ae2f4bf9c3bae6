// Golden model of the PE array: see specvla/pe_array.hpp and docs/arch.md.
#include "specvla/pe_array.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace specvla::pe {
namespace {

constexpr int B = param::BLOCK;

// Operand of the multiplier: the 4-bit code, sign-extended for labels 0 and 2,
// zero-extended for label 1 (numerics §5).
int act_operand(uint8_t code, uint8_t label) {
  const int c = code & 0xF;
  if (label == LABEL_HI_LO) return c;
  return (c & 0x8) ? c - 16 : c;
}

// Row boundaries of one line's stream: index of each row_last beat. Checks the
// structure every consumer of the stream relies on.
std::vector<size_t> row_ends(const std::vector<Beat>& st, int line, const LayerShape& s) {
  std::vector<size_t> ends;
  for (size_t j = 0; j < st.size(); ++j) {
    const Beat& b = st[j];
    if (b.label > LABEL_MARKER)
      throw std::invalid_argument(fmt::format("pe: line {} beat {}: label {} > 3", line, j, b.label));
    if (b.label == LABEL_MARKER && !b.row_last)
      throw std::invalid_argument(fmt::format("pe: line {} beat {}: row marker without row_last", line, j));
    if (b.label != LABEL_MARKER && b.bidx >= static_cast<uint32_t>(s.k_blocks))
      throw std::invalid_argument(
          fmt::format("pe: line {} beat {}: bidx {} >= k_blocks {}", line, j, b.bidx, s.k_blocks));
    if (b.row_last) ends.push_back(j);
  }
  if (!st.empty() && !st.back().row_last)
    throw std::invalid_argument(fmt::format("pe: line {}: beats after the last row_last", line));
  return ends;
}

void check_streams(const Streams& st, const LayerShape& s, const ArrayConfig& c,
                   std::vector<std::vector<size_t>>* ends) {
  c.check();
  if (s.rows < 0 || s.k_blocks < 1 || s.cols < 1)
    throw std::invalid_argument(fmt::format("pe: bad layer shape {} x {} blocks x {} columns", s.rows,
                                            s.k_blocks, s.cols));
  if (static_cast<int>(st.size()) != c.lines)
    throw std::invalid_argument(fmt::format("pe: {} streams for {} lines", st.size(), c.lines));
  if (tiles(s, c) > (1 << c.tile_w))
    throw std::invalid_argument(fmt::format("pe: {} tiles exceed the {}-bit tile index", tiles(s, c), c.tile_w));
  const int act = active_lines(s, c);
  const int ng = groups(s, c);
  ends->assign(c.lines, {});
  for (int l = 0; l < c.lines; ++l) {
    (*ends)[l] = row_ends(st[l], l, s);
    if (l >= act && !st[l].empty())
      throw std::invalid_argument(fmt::format("pe: line {} has beats but only {} lines get blocks", l, act));
    if (l < act && static_cast<int>((*ends)[l].size()) != ng)
      throw std::invalid_argument(fmt::format("pe: line {} closes {} {}, layer has {}", l, (*ends)[l].size(),
                                              c.row_accs > 1 ? "groups" : "rows", ng));
    int g = 0;  // group of the beat
    for (size_t j = 0; j < st[l].size(); ++j) {
      const Beat& b = st[l][j];
      if (b.row >= c.row_accs || int64_t{g} * c.row_accs + b.row >= s.rows)
        throw std::invalid_argument(fmt::format("pe: line {} beat {}: row {} of group {} (of {} rows) is past the "
                                                "layer's {} rows",
                                                l, j, b.row, g, c.row_accs, s.rows));
      g += b.row_last;
    }
  }
}

}  // namespace

void ArrayConfig::check() const {
  if (g != B) throw std::invalid_argument(fmt::format("pe: g = {} must equal BLOCK = {}", g, B));
  if (lines < 1 || pe_per_line < 1 || res_depth < 1)
    throw std::invalid_argument(
        fmt::format("pe: bad configuration {} lines x {} PEs, depth {}", lines, pe_per_line, res_depth));
  if (acc_w < 31 || acc_w > 63) throw std::invalid_argument(fmt::format("pe: acc_w {} not in [31, 63]", acc_w));
  if (tile_w < 1 || tile_w > 30) throw std::invalid_argument(fmt::format("pe: tile_w {} not in [1, 30]", tile_w));
  if (row_accs < 1 || row_accs > 128 || (row_accs & (row_accs - 1)) != 0)
    throw std::invalid_argument(fmt::format("pe: row_accs {} is not a power of two in [1, 128]", row_accs));
  if (res_depth % row_accs != 0)
    throw std::invalid_argument(
        fmt::format("pe: res_depth {} is not a multiple of row_accs {} (the FIFO holds whole groups)", res_depth,
                    row_accs));
}

int groups(const LayerShape& s, const ArrayConfig& c) { return (s.rows + c.row_accs - 1) / c.row_accs; }

int64_t result_rows(const LayerShape& s, const ArrayConfig& c) {
  return int64_t{tiles(s, c)} * groups(s, c) * c.row_accs;
}

int tiles(const LayerShape& s, const ArrayConfig& c) { return (s.cols + c.pe_per_line - 1) / c.pe_per_line; }

int active_lines(const LayerShape& s, const ArrayConfig& c) { return std::min(c.lines, s.k_blocks); }

int lane_of(int line, int tile, const LayerShape& s, const ArrayConfig& c) {
  return c.rotate ? (line + tile) % active_lines(s, c) : line;
}

int64_t wrap(int64_t v, int bits) {
  const uint64_t mask = (uint64_t{1} << bits) - 1;
  uint64_t u = static_cast<uint64_t>(v) & mask;
  if (u >> (bits - 1)) u |= ~mask;
  return static_cast<int64_t>(u);
}

std::vector<Beat> ride_row_ends(const std::vector<Beat>& lane) {
  std::vector<Beat> out;
  out.reserve(lane.size());
  bool open = false;  // the last beat in `out` is payload of a row not yet closed
  for (const Beat& b : lane) {
    if (b.label == LABEL_MARKER) {
      if (!b.row_last) throw std::invalid_argument("pe: row marker without row_last");
      if (open) {
        out.back().row_last = true;
        open = false;
        continue;
      }
      out.push_back(b);
      continue;
    }
    out.push_back(b);
    open = !b.row_last;
  }
  return out;
}

Streams ride_row_ends(const Streams& streams) {
  Streams out;
  out.reserve(streams.size());
  for (const auto& lane : streams) out.push_back(ride_row_ends(lane));
  return out;
}

std::vector<Beat> group_rows(const std::vector<Beat>& lane, int r) {
  if (r < 1 || r > 256) throw std::invalid_argument(fmt::format("pe: group of {} rows", r));
  std::vector<Beat> out;
  out.reserve(lane.size());
  std::vector<Beat> pay;  // payload of the open group, row tags set
  Beat marker;            // the open group's last row marker (kept for an empty group)
  int row = 0;            // row within the open group
  auto close = [&]() {
    // Block-major, then by row; stable: a high block's low beat stays first.
    std::stable_sort(pay.begin(), pay.end(), [](const Beat& a, const Beat& b) {
      return a.bidx != b.bidx ? a.bidx < b.bidx : a.row < b.row;
    });
    if (pay.empty()) pay.push_back(marker);
    for (Beat& b : pay) b.row_last = false;
    pay.back().row_last = true;
    out.insert(out.end(), pay.begin(), pay.end());
    pay.clear();
    row = 0;
  };
  for (size_t j = 0; j < lane.size(); ++j) {
    const Beat& b = lane[j];
    if (b.label == LABEL_MARKER && !b.row_last)
      throw std::invalid_argument(fmt::format("pe: beat {}: row marker without row_last", j));
    if (b.label != LABEL_MARKER) {
      Beat t = b;
      t.row = static_cast<uint8_t>(row);
      pay.push_back(t);
    } else {
      marker = b;
      marker.row = 0;
    }
    if (b.row_last && ++row == r) close();
  }
  if (!lane.empty() && !lane.back().row_last) throw std::invalid_argument("pe: beats after the last row_last");
  if (row > 0) close();  // the last group, fewer than r rows
  return out;
}

Streams group_rows(const Streams& streams, int r) {
  Streams out;
  out.reserve(streams.size());
  for (const auto& lane : streams) out.push_back(group_rows(lane, r));
  return out;
}

int64_t beat_term(const Beat& b, const WeightMat& w, int m) {
  if (b.label == LABEL_MARKER) return 0;
  int64_t sum = 0;
  for (int e = 0; e < B; ++e) sum += int64_t{act_operand(b.code[e], b.label)} * w(b.bidx * B + e, m);
  return b.label == LABEL_HI_HI ? sum * (1 << param::LP_W) : sum;
}

OutMat layer_output(const Streams& streams, const WeightMat& w, const LayerShape& s, const ArrayConfig& c) {
  std::vector<std::vector<size_t>> ends;
  check_streams(streams, s, c, &ends);
  if (w.rows() != int64_t{s.k_blocks} * B || w.cols() != s.cols)
    throw std::invalid_argument(fmt::format("pe: W is {} x {}, layer needs {} x {}", w.rows(), w.cols(),
                                            int64_t{s.k_blocks} * B, s.cols));
  OutMat out = OutMat::Zero(s.rows, s.cols);
  const int act = active_lines(s, c);
  // Tiles do not change the arithmetic: column m is PE m % P of tile m / P.
  // One accumulator per column and row of the group (row_accs = 1: one row).
  const int R = c.row_accs;
  for (int l = 0; l < act; ++l) {
    int base = 0;  // first row of the open group
    std::vector<int64_t> acc(size_t(R) * s.cols, 0);
    for (const Beat& b : streams[l]) {
      int64_t* a = &acc[size_t(b.row) * s.cols];
      for (int m = 0; m < s.cols; ++m) a[m] = wrap(a[m] + wrap(beat_term(b, w, m), c.acc_w), c.acc_w);
      if (b.row_last) {
        for (int r = 0; r < R && base + r < s.rows; ++r)
          for (int m = 0; m < s.cols; ++m) out(base + r, m) = wrap(out(base + r, m) + acc[size_t(r) * s.cols + m], c.acc_w);
        std::fill(acc.begin(), acc.end(), 0);
        base += R;
      }
    }
  }
  return out;
}

double CycleReport::utilization(const ArrayConfig& c) const {
  return cycles ? static_cast<double>(useful_macs) / (static_cast<double>(c.multipliers()) * cycles) : 0.0;
}

double CycleReport::weight_bits_per_pe_cycle(const ArrayConfig& c) const {
  return cycles ? static_cast<double>(weight_reads) * c.g * param::W_W / (static_cast<double>(c.lines) * cycles)
                : 0.0;
}

namespace {

// Weight words one replay of a lane's stream reads in each PE: payload beats,
// less (row_accs > 1) those whose bidx equals the previous payload beat's (the
// line's head compares {tile, bidx}; the first beat of a tile always reads).
int64_t lane_reads(const std::vector<Beat>& lane, const ArrayConfig& c) {
  int64_t reads = 0;
  bool have = false;
  uint32_t prev = 0;
  for (const Beat& b : lane) {
    if (b.label == LABEL_MARKER) continue;
    reads += !(c.row_accs > 1 && have && b.bidx == prev);
    have = true;
    prev = b.bidx;
  }
  return reads;
}

}  // namespace

CycleReport cycles(const Streams& streams, const LayerShape& s, const ArrayConfig& c) {
  std::vector<std::vector<size_t>> ends;
  check_streams(streams, s, c, &ends);
  const int act = active_lines(s, c);
  const int nt = tiles(s, c);
  const int P = c.pe_per_line;
  CycleReport r;
  const int R = c.row_accs;
  const int ng = groups(s, c);
  r.latency = P + 3;
  r.rows_out = result_rows(s, c);
  for (int l = 0; l < act; ++l) {
    int64_t payload = 0;
    for (const Beat& b : streams[l]) payload += b.label != LABEL_MARKER;
    r.payload_beats += payload * nt;
    r.weight_reads += lane_reads(streams[l], c) * nt;
    r.useful_macs += payload * int64_t{c.g} * s.cols;  // every column of every tile once
    r.beats_total += static_cast<int64_t>(streams[l].size()) * nt;
    int64_t beats = 0;  // line l over all tiles
    for (int t = 0; t < nt; ++t) beats += static_cast<int64_t>(streams[lane_of(l, t, s, c)].size());
    r.beats_max = std::max(r.beats_max, beats);
  }
  if (r.rows_out == 0 || act == 0) return r;

  // Group-by-group recurrence over the groups of all tiles (tile-major); a
  // group is a row when row_accs = 1.
  std::vector<int64_t> pop(r.rows_out, 0);
  std::vector<int64_t> last_accept(act, -1);  // accept cycle of each line's previous beat
  const int64_t ngroups = int64_t{nt} * ng;
  for (int64_t grp = 0; grp < ngroups; ++grp) {
    const int n = static_cast<int>(grp % ng);
    const int t = static_cast<int>(grp / ng);
    const int64_t row0 = grp * R;  // first row result of the group
    int64_t ready = row0 > 0 ? pop[row0 - 1] + 1 : 0;
    // Admission: at most res_depth - R rows admitted and not popped.
    const int64_t need = R * (grp + 1) - c.res_depth - 1;
    for (int l = 0; l < act; ++l) {
      const std::vector<size_t>& e = ends[lane_of(l, t, s, c)];
      const size_t first = n == 0 ? 0 : e[n - 1] + 1;
      const size_t nbeats = e[n] - first + 1;
      // Beats before the group's last one enter back to back.
      int64_t a = last_accept[l] + static_cast<int64_t>(nbeats);
      if (need >= 0) a = std::max(a, pop[need] + 1);
      last_accept[l] = a;
      ready = std::max(ready, a + P + 2);
    }
    for (int k = 0; k < R; ++k) pop[row0 + k] = ready + k;
  }
  r.cycles = pop[r.rows_out - 1] + 2;
  return r;
}

}  // namespace specvla::pe
