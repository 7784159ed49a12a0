#pragma once
// The exit codes of every mindstep program (components, tools, benchmarks' drivers), so that a
// launcher, a batch script or CI tells a mistake in what was asked for from a failure of the run:
//   0  success (or --help / --version)
//   1  runtime failure: the run started and did not succeed (robot fell, stream lost, I/O error,
//      out of memory)
//   2  bad input: a configuration, model, scene, plan or data file, or a --set value, is wrong;
//      the message names the file and key or field
//   3  bad command line: unknown option, missing argument, malformed option value

#include <stdexcept>
#include <string>

namespace mindstep::common {

enum ExitCode : int {
  kExitOk = 0,
  kExitRuntime = 1,
  kExitBadInput = 2,
  kExitUsage = 3,
};

/// An input the user supplied that cannot be used: a configuration, data, model or plan file (the
/// message names the file and the field). Exit code 2. common::ConfigError and eeg::EegFileError
/// are the two kinds.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A malformed command-line value found after option parsing (e.g. "--eye 1,2"): exit code 3.
class UsageError : public std::invalid_argument {
 public:
  explicit UsageError(const std::string& what) : std::invalid_argument(what) {}
};

/// CLI11's App::exit(e) returns 0 for --help/--version and its own codes (105, 106, ...) for
/// parse errors; every mindstep program maps those to kExitUsage.
inline int usage_exit_code(int cli11_code) { return cli11_code == 0 ? kExitOk : kExitUsage; }

}  // namespace mindstep::common
