// converge_command.hpp — `attsim converge`: its options and the verb (converge_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

namespace attsim::cli {

/// What `attsim converge` was given, with the defaults of an omitted option.
struct ConvergeOptions {
  std::string scenario;                 //!< file, or "" for the default
  int halvings = 5;                     //!< K
  bool json = false;                    //!< one JSON object on stdout instead of the table
  std::string scalar;                   //!< "", "double" or "float" ("" = the scenario's run.scalar)
  double reference_tolerance = 1e-16;   //!< reference per-step tolerance
  std::string out_dir = "out";          //!< where converge.csv and converge.png go
  bool plot = true;                     //!< draw converge.png
};

/// Runs `attsim converge` as `o` says.
void run_converge(const ConvergeOptions& o);

}  // namespace attsim::cli
