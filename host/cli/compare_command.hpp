// compare_command.hpp — `attsim compare`: its options and the verb (compare_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

namespace attsim::cli {

/// What `attsim compare` was given, with the defaults of an omitted option.
struct CompareOptions {
  std::string scenario;                 //!< file, or "" for the default
  bool json = false;                    //!< one JSON object on stdout instead of the table
  double tolerance = 1e-6;              //!< [rad] pass limit on the double run's max attitude error
  double reference_tolerance = 1e-16;   //!< reference per-step tolerance
  std::string out_dir = "out";          //!< where compare.csv and compare.png go
  bool plot = true;                     //!< draw compare.png
};

/// Runs `attsim compare` as `o` says.
void run_compare(const CompareOptions& o);

}  // namespace attsim::cli
