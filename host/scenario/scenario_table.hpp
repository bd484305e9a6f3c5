// scenario_table.hpp — the strict scenario loader over an already parsed TOML table.
//
// For programs that build or edit a scenario as a table (a campaign sets drawn values at key paths of
// its base scenario): the same checks and the same one-line, key-naming errors as parse_scenario.
// Nodes added by the program carry no source position; their messages name the source only.
#pragma once

#include <string_view>

#include <toml++/toml.h>

#include "scenario/scenario_loader.hpp"

namespace attsim::host {

/// Reads and validates the scenario held in `root`; `source_name` is used in messages.
LoadResult load_scenario_table(const toml::table& root, std::string_view source_name) noexcept;

}  // namespace attsim::host
