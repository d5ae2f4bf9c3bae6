// Cycle-level performance model of the accelerator top (rtl/specvla_top.v),
// documented in docs/perf_model.md. Implemented in three files: the DRAM
// presets, bandwidth gate and memory port (model/src/perf_dram.cpp), the phase
// formulas and layer_timing (perf_model.cpp, with the analytic host plan
// top::plan_layer), the bounds and the design-space sweep (perf_dse.cpp).
// Two entry points:
//  * layer_timing(LayerShape, BlockMix, HwConfig): any layer shape from its
//    block statistics (fractions of zero/low/high blocks) - the host
//    software's and the workload command's model, fast enough for full
//    OpenVLA-7B / RDT-1B shapes (no per-element work);
//  * layer_timing(LayerRegs, BeatCounts, HwConfig): the same recurrences fed
//    with the exact per-row, per-lane beat counts of a frame (from the golden
//    model), used to validate the model against the RTL's cycle counter.
// Both follow the RTL's phase structure (PRE / WLOAD / COMP; with CTRL.OVERLAP
// the next tile's weights are fetched during COMP) with
// a DRAM stream model (latency, bandwidth, burst = one 64-byte word,
// outstanding-request limit) and, optionally, random wait states on the
// memory port's channels, evaluated by Monte Carlo (docs/perf_model.md).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "specvla/pe_array.hpp"
#include "specvla/top.hpp"

namespace specvla::perf {

// DRAM seen from the memory port. Every preset states its source or that it is
// an assumption (docs/perf_model.md).
struct DramConfig {
  std::string name = "ideal";
  double bytes_per_cycle = 64.0;  // sustained bandwidth in bytes per accelerator cycle
  int latency = 4;                // cycles from request handshake to its response
  int burst_bytes = 64;           // bytes per request (one memory word)
  // Independent channels the bandwidth is spread over (HBM2e pseudo-channels,
  // LPDDR5 x16 channels, DDR4 64-bit channels). The top's own channel count
  // is TopConfig::channels (each gets bytes_per_cycle / top.channels in the
  // model and the testbench); this one bounds it in the design-space sweep.
  int channels = 1;
  double channel_bytes_per_cycle() const { return bytes_per_cycle / channels; }
  std::string source = "testbench memory (tb/top_mem.hpp)";
  // Random wait states, i.i.d. per cycle (the testbench's noisy memory,
  // tb/top_mem.hpp): probability that the request channel is not ready, that
  // a due response is withheld, that the write channel is not ready. With any
  // of them > 0 the model is a random variable: layer_timing returns the mean
  // over `trials` Monte-Carlo draws (seeds seed, seed+1, ...) and its spread.
  double req_stall = 0.0, rsp_gap = 0.0, wr_stall = 0.0;
  int trials = 64;
  uint64_t seed = 1;
  bool stochastic() const { return req_stall > 0 || rsp_gap > 0 || wr_stall > 0; }
  // Throws std::invalid_argument on a non-positive bandwidth, latency or
  // burst, a probability outside [0, 1), trials < 1 or channels < 1.
  void check() const;
};
// Presets at freq_hz, from one table (channels x per-channel peak,
// efficiency, latency, source; docs/perf_model.md "DRAM presets"): "ideal"
// (the testbench: 1 word/cycle, latency 4), "ddr4-3200" (1 channel),
// "lpddr4-4266" (4), "lpddr5-6400" (8), "hbm2e" (80 pseudo-channels: the A100
// 80GB PCIe's memory). Throws on an unknown name.
DramConfig dram_preset(const std::string& name, double freq_hz = 500e6);
std::vector<std::string> dram_presets();

// The memory's bandwidth limit, one rule for the model and the testbench
// memory (tb/top_mem.hpp), in bytes: a request of `words` 64-byte words has
// the interval iv = max(1, 64 words / B). A request is accepted in cycle c
// only if c >= earliest() = ceil(next). Taking one at c sets next += iv if
// c < next + 1 (it came as soon as allowed: the fraction is kept, so
// back-to-back one-word requests get exactly one per iv cycles on average,
// request i at 1 + ceil(i iv)), else next = c + iv (after a gap none goes
// early). B >= 64 x words bytes per cycle never blocks (at most one request
// per cycle). Throws std::invalid_argument unless B is a positive finite number.
class BandwidthGate {
 public:
  explicit BandwidthGate(double bytes_per_cycle, int word_bytes = 64);
  int64_t earliest() const;
  bool open(int64_t cycle) const { return cycle >= earliest(); }
  void take(int64_t cycle, int words = 1);
  // The gate's state, for carrying it from one phase of the model to the
  // next (the testbench's gate runs on across phases): `next` and whether a
  // word was taken.
  bool started() const { return started_; }
  double next() const { return next_; }
  void resume(double next) {
    next_ = next;
    started_ = true;
  }

 private:
  double word_iv_ = 1.0;  // 64 / B: cycles of bandwidth one word takes
  double next_ = 0.0;
  bool started_ = false;
};

// The accelerator's memory port(s): `count` ports, each carrying one request
// of `width_bytes` per cycle. rtl/specvla_top.v has one port of PortWords
// words of MEM_W = 512 bits (64 bytes: one block of 32 s16 values per word),
// TopConfig::port_words; width_bytes = 0 (the default) means that port,
// 64 x top.port_words bytes (HwConfig::port_bytes()). A DRAM whose
// sustained bandwidth exceeds count x width_bytes per cycle cannot be carried:
// HwConfig::check() rejects it unless `clip` is set, and then the model runs
// at the port's bandwidth and effective_dram() says so (never silently).
struct PortConfig {
  int width_bytes = 0;  // 0: the RTL's port, 64 x TopConfig::port_words
  int count = 1;
  bool clip = false;
};

struct HwConfig {
  top::TopConfig top;     // buffers, lanes, PEs (the RTL parameters)
  DramConfig dram;
  PortConfig port;        // default: the RTL's one 64-byte port
  double freq_hz = 500e6; // paper: 500 MHz
  // Throws std::invalid_argument on a bad top or DRAM configuration, a port
  // whose width is not a positive multiple of 64 bytes (a word holds whole
  // blocks) or count < 1, and on a DRAM faster than the port unless
  // port.clip; the message names both bandwidths and the ports needed.
  void check() const;
  // The DRAM as the model uses it: bytes_per_cycle = min(DRAM, port) when
  // clipped, else the DRAM's (after check()). `clipped` tells which.
  DramConfig effective_dram(bool* clipped = nullptr) const;
  // Fewest ports of port_width() bytes that carry dram (>= 1).
  int ports_needed() const;
  // The port's width in bytes (port.width_bytes, or the RTL's 64 x
  // top.port_words when 0) and what the ports carry per cycle: count ports
  // on each of the top's top.channels memory channels.
  int port_width() const;
  double port_bytes_per_cycle() const { return static_cast<double>(port_width()) * port.count * top.channels; }
};

// Real layer dimensions: rows (tokens) x k (input channels) -> m (outputs).
struct LayerShape {
  int64_t rows = 0, k = 0, m = 0;
};
// Fractions of zero / low / high blocks (sum 1).
struct BlockMix {
  double zero = 0.0, low = 1.0, high = 0.0;
  void check() const;  // throws std::invalid_argument unless each in [0,1] and sum 1 (+-1e-6)
};

struct LayerTiming {
  int64_t cycles = 0;                       // whole layer (RTL counter CYCLES) = the sum of the
                                            // phases; with wait states the sum of the rounded
                                            // phase means over the trials
  double cycles_sd = 0;                     // spread of one draw (0 for a deterministic DRAM)
  int64_t pre_cycles = 0, wload_cycles = 0, comp_cycles = 0;  // wload: WLOAD phases and the COMP
                                            // cycles that wait for a prefetch (the RTL's counters)
  int64_t groups = 0, tiles = 0, grp_rows = 0;
  int64_t k_parts = 1;                      // host K split (block buffer too small for one row)
  bool tile_outer = false;
  bool overlap = false;                     // CTRL.OVERLAP (weight prefetch during COMP)
  bool condensed = false;                   // CTRL.CONDENSED (groups sized by their beats)
  int64_t dram_read_bytes = 0, dram_write_bytes = 0;
  // dram_read_bytes by stream (top::traffic): X_t and X_{t-1} (re-read per
  // tile in tile-outer order), weights (re-read per group in group-outer
  // order), Y_{t-1}
  int64_t feat_read_bytes = 0, weight_read_bytes = 0, yprev_read_bytes = 0;
  double pe_beats = 0;                      // beats into the PE array (all lanes, all tiles)
  double useful_macs = 0;                   // 4-bit MAC passes on payload beats x real columns
  double pe_util = 0;                       // useful_macs / (multipliers x cycles)
  double flops_full = 0;                    // 2 N K M of the full-precision layer
  double flops_svla = 0;                    // 2 x 32 x M x non-zero blocks
  double seconds = 0;                       // cycles / freq
};

// Analytic model from block statistics; `refresh` models a refresh frame
// (X_{t-1} and Y_{t-1} not read). The layer runs as the host's plan
// (top::plan_layer, top_plan.hpp: the fastest of the candidate K splits,
// loop orders and CTRL.OVERLAP by this model; docs/perf_model.md, "Host
// plan"). Throws std::invalid_argument on an empty shape or K > top::K_MAX.
LayerTiming layer_timing(const LayerShape& s, const BlockMix& mix, const HwConfig& hw,
                         bool refresh = false);
// The same for a given plan: plan.k_parts passes over top::k_slices(k,
// k_parts) (pass 0 a refresh if `refresh`, later passes add into Y), each
// with the plan's CTRL bits. Throws std::invalid_argument (naming the limit)
// if a pass's registers are not ones the RTL runs.
LayerTiming layer_timing(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh,
                         const top::LayerPlan& plan);
// Adds pass p of a K split into the layer's timing t (cycles, phases, bytes,
// beats, FLOPs, groups, seconds; with first, the per-pass shape fields).
// cycles_sd, k_parts and pe_util are left to the caller.
void add_pass(LayerTiming& t, const LayerTiming& p, bool first);

// Physical limits of one layer (docs/perf_model.md, "Bounds"), independent of
// the dataflow:
//  * compute: the 4-bit passes (N x KB x 32 x M' x (low + 2 high), M' = the
//    tiles' padded columns) on lanes x pe_per_line x 32 multipliers at freq;
//  * DRAM: every byte read once (weights at weight_bits, X_t and X_{t-1} as
//    s16, Y_{t-1} as the RTL's 64-bit slots) at the effective read
//    bandwidth; Y_t written once goes to the write channel, which the model
//    does not charge (the same assumption as layer_timing).
// The bounds ignore the host's K split (whose later passes read and write Y
// again): they are what any dataflow needs, not what this RTL does.
struct Bounds {
  double compute_s = 0, dram_s = 0;
  double read_once_bytes = 0, write_once_bytes = 0;  // the traffic floor
  double passes_4bit = 0;                           // 4-bit MAC passes
  double bound_s() const { return compute_s > dram_s ? compute_s : dram_s; }
  double once_bytes() const { return read_once_bytes + write_once_bytes; }
  Bounds& operator+=(const Bounds& o);
};
Bounds layer_bounds(const LayerShape& s, const BlockMix& mix, const HwConfig& hw, bool refresh = false,
                    int weight_bits = 16);

// Exact beat counts of one frame: beats(n, l) = block-buffer entries (= beats
// into the PE array per tile) of lane l for row n. The streams are the
// preprocessing's (numerics §6, with row markers); the top's block buffer lets
// row ends ride on payload (rtl/top_block_buffer.v, pe::ride_row_ends), so a
// marker counts only in a lane row without payload.
struct BeatCounts {
  int rows = 0, lanes = 0;
  std::vector<int64_t> beats;     // rows x lanes
  std::vector<uint8_t> last_high; // per row: the lane-(kb-1 mod lanes) last block is high
  int kb = 0;                     // blocks per row
  std::vector<uint8_t> cls;       // rows x kb block classes (BlockClass), for the PRE flow control
  int64_t zero = 0, low = 0, high = 0, payload = 0;
  int64_t at(int n, int l) const { return beats[static_cast<size_t>(n) * lanes + l]; }
};
BeatCounts beat_counts(const pe::Streams& streams, const QuantizedResidual& qr, int lanes);
// The row groups the top forms for registers r: GRP_ROWS rows each, or with
// CTRL.CONDENSED as many rows (at most GRP_ROWS) as the block buffer holds by
// their beats (row j of a group starts only if every lane holds the group's
// earlier rows plus one all-high row; rtl/top_row_admit.v). `cut`: the group
// ended because its next row did not fit.
struct RowGroup {
  int64_t g0 = 0, rows = 0;
  bool cut = false;
};
std::vector<RowGroup> row_groups(const top::LayerRegs& r, const top::TopConfig& c, const BeatCounts& bc);
LayerTiming layer_timing(const top::LayerRegs& r, int64_t real_cols, const BeatCounts& bc,
                         const HwConfig& hw);

// Cycle of the last response of a stream of n words that starts issuing at
// cycle 1 of a phase (docs/perf_model.md, "DRAM streams"); deterministic
// (wait-state probabilities ignored). Throws std::invalid_argument on a bad
// DramConfig or max_out < 1.
int64_t stream_end(int64_t n, const DramConfig& d, int max_out);

// ---- Design space (docs/perf_model.md, "Design space") ------------------------
// What it takes to reach a target latency. Two ways to time a candidate
// (DseAxes::timing):
//  * kBound: the physical limits only (layer_bounds: an ideal dataflow that
//    keeps every multiplier busy and reads every byte once, on a port wide
//    enough for the DRAM): latency = max(compute bound, DRAM bound) summed
//    over the layers and steps. A configuration that misses the target here
//    misses it with any dataflow.
//  * kRtl: the RTL's dataflow: every layer timed by layer_timing (the host
//    plan top::plan_layer) on the array the multipliers map to (dse_array)
//    with the buffers of DseAxes::top, so the answer is a design this RTL
//    reaches. Never faster than the bound of the same point.
enum class DseTiming { kBound, kRtl };
const char* dse_timing_name(DseTiming t);  // "bound", "rtl"

struct DseAxes {
  // 4-bit multipliers: the paper's 8192 times 1, 2, 4, 8, 12, 16, 24, 32
  std::vector<int64_t> multipliers = {8192, 16384, 32768, 65536, 98304, 131072, 196608, 262144};
  std::vector<double> zero = {0.358, 0.6, 0.8, 0.9};  // zero-block share
  std::vector<int64_t> tokens = {256, 128, 64};       // rows per layer
  std::vector<std::string> drams = {"ddr4-3200", "lpddr5-6400", "hbm2e"};  // dram_preset names
  std::vector<int> weight_bits = {16, 8};
  // The non-zero blocks keep this mix's low : high ratio (default: the
  // paper's 59.3 : 4.9) as the zero share varies.
  BlockMix base{0.358, 0.593, 0.049};
  double freq_hz = 500e6;
  int steps = 1;  // the layer list runs this many times (decode steps)
  DseTiming timing = DseTiming::kBound;
  // kRtl: the top a candidate runs on: lanes and pe_per_line are replaced by
  // dse_array(multipliers); every other field (buffer depths per lane / per
  // PE, MaxOut, ResDepth, PortWords, host policy) is used as given. Default:
  // rtl/specvla_params.vh's. The depths are per lane and per PE, so the
  // buffers' bytes grow with the array (DsePoint::hw.top.bb_bytes(),
  // wb_bytes()); a layer whose K does not fit one pass runs in K passes (the
  // host plan); one that still cannot run makes the candidate skipped.
  top::TopConfig top;
  // kRtl: also choose the read port by the RTL's timing (dse_port_candidates:
  // PortWords from top.port_words up to the lanes, the channels that carry
  // the DRAM at each, the Y_{t-1} FIFO at 1x and 2x its rows); false: the
  // one candidate top.port_words (at most the lanes) on dse_channels.
  bool sweep_port = true;
};

// The RTL array of `multipliers` 4-bit multipliers: PEs = multipliers / 32,
// lanes = LANES (8, the paper's) doubled until pe_per_line = PEs / lanes <=
// 255 (the RTL's limit, TopConfig::check), other fields from base (port_words
// at most lanes). Throws std::invalid_argument, naming the rule, if the
// multipliers are not a whole number of PEs, or the PEs do not split evenly
// into those lanes (e.g. 8192 + 32).
top::TopConfig dse_array(int64_t multipliers, const top::TopConfig& base = {});
// The memory channels the design-space sweep gives an array on a DRAM
// (docs/perf_model.md "Design space"): enough channels of PortWords x 64
// bytes per cycle to carry the DRAM's bandwidth, rounded up to a power of
// two, capped by the DRAM's own channel count, the PEs per line (the weights
// split by column) and DSE_MAX_CHANNELS (the read bus: channels x PortWords
// x 512 bits).
inline constexpr int DSE_MAX_CHANNELS = 8;
int dse_channels(const DramConfig& d, const top::TopConfig& c);
// Rows of Y_{t-1} the prefetch FIFO of c holds (yf_entries / y_chunks: a row
// takes y_chunks entries of y_chunk_words words), and the depth in words
// that holds `rows` rows (rows x y_chunks x y_chunk_words).
int dse_yf_rows(const top::TopConfig& c);
int dse_yf_depth(const top::TopConfig& c, int rows);
// The read ports the RTL-timed sweep tries for `multipliers` on DRAM d
// (docs/perf_model.md "Design space"): dse_array(multipliers, base) with
// PortWords = base.port_words, 2x, ... up to the lanes, each on
// dse_channels(d, .) channels and with the Y_{t-1} FIFO at dse_array's rows
// and twice them. sweep = false: the first one only (the base's PortWords,
// dse_array's FIFO). Throws as dse_array.
std::vector<top::TopConfig> dse_port_candidates(const DramConfig& d, int64_t multipliers, const top::TopConfig& base,
                                                bool sweep = true);
// The read bus of c in bits: PortWords x MEM_W x Channels.
int64_t read_bus_bits(const top::TopConfig& c);
// One read-port candidate of an RTL-timed point, timed on the RTL.
struct DsePort {
  int port_words = 0, channels = 0, yf_depth = 0;
  int64_t bus_bits = 0;  // read_bus_bits
  int64_t yf_bits = 0;   // Y_{t-1} FIFO: yf_depth x MEM_W
  double seconds = 0, pre_s = 0, wload_s = 0, comp_s = 0;
  std::string skip;      // why the RTL cannot run it (empty if it can)
};

struct DsePoint {
  int64_t multipliers = 0;  // 4-bit multipliers; PEs = multipliers / 32
  double zero = 0;          // zero-block share
  BlockMix mix;             // the mix that share gives
  int64_t tokens = 0;
  std::string dram;
  double dram_gbps = 0;     // sustained (the preset's efficiency applied)
  int ports = 0;            // 64-byte ports the DRAM needs at freq
  int weight_bits = 16;
  double compute_s = 0, dram_s = 0;  // the bounds, summed over layers and steps
  double bound_s = 0;       // sum over layers of max(compute, DRAM) (>= max of the sums)
  DseTiming timing = DseTiming::kBound;
  double seconds = 0;       // as timed: bound_s (kBound) or the RTL's layer_timing sum (kRtl)
  bool meets = false;       // seconds <= target (false if skipped)
  double ratio() const { return bound_s > 0 ? seconds / bound_s : 0; }  // seconds / bound_s (>= 1)
  // The array the multipliers map to (dse_array; 0 x 0 if they do not map)
  // and the configuration kRtl times on: hw.top = the fastest of
  // dse_port_candidates(multipliers, axes.top) (kBound: the first), hw.dram =
  // the preset, hw.port.count = ports of the RTL's PortWords x 64 bytes that
  // carry the DRAM (the model's port does not clip; the top's channels carry
  // what they can, one request per cycle each).
  int lanes = 0, pe_per_line = 0;
  HwConfig hw;
  // kRtl, summed over layers and steps: the RTL's phases, its DRAM traffic
  // (reads + writes) and the once-traffic floor, the host plan's K passes.
  double pre_s = 0, wload_s = 0, comp_s = 0;
  double dram_bytes = 0, once_bytes = 0;
  int64_t max_k_parts = 0;  // most K passes of any layer
  // kRtl: every read port tried (dse_port_candidates), timed; hw.top is the
  // fastest (ties: the narrower read bus, fewer channels, the smaller FIFO).
  std::vector<DsePort> port_sweep;
  // Why the RTL cannot run this point (layer_timing's or dse_array's
  // message, or 8-bit weights: the RTL's are W_W = 16 bits); empty if it
  // can. A point with a reason is skipped (meets = false), never timed.
  std::string skip;
  bool skipped() const { return !skip.empty(); }
};
// One point. layers: k and m of each layer (rows are replaced by `tokens`).
// kRtl times it with layer_timing (each distinct (k, m) once). Throws
// std::invalid_argument on an empty layer list, bad shapes, an unknown DRAM,
// multipliers < 1, weight bits other than 8/16, zero outside [0, 1], a bad
// axes.top; what only the RTL cannot run is returned in DsePoint::skip.
DsePoint dse_point(const std::vector<LayerShape>& layers, int64_t multipliers, double zero, int64_t tokens,
                   const std::string& dram, int weight_bits, double target_s, const DseAxes& axes = {});
// What a search did: the points the RTL could not run (DsePoint::skip says
// why), how many were timed with layer_timing and how many the bound ruled
// out first (an RTL time is never below its bound, so those are not timed).
struct DseLog {
  std::vector<DsePoint> skipped;
  int64_t timed = 0, ruled_out = 0;
};
// The table: for every (tokens, zero, DRAM, weight bits), in that nesting
// order, the point with the fewest multipliers of axes.multipliers that meets
// target_s, or, if none does, the point with the most (meets = false; in kRtl
// it may be a skipped point).
std::vector<DsePoint> dse_table(const std::vector<LayerShape>& layers, double target_s, const DseAxes& axes = {},
                                DseLog* log = nullptr);
// The smallest configuration that meets target_s: the fewest multipliers;
// among equals the one that changes the least from the paper's operating
// point, in this order: more tokens (256 before 64), a lower zero share,
// 16-bit before 8-bit weights, the slower DRAM. std::nullopt if no point
// meets the target. This is the entry point for the host evaluation ("what
// would reach the paper's ~27 ms per sVLA call"); with axes.timing = kRtl the
// answer is a design the RTL reaches (the search goes through the
// multipliers in increasing order and stops at the first that meets).
std::optional<DsePoint> dse_smallest(const std::vector<LayerShape>& layers, double target_s,
                                     const DseAxes& axes = {}, DseLog* log = nullptr);
// The paper's implied time of one sVLA call: an A100 runs OpenVLA in about
// 0.24 s, the paper reports 8.78x end to end for the sVLA on its hardware.
inline constexpr double PAPER_SVLA_CALL_S = 0.24 / 8.78;

}  // namespace specvla::perf
