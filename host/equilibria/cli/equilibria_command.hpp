// equilibria_command.hpp — `attsim equilibria`: its options and the verb (equilibria_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/verification.hpp"

namespace attsim::cli {

/// What `attsim equilibria` was given, with the defaults of an omitted option.
struct EquilibriaOptions {
  std::string scenario;                    //!< file, or "" for the default
  bool json = false;                       //!< one JSON object on stdout instead of the table
  bool verify = false;                     //!< run the firmware from each perturbed equilibrium
  int starts = equilibria::FinderOptions{}.starts;  //!< first round of Newton starts
  double orbits = equilibria::VerifyOptions{}.orbits;  //!< length of each verification run
};

/// Runs `attsim equilibria` as `o` says.
void run_equilibria(const EquilibriaOptions& o);

}  // namespace attsim::cli
