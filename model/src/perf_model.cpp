#include "specvla/perf_model.hpp"

#include "specvla/top_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

namespace specvla::perf {
namespace {
constexpr int WORD_BYTES = param::MEM_W / 8;

// Wait states of one Monte-Carlo draw: the number of cycles a ready item
// waits on a channel that is not ready with probability p in every cycle
// (geometric). A deterministic DRAM draws nothing.
class Waits {
 public:
  Waits(const DramConfig& d, uint64_t seed) : d_(d), rng_(seed) {}
  double req() { return draw(d_.req_stall); }
  double rsp() { return draw(d_.rsp_gap); }
  double wr() { return draw(d_.wr_stall); }

 private:
  double draw(double p) {
    if (p <= 0) return 0;
    return static_cast<double>(std::geometric_distribution<int64_t>(1.0 - p)(rng_));
  }
  const DramConfig& d_;
  std::mt19937_64 rng_;
};

// The bandwidth gate with the channel's wait states: the cycle in which a
// request that is ready from cycle `ready` is accepted.
double accept(BandwidthGate& g, double ready, Waits& w, int words = 1) {
  double c = std::max(ready, static_cast<double>(g.earliest()));
  c += w.req();
  g.take(static_cast<int64_t>(std::ceil(c)), words);
  return c;
}

// The requests of a stream that reads `units` rows (features) or columns
// (weights) of kb blocks in runs of at most w consecutive blocks (the RTL's
// PortWords, docs/arch.md "Memory port"), `per` requests per run (X_t and
// X_{t-1}: 2). Request i reads len(i) words.
struct Runs {
  int kb = 1, w = 1, per = 1;
  int64_t units = 0;
  int64_t runs() const { return (kb + w - 1) / w; }
  int64_t count() const { return units * runs() * per; }
  int len(int64_t i) const { return static_cast<int>(std::min<int64_t>(w, kb - (i / per) % runs() * w)); }
};

// One phase's view of the memory port's bandwidth gate. The testbench's gate
// runs on across phases; a phase sees the previous one's state through
// `gate_in` = the gate's `next` relative to this phase's cycle 0 (<= 0: it
// cannot delay any request of this phase, which then behaves as with a fresh
// gate) and hands its own on in `gate_out`, relative to the next phase's cycle 0.
// With memory channels (TopConfig::channels) every channel has its own gate
// (the DRAM's bytes_per_cycle spread evenly over them, as tb/top_mem.hpp):
// the state is one value per channel.
using GateState = std::vector<double>;
struct PhaseIo {
  double cycles = 0;
  GateState gate_out;
  double tail = 0;  // of the cycles, a COMP's wait for its prefetch after its outputs (counted as WLOAD)
};
std::vector<BandwidthGate> phase_gates(const DramConfig& d, int channels, const GateState& gate_in) {
  std::vector<BandwidthGate> g;
  for (int i = 0; i < channels; ++i) {
    g.emplace_back(d.bytes_per_cycle / channels, WORD_BYTES);
    if (i < static_cast<int>(gate_in.size()) && gate_in[static_cast<size_t>(i)] > 0) g.back().resume(gate_in[static_cast<size_t>(i)]);
  }
  return g;
}
PhaseIo phase_end(const std::vector<BandwidthGate>& g, double cycles, const GateState& gate_in) {
  PhaseIo io{cycles, {}, 0};
  for (size_t i = 0; i < g.size(); ++i) {
    const double in = i < gate_in.size() ? gate_in[i] : -1;
    io.gate_out.push_back((g[i].started() ? g[i].next() : in) - cycles);
  }
  return io;
}
bool carries(const GateState& s) {
  return std::any_of(s.begin(), s.end(), [](double v) { return v > 0; });
}

// A read stream of n words requested from cycle 1, one request per cycle,
// request i on channel i mod gates.size() (the ordered stream of
// rtl/top_rd_arb.v; one gate: one channel), at most max_out in flight per
// channel (a slot frees with its response: request i waits for the response
// of request i - channels x max_out). Responses are taken in request order.
// `hold(i, due)` returns the cycle from which word i's response can be taken
// (the consumer's ready), `took(i, t)` is told the cycle it was. Returns the
// cycle of the last response. `admit(i, ready)` may delay word i's request
// (the condensed row admission).
template <class Hold, class Took, class Admit>
double stream_draw(const Runs& rq, const DramConfig& d, int max_out, std::vector<BandwidthGate>& gates, Waits& w,
                   Hold hold, Took took, Admit admit) {
  const int64_t n = rq.count();
  if (n <= 0) return 0;
  const int64_t ch = static_cast<int64_t>(gates.size()), win = ch * max_out;
  std::vector<double> rsp(static_cast<size_t>(std::min<int64_t>(win, n)), 0.0);  // ring: response of i - win
  double req_prev = 0, rsp_prev = 0;
  for (int64_t i = 0; i < n; ++i) {
    double ready = i == 0 ? 1.0 : req_prev + 1;
    const size_t slot = static_cast<size_t>(i % win);
    if (i >= win) ready = std::max(ready, rsp[slot] + 1);
    req_prev = accept(gates[static_cast<size_t>(i % ch)], admit(i, ready), w, rq.len(i));
    rsp_prev = hold(i, std::max(req_prev + d.latency, rsp_prev + 1)) + w.rsp();
    took(i, rsp_prev);
    rsp[slot] = rsp_prev;
  }
  return rsp_prev;
}
double stream_end_draw(const Runs& rq, const DramConfig& d, int max_out, std::vector<BandwidthGate>& gates, Waits& w) {
  return stream_draw(rq, d, max_out, gates, w, [](int64_t, double t) { return t; }, [](int64_t, double) {},
                     [](int64_t, double t) { return t; });
}
// Channel ch's share of a tile's weight requests: columns ch, ch + channels, ...
Runs weight_runs(int kb, const top::TopConfig& c, int ch) {
  return Runs{kb, c.port_words, 1, (c.pe_per_line - ch + c.channels - 1) / c.channels};
}

// The per-(group, tile) part of the model, from per-row per-lane beats
// beats[r][l]. Returns the COMP cycles. pf_kb > 0: the COMP prefetches the
// next tile's weights (CTRL.OVERLAP, KBLK = pf_kb), each channel its columns
// (weight_runs). On each channel the RTL presents a weight request only in a
// cycle in which Y_{t-1} does not request there, and holds a presented one
// until it is taken: on a channel the two streams merge in the order of the
// cycle from which each request is ready (ties to Y_{t-1}; a weight request is
// ready no earlier than the cycle after the last Y_{t-1} request on its
// channel was taken), every request subject to its channel's bandwidth gate
// and outstanding limit (request k of the channel waits for the response of
// its request k - max_out). Y_{t-1} request i goes to channel i mod channels;
// each channel answers in order and the Y_{t-1} responses are taken in
// stream order (one per cycle), a weight response as soon as it is at its
// channel's head. The phase ends when the last output word is written and the
// cycle after the last weight word is in, whichever is later; the cycles
// after the outputs are the `tail`.
PhaseIo comp_cycles(const std::vector<std::vector<double>>& beats, const top::TopConfig& c, const DramConfig& d,
                    bool refresh, Waits& wt, const GateState& gate_in, int pf_kb = 0) {
  const int rows = static_cast<int>(beats.size());
  const int lanes = c.lanes, chunks = c.y_chunks(), nch = c.channels;
  const double P = c.pe_per_line;
  // Lane l's last accepted beat so far; the first beat is accepted in cycle 1.
  std::vector<double> t(lanes, 0.0);
  std::vector<double> pop(rows, 0.0), wlast(rows, 0.0);
  // Y_{t-1} chunks (c.y_chunk_words() words of a row per request): chunk i
  // may be requested once the prefetch FIFO has a free entry (an entry is
  // held from the request until its chunk is written: the RTL issues while
  // outstanding + FIFO count < yf_entries), subject to the bandwidth gate
  // (len words); it is usable the cycle after its response.
  const int yslots = c.yf_entries();
  std::vector<BandwidthGate> gates = phase_gates(d, nch, gate_in);
  std::vector<double> wtime;
  struct Chan {
    std::vector<double> ring;  // response of the channel's request k - max_out
    int64_t k = 0;             // requests issued on the channel
    double rsp_prev = 0;       // its last response
    Runs pf;                   // its weight prefetch
    int64_t wi = 0;
    double w_ready = 1, w_rsp_last = 0;
  };
  std::vector<Chan> ch(static_cast<size_t>(nch));
  for (int q = 0; q < nch; ++q) {
    ch[static_cast<size_t>(q)].ring.assign(static_cast<size_t>(c.max_out), 0.0);
    if (pf_kb > 0) ch[static_cast<size_t>(q)].pf = weight_runs(pf_kb, c, q);
  }
  double y_rsp_prev = 0;  // the last Y_{t-1} response (taken in stream order)
  auto slot_free = [&](Chan& h, double ready) {
    return h.k >= c.max_out ? std::max(ready, h.ring[static_cast<size_t>(h.k % c.max_out)] + 1) : ready;
  };
  auto issue = [&](int q, double ready, int words, double after) {
    Chan& h = ch[static_cast<size_t>(q)];
    const double acc = accept(gates[static_cast<size_t>(q)], ready, wt, words);
    h.rsp_prev = std::max({acc + d.latency, h.rsp_prev + 1, after}) + wt.rsp();
    h.ring[static_cast<size_t>(h.k % c.max_out)] = h.rsp_prev;
    ++h.k;
    return acc;
  };
  // channel q's prefetch: weight requests issued before a Y_{t-1} request ready from `limit`
  auto pump = [&](int q, double limit) {
    Chan& h = ch[static_cast<size_t>(q)];
    while (h.wi < h.pf.count()) {
      const double r = slot_free(h, h.w_ready);
      if (!(r < slot_free(h, limit))) break;
      h.w_ready = issue(q, r, h.pf.len(h.wi), 0) + 1;
      h.w_rsp_last = h.rsp_prev;
      ++h.wi;
    }
  };
  double yreq_prev = 0;
  int64_t yi = 0;
  auto y_avail = [&](int len) -> double {
    if (refresh) return 0;
    double ready = yi == 0 ? 1.0 : yreq_prev + 1;
    if (yi >= yslots) ready = std::max(ready, wtime[static_cast<size_t>(yi - yslots)] + 1);
    const int q = static_cast<int>(yi % nch);
    Chan& h = ch[static_cast<size_t>(q)];
    ++yi;
    pump(q, ready);
    yreq_prev = issue(q, slot_free(h, ready), len, y_rsp_prev + 1);
    y_rsp_prev = h.rsp_prev;
    h.w_ready = std::max(h.w_ready, yreq_prev + 1);  // no weight request is presented while Y_{t-1} waits
    return h.rsp_prev + 1;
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
    double p = arrive + P + 2;
    if (r > 0) p = std::max(p, std::max(pop[r - 1] + 1, wlast[r - 1]));
    pop[r] = p;
    double w = 0;
    for (int j = 0; j < chunks; ++j) {
      w = std::max({p + 1 + j, w_prev + 1, y_avail(c.y_chunk_len(j))}) + wt.wr();
      w_prev = w;
      wtime.push_back(w);
    }
    wlast[r] = w;
  }
  double w_rsp_last = 0;
  for (int q = 0; q < nch; ++q) {
    pump(q, std::numeric_limits<double>::infinity());
    w_rsp_last = std::max(w_rsp_last, ch[static_cast<size_t>(q)].w_rsp_last);
  }
  const double outs = std::ceil(wlast.back()) + 1;
  const double end = pf_kb > 0 ? std::max(outs, std::ceil(w_rsp_last) + 2) : outs;
  PhaseIo io = phase_end(gates, end, gate_in);
  io.tail = end - outs;
  return io;
}

// PRE from the block mix (analytic model): last response at R; the pair
// enters the preprocessing at R + 1, its last beat leaves 4 (5 for a high
// block) cycles later, the row count is updated on that edge and PRE ends one
// cycle after. The preprocessing's flow control is not modelled here (it
// matters only when a lane receives blocks faster than one per two cycles:
// refresh frames with fewer blocks per row than 2 x lanes).
// A condensed group that ends because its next row does not fit (cut) ends one
// cycle later: the top sees every lane closed, then ends the requests.
PhaseIo pre_cycles(const Runs& rq, double p_last_high, bool cut, const DramConfig& d, const top::TopConfig& c, Waits& w,
                   const GateState& gate_in) {
  std::vector<BandwidthGate> gates = phase_gates(d, c.channels, gate_in);
  const double r = stream_end_draw(rq, d, c.max_out, gates, w);
  return phase_end(gates, r + 7 + std::round(p_last_high) + (cut ? 1 : 0), gate_in);
}

// PRE of one group exactly as the RTL runs it, from the group's block classes
// (cls: rows x kb, row-major). Word i of the stream is X_t or X_{t-1} of block
// i / wpb; the block's pair enters the pair register with the X_{t-1} word
// (every word in a refresh frame), which the response channel accepts only
// once the previous pair has left (rd_rsp_ready_o). The pair goes to lane
// b mod lanes when the lane has a credit: a lane holds at most 5 blocks in its
// three pipeline stages and its buffer (preproc_lane.v); a block is in S1..S3
// the 3 cycles after it was taken, then (unless it is a zero block that is
// not the lane's last of the row) in the buffer until its last beat (a high
// block has two, one per cycle, in order) has left. PRE ends 2 cycles after
// the last row-closing beat of every lane.
//
// Condensed groups (adm != nullptr): the first request of row j waits until
// every enabled lane l has closed enough rows k that its closed beats plus
// (j - k + 1) worst-case rows fit the block buffer (top_row_admit.v; a close
// in cycle c is seen from c + 1); a group cut short by that rule ends one
// cycle later (pre_cycles).
struct Admission {
  int depth = 0;      // block buffer entries per lane
  int row_beats = 0;  // worst-case beats of one row per lane (2 ceil(KBLK / lanes))
  bool cut = false;   // the group ends because its next row does not fit
};
PhaseIo pre_exact(const uint8_t* cls, int64_t rows, int kb, const top::TopConfig& c, bool refresh, const DramConfig& d,
                  Waits& w, const GateState& gate_in, const Admission* adm = nullptr) {
  constexpr size_t CREDITS = 5;
  const int lanes = c.lanes, port_words = c.port_words;
  const int wpb = refresh ? 1 : 2;
  const Runs rq{kb, port_words, wpb, rows};
  const int64_t runs = rq.runs();
  struct Lane {
    std::vector<double> busy;  // the cycle up to which each block in the lane holds a credit
    double last_beat = -1e300, close = 0;
    std::vector<double> closes;  // close cycle of each row
    std::vector<int64_t> cum{0}; // beats of the first k rows
  };
  std::vector<Lane> ln(static_cast<size_t>(lanes));
  double fire_prev = 0;  // the previous response's last pair left the pair register in this cycle
  std::vector<BandwidthGate> gates = phase_gates(d, c.channels, gate_in);
  auto hold = [&](int64_t i, double due) { return (i % wpb == wpb - 1) ? std::max(due, fire_prev) : due; };
  // block j (row-major over the group) enters its lane from cycle x at the earliest
  auto enter = [&](int64_t j, double x) {
    const int b = static_cast<int>(j % kb);
    Lane& L = ln[static_cast<size_t>(b % lanes)];
    auto drop = [&]() {
      L.busy.erase(std::remove_if(L.busy.begin(), L.busy.end(), [&](double e) { return e < x; }), L.busy.end());
    };
    drop();
    if (L.busy.size() >= CREDITS) {  // wait until fewer than 5 blocks hold a credit
      std::vector<double> e = L.busy;
      std::sort(e.begin(), e.end(), std::greater<double>());
      x = e[CREDITS - 1] + 1;
      drop();
    }
    const auto bc = static_cast<BlockClass>(cls[j]);
    const bool last = b + lanes >= kb;
    if (bc == BlockClass::Zero && !last) {
      L.busy.push_back(x + 3);  // dropped at S3
      return x;
    }
    const double o = std::max(x + 4, L.last_beat + 1);
    L.last_beat = o + (bc == BlockClass::High ? 1 : 0);
    L.busy.push_back(L.last_beat);
    if (last) L.close = L.last_beat;
    return x;
  };
  // block-buffer entries of row n in lane l: payload beats, or one marker when
  // the lane has no payload in the row (row ends ride on payload otherwise)
  auto row_beats = [&](int64_t n, int l) {
    int64_t v = 0;
    for (int b = l; b < kb; b += lanes) {
      const auto bc = static_cast<BlockClass>(cls[n * kb + b]);
      v += bc == BlockClass::High ? 2 : bc == BlockClass::Low ? 1 : 0;
    }
    return l < kb ? std::max<int64_t>(v, 1) : v;
  };
  // The response that completes a run's pairs (its X_{t-1} words; every
  // response in a refresh frame) fills the pair register the next cycle; each
  // of its len(i) pairs leaves for its own lane (distinct lanes), the register
  // is free once the last has left.
  auto took = [&](int64_t i, double t) {
    if (i % wpb != wpb - 1) return;
    const int64_t run = i / wpb, n = run / runs;
    const int b0 = static_cast<int>(run % runs) * port_words;
    double free = t + 1;
    for (int q = 0; q < rq.len(i); ++q) free = std::max(free, enter(n * kb + b0 + q, t + 1));
    fire_prev = free;
    for (int q = 0; q < rq.len(i); ++q) {
      const int b = b0 + q;
      if (b + lanes < kb) continue;  // not the lane's last block of the row
      Lane& L = ln[static_cast<size_t>(b % lanes)];
      L.closes.push_back(L.close);
      L.cum.push_back(L.cum.back() + row_beats(n, b % lanes));
    }
  };
  const int64_t row_reqs = runs * wpb;
  auto admit = [&](int64_t i, double ready) {
    if (!adm || i % row_reqs != 0 || i == 0) return ready;
    const int64_t j = i / row_reqs;
    for (int l = 0; l < lanes && l < kb; ++l) {
      const Lane& L = ln[static_cast<size_t>(l)];
      int64_t k = 0;
      while (k < j && L.cum[static_cast<size_t>(k)] + (j - k + 1) * adm->row_beats > adm->depth) ++k;
      if (k > 0) ready = std::max(ready, L.closes[static_cast<size_t>(k - 1)] + 1);
    }
    return ready;
  };
  stream_draw(rq, d, c.max_out, gates, w, hold, took, admit);
  double end = 0;
  for (const Lane& L : ln) end = std::max(end, L.close);
  return phase_end(gates, end + 2 + (adm && adm->cut ? 1 : 0), gate_in);
}

// WLOAD: every channel fetches its columns of the tile (weight_runs) at once,
// each its own stream (own gate and max_out; weight responses are always
// taken); the phase ends 2 cycles after the last response of any channel.
PhaseIo wload_cycles(int kb, const top::TopConfig& c, const DramConfig& d, Waits& w, const GateState& gate_in) {
  std::vector<BandwidthGate> gates = phase_gates(d, c.channels, gate_in);
  double r = 0;
  for (int q = 0; q < c.channels; ++q) {
    std::vector<BandwidthGate> one{gates[static_cast<size_t>(q)]};
    r = std::max(r, stream_end_draw(weight_runs(kb, c, q), d, c.max_out, one, w));
    gates[static_cast<size_t>(q)] = one[0];
  }
  return phase_end(gates, r + 2, gate_in);
}

struct Plan {
  int64_t groups, tiles, grp_rows, kb;
  bool tile_outer, overlap;
  std::vector<RowGroup> grp;  // the groups the top forms
};

Plan plan_of(const top::LayerRegs& r, std::vector<RowGroup> grp) {
  Plan p;
  p.kb = r.k_blocks;
  p.tiles = r.tiles;
  p.grp_rows = r.grp_rows;
  p.grp = std::move(grp);
  p.groups = static_cast<int64_t>(p.grp.size());
  p.tile_outer = r.tile_outer;
  p.overlap = r.overlap;
  return p;
}

// Groups of GRP_ROWS rows (the last one shorter).
std::vector<RowGroup> fixed_groups(int64_t rows, int64_t grp_rows) {
  std::vector<RowGroup> v;
  for (int64_t g0 = 0; g0 < rows; g0 += grp_rows) v.push_back({g0, std::min(grp_rows, rows - g0), false});
  return v;
}

// Condensed groups: row j of a group is admitted iff every enabled lane holds
// the beats of the group's rows before it plus one worst-case row; beats(n, l)
// gives the beats of row n in lane l.
template <class Beats>
std::vector<RowGroup> condensed_groups(int64_t rows, int64_t cap, int kb, const top::TopConfig& c, Beats beats) {
  const int rb = 2 * top::blocks_per_lane(kb, c);
  const int en = std::min(c.lanes, kb);
  std::vector<RowGroup> v;
  std::vector<double> used(static_cast<size_t>(en));
  for (int64_t g0 = 0; g0 < rows;) {
    const int64_t lim = std::min(cap, rows - g0);
    std::fill(used.begin(), used.end(), 0.0);
    int64_t n = 0;
    for (; n < lim; ++n) {
      bool fit = true;
      for (int l = 0; l < en; ++l) fit = fit && used[static_cast<size_t>(l)] + rb <= c.bb_depth + 1e-9;
      if (!fit) break;
      for (int l = 0; l < en; ++l) used[static_cast<size_t>(l)] += beats(g0 + n, l);
    }
    v.push_back({g0, n, n < lim});
    g0 += n;
  }
  return v;
}

struct PhaseSums {
  double pre = 0, wload = 0, comp = 0;
  double total() const { return pre + wload + comp; }
};

// The phase sequence with CTRL.OVERLAP (rtl/top_phase_ctrl.v): a COMP whose
// successor COMP computes another tile prefetches it (pf), so that tile
// needs no WLOAD.
//   group outer: for g { PRE(g); for t { WLOAD unless loaded; COMP(g, pf = TILES > 1 and not the layer's last) } }
//   tile outer:  WLOAD(0); for t { for g { PRE(g) (not again if one group); COMP(g, pf = last group, t < TILES - 1) } }
// pre(g, gate), comp(g, pf, gate), wl(gate) give one phase (PhaseIo).
template <class Pre, class Comp, class Wl>
PhaseSums sum_phases_overlap(const Plan& p, Pre pre, Comp comp, Wl wl) {
  PhaseSums s;
  GateState gate;
  auto add = [&](double& sum, const PhaseIo& io) {
    sum += io.cycles - io.tail;
    s.wload += io.tail;
    gate = io.gate_out;
  };
  if (p.tile_outer) {
    add(s.wload, wl(gate));
    for (int64_t t = 0; t < p.tiles; ++t)
      for (int64_t g = 0; g < p.groups; ++g) {
        if (t == 0 || p.groups > 1) add(s.pre, pre(g, gate));
        add(s.comp, comp(g, t + 1 < p.tiles && g + 1 == p.groups, gate));
      }
  } else {
    bool loaded = false;
    for (int64_t g = 0; g < p.groups; ++g) {
      add(s.pre, pre(g, gate));
      for (int64_t t = 0; t < p.tiles; ++t) {
        if (!loaded) add(s.wload, wl(gate));
        const bool pf = p.tiles > 1 && (t + 1 < p.tiles || g + 1 < p.groups);
        add(s.comp, comp(g, pf, gate));
        loaded = pf || p.tiles == 1;
      }
    }
  }
  return s;
}

// Sums the phases in the RTL's loop order (docs/arch.md):
//   group outer: for g { PRE(g); for t { WLOAD (not again if one tile); COMP(g) } }
//   tile outer:  for t { WLOAD; for g { PRE(g) (not again if one group); COMP(g) } }
// pre(g, w, gate), comp(g, w, gate), wl(w, gate) give one phase (PhaseIo).
// With a deterministic DRAM a phase depends only on its key (key(g) for PRE
// and COMP) and the gate state it inherits, so each distinct one is evaluated
// once; when no phase hands a gate state on (the usual case: a phase ends
// more than one bandwidth interval after its last request) the loops are
// counted instead of run.
template <class Key, class Pre, class Comp, class Wl>
PhaseSums sum_phases(const Plan& p, bool stochastic, Waits& w, Key key, Pre pre, Comp comp_pf, Wl wl) {
  using Memo = std::map<std::pair<int64_t, GateState>, PhaseIo>;
  Memo pre_memo, comp_memo, wl_memo, pf_memo;
  auto comp = [&](int64_t g, Waits& ww, const GateState& gi) { return comp_pf(g, false, ww, gi); };
  auto run = [&](Memo& m, int64_t k, const GateState& gate, auto f) {
    if (stochastic) return f(w, gate);
    // a state that delays nothing is the fresh one (empty)
    GateState norm;
    if (carries(gate))
      for (double v : gate) norm.push_back(v > 0 ? v : -1.0);
    const auto mk = std::make_pair(k, norm);
    auto it = m.find(mk);
    if (it != m.end()) return it->second;
    return m[mk] = f(w, gate);
  };
  using G = const GateState&;
  auto pre_of = [&](int64_t g, G gate) { return run(pre_memo, key(g), gate, [&](Waits& ww, G gi) { return pre(g, ww, gi); }); };
  auto comp_of = [&](int64_t g, G gate) { return run(comp_memo, key(g), gate, [&](Waits& ww, G gi) { return comp(g, ww, gi); }); };
  auto wl_of = [&](G gate) { return run(wl_memo, 0, gate, [&](Waits& ww, G gi) { return wl(ww, gi); }); };
  if (p.overlap) {
    auto comp_any = [&](int64_t g, bool pf, G gate) {
      if (!pf) return comp_of(g, gate);
      return run(pf_memo, key(g), gate, [&](Waits& ww, G gi) { return comp_pf(g, true, ww, gi); });
    };
    return sum_phases_overlap(p, pre_of, comp_any, wl_of);
  }
  PhaseSums s;
  if (!stochastic) {
    // Every phase from a fresh gate: if none hands a state on, the order
    // does not matter and every tile replays the same groups.
    bool carry = false;
    double pre_sum = 0, comp_sum = 0;
    for (int64_t g = 0; g < p.groups; ++g) {
      const PhaseIo a = pre_of(g, {}), b = comp_of(g, {});
      pre_sum += a.cycles;
      comp_sum += b.cycles;
      carry = carry || carries(a.gate_out) || carries(b.gate_out);
    }
    const PhaseIo wv = wl_of({});
    carry = carry || carries(wv.gate_out);
    if (!carry) {
      const double t = static_cast<double>(p.tiles);
      s.comp = t * comp_sum;
      if (p.tile_outer) {
        s.wload = t * wv.cycles;
        s.pre = (p.groups > 1 ? t : 1.0) * pre_sum;
      } else {
        s.wload = (p.tiles > 1 ? t * static_cast<double>(p.groups) : 1.0) * wv.cycles;
        s.pre = pre_sum;
      }
      return s;
    }
  }
  GateState gate;
  auto add = [&](double& sum, const PhaseIo& io) {
    sum += io.cycles;
    gate = io.gate_out;
  };
  if (p.tile_outer) {
    for (int64_t t = 0; t < p.tiles; ++t) {
      add(s.wload, wl_of(gate));
      for (int64_t g = 0; g < p.groups; ++g) {
        if (t == 0 || p.groups > 1) add(s.pre, pre_of(g, gate));
        add(s.comp, comp_of(g, gate));
      }
    }
  } else {
    for (int64_t g = 0; g < p.groups; ++g) {
      add(s.pre, pre_of(g, gate));
      for (int64_t t = 0; t < p.tiles; ++t) {
        if (g == 0 || p.tiles > 1) add(s.wload, wl_of(gate));
        add(s.comp, comp_of(g, gate));
      }
    }
  }
  return s;
}

// Evaluates `draw(w)` (one PhaseSums) once for a deterministic DRAM, or
// `trials` times with independent wait states, into lt's cycle fields.
template <class Draw>
void evaluate(const DramConfig& d, LayerTiming& lt, Draw draw) {
  const int n = d.stochastic() ? d.trials : 1;
  std::vector<double> totals;
  PhaseSums acc;
  for (int i = 0; i < n; ++i) {
    Waits w(d, d.seed + static_cast<uint64_t>(i));
    const PhaseSums s = draw(w);
    acc.pre += s.pre;
    acc.wload += s.wload;
    acc.comp += s.comp;
    totals.push_back(s.total());
  }
  // Phase means rounded one by one; `cycles` is their sum (within 1.5 cycles
  // of the mean total) so that it splits into the phases as the RTL's does.
  lt.pre_cycles = std::llround(acc.pre / n);
  lt.wload_cycles = std::llround(acc.wload / n);
  lt.comp_cycles = std::llround(acc.comp / n);
  lt.cycles = lt.pre_cycles + lt.wload_cycles + lt.comp_cycles;
  const double mean = (acc.pre + acc.wload + acc.comp) / n;
  double ss = 0;
  for (double t : totals) ss += (t - mean) * (t - mean);
  lt.cycles_sd = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
}

void finish(LayerTiming& lt, const top::LayerRegs& r, const top::TopConfig& c, int64_t groups, int64_t real_cols,
            double nonzero_blocks, double payload_beats, double freq) {
  const top::Traffic tr = top::traffic(r, c, groups);
  lt.dram_read_bytes = tr.read_words() * WORD_BYTES;
  lt.dram_write_bytes = tr.y_words * WORD_BYTES;
  lt.feat_read_bytes = tr.feat_words * WORD_BYTES;
  lt.weight_read_bytes = tr.weight_words * WORD_BYTES;
  lt.yprev_read_bytes = tr.yprev_words * WORD_BYTES;
  lt.tiles = r.tiles;
  lt.grp_rows = r.grp_rows;
  lt.groups = groups;
  lt.tile_outer = r.tile_outer;
  lt.overlap = r.overlap;
  lt.condensed = r.condensed;
  lt.pe_beats *= r.tiles;
  lt.useful_macs = payload_beats * param::BLOCK * static_cast<double>(real_cols);
  const double mults = static_cast<double>(c.lanes) * c.pe_per_line * param::PE_G;
  lt.pe_util = lt.cycles > 0 ? lt.useful_macs / (mults * static_cast<double>(lt.cycles)) : 0;
  lt.flops_svla = 2.0 * param::BLOCK * static_cast<double>(real_cols) * nonzero_blocks;
  lt.seconds = static_cast<double>(lt.cycles) / freq;
}

}  // namespace

void BlockMix::check() const {
  for (double f : {zero, low, high})
    if (!(f >= 0 && f <= 1)) throw std::invalid_argument("block mix: fractions must lie in [0, 1]");
  if (std::abs(zero + low + high - 1.0) > 1e-6)
    throw std::invalid_argument(fmt::format("block mix: zero + low + high = {} != 1", zero + low + high));
}

int64_t stream_end(int64_t n, const DramConfig& d, int max_out) {
  d.check();
  if (max_out < 1) throw std::invalid_argument("stream_end: max_out must be >= 1");
  DramConfig det = d;
  det.req_stall = det.rsp_gap = det.wr_stall = 0;
  Waits none(det, 0);
  std::vector<BandwidthGate> gate{BandwidthGate(det.bytes_per_cycle, WORD_BYTES)};
  return std::llround(stream_end_draw(Runs{1, 1, 1, n}, det, max_out, gate, none));
}

namespace {
LayerTiming layer_timing_one(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh,
                             const top::LayerPlan& plan) {
  hw.dram.check();
  hw.top.check();
  if (s.rows <= 0 || s.k <= 0 || s.m <= 0) throw std::invalid_argument("layer_timing: empty shape");
  const top::TopConfig& c = hw.top;
  if (s.rows >= (1 << param::BIDX_W)) throw std::invalid_argument("layer_timing: too many rows for ROWS");
  const int kb = static_cast<int>((s.k + param::BLOCK - 1) / param::BLOCK);
  if (kb > c.max_k_blocks())
    throw std::invalid_argument(fmt::format("layer_timing: K = {} ({} blocks) exceeds the weight buffer ({} blocks)", s.k, kb, c.max_k_blocks()));
  const top::LayerRegs r = top::plan_regs(plan, static_cast<int>(s.rows), kb, static_cast<int>(s.m), PreprocConfig{}, 0, refresh, c);
  if (!top::regs_valid(r, c))
    throw std::invalid_argument(fmt::format("layer_timing: plan '{}': {}", top::plan_text(plan), top::regs_error_text(r, c)));
  // Expected beats per (row, lane): lane l holds ceil or floor of kb / lanes blocks.
  const double per_block = mix.low + 2 * mix.high;
  std::vector<double> lane_beats(c.lanes, 0.0);
  for (int l = 0; l < c.lanes; ++l) {
    const int nb = kb / c.lanes + (l < kb % c.lanes ? 1 : 0);
    // + a marker when the lane's blocks of the row are all zero (row ends ride
    // on payload otherwise, rtl/top_block_buffer.v)
    lane_beats[l] = nb > 0 ? nb * per_block + std::pow(mix.zero, nb) : 0;
  }
  const Plan p = plan_of(r, r.condensed ? condensed_groups(s.rows, r.grp_rows, kb, c,
                                                           [&](int64_t, int l) { return lane_beats[l]; })
                                        : fixed_groups(s.rows, r.grp_rows));
  const int wpb = refresh ? 1 : 2;
  auto grp = [&](int64_t g) { return p.grp[static_cast<size_t>(g)]; };
  // Groups of equal size (and cut) have equal timing.
  auto key_of = [&](int64_t g) { return grp(g).rows * 2 + (grp(g).cut ? 1 : 0); };
  using G = const GateState&;
  auto comp = [&](int64_t g, bool pf, Waits& w, G gate) {
    std::vector<std::vector<double>> b(static_cast<size_t>(grp(g).rows), lane_beats);
    return comp_cycles(b, c, hw.dram, refresh, w, gate, pf ? kb : 0);
  };
  auto pre = [&](int64_t g, Waits& w, G gate) {
    return pre_cycles(Runs{kb, c.port_words, wpb, grp(g).rows}, mix.high, grp(g).cut, hw.dram, c, w, gate);
  };
  auto wl = [&](Waits& w, G gate) { return wload_cycles(kb, c, hw.dram, w, gate); };
  LayerTiming total;
  // Groups of equal size have equal timing (key = rows of the group).
  evaluate(hw.dram, total, [&](Waits& w) { return sum_phases(p, hw.dram.stochastic(), w, key_of, pre, comp, wl); });
  double lanes_sum = 0;
  for (double v : lane_beats) lanes_sum += v;
  total.pe_beats = lanes_sum * static_cast<double>(s.rows);
  const double blocks = static_cast<double>(s.rows) * kb;
  finish(total, r, c, p.groups, s.m, blocks * (mix.low + mix.high), blocks * per_block, hw.freq_hz);
  total.flops_full = 2.0 * static_cast<double>(s.rows) * static_cast<double>(s.k) * static_cast<double>(s.m);
  return total;
}
}  // namespace

LayerTiming layer_timing(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh) {
  return top::plan_layer(s, mix, hw, refresh).timing;
}

LayerTiming layer_timing(const LayerShape& s, const BlockMix& mix, const HwConfig& hw_in, bool refresh,
                         const top::LayerPlan& plan) {
  mix.check();
  HwConfig hw = hw_in;
  hw.dram = hw_in.effective_dram();  // checks; a clip the caller allowed
  hw.port.clip = true;
  if (s.rows <= 0 || s.k <= 0 || s.m <= 0) throw std::invalid_argument("layer_timing: empty shape");
  // K split (host, top::k_slices): each pass adds its dY to Y (pass 0 may be
  // a refresh; later passes read the partial Y back, with X_{t-1} pointed at
  // a zero buffer in a refresh frame).
  const std::vector<top::KSlice> sl = top::k_slices(s.k, plan.k_parts, hw.top);
  if (sl.size() == 1) return layer_timing_one(s, mix, hw, refresh, plan);
  LayerTiming t;
  double var = 0;
  LayerTiming p;
  for (size_t i = 0; i < sl.size(); ++i) {
    // A pass is a pure function of its slice width and refresh flag: the
    // host's equal slices are timed once (k_slices differ by at most a block).
    const bool same = i > 0 && sl[i].k == sl[i - 1].k && !(refresh && i == 1);
    if (!same) p = layer_timing_one({s.rows, sl[i].k, s.m}, mix, hw, refresh && i == 0, plan);
    add_pass(t, p, i == 0);
    var += p.cycles_sd * p.cycles_sd;
  }
  t.cycles_sd = std::sqrt(var);
  t.k_parts = static_cast<int64_t>(sl.size());
  const double mults = static_cast<double>(hw.top.lanes) * hw.top.pe_per_line * param::PE_G;
  t.pe_util = t.useful_macs / (mults * static_cast<double>(t.cycles));
  t.seconds = static_cast<double>(t.cycles) / hw.freq_hz;
  return t;
}

void add_pass(LayerTiming& t, const LayerTiming& p, bool first) {
  t.cycles += p.cycles;
  t.pre_cycles += p.pre_cycles;
  t.wload_cycles += p.wload_cycles;
  t.comp_cycles += p.comp_cycles;
  t.dram_read_bytes += p.dram_read_bytes;
  t.dram_write_bytes += p.dram_write_bytes;
  t.feat_read_bytes += p.feat_read_bytes;
  t.weight_read_bytes += p.weight_read_bytes;
  t.yprev_read_bytes += p.yprev_read_bytes;
  t.pe_beats += p.pe_beats;
  t.useful_macs += p.useful_macs;
  t.flops_full += p.flops_full;
  t.flops_svla += p.flops_svla;
  t.groups += p.groups;
  t.seconds += p.seconds;
  if (first) {  // per-pass shape fields: pass 0's (every pass has the plan's CTRL bits)
    t.tiles = p.tiles;
    t.grp_rows = p.grp_rows;
    t.tile_outer = p.tile_outer;
    t.overlap = p.overlap;
    t.condensed = p.condensed;
  }
}

BeatCounts beat_counts(const pe::Streams& streams, const QuantizedResidual& qr, int lanes) {
  BeatCounts bc;
  bc.rows = qr.rows;
  bc.lanes = lanes;
  bc.beats.assign(static_cast<size_t>(qr.rows) * lanes, 0);
  bc.last_high.assign(static_cast<size_t>(qr.rows), 0);
  for (int l = 0; l < lanes && l < static_cast<int>(streams.size()); ++l) {
    int row = 0;
    bool open = false;  // the lane's row has an entry (a marker then rides on it)
    for (const Beat& b : streams[l]) {
      if (row >= qr.rows) throw std::invalid_argument("beat_counts: beats after the last row");
      const bool marker = b.label == LABEL_MARKER;
      if (!(marker && open)) ++bc.beats[static_cast<size_t>(row) * lanes + l];
      if (!marker) ++bc.payload;
      open = !b.row_last;
      if (b.row_last) ++row;
    }
  }
  const int kb = qr.blocks_per_row();
  bc.kb = kb;
  bc.cls.assign(static_cast<size_t>(qr.rows) * kb, 0);
  for (int n = 0; n < qr.rows; ++n) {
    for (int b = 0; b < kb; ++b) {
      const auto cls = static_cast<BlockClass>(qr.cls(n, b));
      bc.cls[static_cast<size_t>(n) * kb + b] = static_cast<uint8_t>(cls);
      if (cls == BlockClass::Zero) ++bc.zero;
      else if (cls == BlockClass::Low) ++bc.low;
      else ++bc.high;
    }
    bc.last_high[static_cast<size_t>(n)] = static_cast<BlockClass>(qr.cls(n, kb - 1)) == BlockClass::High;
  }
  return bc;
}

std::vector<RowGroup> row_groups(const top::LayerRegs& r, const top::TopConfig& c, const BeatCounts& bc) {
  if (!r.condensed) return fixed_groups(r.rows, r.grp_rows);
  return condensed_groups(r.rows, r.grp_rows, r.k_blocks, c,
                          [&](int64_t n, int l) { return static_cast<double>(bc.at(static_cast<int>(n), l)); });
}

LayerTiming layer_timing(const top::LayerRegs& r, int64_t real_cols, const BeatCounts& bc, const HwConfig& hw_in) {
  HwConfig hw = hw_in;
  hw.dram = hw_in.effective_dram();
  hw.port.clip = true;
  const top::TopConfig& c = hw.top;
  c.check();
  if (!top::regs_valid(r, c)) throw std::invalid_argument("layer_timing: registers rejected by the RTL");
  if (bc.rows != r.rows || bc.lanes != c.lanes || bc.kb != r.k_blocks ||
      bc.cls.size() != static_cast<size_t>(r.rows) * r.k_blocks)
    throw std::invalid_argument("layer_timing: beat counts do not match the layer");
  const Plan p = plan_of(r, row_groups(r, c, bc));
  const int kb = static_cast<int>(p.kb);
  using G = const GateState&;
  LayerTiming lt;
  auto rows_of = [&](int64_t g) {
    const RowGroup& q = p.grp[static_cast<size_t>(g)];
    return std::make_pair(q.g0, q.rows);
  };
  auto comp = [&](int64_t g, bool pf, Waits& w, G gate) {
    const auto [g0, gn] = rows_of(g);
    std::vector<std::vector<double>> b(static_cast<size_t>(gn), std::vector<double>(c.lanes));
    for (int64_t n = 0; n < gn; ++n)
      for (int l = 0; l < c.lanes; ++l) b[n][l] = static_cast<double>(bc.at(static_cast<int>(g0 + n), l));
    return comp_cycles(b, c, hw.dram, r.refresh, w, gate, pf ? kb : 0);
  };
  auto pre = [&](int64_t g, Waits& w, G gate) {
    const auto [g0, gn] = rows_of(g);
    Admission adm{c.bb_depth, 2 * top::blocks_per_lane(r.k_blocks, c), p.grp[static_cast<size_t>(g)].cut};
    return pre_exact(bc.cls.data() + g0 * p.kb, gn, kb, c, r.refresh, hw.dram, w, gate, r.condensed ? &adm : nullptr);
  };
  auto wl = [&](Waits& w, G gate) { return wload_cycles(kb, c, hw.dram, w, gate); };
  evaluate(hw.dram, lt, [&](Waits& w) {
    return sum_phases(p, hw.dram.stochastic(), w, [](int64_t g) { return g; }, pre, comp, wl);
  });
  for (int64_t v : bc.beats) lt.pe_beats += static_cast<double>(v);
  finish(lt, r, c, p.groups, real_cols, static_cast<double>(bc.low + bc.high), static_cast<double>(bc.payload), hw.freq_hz);
  lt.flops_full = 2.0 * r.rows * static_cast<double>(real_cols) * p.kb * param::BLOCK;
  return lt;
}

}  // namespace specvla::perf

namespace specvla::top {

// The analytic plan (top_plan.hpp) lives with the model it times with: it
// calls top::choose_plan with perf::layer_timing(..., plan), and
// layer_timing without a plan calls it. top_plan.cpp calls nothing here.
PlanChoice plan_layer(const perf::LayerShape& s, const perf::BlockMix& mix, const perf::HwConfig& hw, bool refresh) {
  mix.check();
  if (s.rows <= 0 || s.k <= 0 || s.m <= 0) throw std::invalid_argument("layer_timing: empty shape");
  // Planned on the memory without wait states (one deterministic draw per
  // candidate); the chosen plan is then timed on hw as it is.
  perf::HwConfig det = hw;
  det.dram.req_stall = det.dram.rsp_gap = det.dram.wr_stall = 0;
  PlanChoice c = choose_plan(plan_candidates(s.rows, s.k, s.m, hw.top),
                             [&](const LayerPlan& p) { return perf::layer_timing(s, mix, det, refresh, p); });
  if (hw.dram.stochastic()) c.timing = perf::layer_timing(s, mix, hw, refresh, c.plan);
  return c;
}

}  // namespace specvla::top
