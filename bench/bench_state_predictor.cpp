// bench_state_predictor: cost of the host entry points the controller calls per
// control step (sp::verify, sp::predict_state, the float references) and the
// Verilator throughput of rtl/state_predictor.v. Every figure is the median of
// --reps repetitions. Prints figures; asserts nothing about speed (it reports
// RTL-vs-model mismatches, which must be 0).
#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_common.hpp"
#include "specvla/state_predictor.hpp"
#include "state_predictor_configs.hpp"
#include "state_predictor_harness.hpp"

namespace sp = specvla::sp;
namespace h = specvla::tb::sp;
using Clock = std::chrono::steady_clock;

namespace {
using specvla::bench::median;

// Median over reps of nanoseconds per call of f(i), i = 0..calls-1.
template <class F>
double ns_per_call(int reps, int calls, F&& f) {
  std::vector<double> v;
  uint64_t sink = 0;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < calls; ++i) sink += f(i);
    v.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / calls);
  }
  if (sink == 42) fmt::print(" ");  // keep the results alive
  return median(v);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"state predictor benchmark"};
  int reps = 7, calls = 200000, rtl_txns = 20000;
  app.add_option("--reps", reps, "repetitions (median reported)")->check(CLI::PositiveNumber);
  app.add_option("--calls", calls, "model calls per repetition")->check(CLI::PositiveNumber);
  app.add_option("--rtl-txns", rtl_txns, "transactions per RTL repetition")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const sp::RealConfig rc = h::example_config();
  const sp::Config cfg = sp::Config::from_real(rc);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int N = 1024;
  std::vector<std::array<double, 7>> pa(N), ea(N);
  std::vector<std::array<double, 3>> grip(N);
  std::vector<std::vector<std::array<double, 3>>> objs4(N), objs16(N);
  for (int i = 0; i < N; ++i) {
    for (int k = 0; k < 7; ++k) {
      pa[i][k] = rc.a_high[k] * u(rng);
      ea[i][k] = rc.a_high[k] * u(rng);
    }
    grip[i] = {u(rng), u(rng), u(rng)};
    for (int j = 0; j < 16; ++j) {
      const std::array<double, 3> o{u(rng), u(rng), u(rng)};
      if (j < 4) objs4[i].push_back(o);
      objs16[i].push_back(o);
    }
  }
  const int m = N - 1;
  fmt::print("model (median of {} x {} calls):\n", reps, calls);
  fmt::print("  sp::verify                       {:8.1f} ns/call\n",
             ns_per_call(reps, calls, [&](int i) { return sp::verify(cfg, pa[i & m], ea[i & m]).dist_raw; }));
  fmt::print("  sp::verify_distance_float        {:8.1f} ns/call\n", ns_per_call(reps, calls, [&](int i) {
               return static_cast<uint64_t>(sp::verify_distance_float(rc, pa[i & m], ea[i & m]) > rc.t_s);
             }));
  for (const auto* set : {&objs4, &objs16}) {
    const size_t n = (*set)[0].size();
    fmt::print("  sp::predict_state ({:2} objects)   {:8.1f} ns/call\n", n, ns_per_call(reps, calls, [&](int i) {
                 return sp::predict_state(cfg, -1, grip[i & m], (*set)[i & m]).min_dist_raw;
               }));
    fmt::print("  sp::predict_state_float ({:2} obj) {:8.1f} ns/call\n", n, ns_per_call(reps, calls, [&](int i) {
                 return static_cast<uint64_t>(sp::predict_state_float(rc, -1, grip[i & m], (*set)[i & m]));
               }));
  }

  // Verilator co-simulation (no trace), random traffic with no stalls.
  std::vector<double> cps, rps;
  uint64_t mism = 0, cycles = 0;
  for (int r = 0; r < reps; ++r) {
    std::mt19937_64 srng(r + 1);
    sp::Config c = h::random_config(srng);
    const auto txns = h::random_txns(srng, rtl_txns);
    h::thresholds_on_data(srng, c, txns);
    h::Harness hw("bench_state_predictor", false);
    hw.set_config(c);
    const auto t0 = Clock::now();
    const auto rep = hw.run(txns, {});
    const double dt = specvla::bench::seconds_between(t0, Clock::now());
    mism += !rep.ok;
    cycles = rep.cycles;
    cps.push_back(static_cast<double>(rep.cycles) / dt);
    rps.push_back(static_cast<double>(rep.results) / dt);
  }
  fmt::print("RTL (Verilator, harness included, median of {} runs of {} transactions, {} cycles each):\n", reps,
             rtl_txns, cycles);
  fmt::print("  {:.3g} cycles/s, {:.3g} results/s, mismatching runs: {}\n", median(cps), median(rps), mism);
  return mism == 0 ? 0 : 1;
}
