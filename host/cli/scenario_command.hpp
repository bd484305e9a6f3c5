// scenario_command.hpp — `attsim scenario`: its options and the verb (scenario_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

namespace attsim::cli {

/// What `attsim scenario` was given (one of the two).
struct ScenarioOptions {
  bool print_default = false;  //!< print the built-in default as a TOML file
  std::string check;           //!< a file to load, validate and print back as read, or ""
};

/// Runs `attsim scenario` as `o` says.
void run_scenario(const ScenarioOptions& o);

}  // namespace attsim::cli
