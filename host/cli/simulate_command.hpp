// simulate_command.hpp — `attsim simulate`: its options and the verb (simulate_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

namespace attsim::cli {

/// What `attsim simulate` was given, with the defaults of an omitted option.
struct SimulateOptions {
  std::string scenario;  //!< file, or "" for the default
  std::string output;    //!< CSV path, or "" for stdout
  bool quiet = false;    //!< no progress bar
};

/// Runs `attsim simulate` as `o` says.
void run_simulate(const SimulateOptions& o);

}  // namespace attsim::cli
