// bench_env: per-frame cost of the host-software world (docs/sw.md): one
// environment step with the expert (kinematic, or MuJoCo physics with --env mujoco), the scene rendering + patch embedding, the
// sVLA's quantized and float forward passes, the readout fit, and trace write /
// read throughput. Every figure is the median of --reps repetitions of an
// expert episode. Prints figures; asserts nothing about speed. BENCH_ENV_KEEP=1
// keeps the last trace file (its path is printed) for inspection.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_common.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/policy.hpp"
#include "specvla/sw/trace.hpp"

using namespace specvla::sw;
using Clock = std::chrono::steady_clock;
using specvla::bench::median;
using specvla::bench::seconds_between;

int main(int argc, char** argv) {
  CLI::App app{"bench_env: environment, features, sVLA and trace throughput"};
  std::string suite = "libero_goal", backend = "kinematic";
  int reps = 5, rows = 64, cols = 256, hidden = 256;
  app.add_option("--suite", suite, "task suite")->capture_default_str();
  app.add_option("--env", backend, "environment backend: kinematic or mujoco")->capture_default_str();
  app.add_option("--reps", reps, "repetitions (episodes)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--rows", rows, "feature rows")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--cols", cols, "feature columns (multiple of 32)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--hidden", hidden, "sVLA hidden width")->capture_default_str()->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    EnvOptions o;
    o.features.rows = rows;
    o.features.cols = cols;
    o.backend = backend;
    auto env = make_env(suite, o);
    SvlaConfig cfg;
    cfg.hidden = hidden;
    const auto f0 = Clock::now();
    auto w = fit_svla(*env, cfg, 3, 0, 1000000);
    const double fit_s = seconds_between(f0, Clock::now());
    std::vector<double> step_us, feat_ms, q_ms, f_ms, wr_mbs, rd_mbs;
    const std::string path =
        (std::filesystem::temp_directory_path() / fmt::format("bench_env_{}.trace", ::getpid())).string();
    int frames = 0;
    for (int r = 0; r < reps; ++r) {
      env->reset(static_cast<uint64_t>(r + 1));
      SvlaNet net(w, cfg);
      double ts = 0, tf = 0, tq = 0, tfl = 0;
      int n = 0;
      TraceHeader h = trace_header_for(*env, cfg, static_cast<uint64_t>(r + 1));
      std::vector<TraceStep> steps;
      while (!env->done()) {
        auto t0 = Clock::now();
        const FeatureFrame f = env->features();
        auto t1 = Clock::now();
        const Observation ob = env->observe();
        const Action q = net.forward_quantized(f, ob);
        auto t2 = Clock::now();
        net.forward_float(f, ob);
        auto t3 = Clock::now();
        TraceStep s;
        s.step = ob.step, s.observed = ob, s.truth = env->observe_true(), s.expected = q;
        s.set_features(f);
        steps.push_back(std::move(s));
        auto t4 = Clock::now();
        const Action a = env->expert_action();
        env->step(a);
        auto t5 = Clock::now();
        tf += seconds_between(t0, t1), tq += seconds_between(t1, t2), tfl += seconds_between(t2, t3);
        ts += seconds_between(t4, t5);
        ++n;
      }
      frames += n;
      step_us.push_back(1e6 * ts / n), feat_ms.push_back(1e3 * tf / n);
      q_ms.push_back(1e3 * tq / n), f_ms.push_back(1e3 * tfl / n);
      auto w0 = Clock::now();
      {
        TraceWriter tw(path, h);
        for (const auto& tws : trace_weights(*w)) tw.add_weights(tws);
        for (const auto& s : steps) tw.add_step(s);
        tw.close();
      }
      auto w1 = Clock::now();
      const Trace t = read_trace(path);
      auto w2 = Clock::now();
      const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
      wr_mbs.push_back(mb / seconds_between(w0, w1));
      rd_mbs.push_back(mb / seconds_between(w1, w2));
      if (t.steps.size() != steps.size()) throw std::runtime_error("trace round trip lost steps");
    }
    if (!std::getenv("BENCH_ENV_KEEP")) std::remove(path.c_str());
    else fmt::print("kept {}\n", path);
    fmt::print("bench_env: suite {}, env {}, frames {}x{}, hidden {}, {} episodes ({} frames), medians over episodes\n",
               suite, backend, rows, cols, hidden, reps, frames);
    const double us = median(step_us);
    // Bound: the control period (real-time factor 1 at 20 Hz).
    fmt::print("  expert action + {:<9} step   {:8.2f} us/step = {:.0f} steps/s ({:.0f}x real time at {:.0f} Hz)\n",
               backend, us, 1e6 / us, 1e6 / us * env->control_period(), 1.0 / env->control_period());
    fmt::print("  render + embed features          {:8.3f} ms/frame\n", median(feat_ms));
    fmt::print("  sVLA quantized forward (2 layers){:8.3f} ms/frame\n", median(q_ms));
    fmt::print("  sVLA float twin forward          {:8.3f} ms/frame\n", median(f_ms));
    fmt::print("  readout fit (3 demo episodes)    {:8.2f} s (one run)\n", fit_s);
    fmt::print("  trace write                      {:8.1f} MB/s\n", median(wr_mbs));
    fmt::print("  trace read + validate            {:8.1f} MB/s\n", median(rd_mbs));
  } catch (const std::exception& e) {
    fmt::print(stderr, "bench_env: {}\n", e.what());
    return 1;
  }
  return 0;
}
