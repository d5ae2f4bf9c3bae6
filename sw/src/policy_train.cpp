// Behaviour cloning with DAgger from the scripted expert (policy_net.hpp,
// docs/sw.md "Learned policy"). Deterministic for a seed: the environment, the
// initialisation, the minibatch order and the DAgger mixing all draw from
// seeded xoshiro streams; Eigen's float GEMMs run single-threaded.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "specvla/fixed.hpp"
#include "specvla/sw/config.hpp"
#include "specvla/sw/env.hpp"
#include "specvla/sw/policy_net.hpp"
#include "specvla/sw/rng.hpp"

namespace specvla::sw {

void TrainConfig::validate() const {
  shape.validate();
  if (demo_episodes < 1 || dagger_rounds < 0 || dagger_episodes < 0 || epochs < 1 || batch < 1 || !(lr > 0) ||
      !(lr_final > 0) || !(lr_final <= 1) || max_samples < batch || perturb < 0 || eval_episodes < 0 || eval_cap < 0 ||
      dagger_replan < 1 || !(first_weight > 0) || !std::isfinite(first_weight) || !(quant_noise >= 0) ||
      !std::isfinite(quant_noise))
    throw std::invalid_argument(
        "bad training configuration (counts must be positive, lr > 0, 0 < lr_final <= 1, max_samples >= batch, "
        "eval_cap >= 0, dagger_replan >= 1, first_weight > 0, quant_noise >= 0)");
}

namespace {

using MatF = Eigen::MatrixXf;
using RowF = Eigen::RowVectorXf;

struct Sample {
  FeatMat frame;             // Q7.8, what the hardware sees
  std::vector<float> state;  // policy_state
  std::vector<float> target; // L x 7 normalized expert plan
  bool expert = true;        // from an expert rollout (kept when the cap is hit)
};

struct Param {
  MatF w, gw, m, v;
};

// The trainable network in float.
struct Net {
  PolicyShape sh;
  std::array<Param, POLICY_LAYERS> W, B;  // B: 1 x out
  int t = 0;
  void init(Rng& r) {
    const std::array<std::pair<int, int>, POLICY_LAYERS> d{
        {{sh.cols, sh.tok}, {sh.tok, sh.tok}, {sh.head_in(), sh.hidden}, {sh.hidden, sh.hidden},
         {sh.hidden, ACTION_DIMS * sh.L}}};
    for (int l = 0; l < POLICY_LAYERS; ++l) {
      const double s = l == POLICY_LAYERS - 1 ? 0.5 / std::sqrt(d[l].first) : std::sqrt(2.0 / d[l].first);  // He
      W[l].w.resize(d[l].first, d[l].second);
      for (int i = 0; i < W[l].w.size(); ++i) W[l].w.data()[i] = static_cast<float>(r.normal(0.0, s));
      B[l].w = MatF::Zero(1, d[l].second);
      for (Param* p : {&W[l], &B[l]}) {
        p->gw = MatF::Zero(p->w.rows(), p->w.cols());
        p->m = p->gw;
        p->v = p->gw;
      }
    }
  }
  void adam(double lr) {
    ++t;
    const float b1 = 0.9f, b2 = 0.999f, eps = 1e-8f;
    const float c1 = 1.0f - std::pow(b1, static_cast<float>(t)), c2 = 1.0f - std::pow(b2, static_cast<float>(t));
    for (int l = 0; l < POLICY_LAYERS; ++l)
      for (Param* p : {&W[l], &B[l]}) {
        p->m = b1 * p->m + (1 - b1) * p->gw;
        p->v = b2 * p->v + (1 - b2) * p->gw.cwiseProduct(p->gw);
        p->w.array() -= static_cast<float>(lr) * (p->m.array() / c1) / ((p->v.array() / c2).sqrt() + eps);
      }
  }
  // One minibatch: forward, loss, gradients into gw. Returns the loss.
  // noise > 0: uniform noise of that half-width on the inputs of layers 1-4 (TrainConfig::quant_noise),
  // drawn from `nr` (a stream of its own, so noise 0 leaves every other draw unchanged).
  double step(const std::vector<const Sample*>& batch, const RowF& dim_w, double noise, Rng& nr) {
    const int Bn = static_cast<int>(batch.size()), R = sh.rows;
    MatF X(Bn * R, sh.cols), S(Bn, sh.state), T(Bn, ACTION_DIMS * sh.L);
    for (int b = 0; b < Bn; ++b) {
      X.middleRows(b * R, R) = batch[b]->frame.cast<float>() / 256.0f;
      S.row(b) = Eigen::Map<const RowF>(batch[b]->state.data(), sh.state);
      T.row(b) = Eigen::Map<const RowF>(batch[b]->target.data(), ACTION_DIMS * sh.L);
    }
    auto lin = [&](const MatF& x, int l) { return MatF((x * W[l].w).rowwise() + B[l].w.row(0)); };
    auto noisy = [&](MatF m) {
      if (noise > 0)
        for (int i = 0; i < m.size(); ++i) m.data()[i] += static_cast<float>(nr.uniform(-noise, noise));
      return m;
    };
    // R*: the ReLU outputs (their masks gate the gradients); A1, Z0-Z2: what the next layer sees.
    const MatF R1 = lin(X, 0).cwiseMax(0.0f);
    const MatF A1 = noisy(R1);
    const MatF A2 = lin(A1, 1).cwiseMax(0.0f);
    MatF P(Bn, sh.tok);
    for (int b = 0; b < Bn; ++b) P.row(b) = A2.middleRows(b * R, R).colwise().mean();
    MatF Z0(Bn, sh.head_in());
    Z0 << P, S;
    Z0 = noisy(Z0);
    const MatF R3 = lin(Z0, 2).cwiseMax(0.0f);
    const MatF Z1 = noisy(R3);
    const MatF R4 = lin(Z1, 3).cwiseMax(0.0f);
    const MatF Z2 = noisy(R4);
    const MatF Y = lin(Z2, 4);
    const MatF E = Y - T;
    const MatF dY = ((E.array().rowwise() * dim_w.array()) * (2.0f / static_cast<float>(Bn))).matrix();
    const double loss = (E.array().square().rowwise() * dim_w.array()).sum() / Bn;
    auto back = [&](int l, const MatF& x, const MatF& dy) {
      W[l].gw = x.transpose() * dy;
      B[l].gw = dy.colwise().sum();
    };
    back(4, Z2, dY);
    MatF dZ2 = (dY * W[4].w.transpose()).cwiseProduct((R4.array() > 0).cast<float>().matrix());
    back(3, Z1, dZ2);
    MatF dZ1 = (dZ2 * W[3].w.transpose()).cwiseProduct((R3.array() > 0).cast<float>().matrix());
    back(2, Z0, dZ1);
    const MatF dZ0 = dZ1 * W[2].w.transpose();
    MatF dA2(Bn * R, sh.tok);
    for (int b = 0; b < Bn; ++b)
      dA2.middleRows(b * R, R) = (dZ0.row(b).leftCols(sh.tok) / static_cast<float>(R)).replicate(R, 1);
    dA2 = dA2.cwiseProduct((A2.array() > 0).cast<float>().matrix());
    back(1, A1, dA2);
    const MatF dA1 = (dA2 * W[1].w.transpose()).cwiseProduct((R1.array() > 0).cast<float>().matrix());
    back(0, X, dA1);
    return loss;
  }
  std::shared_ptr<PolicyWeights> export_weights(const std::string& suite, const ActionBounds& b) const {
    auto w = std::make_shared<PolicyWeights>();
    w->suite = suite;
    w->shape = sh;
    w->bounds = b;
    for (int l = 0; l < POLICY_LAYERS; ++l) w->layers[l] = PolicyLayer::from_float(W[l].w, B[l].w.row(0));
    return w;
  }
};

std::vector<float> normalized_plan(const std::vector<Action>& plan, const ActionBounds& b) {
  std::vector<float> t;
  for (const Action& a : plan)
    for (int d = 0; d < ACTION_DIMS; ++d)
      t.push_back(static_cast<float>((a.v[d] - 0.5 * (b.high[d] + b.low[d])) / (0.5 * (b.high[d] - b.low[d]))));
  return t;
}

Sample make_sample(const TaskEnv& env, int L, bool expert) {
  Sample s;
  const FeatureFrame f = env.features();
  s.frame.resize(f.rows, f.cols);
  for (int i = 0; i < f.rows * f.cols; ++i) s.frame.data()[i] = feature_to_fixed(f.data[static_cast<size_t>(i)]);
  const Observation o = env.observe();
  for (double v : env.policy_state(o)) s.state.push_back(static_cast<float>(v));
  s.target = normalized_plan(env.expert_plan(env.observe_true(), L), env.bounds());
  s.expert = expert;
  return s;
}

// Chunk consistency (TrainConfig::visited_targets): entry k of the sample at step t of one episode
// (data[first..]) becomes the first entry of the sample at step t + k, the expert's label at the
// state the rollout reached; entries past the episode's end keep the expert's plan.
void retarget_visited(std::vector<Sample>& data, size_t first, int L) {
  const size_t n = data.size();
  for (size_t t = first; t < n; ++t)
    for (int k = 1; k < L && t + static_cast<size_t>(k) < n; ++k)
      std::copy_n(data[t + static_cast<size_t>(k)].target.begin(), ACTION_DIMS,
                  data[t].target.begin() + static_cast<std::ptrdiff_t>(k) * ACTION_DIMS);
}

EnvOptions train_env_options(int perturb, int cap = 0) {
  EnvOptions o;
  o.perturb_count = perturb;
  o.step_cap = cap;
  return o;
}

}  // namespace

double policy_success(const PolicyWeights& w, int episodes, uint64_t seed, int perturb, int replan, int cap) {
  if (episodes < 1) return 0;
  auto env = make_env(w.suite, train_env_options(perturb, cap));
  int ok = 0;
  for (int e = 0; e < episodes; ++e) {
    env->reset(seed + static_cast<uint64_t>(e));
    std::vector<Action> chunk;
    size_t idx = 0;
    while (!env->done()) {
      if (idx >= chunk.size()) {
        chunk = policy_chunk(w, env->features(), env->policy_state(env->observe()), std::min(replan, w.shape.L));
        idx = 0;
      }
      env->step(chunk[idx++]);
    }
    ok += env->success() ? 1 : 0;
  }
  return 100.0 * ok / episodes;
}

std::shared_ptr<PolicyWeights> train_policy(const std::string& suite, const TrainConfig& cfg, TrainReport* rep,
                                            const TrainLog& log) {
  cfg.validate();
  const auto t0 = std::chrono::steady_clock::now();
  auto env = make_env(suite, train_env_options(cfg.perturb));
  env->reset(cfg.seed);
  {
    const FeatureFrame f = env->features();
    if (f.rows != cfg.shape.rows || f.cols != cfg.shape.cols)
      throw std::invalid_argument(fmt::format("train_policy: the environment's frames are {}x{}, the shape says {}x{}",
                                              f.rows, f.cols, cfg.shape.rows, cfg.shape.cols));
    if (static_cast<int>(env->policy_state(env->observe()).size()) != cfg.shape.state)
      throw std::invalid_argument("train_policy: policy_state size differs from the shape's state");
  }
  const ActionBounds bounds = env->bounds();
  Rng rng(hash_seed(cfg.seed, 0x7EA1));
  Net net;
  net.sh = cfg.shape;
  net.init(rng);
  // Loss weights per output: the gripper command (+-1) would dominate the squared
  // error of the small motions otherwise (assumption: a quarter).
  RowF dim_w(ACTION_DIMS * cfg.shape.L);
  // Later chunk actions weigh less (1 / (1 + k / 2), assumption): the first ones
  // drive the closed loop and the verification.
  for (int k = 0; k < cfg.shape.L; ++k)
    for (int d = 0; d < ACTION_DIMS; ++d)
      dim_w(k * ACTION_DIMS + d) = (d == 6 ? 0.25f : 1.0f) / (1.0f + 0.5f * static_cast<float>(k)) *
                                   (k == 0 ? static_cast<float>(cfg.first_weight) : 1.0f);

  std::vector<Sample> data;
  uint64_t ep_seed = cfg.seed * 1000003ULL + 11;  // training seeds: far from the evaluation's (1, 2, ...)
  auto collect = [&](int episodes, double beta, bool policy_round) {
    std::shared_ptr<PolicyWeights> cur;
    if (policy_round) cur = net.export_weights(suite, bounds);
    for (int e = 0; e < episodes; ++e) {
      env->reset(ep_seed++);
      const size_t first = data.size();
      // Half the policy episodes re-predict every step, half execute open-loop
      // chunks of dagger_replan (8: the states a chunked VLA visits).
      const int replan = (e % 2 == 0) ? 1 : cfg.dagger_replan;
      std::vector<Action> chunk;
      size_t idx = 0;
      while (!env->done()) {
        data.push_back(make_sample(*env, cfg.shape.L, !policy_round));
        Action a = env->expert_action();
        if (policy_round) {
          if (idx >= chunk.size()) {
            chunk = policy_chunk(*cur, env->features(), env->policy_state(env->observe()), replan);
            idx = 0;
          }
          const Action p = chunk[idx++];
          if (rng.uniform() >= beta) a = p;
        }
        env->step(a);
      }
      if (cfg.visited_targets) retarget_visited(data, first, cfg.shape.L);
    }
    // Cap: drop the oldest policy samples first (expert demonstrations are kept).
    if (static_cast<int>(data.size()) > cfg.max_samples) {
      const size_t excess = data.size() - static_cast<size_t>(cfg.max_samples);
      size_t dropped = 0;
      std::vector<Sample> kept;
      kept.reserve(static_cast<size_t>(cfg.max_samples));
      for (auto& s : data) {
        if (!s.expert && dropped < excess) {
          ++dropped;
          continue;
        }
        kept.push_back(std::move(s));
      }
      if (kept.size() > static_cast<size_t>(cfg.max_samples)) kept.resize(static_cast<size_t>(cfg.max_samples));
      data = std::move(kept);
    }
  };
  Rng noise_rng(hash_seed(cfg.seed, 0x9015E));
  auto train_epochs = [&](int round) {
    std::vector<size_t> order(data.size());
    std::iota(order.begin(), order.end(), 0);
    for (int ep = 0; ep < cfg.epochs; ++ep) {
      const double frac = cfg.epochs > 1 ? static_cast<double>(ep) / (cfg.epochs - 1) : 1.0;
      const double lr = cfg.lr * (1.0 - (1.0 - cfg.lr_final) * frac);
      for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
      double sum = 0;
      int nb = 0;
      std::vector<const Sample*> batch;
      for (size_t i = 0; i + static_cast<size_t>(cfg.batch) <= order.size(); i += static_cast<size_t>(cfg.batch)) {
        batch.clear();
        for (int j = 0; j < cfg.batch; ++j) batch.push_back(&data[order[i + static_cast<size_t>(j)]]);
        sum += net.step(batch, dim_w, cfg.quant_noise, noise_rng);
        net.adam(lr);
        ++nb;
      }
      const double loss = nb ? sum / nb : 0.0;
      if (rep) rep->loss.push_back(loss);
      if (log) log(fmt::format("{} round {} epoch {}: {} samples, loss {:.5f}", suite, round, ep + 1, data.size(), loss));
    }
  };
  if (rep) *rep = TrainReport{};
  collect(cfg.demo_episodes, 1.0, false);
  train_epochs(0);
  for (int r = 1; r <= cfg.dagger_rounds; ++r) {
    collect(cfg.dagger_episodes, std::pow(0.5, r), true);
    train_epochs(r);
  }
  auto w = net.export_weights(suite, bounds);
  const uint64_t eval_seed = cfg.seed * 7919ULL + 500000007ULL;
  const double succ = policy_success(*w, cfg.eval_episodes, eval_seed, cfg.perturb, 1, cfg.eval_cap);
  const double succ8 = policy_success(*w, cfg.eval_episodes, eval_seed, cfg.perturb, 8, cfg.eval_cap);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  w->info = {{"seed", cfg.seed},
             {"samples", data.size()},
             {"demo_episodes", cfg.demo_episodes},
             {"dagger_rounds", cfg.dagger_rounds},
             {"dagger_episodes", cfg.dagger_episodes},
             {"epochs_per_round", cfg.epochs},
             {"lr", cfg.lr},
             {"lr_final", cfg.lr_final},
             {"max_samples", cfg.max_samples},
             {"final_loss", rep && !rep->loss.empty() ? rep->loss.back() : 0.0},
             {"closed_loop_success_pct", succ},
             {"closed_loop_success_chunk8_pct", succ8},
             {"eval_cap", cfg.eval_cap},
             {"eval_episodes", cfg.eval_episodes},
             {"eval_seed", eval_seed},
             {"perturb", cfg.perturb},
             {"chunk_targets", cfg.visited_targets ? "visited" : "plan"},
             {"dagger_replan", cfg.dagger_replan},
             {"first_weight", cfg.first_weight},
             {"quant_noise", cfg.quant_noise},
             {"train_seconds", secs}};
  if (rep) {
    rep->samples = static_cast<int>(data.size());
    rep->seconds = secs;
    rep->success = succ;
    rep->success_chunk8 = succ8;
    rep->eval_episodes = cfg.eval_episodes;
  }
  return w;
}

TrainConfig train_defaults(const std::string& suite) {
  TrainConfig c;
  // Closed-loop success is measured at the evaluation's step cap (docs/sw.md "Step caps").
  c.eval_cap = paper_step_cap(suite);
  // One recipe for every suite (measured on maniskill_pushcube, docs/sw.md "Learned policy"):
  // 4x more Adam steps per epoch than batch 64 and a decaying rate took it from 5 % to 85 %
  // closed-loop success at about the CPU time of the earlier 40-epoch runs.
  c.demo_episodes = 24;
  c.dagger_rounds = 4;
  c.dagger_episodes = 16;
  c.epochs = 30;
  c.batch = 16;
  c.lr_final = 0.1;
  c.max_samples = 16000;
  // Later chunk entries against the expert's plan: the "visited" targets (TrainConfig) were measured
  // worse on maniskill_pickcube (docs/sw.md "Learned policy"), so no suite uses them by default.
  c.visited_targets = false;
  return c;
}

}  // namespace specvla::sw
