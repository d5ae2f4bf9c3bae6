// specvla_train: trains the learned policy (VLA stand-in and, on the
// differential quantized datapath, the sVLA) by behaviour cloning with DAgger
// from the scripted expert, one network per suite, and writes the weights file
// (docs/sw.md "Learned policy"). Deterministic for a seed.
#include <chrono>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "specvla/sw/env.hpp"
#include "specvla/sw/policy_net.hpp"

using namespace specvla::sw;

int main(int argc, char** argv) {
  CLI::App app{"specvla_train: behaviour cloning + DAgger of the learned policy from the scripted expert; writes "
               "the weights file specvla_eval loads (docs/sw.md \"Learned policy\")"};
  // Options given on the command line override train_defaults(suite), the
  // per-suite settings the shipped weights were made with.
  TrainConfig cfg;
  std::string out = "sw/data/policy.bin", suites_opt = "all";
  bool quiet = false, show_defaults = false;
  std::vector<std::string> merge;
  std::string chunk_targets, merge_command;
  app.add_option("--out", out, "weights file to write (temp file + rename)");
  app.add_option("--suite", suites_opt, "comma-separated suites or 'all'");
  app.add_option("--seed", cfg.seed, "training seed");
  app.add_option("--demo-episodes", cfg.demo_episodes, "expert episodes (round 0)");
  app.add_option("--dagger-rounds", cfg.dagger_rounds, "DAgger rounds");
  app.add_option("--dagger-episodes", cfg.dagger_episodes, "policy episodes per DAgger round");
  app.add_option("--epochs", cfg.epochs, "epochs after each round");
  app.add_option("--batch", cfg.batch, "minibatch size");
  app.add_option("--lr", cfg.lr, "Adam learning rate");
  app.add_option("--lr-final", cfg.lr_final, "learning rate at a round's last epoch, fraction of --lr (linear decay)");
  app.add_option("--max-samples", cfg.max_samples, "cap of the aggregated data set");
  app.add_option("--tok", cfg.shape.tok, "token trunk width");
  app.add_option("--hidden", cfg.shape.hidden, "head width");
  app.add_option("--eval-episodes", cfg.eval_episodes, "closed-loop evaluation episodes after training");
  app.add_option("--eval-cap", cfg.eval_cap,
                 "step cap of those episodes (default: the evaluation's cap; 0: the environment's own)");
  app.add_option("--chunk-targets", chunk_targets,
                 "later chunk entries against the expert's 'plan' or the states the rollout 'visited'")
      ->check(CLI::IsMember({"plan", "visited"}));
  app.add_option("--dagger-replan", cfg.dagger_replan,
                 "open-loop chunk length of every second DAgger episode (the others re-plan every step; 1 = all)");
  app.add_option("--first-weight", cfg.first_weight, "loss weight of the head's first action (x its schedule weight)");
  app.add_option("--quant-noise", cfg.quant_noise,
                 "half-width of uniform noise on the layer inputs during training (feature units; 0 = none)");
  app.add_flag("--defaults", show_defaults, "print each suite's settings (after the options given) and exit");
  app.add_flag("-q,--quiet", quiet, "no per-epoch log");
  app.add_option("--merge", merge, "instead of training: combine these weights files (e.g. per-suite runs) into --out");
  app.add_option("--command", merge_command,
                 "with --merge: the regeneration command to record (default: the parts' commands joined by ' ; ')");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  // The settings of one suite: its defaults with every option given applied.
  auto config_for = [&](const std::string& suite) {
    TrainConfig c = train_defaults(suite);
    auto given = [&](const char* o) { return app.count(o) > 0; };
    if (given("--seed")) c.seed = cfg.seed;
    if (given("--demo-episodes")) c.demo_episodes = cfg.demo_episodes;
    if (given("--dagger-rounds")) c.dagger_rounds = cfg.dagger_rounds;
    if (given("--dagger-episodes")) c.dagger_episodes = cfg.dagger_episodes;
    if (given("--epochs")) c.epochs = cfg.epochs;
    if (given("--batch")) c.batch = cfg.batch;
    if (given("--lr")) c.lr = cfg.lr;
    if (given("--lr-final")) c.lr_final = cfg.lr_final;
    if (given("--max-samples")) c.max_samples = cfg.max_samples;
    if (given("--tok")) c.shape.tok = cfg.shape.tok;
    if (given("--hidden")) c.shape.hidden = cfg.shape.hidden;
    if (given("--eval-episodes")) c.eval_episodes = cfg.eval_episodes;
    if (given("--eval-cap")) c.eval_cap = cfg.eval_cap;
    if (given("--chunk-targets")) c.visited_targets = chunk_targets == "visited";
    if (given("--dagger-replan")) c.dagger_replan = cfg.dagger_replan;
    if (given("--first-weight")) c.first_weight = cfg.first_weight;
    if (given("--quant-noise")) c.quant_noise = cfg.quant_noise;
    c.validate();
    return c;
  };
  try {
    cfg.validate();
    if (!merge_command.empty() && merge.empty()) {
      fmt::print(stderr, "specvla_train: error: --command is only meaningful with --merge\n");
      return 2;
    }
    if (!merge.empty()) {
      PolicyFile f;
      for (const auto& m : merge) {
        const PolicyFile part = load_policy_file(m);
        f.command += (f.command.empty() ? "" : " ; ") + part.command;
        for (const auto& [k, v] : part.suites) f.suites[k] = v;
      }
      if (!merge_command.empty()) f.command = merge_command;
      save_policy_file(out, f);
      fmt::print("merged {} files ({} suites) into {}\n", merge.size(), load_policy_file(out).suites.size(), out);
      return 0;
    }
    std::vector<std::string> suites;
    if (suites_opt == "all") {
      suites = suite_names();
    } else {
      std::stringstream ss(suites_opt);
      for (std::string s; std::getline(ss, s, ',');)
        if (!s.empty()) suites.push_back(s);
    }
    for (const auto& s : suites) make_env(s), config_for(s);  // unknown names and bad settings fail first
    if (show_defaults) {
      for (const auto& s : suites) {
        const TrainConfig c = config_for(s);
        fmt::print("{:<22} seed {} demo {} dagger {} x {} epochs {} batch {} lr {} -> x{} max_samples {} tok {} hidden {} "
                   "chunk targets {} eval {} episodes at cap {}\n",
                   s, c.seed, c.demo_episodes, c.dagger_rounds, c.dagger_episodes, c.epochs, c.batch, c.lr, c.lr_final,
                   c.max_samples, c.shape.tok, c.shape.hidden, c.visited_targets ? "visited" : "plan",
                   c.eval_episodes, c.eval_cap);
      }
      return 0;
    }
    std::ostringstream cmd;
    for (int i = 0; i < argc; ++i) cmd << (i ? " " : "") << argv[i];
    PolicyFile f;
    f.command = cmd.str();
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& s : suites) {
      TrainReport rep;
      const TrainLog log = [&](const std::string& m) {
        if (!quiet) fmt::print(stderr, "{}\n", m);
      };
      const TrainConfig c = config_for(s);
      auto w = train_policy(s, c, &rep, log);
      fmt::print("{:<22} {:>6} samples  loss {:.5f} -> {:.5f}  closed-loop success {:5.1f} % one action per "
                 "inference, {:5.1f} % chunks of 8 ({} episodes, cap {})  {:.1f} s\n",
                 s, rep.samples, rep.loss.front(), rep.loss.back(), rep.success, rep.success_chunk8, rep.eval_episodes,
                 c.eval_cap, rep.seconds);
      f.suites[s] = w;
    }
    save_policy_file(out, f);
    const PolicyFile back = load_policy_file(out);  // verifies the hash and shapes as specvla_eval will
    fmt::print("wrote {} ({} suites) in {:.1f} s\n", out, back.suites.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "specvla_train: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "specvla_train: error: {}\n", e.what());
    return 1;
  }
}
