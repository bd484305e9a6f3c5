// scenario_writer.hpp — a scenario printed as a TOML file that loads back to the same parameters.
//
// Alternatives are printed in the form the scenario was read (ScenarioForm); numbers in the shortest
// form that reads back to the same double, so load(print(s)) reproduces s.params exactly.
#pragma once

#include <string>

#include "scenario/scenario.hpp"

namespace attsim::host {

/// The scenario as commented TOML (contract 1 keys).
std::string scenario_to_toml(const Scenario& s);

}  // namespace attsim::host
