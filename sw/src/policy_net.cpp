// The learned policy: forward passes, weights file, differential quantized path
// (policy_net.hpp; training is in policy_train.cpp).
#include "specvla/sw/policy_net.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "specvla/fixed.hpp"
#include "specvla/params.hpp"
#include "specvla/sw/policy.hpp"

#ifndef SPECVLA_SOURCE_DIR
#define SPECVLA_SOURCE_DIR "."
#endif

namespace specvla::sw {

using nlohmann::json;

namespace {
double half_range(const ActionBounds& b, int d) { return 0.5 * (b.high[d] - b.low[d]); }
double mid_range(const ActionBounds& b, int d) { return 0.5 * (b.high[d] + b.low[d]); }

Action denormalize(const double* y, const ActionBounds& b) {
  Action a;
  for (int d = 0; d < ACTION_DIMS; ++d)
    a.v[d] = std::clamp(mid_range(b, d) + half_range(b, d) * y[d], b.low[d], b.high[d]);
  return a;
}

void check_inputs(const PolicyWeights& w, const FeatureFrame& f, const std::vector<double>& s) {
  if (f.rows != w.shape.rows || f.cols != w.shape.cols || f.data.size() != size_t(f.rows) * f.cols)
    throw std::invalid_argument(fmt::format("policy ({}) built for {}x{} frames got {}x{} ({} values)", w.suite,
                                            w.shape.rows, w.shape.cols, f.rows, f.cols, f.data.size()));
  if (static_cast<int>(s.size()) != w.shape.state)
    throw std::invalid_argument(
        fmt::format("policy ({}) expects {} state values, got {}", w.suite, w.shape.state, s.size()));
  for (double v : f.data)
    if (!std::isfinite(v)) throw std::invalid_argument("policy: feature frame contains NaN/inf");
  for (double v : s)
    if (!std::isfinite(v)) throw std::invalid_argument("policy: state contains NaN/inf");
}

// Layer shapes (in x out) of a policy shape.
std::array<std::pair<int, int>, POLICY_LAYERS> layer_dims(const PolicyShape& s) {
  return {{{s.cols, s.tok}, {s.tok, s.tok}, {s.head_in(), s.hidden}, {s.hidden, s.hidden},
           {s.hidden, ACTION_DIMS * s.L}}};
}
}  // namespace

std::vector<LinearShape> svla_policy_layers(const PolicyShape& s) {
  return {{s.rows, s.cols, s.tok},
          {s.rows, s.tok, s.tok},
          {1, s.head_in(), s.hidden},
          {1, s.hidden, s.hidden},
          {1, s.hidden, ACTION_DIMS}};
}

const std::array<const char*, POLICY_LAYERS>& policy_layer_names() {
  static const std::array<const char*, POLICY_LAYERS> n{"t1", "t2", "h1", "h2", "out"};
  return n;
}

void PolicyShape::validate() const {
  if (rows < 1 || cols < 1 || cols % param::BLOCK != 0 || tok < 1 || state < 1 || hidden < 1 || L < 1 || L > 64 ||
      tok > 4096 || hidden > 4096)
    throw std::invalid_argument(fmt::format("bad policy shape: frame {}x{} (cols a multiple of {}), tok {}, state {}, "
                                            "hidden {}, L {} (1..64)",
                                            rows, cols, param::BLOCK, tok, state, hidden, L));
}

PolicyLayer PolicyLayer::from_float(const Eigen::MatrixXf& w, const Eigen::RowVectorXf& b) {
  PolicyLayer l;
  l.frac = quantize_weights(w.cast<double>(), l.w, l.wr);
  l.b = b.cast<double>();
  return l;
}

std::vector<Action> policy_chunk(const PolicyWeights& w, const FeatureFrame& f, const std::vector<double>& state,
                                 int L) {
  if (L < 1 || L > w.shape.L)
    throw std::invalid_argument(
        fmt::format("policy ({}) predicts 1..{} actions per chunk, {} requested", w.suite, w.shape.L, L));
  check_inputs(w, f, state);
  const auto& ly = w.layers;
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> x(f.data.data(), f.rows,
                                                                                                    f.cols);
  const Eigen::MatrixXd a1 = ((x * ly[0].wr).rowwise() + ly[0].b).cwiseMax(0.0);
  const Eigen::MatrixXd a2 = ((a1 * ly[1].wr).rowwise() + ly[1].b).cwiseMax(0.0);
  Eigen::RowVectorXd z0(w.shape.head_in());
  z0 << a2.colwise().mean(), Eigen::Map<const Eigen::RowVectorXd>(state.data(), w.shape.state);
  const Eigen::RowVectorXd z1 = (z0 * ly[2].wr + ly[2].b).cwiseMax(0.0);
  const Eigen::RowVectorXd z2 = (z1 * ly[3].wr + ly[3].b).cwiseMax(0.0);
  const Eigen::RowVectorXd y = z2 * ly[4].wr.leftCols(ACTION_DIMS * L) + ly[4].b.head(ACTION_DIMS * L);
  std::vector<Action> out;
  for (int k = 0; k < L; ++k) out.push_back(denormalize(y.data() + ACTION_DIMS * k, w.bounds));
  return out;
}

// ---- Weights file ----------------------------------------------------------------

uint64_t fnv1a64(const void* data, size_t n, uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

std::string policy_regen_command() { return "build/bin/specvla_train --out sw/data/policy.bin"; }

std::string default_policy_path() {
  if (const char* p = std::getenv("SPECVLA_POLICY"); p && *p) return p;
  return std::string(SPECVLA_SOURCE_DIR) + "/sw/data/policy.bin";
}

namespace {
constexpr const char* kMagic = "SPECVLA_POLICY 1";

void put_bytes(std::string& out, const void* p, size_t n) { out.append(static_cast<const char*>(p), n); }

json bounds_json(const ActionBounds& b) { return {{"low", b.low}, {"high", b.high}}; }
}  // namespace

void save_policy_file(const std::string& path, const PolicyFile& f) {
  std::string payload;
  json suites = json::array();
  for (const auto& [name, w] : f.suites) {
    json s{{"suite", name},
           {"shape", {{"rows", w->shape.rows}, {"cols", w->shape.cols}, {"tok", w->shape.tok},
                      {"state", w->shape.state}, {"hidden", w->shape.hidden}, {"L", w->shape.L}}},
           {"bounds", bounds_json(w->bounds)},
           {"offset", payload.size()},
           {"info", w->info}};
    json fr = json::array();
    for (const auto& l : w->layers) {
      fr.push_back(l.frac);
      put_bytes(payload, l.w.data(), sizeof(int16_t) * static_cast<size_t>(l.w.size()));
      put_bytes(payload, l.b.data(), sizeof(double) * static_cast<size_t>(l.b.size()));
    }
    s["frac"] = fr;
    suites.push_back(s);
  }
  json h{{"format", "specvla learned policy weights (docs/sw.md \"Learned policy\")"},
         {"command", f.command},
         {"suites", suites},
         {"payload_bytes", payload.size()},
         {"payload_fnv1a64", fmt::format("{:016x}", fnv1a64(payload.data(), payload.size()))}};
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (!o) throw PolicyFileError(fmt::format("cannot write '{}'", tmp));
    o << kMagic << "\n" << h.dump() << "\n";
    o.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    if (!o) throw PolicyFileError(fmt::format("write to '{}' failed", tmp));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw PolicyFileError(fmt::format("cannot rename '{}' to '{}'", tmp, path));
}

PolicyFile load_policy_file(const std::string& path) {
  auto fail = [&](const std::string& why) {
    return PolicyFileError(fmt::format("policy weights '{}': {}; regenerate them with '{}' (docs/sw.md \"Learned "
                                       "policy\") or point --policy / $SPECVLA_POLICY at a valid file",
                                       path, why, policy_regen_command()));
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("cannot open the file");
  std::string magic, header;
  std::getline(in, magic);
  if (magic != kMagic) throw fail(fmt::format("not a policy file (first line '{}', expected '{}')", magic.substr(0, 40), kMagic));
  std::getline(in, header);
  json h;
  try {
    h = json::parse(header);
  } catch (const std::exception& e) {
    throw fail(std::string("malformed JSON header: ") + e.what());
  }
  std::string payload((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PolicyFile f;
  try {
    f.command = h.at("command").get<std::string>();
    const size_t n = h.at("payload_bytes").get<size_t>();
    if (payload.size() != n) throw fail(fmt::format("payload is {} bytes, the header says {} (truncated?)", payload.size(), n));
    const std::string want = h.at("payload_fnv1a64").get<std::string>();
    const std::string got = fmt::format("{:016x}", fnv1a64(payload.data(), payload.size()));
    if (want != got) throw fail(fmt::format("hash mismatch (FNV-1a 64 {} , header {}): the file is corrupted", got, want));
    f.hash = got;
    for (const auto& s : h.at("suites")) {
      auto w = std::make_shared<PolicyWeights>();
      w->suite = s.at("suite").get<std::string>();
      const json& sh = s.at("shape");
      w->shape = PolicyShape{sh.at("rows"), sh.at("cols"), sh.at("tok"), sh.at("state"), sh.at("hidden"), sh.at("L")};
      try {
        w->shape.validate();
      } catch (const std::exception& e) {
        throw fail(fmt::format("suite {}: {}", w->suite, e.what()));
      }
      w->bounds.low = s.at("bounds").at("low").get<std::array<double, ACTION_DIMS>>();
      w->bounds.high = s.at("bounds").at("high").get<std::array<double, ACTION_DIMS>>();
      w->info = s.value("info", json::object());
      size_t off = s.at("offset").get<size_t>();
      const auto fr = s.at("frac").get<std::vector<int>>();
      if (fr.size() != POLICY_LAYERS) throw fail(fmt::format("suite {}: {} layers, expected {}", w->suite, fr.size(), POLICY_LAYERS));
      const auto dims = layer_dims(w->shape);
      for (int l = 0; l < POLICY_LAYERS; ++l) {
        const auto [in_d, out_d] = dims[l];
        const size_t wb = sizeof(int16_t) * size_t(in_d) * out_d, bb = sizeof(double) * size_t(out_d);
        if (off + wb + bb > payload.size())
          throw fail(fmt::format("suite {} layer {} ({}x{}) runs past the payload (wrong shape)", w->suite,
                                 policy_layer_names()[l], in_d, out_d));
        PolicyLayer& L = w->layers[l];
        L.frac = fr[l];
        L.w.resize(in_d, out_d);
        std::memcpy(L.w.data(), payload.data() + off, wb);
        off += wb;
        L.b.resize(out_d);
        std::memcpy(L.b.data(), payload.data() + off, bb);
        off += bb;
        L.wr = L.w.cast<double>() * std::ldexp(1.0, -L.frac);
        for (int i = 0; i < out_d; ++i)
          if (!std::isfinite(L.b(i))) throw fail(fmt::format("suite {} layer {}: non-finite bias", w->suite, policy_layer_names()[l]));
      }
      f.suites[w->suite] = w;
    }
  } catch (const PolicyFileError&) {
    throw;
  } catch (const std::exception& e) {
    throw fail(std::string("malformed header: ") + e.what());
  }
  if (f.suites.empty()) throw fail("no suites in the file");
  return f;
}

// ---- Differential path -------------------------------------------------------------

double DiffFrameStats::frac(const std::array<int64_t, POLICY_LAYERS>& part) const {
  int64_t n = 0, p = 0;
  for (int l = 0; l < POLICY_LAYERS; ++l) n += zero[l] + low[l] + high[l], p += part[l];
  return n > 0 ? static_cast<double>(p) / n : 0.0;
}

DiffPolicy::DiffPolicy(std::shared_ptr<const PolicyWeights> w, const DiffConfig& cfg) : w_(std::move(w)), cfg_(cfg) {
  if (!w_) throw std::invalid_argument("DiffPolicy: no weights");
  if (!(cfg.t_z >= 0) || !(cfg.t_h >= cfg.t_z) || !std::isfinite(cfg.t_h))
    throw std::invalid_argument(fmt::format("DiffPolicy: need 0 <= T_z ({}) <= T_h ({})", cfg.t_z, cfg.t_h));
  const QuantStep qs = choose_quant_step(cfg.quant_step);
  pcfg_ = PreprocConfig{encode_tz(cfg.t_z), encode_th(cfg.t_h), qs.m, qs.sh};
  check_config(pcfg_, true);
}

void DiffPolicy::reset() { have_prev_ = false; }

void DiffPolicy::layer(int idx, const FeatMat& x, bool dense, int out_cols, DiffFrameStats* st) {
  const PolicyLayer& L = w_->layers[idx];
  LayerState& s = ls_[idx];
  if (dense) {
    s.y = (x.cast<double>() / 256.0) * L.wr.leftCols(out_cols);
    s.y.rowwise() += L.b.head(out_cols);
    s.xhat = x;
    return;
  }
  const QuantizedResidual qr = quantize_residual(x, s.xhat, pcfg_);
  const double scale = quant_step(pcfg_) * std::ldexp(1.0, -L.frac);
  const double step_fixed = quant_step(pcfg_) * 256.0;  // codes -> Q7.8 units
  const auto t = accumulate_residual(qr, L.w, out_cols, scale, s.y, &s.xhat, step_fixed);
  if (st) st->zero[idx] += t[0], st->low[idx] += t[1], st->high[idx] += t[2];
}

Action DiffPolicy::first_action(const FeatureFrame& f, const std::vector<double>& state, DiffFrameStats* st) {
  const PolicyWeights& w = *w_;
  check_inputs(w, f, state);
  const bool dense = !have_prev_;
  if (st) *st = DiffFrameStats{}, st->dense = dense;
  layer(0, frame_to_fixed(f), dense, w.shape.tok, st);
  layer(1, relu_fixed(ls_[0].y), dense, w.shape.tok, st);
  // Mean pooling over the tokens of ReLU(t2), then the state: the head's input row.
  const Eigen::RowVectorXd pooled = ls_[1].y.cwiseMax(0.0).colwise().mean();
  FeatMat z0(1, w.shape.head_in());
  for (int j = 0; j < w.shape.tok; ++j) z0(0, j) = feature_to_fixed(pooled(j));
  for (int j = 0; j < w.shape.state; ++j) z0(0, w.shape.tok + j) = feature_to_fixed(state[static_cast<size_t>(j)]);
  layer(2, z0, dense, w.shape.hidden, st);
  layer(3, relu_fixed(ls_[2].y), dense, w.shape.hidden, st);
  layer(4, relu_fixed(ls_[3].y), dense, ACTION_DIMS, st);  // only the first action's outputs
  have_prev_ = true;
  return denormalize(ls_[4].y.data(), w.bounds);
}

// ---- Dataflow adapters -------------------------------------------------------------

std::vector<Action> LearnedVla::predict_chunk(const TaskEnv& env, int L) {
  const Observation o = env.observe();
  return policy_chunk(*w_, env.features(), env.policy_state(o), L);
}

Action LearnedVla::fresh_action(const TaskEnv& env) const {
  const Observation o = env.observe();
  return policy_chunk(*w_, env.features(), env.policy_state(o), 1).front();
}

Action LearnedSVla::expected_action(const TaskEnv& env) {
  const int64_t step = env.observe_true().step;
  if (step == last_step_) return last_;
  if (last_step_ < 0 || step < last_step_ || step == 0) net_.reset();
  const Observation o = env.observe();
  last_ = net_.first_action(env.features(), env.policy_state(o), &stats_);
  last_step_ = step;
  return last_;
}

}  // namespace specvla::sw
