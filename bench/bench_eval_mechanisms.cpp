// bench_eval_mechanisms: the measurements behind two of docs/sw.md's "Remaining gaps"
// explanations, on the shipped learned policy (figures printed, nothing asserted).
//
// 1. Dadu-Corki-like streaming on maniskill_pickcube: the baseline's action schedule
//    (execute a chunk up to its first waypoint, the next chunk predicted from the frame
//    before the segment's last action, its first action dropped as a repeat of the
//    motion in progress; dataflow.cpp corki_segment) against three variants that each
//    change one rule: keep the streamed chunk's first action, re-plan on the fresh
//    frame after the segment, or cut every segment after one action. Success over the
//    evaluation's seeds and cap, and how often a segment ended at a gripper change.
// 2. The quantized sVLA's distance from the float pass per action dimension, in the
//    verifier's units (|float - quantized| / (range sigma), sigma from the policy's own
//    actions as the evaluation computes it), on open-loop chunk-of-8 episodes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "specvla/sw/config.hpp"
#include "specvla/sw/controller.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/metrics.hpp"
#include "specvla/sw/policy_net.hpp"

using namespace specvla::sw;

namespace {

enum class Stream { AsBaseline, KeepFirst, FreshReplan, OneAction };
const char* stream_name(Stream s) {
  switch (s) {
    case Stream::AsBaseline:
      return "as the baseline (stream before the last action, drop its first)";
    case Stream::KeepFirst:
      return "keep the streamed chunk's first action";
    case Stream::FreshReplan:
      return "re-plan on the fresh frame after the segment";
    case Stream::OneAction:
      return "as the baseline, every segment cut after 1 action";
  }
  return "?";
}

void corki(const std::shared_ptr<const PolicyWeights>& wp, const std::string& suite, int episodes, double angle_deg) {
  EnvOptions o;
  o.perturb_count = 2;
  o.step_cap = paper_step_cap(suite);
  auto env = make_env(suite, o);
  LearnedVla vla(wp);
  std::printf("Dadu-Corki-like streaming, %s, %d episodes (seeds 1-%d), cap %d, waypoint angle %.0f deg, L 8:\n",
              suite.c_str(), episodes, episodes, o.step_cap, angle_deg);
  for (Stream var : {Stream::AsBaseline, Stream::KeepFirst, Stream::FreshReplan, Stream::OneAction}) {
    int success = 0;
    long steps = 0, segments = 0, seg_actions = 0, grip_cuts = 0;
    std::string failed_stage;  // sub-tasks completed by each failed episode
    std::string failed_detail;  // per failed episode: segments at a gripper change, steps with the gripper closed
    for (int e = 0; e < episodes; ++e) {
      env->reset(1 + static_cast<uint64_t>(e));
      std::vector<Action> chunk = vla.predict_chunk(*env, 8);
      long ep_segments = 0, ep_grip = 0, ep_closed = 0;
      while (!env->done()) {
        int n = var == Stream::OneAction ? 1 : waypoint_cut(chunk, angle_deg);
        n = std::min<int>(n, static_cast<int>(chunk.size()));
        const bool grip = n < static_cast<int>(chunk.size()) && (chunk[n - 1].v[6] >= 0) != (chunk[n].v[6] >= 0);
        grip_cuts += grip, ep_grip += grip;
        ++segments, ++ep_segments;
        std::vector<Action> next;
        for (int i = 0; i < n && !env->done(); ++i) {
          if (i == n - 1 && var != Stream::FreshReplan) next = vla.predict_chunk(*env, 8);
          ep_closed += chunk[i].v[6] >= 0;
          env->step(chunk[i]);
          ++seg_actions;
        }
        if (env->done()) break;
        if (var == Stream::FreshReplan) next = vla.predict_chunk(*env, 8);
        if ((var == Stream::AsBaseline || var == Stream::OneAction) && next.size() > 1) next.erase(next.begin());
        chunk = std::move(next);
      }
      steps += env->observe().step;
      success += env->success();
      if (!env->success()) {
        failed_stage += (failed_stage.empty() ? "" : ",") + std::to_string(env->stage());
        char buf[160];
        std::snprintf(
            buf, sizeof buf,
            "    seed %d: %ld segments, %.0f %% ending at a gripper change, gripper closed in %.0f %% of %ld steps\n",
            1 + e, ep_segments, 100.0 * double(ep_grip) / double(ep_segments),
            100.0 * double(ep_closed) / double(env->observe().step), static_cast<long>(env->observe().step));
        failed_detail += buf;
      }
    }
    std::printf(
        "  %-64s success %3.0f %%, steps/episode %5.0f, actions/segment %.2f, segments ending at a gripper change "
        "%4.1f %%, sub-tasks done by the failed episodes: %s\n",
        stream_name(var), 100.0 * success / episodes, double(steps) / episodes, double(seg_actions) / double(segments),
        100.0 * double(grip_cuts) / double(segments), failed_stage.empty() ? "-" : failed_stage.c_str());
    if (var == Stream::AsBaseline) std::printf("%s", failed_detail.c_str());
  }
}

void quant_dims(const std::shared_ptr<const PolicyWeights>& wp, const std::string& suite, int episodes, double t_h) {
  EnvOptions o;
  o.perturb_count = 2;
  o.step_cap = paper_step_cap(suite);
  auto env = make_env(suite, o);
  const PolicyWeights& w = *wp;
  EnvOptions so = o;
  so.step_cap = 3 * o.step_cap;  // the evaluation's environment (specvla_eval env_options)
  auto sigma_env = make_env(suite, so);
  const auto sigma = learned_policy_sigma(*sigma_env, w, 8, 4, 1);  // the evaluation's sigma (seed 1, 4 episodes)
  const ActionBounds b = env->bounds();
  std::array<double, ACTION_DIMS> raw{}, weighted{};
  long n = 0;
  for (int e = 0; e < episodes; ++e) {
    env->reset(1 + static_cast<uint64_t>(e));
    DiffPolicy sv(wp, DiffConfig{0.2, t_h, 1.0 / 32});
    std::vector<Action> chunk;
    size_t idx = 0;
    bool first = true;
    while (!env->done()) {
      const FeatureFrame f = env->features();
      const auto st = env->policy_state(env->observe());
      const Action fresh = policy_chunk(w, f, st, 1).front();
      const Action q = sv.first_action(f, st);
      if (!first) {  // the first frame is dense (exact up to rounding)
        for (int k = 0; k < ACTION_DIMS; ++k) {
          const double d = std::abs(fresh.v[k] - q.v[k]) / (b.high[k] - b.low[k]);
          raw[k] += d;
          weighted[k] += d / sigma[k];
        }
        ++n;
      }
      first = false;
      if (idx >= chunk.size()) chunk = policy_chunk(w, f, st, 8), idx = 0;
      env->step(chunk[idx++]);
    }
  }
  double total = 0;
  for (double x : weighted) total += x / double(n);
  std::printf("%s, T_h %.2g: %ld differential frames of %d chunk-of-8 episodes, mean weighted L1 %.2f (T_s 5)\n",
              suite.c_str(), t_h, n, episodes, total);
  static const char* dim[ACTION_DIMS] = {"x", "y", "z", "roll", "pitch", "yaw", "gripper"};
  for (int k = 0; k < ACTION_DIMS; ++k)
    std::printf("  %-8s sigma %.4f  |float - quantized| / range %.5f  -> weighted %.3f (%4.1f %% of the distance)\n",
                dim[k], sigma[k], raw[k] / double(n), weighted[k] / double(n), 100.0 * weighted[k] / double(n) / total);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_eval_mechanisms: measurements behind docs/sw.md's gap explanations (learned policy)"};
  int episodes = 20, quant_episodes = 5;
  double angle = 30;
  std::vector<std::string> quant_suites{"libero_spatial", "maniskill_pickcube", "maniskill_pushcube",
                                        "maniskill_plugcharger"};
  app.add_option("--episodes", episodes, "episodes of each Dadu-Corki-like variant")->check(CLI::PositiveNumber);
  app.add_option("--corki-angle", angle, "waypoint turn angle, degrees (the evaluation's corki_angle_deg)")
      ->check(CLI::Range(1.0, 179.0));
  app.add_option("--quant-episodes", quant_episodes, "episodes per suite of the quantization breakdown")
      ->check(CLI::PositiveNumber);
  app.add_option("--quant-suites", quant_suites, "suites of the quantization breakdown");
  CLI11_PARSE(app, argc, argv);
  try {
    const PolicyFile pf = load_policy_file(default_policy_path());
    std::printf("policy %s (FNV-1a %s)\n\n", default_policy_path().c_str(), pf.hash.c_str());
    corki(pf.suites.at("maniskill_pickcube"), "maniskill_pickcube", episodes, angle);
    std::printf("\n");
    for (const auto& s : quant_suites) {
      const auto it = pf.suites.find(s);
      if (it == pf.suites.end()) throw std::runtime_error("no network for suite '" + s + "' in the policy file");
      quant_dims(it->second, s, quant_episodes, 2.0);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_eval_mechanisms: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
