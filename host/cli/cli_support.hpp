// cli_support.hpp — what every `attsim` verb shares: failing with a one-line reason, loading a scenario.
//
// Contract 3 (docs/contracts.md): exit status 0 on success, non-zero with a one-line reason on stderr
// otherwise. A verb fails by calling fail(), which prints "attsim <verb>: <reason>" and unwinds to
// main() through VerbExit, whose exit status main() returns.
#pragma once

#include <string>

#include "scenario/scenario.hpp"

namespace attsim::cli {

/// Exit status of a run that worked but whose result is out of tolerance (compare, converge).
inline constexpr int kExitOutOfTolerance = 2;

/// Exit status of bad input or a failed run.
inline constexpr int kExitFailure = 1;

/// Thrown by end_verb() and fail(): main() catches it and exits with exit_code.
struct VerbExit {
  int exit_code;  //!< the process's exit status
};

/// Ends the verb with exit_code, what went wrong already said (on stderr, or by another MPI rank).
[[noreturn]] void end_verb(int exit_code);

/// Prints "attsim <verb>: <reason>" on stderr and ends the verb with exit_code.
[[noreturn]] void fail(const std::string& verb, const std::string& reason, int exit_code = kExitFailure);

/// The scenario at `path`, or the built-in default when `path` is empty; fails with the loader's message.
host::Scenario load_scenario_or_fail(const std::string& verb, const std::string& path);

}  // namespace attsim::cli
