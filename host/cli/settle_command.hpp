// settle_command.hpp — `attsim settle`: its options and the verb (settle_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

namespace attsim::cli {

/// What `attsim settle` was given, with the defaults of an omitted option.
struct SettleOptions {
  std::string scenario;                 //!< file, or "" for the default
  bool json = false;                    //!< one JSON object on stdout
  std::string png = "out/settle.png";   //!< plot path NAME.png (the series goes to NAME.csv beside it)
  bool plot = true;                     //!< draw the plot
  bool quiet = false;                   //!< no progress bar
};

/// Runs `attsim settle` as `o` says.
void run_settle(const SettleOptions& o);

}  // namespace attsim::cli
