#include "specvla/top_plan.hpp"

#include <stdexcept>

namespace specvla::top {

PlanChoice choose_plan(const std::vector<LayerPlan>& cands, const std::function<perf::LayerTiming(const LayerPlan&)>& time) {
  if (cands.empty()) throw std::invalid_argument("plan: no candidate plan");
  PlanChoice best;
  auto bytes = [](const perf::LayerTiming& t) { return t.dram_read_bytes + t.dram_write_bytes; };
  for (const LayerPlan& p : cands) {
    const perf::LayerTiming t = time(p);
    const bool better = best.candidates == 0 || t.cycles < best.timing.cycles ||
                        (t.cycles == best.timing.cycles && bytes(t) < bytes(best.timing));
    if (better) {
      best.plan = p;
      best.timing = t;
    }
    ++best.candidates;
  }
  return best;
}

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
