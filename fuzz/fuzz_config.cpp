// Fuzz target: specvla_eval's settings, i.e. the --config JSON parser
// (sw/src/config.cpp, parse_config_text + validate) and the command line
// (sw/src/cli.cpp, parse_eval_cli, the function specvla_eval's main calls).
// Contract: bad input gives ConfigError (JSON) or a non-zero exit code with a
// message (CLI); any other exception, a crash, a sanitizer report or a leak is
// a bug.
//
// Input: the JSON text up to the first NUL byte, then the command-line
// arguments separated by NUL bytes. A "--config" argument is dropped (the
// JSON part is the config file; the target never touches the file system).
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

#include "specvla/sw/cli.hpp"
#include "specvla/sw/config.hpp"

namespace {

struct NullBuf : std::streambuf {
  int overflow(int c) override { return c; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const size_t nul = in.find('\0');
  const std::string json = in.substr(0, nul);
  try {
    specvla::sw::EvalConfig cfg;
    specvla::sw::parse_config_text(json, "<fuzz>", cfg);
    specvla::sw::validate(cfg);
  } catch (const specvla::sw::ConfigError&) {
    // rejected with a message
  }
  if (nul == std::string::npos) return 0;
  std::vector<std::string> argv{"specvla_eval"};
  for (size_t p = nul + 1; p <= in.size();) {
    size_t e = in.find('\0', p);
    if (e == std::string::npos) e = in.size();
    argv.push_back(in.substr(p, e - p));
    p = e + 1;
  }
  for (size_t i = 1; i < argv.size(); ++i)
    if (argv[i].rfind("--config", 0) == 0) argv[i] = "--no-plots";
  NullBuf nb;
  std::ostream null_out(&nb);
  int rc = 0;
  const auto cli = specvla::sw::parse_eval_cli(argv, null_out, null_out, rc);
  (void)cli;  // accepted or refused with an exit code and a message: both fine
  return 0;
}
