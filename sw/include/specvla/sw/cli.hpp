// specvla_eval's command line (docs/sw.md "CLI"): options, the --config file and
// their merge, as a library function so tests and the fuzz target
// (fuzz/fuzz_config.cpp) exercise exactly what the command runs.
#pragma once
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "specvla/sw/config.hpp"

namespace specvla::sw {

struct EvalCli {
  EvalConfig cfg;
  bool no_plots = false;
  bool calibration_only = false;
  int trace_rows = 0, trace_cols = 0;  // 0 = all
};

// Parses argv (argv[0] is the program name), reads the --config file (its keys
// first, explicit options override them), splits --suite / --modes and
// validates everything. No other file system access: the caller checks --out
// and --trace. Returns the settings, or nullopt with `exit_code` set when the
// command must stop: --help (0, help text on `out`), a CLI11 parse error
// (CLI11's code and message on `err`), a ConfigError (2, "specvla_eval: error:
// ..." on `err`).
std::optional<EvalCli> parse_eval_cli(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err,
                                      int& exit_code);

}  // namespace specvla::sw
