// scenario_command.cpp — `attsim scenario --print-default | --check FILE`.
#include "cli/scenario_command.hpp"

#include <cstdio>

#include "cli/cli_support.hpp"
#include "scenario/scenario_writer.hpp"

namespace attsim::cli {

void run_scenario(const ScenarioOptions& o) {
  if (o.print_default) {
    std::fputs(host::scenario_to_toml(host::default_scenario()).c_str(), stdout);
  } else if (!o.check.empty()) {
    const host::Scenario s = load_scenario_or_fail("scenario", o.check);
    std::fputs(host::scenario_to_toml(s).c_str(), stdout);
  } else {
    fail("scenario", "give --print-default or --check FILE");
  }
}

}  // namespace attsim::cli
