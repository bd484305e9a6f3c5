// scenario_loader.hpp — strict reading of scenario files (TOML, contract 1 of docs/contracts.md).
//
// Strict means: an unknown key, a wrong type, a wrong array length, a missing required key, a
// non-finite number or a value the firmware's own validation (attsim::validate) rejects is an error.
// The error is one line, `<source>:<line>:<column>: key '<dotted.key>': <what is wrong>`, naming the
// offending key and where it is in the file (for a missing key, the table that lacks it).
// The schema, with which keys are optional, is in host/scenario/README.md.
//
// Neither function throws: every failure, including running out of memory, comes back as an error.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "scenario/scenario.hpp"

namespace attsim::host {

/// Outcome of loading a scenario: the scenario, or an error naming the key.
struct LoadResult {
  std::optional<Scenario> scenario;  //!< set on success
  std::string error;                 //!< one-line message on failure, empty on success
  std::string key;                   //!< offending dotted key ("" for TOML syntax errors)

  bool ok() const noexcept { return scenario.has_value(); }  //!< loaded and valid
};

/// Parses and validates scenario text; `source_name` is used in messages (e.g. the file name).
LoadResult parse_scenario(std::string_view text, std::string_view source_name) noexcept;

/// Reads the file at `path` and parses it; a file that cannot be read is an error too.
LoadResult load_scenario_file(const std::string& path) noexcept;

}  // namespace attsim::host
