// preproc_demo: a generated feature sequence with temporal redundancy (static
// background, a moving bright patch, a slowly drifting band, small noise) runs
// through the golden model and the Verilated preprocessing module (LANES = 8,
// the paper's configuration). Prints per-frame block statistics (zero / low /
// high), the reconstruction error against the double-precision reference, and
// the RTL-vs-model mismatch count. Exits non-zero on any mismatch or bad option.
// --json FILE also writes the totals for the demo report (docs/sw.md).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "Vpreproc_l8.h"
#include "preproc_harness.hpp"
#include "preproc_stim.hpp"
#include "specvla/fixed.hpp"
#include "specvla/preproc.hpp"

using namespace specvla;

namespace {
struct Options {
  int frames = 8, rows = 256, cols = 256, motion = 8;
  double tz = 0.2, th = 2.0;  // paper's thresholds, feature units (block sums)
  double qstep = 1.0 / 32;    // quantization step, feature units per code
  double noise = 0.002, stall = 0.0;
  uint64_t seed = 1;
  std::string json_out;
};

// Writes through a temporary file renamed into place, so a reader never sees half a file.
void write_json(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << j.dump(1) << "\n";
    if (!f.flush()) {
      std::remove(tmp.c_str());
      throw std::runtime_error(fmt::format("cannot write '{}'", tmp));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}'", tmp, path));
  }
}

void validate(const Options& o) {
  auto bad = [](const std::string& m) { throw std::invalid_argument(m); };
  if (o.frames < 1 || o.frames > 1000) bad(fmt::format("--frames {} must be in 1..1000", o.frames));
  if (o.rows < 1 || o.rows > 65536) bad(fmt::format("--rows {} must be in 1..65536", o.rows));
  if (o.cols < 1 || o.cols > 131072) bad(fmt::format("--cols {} must be in 1..131072", o.cols));
  if (static_cast<int64_t>(o.rows) * o.cols > (int64_t{1} << 24)) bad("--rows x --cols must be at most 2^24 elements");
  if (!std::isfinite(o.tz) || o.tz < 0) bad(fmt::format("--tz {} must be finite and >= 0", o.tz));
  if (!std::isfinite(o.th) || o.th < 0) bad(fmt::format("--th {} must be finite and >= 0", o.th));
  if (o.tz > o.th) bad(fmt::format("--tz {} is above --th {} (need T_z <= T_h)", o.tz, o.th));
  if (!std::isfinite(o.qstep) || o.qstep <= 0) bad(fmt::format("--step {} must be finite and > 0", o.qstep));
  if (!std::isfinite(o.noise) || o.noise < 0) bad(fmt::format("--noise {} must be finite and >= 0", o.noise));
  if (!std::isfinite(o.stall) || o.stall < 0 || o.stall >= 1) bad(fmt::format("--stall {} must be in [0, 1)", o.stall));
  if (o.motion < 0) bad(fmt::format("--motion {} must be >= 0", o.motion));
}
}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"SpecVLA preprocessing module demo: golden model vs RTL (LANES = 8) on a generated feature sequence"};
  app.add_option("--frames", o.frames, "number of frames (the first one is processed against a zero frame)");
  app.add_option("--rows", o.rows, "rows (tokens) per frame");
  app.add_option("--cols", o.cols, "columns (channels) per frame; padded to a multiple of 32");
  app.add_option("--tz", o.tz, "zero threshold t_z on the block sum of |dX|, feature units");
  app.add_option("--th", o.th, "high threshold t_h, feature units");
  app.add_option("--step", o.qstep, "quantization step, feature units per code");
  app.add_option("--motion", o.motion, "columns the bright patch moves per frame");
  app.add_option("--noise", o.noise, "std of the per-frame feature noise, feature units");
  app.add_option("--stall", o.stall, "probability of output backpressure per lane and cycle");
  app.add_option("--seed", o.seed, "seed of the noise and of the backpressure");
  app.add_option("--json", o.json_out, "also write the totals as JSON to this file (read by scripts/report.py)");
  try {
    app.parse(argc, argv);
    validate(o);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "preproc_demo: error: {}\n", e.what());
    return 2;
  }

  try {
    const QuantStep qs = choose_quant_step(o.qstep);
    const PreprocConfig cfg{encode_tz(o.tz), encode_th(o.th), qs.m, qs.sh};
    check_config(cfg, true);
    const double s = quant_step(cfg);
    tb::SceneSpec sc;
    sc.frames = o.frames;
    sc.rows = o.rows;
    sc.cols = o.cols;
    sc.step = o.motion;
    sc.noise = o.noise;
    sc.seed = o.seed;
    const std::vector<RealMat> seq = tb::moving_patch_scene(sc);

    constexpr int lanes = 8;
    tb::PreprocHarness<Vpreproc_l8> h("preproc_demo", lanes, false);
    h.set_config(cfg);
    std::mt19937_64 rng(o.seed);

    fmt::print("preproc_demo: {} frames of {} x {} (K padded to {}), LANES = {}\n", o.frames, o.rows, o.cols,
               padded_cols(o.cols), lanes);
    fmt::print("  t_z = {} -> T_z = {}, t_h = {} -> T_h = {}, step {} -> M = {}, SH = {} (s = {:.6g})\n", o.tz, cfg.tz,
               o.th, cfg.th, o.qstep, cfg.qm, cfg.qsh, s);
    fmt::print("{:>5} {:>8} {:>7} {:>7} {:>7} {:>8} {:>11} {:>11} {:>10} {:>9} {:>10}\n", "frame", "blocks", "zero%",
               "low%", "high%", "beats", "max|err|", "rms err", "float max", "cycles", "mismatch");
    const RealMat zero = RealMat::Zero(o.rows, o.cols);
    PreprocStats tot;
    double sq = 0, fsq = 0;
    int64_t mismatches = 0, cycles = 0, beats = 0;
    for (int f = 0; f < o.frames; ++f) {
      const RealMat& prev_f = f == 0 ? zero : seq[f - 1];
      const FeatMat cur = tb::to_fixed(seq[f]), prev = tb::to_fixed(prev_f);
      const QuantizedResidual qr = quantize_residual(cur, prev, cfg);
      const auto exp = condense(qr, lanes);
      const PreprocStats st = stats(qr, cfg, seq[f], prev_f, o.tz, o.th, o.qstep);
      const tb::RunResult r = h.run(tb::lane_inputs(cur, prev, lanes), tb::Traffic{0.0, o.stall}, rng,
                                    200 + 40 * static_cast<uint64_t>(st.blocks() + st.payload_beats()));
      int64_t frame_mm = 0, frame_beats = 0;
      for (int l = 0; l < lanes; ++l) {
        frame_beats += static_cast<int64_t>(exp[l].size());
        const size_t n = std::max(exp[l].size(), r.got[l].size());
        for (size_t i = 0; i < n; ++i) {
          const bool same = i < exp[l].size() && i < r.got[l].size() && exp[l][i] == r.got[l][i];
          if (same) continue;
          if (frame_mm == 0 && mismatches == 0)
            fmt::print("  first mismatch: frame {} lane {} beat {}\n    expected {}\n    got      {}\n", f, l, i,
                       i < exp[l].size() ? to_string(exp[l][i]) : "(nothing)",
                       i < r.got[l].size() ? to_string(r.got[l][i]) : "(nothing)");
          ++frame_mm;
        }
      }
      if (r.timeout || !r.protocol.empty()) ++frame_mm;
      mismatches += frame_mm;
      cycles += static_cast<int64_t>(r.cycles);
      beats += frame_beats;
      const double n_el = static_cast<double>(qr.rows) * qr.cols;
      sq += st.rms_err * st.rms_err * n_el;
      fsq += st.float_rms_err * st.float_rms_err * n_el;
      tot.zero += st.zero;
      tot.low += st.low;
      tot.high += st.high;
      tot.max_abs_err = std::max(tot.max_abs_err, st.max_abs_err);
      tot.float_max_abs_err = std::max(tot.float_max_abs_err, st.float_max_abs_err);
      tot.class_disagree += st.class_disagree;
      fmt::print("{:>5} {:>8} {:>7.2f} {:>7.2f} {:>7.2f} {:>8} {:>11.6f} {:>11.6f} {:>10.6f} {:>9} {:>10}\n", f,
                 st.blocks(), 100 * st.frac(st.zero), 100 * st.frac(st.low), 100 * st.frac(st.high), frame_beats,
                 st.max_abs_err, st.rms_err, st.float_max_abs_err, r.cycles, frame_mm);
    }
    const double n_tot = static_cast<double>(o.frames) * o.rows * padded_cols(o.cols);
    fmt::print("total: {} blocks, zero {:.2f}%, low {:.2f}%, high {:.2f}%, {} beats ({:.3f} per block)\n",
               tot.blocks(), 100 * tot.frac(tot.zero), 100 * tot.frac(tot.low), 100 * tot.frac(tot.high), beats,
               static_cast<double>(beats) / static_cast<double>(tot.blocks()));
    fmt::print("reconstruction error vs double reference: max {:.6f}, rms {:.6f} (double-path quantization alone: "
               "max {:.6f}, rms {:.6f}); {} blocks classed differently from the double reference\n",
               tot.max_abs_err, std::sqrt(sq / n_tot), tot.float_max_abs_err, std::sqrt(fsq / n_tot),
               tot.class_disagree);
    fmt::print("RTL: {} cycles for {} blocks on {} lanes ({:.3f} blocks/cycle); RTL-vs-model mismatches: {}\n", cycles,
               tot.blocks(), lanes, static_cast<double>(tot.blocks()) / static_cast<double>(cycles), mismatches);
    if (!o.json_out.empty())
      write_json(o.json_out, {{"frames", o.frames}, {"rows", o.rows}, {"cols", o.cols}, {"lanes", lanes},
                              {"tz", o.tz}, {"th", o.th}, {"blocks", tot.blocks()}, {"zero", tot.zero},
                              {"low", tot.low}, {"high", tot.high}, {"beats", beats},
                              {"max_abs_err", tot.max_abs_err}, {"rms_err", std::sqrt(sq / n_tot)},
                              {"float_max_abs_err", tot.float_max_abs_err}, {"float_rms_err", std::sqrt(fsq / n_tot)},
                              {"class_disagree", tot.class_disagree}, {"cycles", cycles},
                              {"mismatches", mismatches}});
    return mismatches == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "preproc_demo: error: {}\n", e.what());
    return 2;
  }
}
