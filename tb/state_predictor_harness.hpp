// Verilator harness of rtl/state_predictor.v: drives transactions with random
// input bubbles, output backpressure and resets, and compares every result with
// the bit-accurate model (specvla/state_predictor.hpp).
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "specvla/state_predictor.hpp"

class Vstate_predictor;

namespace specvla::tb::sp {

namespace m = specvla::sp;

// One transaction: a verification (one beat) or a state prediction (header
// plus one beat per object).
struct Txn {
  bool state = false;
  m::ActionRaw a{}, b{};  // verification: predicted, expected
  bool closed = false;    // state: gripper closed (G_s = +1)
  m::CoordRaw g{};
  std::vector<m::CoordRaw> objs;
};

// One input beat of the stream (numerics.md §9.7).
struct Beat {
  bool mode = false, hdr = false, last = false, gs = false;
  m::ActionRaw a{}, b{};
};

// One result as the RTL's output stream carries it.
struct Result {
  bool state = false;
  bool accept = false;
  bool active = false;
  int count = 0;
  uint64_t dist = 0;
  bool operator==(const Result& o) const {
    return state == o.state && accept == o.accept && active == o.active && count == o.count && dist == o.dist;
  }
};
std::string to_string(const Result& r);

// The model's result for a transaction (the golden reference).
Result expected(const m::Config& cfg, const Txn& t);
// The input beats of a transaction (replaces `out`).
void beats_of(const Txn& t, std::vector<Beat>& out);

struct RunOpts {
  uint64_t seed = 1;          // drives bubbles, backpressure and reset times
  double bubble = 0.0;        // probability of no new input beat in a cycle
  double stall = 0.0;         // probability of out_ready_i = 0 in a cycle
  double reset_rate = 0.0;    // probability per cycle of an asynchronous reset
  uint64_t max_idle = 10000;  // cycles without any handshake before "hang"
};

struct RunReport {
  bool ok = true;
  std::string message;        // first mismatch (empty when ok)
  uint64_t results = 0;       // results compared
  uint64_t cycles = 0;
  uint64_t resets = 0;
  uint64_t terminate_pulses = 0;
  uint64_t dropped = 0;       // transactions lost to resets (not compared)
  uint64_t in_stall_cycles = 0;  // cycles with in_valid_i = 1 and in_ready_o = 0
};

class Harness {
 public:
  // `name` names the FST file (kept, path printed, on a mismatch).
  explicit Harness(const std::string& name, bool trace = true);
  ~Harness();
  // Configuration registers; held stable during run() (idle in between).
  void set_config(const m::Config& cfg);
  RunReport run(const std::vector<Txn>& txns, const RunOpts& opts);
  std::string keep_wave();  // keep the waveform, return its path
  // Drives one raw beat (legal or not) until accepted, output always ready.
  // For protocol-assertion tests; no result checking.
  void send_raw(const Beat& b);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  m::Config cur_cfg_;
};

// Constrained-random stimulus.
m::Config random_config(std::mt19937_64& rng);
std::vector<Txn> random_txns(std::mt19937_64& rng, int n);
// Moves T_s / T_d onto distances the transactions produce (exact ties and
// ties + 1), so both sides of every comparison are exercised.
void thresholds_on_data(std::mt19937_64& rng, m::Config& cfg, const std::vector<Txn>& txns);

}  // namespace specvla::tb::sp
