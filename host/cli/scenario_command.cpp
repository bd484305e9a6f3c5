// scenario_command.cpp — `attsim scenario --print-default | --check FILE`.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/cli_support.hpp"
#include "scenario/scenario_writer.hpp"

namespace attsim::cli {

void add_scenario_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("scenario", "Print the built-in default scenario, or check a scenario file");
  auto print_default = std::make_shared<bool>(false);
  auto check = std::make_shared<std::string>();
  CLI::Option* p = sub->add_flag("--print-default", *print_default, "Print the built-in default as a TOML file");
  CLI::Option* c = sub->add_option("--check", *check, "Load and validate FILE; print it back as read");
  p->excludes(c);
  sub->callback([print_default, check] {
    if (*print_default) {
      std::fputs(host::scenario_to_toml(host::default_scenario()).c_str(), stdout);
    } else if (!check->empty()) {
      const host::Scenario s = load_scenario_or_fail("scenario", *check);
      std::fputs(host::scenario_to_toml(s).c_str(), stdout);
    } else {
      fail("scenario", "give --print-default or --check FILE");
    }
  });
}

}  // namespace attsim::cli
