// Shared pieces of every Verilator harness: replayable seeds (tb_seeds.hpp),
// port bit access (tb_bits.hpp), FST waveforms that are kept only when a test fails, and a clock/reset driver.
//
//   SPECVLA_SEED=<n>   run exactly this seed (printed by every randomized test)
//   SPECVLA_SEEDS=<k>  number of seeds for multi-seed tests (default per test)
//   SPECVLA_WAVES=1    keep the FST waveform even when the test passes
//   SPECVLA_WAVE_DIR   where waveforms go (default: <build>/waves)
//   SPECVLA_XSEED=<n>  seed of the random initial values of every register and
//                      memory without reset (Verilated with --x-initial unique;
//                      default 1, printed by every Dut; 0 = all zeros)
//   SPECVLA_COVERAGE_DIR  coverage build only (-DSPECVLA_COVERAGE=ON, make coverage):
//                      where each process writes its merged coverage counts
//                      (default: <build>/coverage)
#pragma once
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <verilated.h>
#include <verilated_fst_c.h>
#if SPECVLA_COVERAGE
#include <unistd.h>

#include <fstream>
#include <unordered_map>
#include <verilated_cov.h>
#endif

#include "tb_bits.hpp"
#include "tb_seeds.hpp"

namespace specvla::tb {

inline std::filesystem::path wave_dir() {
#ifdef SPECVLA_BUILD_DIR
  const std::string dflt = std::string(SPECVLA_BUILD_DIR) + "/waves";
#else
  const std::string dflt = "waves";
#endif
  return env_or("SPECVLA_WAVE_DIR", dflt);
}

#if SPECVLA_COVERAGE
// Coverage counts of every Dut of this process, summed per coverage point and
// written once, at exit, to <SPECVLA_COVERAGE_DIR>/cov-<pid>.dat (Verilator's
// format, read by verilator_coverage and scripts/coverage_report.py). A
// context's counters live in its model, so each Dut hands its counts over
// before the model goes; one file per process instead of one per Dut keeps the
// coverage run to a few hundred files. A function-local static: it must
// outlive every Dut, and only the process exit may write it.
class CoverageSink {
 public:
  static CoverageSink& get() {
    static CoverageSink sink;
    return sink;
  }
  void add(VerilatedContext& ctx) {
    const auto tmp = dir_ / fmt::format(".tmp-{}.dat", ::getpid());
    ctx.coveragep()->write(tmp.c_str());
    std::ifstream in(tmp);
    std::string line;
    while (std::getline(in, line)) {
      const auto end = line.rfind('\'');
      if (line.rfind("C '", 0) != 0 || end < 3) continue;
      counts_[line.substr(2, end - 1)] += std::stoull(line.substr(end + 1));
    }
    std::filesystem::remove(tmp);
  }
  CoverageSink(const CoverageSink&) = delete;
  CoverageSink& operator=(const CoverageSink&) = delete;
  ~CoverageSink() {
    if (counts_.empty()) return;
    std::ofstream out(dir_ / fmt::format("cov-{}.dat", ::getpid()));
    out << "# SystemC::Coverage-3\n";
    for (const auto& [key, n] : counts_) out << "C " << key << ' ' << n << '\n';
  }

 private:
  CoverageSink() : dir_(env_or("SPECVLA_COVERAGE_DIR", std::string(SPECVLA_BUILD_DIR) + "/coverage")) {
    std::filesystem::create_directories(dir_);
  }
  std::filesystem::path dir_;
  std::unordered_map<std::string, uint64_t> counts_;
};
#endif

// The x-initial seed of this process (SPECVLA_XSEED, default 1).
inline uint64_t x_seed() { return parse_u64(env_or("SPECVLA_XSEED", "1"), "SPECVLA_XSEED"); }

// Owns a Verilated model, its context and an FST trace. The trace is written to
// <wave_dir>/<name>.fst while the test runs; call keep() on a mismatch (the path
// is printed), otherwise the file is deleted at destruction unless SPECVLA_WAVES=1.
// Tracing costs simulation speed and disk: long random runs construct with
// trace=false and, on a mismatch, replay the same seed with trace=true (runs are
// deterministic), so the waveform still exists for every failure.
template <class Model>
class Dut {
 public:
  explicit Dut(const std::string& name, bool trace = true) : name_(name) {
    ctx_ = std::make_unique<VerilatedContext>();
    // Unreset state starts random (seeded), not zero, so a design that reads a
    // register before writing it differs between x-seeds. Must precede the model.
    const uint64_t xs = x_seed();
    ctx_->randReset(xs == 0 ? 0 : 2);
    ctx_->randSeed(static_cast<int>(xs & 0x7fffffff));
    announce_x_seed(xs);
    ctx_->traceEverOn(trace);
    m_ = std::make_unique<Model>(ctx_.get(), "dut");
    // Enter reset with a real falling edge of rst_ni. Verilator takes the port
    // values of the first eval() as the previous ones, so a reset asserted
    // before it is no edge: the registers would keep their random initial
    // values until the first clock edge, where checks that are not gated by
    // reset would see them. Reset stays asserted until reset() releases it.
    m_->clk_i = 0;
    m_->rst_ni = 1;
    m_->eval();
    m_->rst_ni = 0;
    m_->eval();
    if (trace) {
      std::filesystem::create_directories(wave_dir());
      path_ = wave_dir() / (name + ".fst");
      fst_ = std::make_unique<VerilatedFstC>();
      m_->trace(fst_.get(), 99);
      fst_->open(path_.c_str());
    }
    keep_ = env_or("SPECVLA_WAVES", "0") == "1";
  }
  ~Dut() {
    // Verilator 5.006 unregisters a model's scopes through the thread's current
    // context; make it ours, or destroying Duts out of construction order hangs.
    Verilated::threadContextp(ctx_.get());
    if (fst_) fst_->close();
    m_->final();
#if SPECVLA_COVERAGE
    CoverageSink::get().add(*ctx_);
#endif
    if (fst_ && !keep_) std::filesystem::remove(path_);
  }
  Model* operator->() { return m_.get(); }
  Model& m() { return *m_; }
  uint64_t cycle() const { return cycle_; }

  // Settle combinational logic with the current inputs (clock low).
  void eval() { model_eval(); }
  // One full clock cycle: rising edge, then falling edge. Inputs must be set
  // before calling; outputs sampled after it reflect the new state.
  // Without a waveform the falling edge is not evaluated: the RTL has no
  // negedge-clock or clock-level logic, and the next eval() (after the
  // harness has set the inputs) sees the falling edge anyway. That saves one
  // of the three evaluations per cycle (Verilator evaluates the logic that
  // depends on inputs at every eval() call).
  void tick() {
    m_->clk_i = 1;
    model_eval();
    dump(2 * cycle_ + 1);
    m_->clk_i = 0;
    if (fst_) {
      model_eval();
      dump(2 * cycle_ + 2);
    }
    ++cycle_;
  }
  // Benchmarks: the thread CPU time spent inside the model's eval() (the
  // Verilated code alone, apart from the harness around it). Off by default.
  // A CPU clock read costs about 1 us here, so this is meant for models whose
  // eval costs far more (bench_top's paper-size top). The cost of the clock
  // reads themselves (an empty interval, the minimum of 64) is subtracted
  // from every timed eval.
  void measure_eval(bool on) {
    measure_ = on;
    clock_ns_ = INT64_MAX;
    for (int i = 0; on && i < 64; ++i) {
      const int64_t t0 = thread_cpu_ns();
      clock_ns_ = std::min(clock_ns_, thread_cpu_ns() - t0);
    }
  }
  double eval_cpu_seconds() const { return static_cast<double>(eval_ns_) * 1e-9; }
  // Asynchronous active-low reset held for `cycles` clock cycles.
  void reset(int cycles = 2) {
    m_->rst_ni = 0;
    m_->eval();
    for (int i = 0; i < cycles; ++i) tick();
    m_->rst_ni = 1;
    m_->eval();
  }
  // Keep the waveform of this run and return its path (for the failure message).
  std::string keep() {
    keep_ = true;
    if (fst_) fst_->flush();
    return path_.string();
  }

 private:
  // Once per process and model type: the x-seed goes with the test seeds into the log.
  static void announce_x_seed(uint64_t xs) {
    static bool done = false;
    if (done) return;
    done = true;
    fmt::print(stderr, "x-initial seed {} (replay: SPECVLA_XSEED={})\n", xs, xs);
  }
  void dump(uint64_t t) {
    if (fst_) fst_->dump(t);
  }
  static int64_t thread_cpu_ns() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return int64_t{ts.tv_sec} * 1000000000 + ts.tv_nsec;
  }
  void model_eval() {
    if (!measure_) {
      m_->eval();
      return;
    }
    const int64_t t0 = thread_cpu_ns();
    m_->eval();
    eval_ns_ += std::max<int64_t>(0, thread_cpu_ns() - t0 - clock_ns_);
  }
  std::string name_;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Model> m_;
  std::unique_ptr<VerilatedFstC> fst_;
  std::filesystem::path path_;
  bool keep_ = false;
  bool measure_ = false;
  int64_t eval_ns_ = 0, clock_ns_ = 0;
  uint64_t cycle_ = 0;
};

}  // namespace specvla::tb
