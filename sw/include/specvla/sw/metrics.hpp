// Aggregates of a configuration's episodes (docs/sw.md "Metrics").
#pragma once
#include <array>
#include <string>
#include <vector>

#include "specvla/sw/dataflow.hpp"

namespace specvla::sw {

struct Summary {
  std::string suite, mode;
  int episodes = 0;
  double success_rate = 0;       // %
  double per_action_ms = 0;      // total wall time / committed actions
  double speedup_vs_v1 = 0;      // filled by add_speedups(); 0 when no v1 of the suite
  double eff_action_len = 0;     // committed actions / completed VLA inferences
  double rollback_pct = 0;       // rollbacks / committed actions, %
  double rollback_complex_pct = 0;  // same over the longer half of the episodes (by committed actions)
  double reject_pct = 0;         // rejected / verified, %
  double active_pct = 0;         // active / (active + inactive), %
  double path_m = 0;             // mean gripper path per episode, metres
  double steps = 0;              // mean robot steps per episode (incl. reverse motions)
  double actions = 0;            // mean committed actions per episode
  double vla_calls = 0;          // mean per episode
  double energy_per_action_j = 0;
  std::array<double, NUM_RESOURCES> busy_pct{}, wasted_pct{}, idle_pct{};  // of wall time
  std::array<bool, NUM_RESOURCES> present{};
  double block_zero = 0, block_low = 0, block_high = 0;
};

Summary summarize(const std::string& suite, Mode mode, const std::vector<EpisodeStats>& eps);
// Sets speedup_vs_v1 of every summary from the v1 summary of the same suite.
void add_speedups(std::vector<Summary>& s);
// Latency change of configuration b against a (negative = faster), %.
double latency_change_pct(const Summary& a, const Summary& b);

}  // namespace specvla::sw
