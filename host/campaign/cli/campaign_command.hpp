// campaign_command.hpp — `attsim campaign`: its options and the verb (campaign_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <optional>
#include <string>

namespace attsim::cli {

/// What `attsim campaign` was given, with the defaults of an omitted option.
struct CampaignOptions {
  std::string file;         //!< campaign TOML
  std::string output;       //!< DIR (or the CSV with --rerun)
  unsigned threads = 0;     //!< 0: one per core (one per rank under MPI)
  bool resume = false;
  std::string runs;         //!< "A:B"
  std::optional<long long> rerun;  //!< --rerun K as given (a negative K is refused), or none
  bool quiet = false;
  bool no_plot = false;
};

/// Runs `attsim campaign` as `o` says.
void run_campaign(const CampaignOptions& o);

}  // namespace attsim::cli
