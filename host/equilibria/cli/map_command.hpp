// map_command.hpp — `attsim map`: its options and the verb (map_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>
#include <vector>

namespace attsim::cli {

/// What `attsim map` was given, with the defaults of an omitted option.
struct MapOptions {
  std::string png = "out/map.png";    //!< plot; the CSV goes beside it
  int resolution = 64;                //!< cells along m and along n
  std::vector<double> m_range{-4.0, 4.0};
  std::vector<double> n_range{-4.0, 4.0};
  bool plot = true;                   //!< draw the PNG
};

/// Runs `attsim map` as `o` says.
void run_map(const MapOptions& o);

}  // namespace attsim::cli
