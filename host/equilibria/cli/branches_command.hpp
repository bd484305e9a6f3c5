// branches_command.hpp — `attsim branches`: its options and the verb (branches_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>
#include <vector>

namespace attsim::cli {

/// What `attsim branches` was given, with the defaults of an omitted option.
struct BranchesOptions {
  double m = 0.0;                     //!< paper 2's m (required)
  std::string png;                    //!< plot; default out/branches_m<M>.png
  int samples = 480;                  //!< values of n
  std::vector<double> n_range{-6.0, 6.0};
  bool plot = true;                   //!< draw the PNG
};

/// Runs `attsim branches` as `o` says.
void run_branches(const BranchesOptions& o);

}  // namespace attsim::cli
