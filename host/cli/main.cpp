// main.cpp — the `attsim` command line: one verb per file, each added by its registration function.
//
// To add a verb: write `void add_<verb>_command(CLI::App&)` in its own file (in host/cli/ or in the part
// that owns it, see CMakeLists.txt here), declare it below and call it in main().
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/interrupt.hpp"
#include "version.hpp"

namespace attsim::cli {
void add_scenario_command(CLI::App& app);  // scenario_command.cpp
void add_simulate_command(CLI::App& app);  // simulate_command.cpp
void add_compare_command(CLI::App& app);   // compare_command.cpp
void add_converge_command(CLI::App& app);  // converge_command.cpp
void add_settle_command(CLI::App& app);    // settle_command.cpp
void add_field_command(CLI::App& app);     // field_command.cpp
void add_equilibria_command(CLI::App& app);  // host/equilibria/cli/equilibria_command.cpp
void add_map_command(CLI::App& app);         // host/equilibria/cli/map_command.cpp
void add_branches_command(CLI::App& app);    // host/equilibria/cli/branches_command.cpp
void add_campaign_command(CLI::App& app);    // host/campaign/cli/campaign_command.cpp
}  // namespace attsim::cli

namespace {

/// Sets the verbs up and runs the one the command line names.
int run(int argc, char** argv) {
  CLI::App app{"attsim — attitude simulation harness: firmware RK4 runs, reference comparisons, convergence"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("attsim ") + attsim::host::version() + " (git " +
                                        attsim::host::git_revision() + ")",
                       "Print the version and the git revision built, and exit");
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("attsim: ") + e.what() + " (attsim --help lists the verbs)\n";
  });
  attsim::cli::add_scenario_command(app);
  attsim::cli::add_simulate_command(app);
  attsim::cli::add_compare_command(app);
  attsim::cli::add_converge_command(app);
  attsim::cli::add_settle_command(app);
  attsim::cli::add_field_command(app);
  attsim::cli::add_equilibria_command(app);
  attsim::cli::add_map_command(app);
  attsim::cli::add_branches_command(app);
  attsim::cli::add_campaign_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "attsim: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  attsim::cli::install_interrupt_handlers();
  try {
    return run(argc, argv);
  } catch (...) {  // e.g. out of memory while the verbs are set up
    std::fprintf(stderr, "attsim: unexpected error while setting up the command line\n");
    return 1;
  }
}
