// attsim/equilibria/error.hpp — the one exception the equilibria library throws: bad input, named.
//
// Host-side code (not firmware): a parameter set that has no relative equilibria to look for, or that the
// firmware's validation rejects, is reported with the parameter and what is wrong with it.
#pragma once

#include <stdexcept>
#include <string>

namespace attsim::equilibria {

/// Invalid input to the equilibria library; what() names the parameter and the problem.
class EquilibriaError : public std::runtime_error {
 public:
  explicit EquilibriaError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace attsim::equilibria
