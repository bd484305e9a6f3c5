// main.cpp — the `attsim` command line: its grammar (every verb's options, help and checks) and main().
//
// Each verb is a pair of files, <verb>_command.{hpp,cpp} (in host/cli/ or in the part that owns it, see
// CMakeLists.txt here): an options struct and run_<verb>(options). This file maps the command line onto
// the options and so is the one unit that compiles CLI11. To add a verb: write its pair and add it below.
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "attsim/field/igrf14_coefficients.hpp"
#include "campaign/cli/campaign_command.hpp"
#include "campaign/mpi_world.hpp"
#include "cli/cli_support.hpp"
#include "cli/compare_command.hpp"
#include "cli/converge_command.hpp"
#include "cli/field_command.hpp"
#include "cli/interrupt.hpp"
#include "cli/scenario_command.hpp"
#include "cli/settle_command.hpp"
#include "cli/simulate_command.hpp"
#include "equilibria/cli/branches_command.hpp"
#include "equilibria/cli/equilibria_command.hpp"
#include "equilibria/cli/map_command.hpp"
#include "version.hpp"

namespace attsim::cli {
namespace {

constexpr const char* kScenarioHelp = "Scenario file (TOML); the built-in default when omitted";

/// The verb `name`, whose options live as long as the command line: `bind` adds them, the callback runs it.
template <class Options, class Bind>
void add_verb(CLI::App& app, const char* name, const std::string& help, void (*run)(const Options&), Bind bind) {
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(name, help);
  bind(*sub, *o);
  sub->callback([o, run] { run(*o); });
}

/// `--no-plot`, which clears `plot`.
void add_no_plot(CLI::App& sub, bool& plot, const std::string& help) {
  sub.add_flag("--no-plot", [&plot](std::int64_t) { plot = false; }, help);
}

/// What the verbs run against the reference share: its tolerance, the output directory of <verb>.csv and
/// <verb>.png, and --no-plot.
template <class Options> void add_reference_outputs(CLI::App& sub, Options& o, const std::string& verb) {
  sub.add_option("--reference-tolerance", o.reference_tolerance, "Reference per-step tolerance")->capture_default_str();
  sub.add_option("--out-dir", o.out_dir, "Directory for " + verb + ".csv and " + verb + ".png")->capture_default_str();
  add_no_plot(sub, o.plot, "Do not draw " + verb + ".png");
}

void add_verbs(CLI::App& app) {
  add_verb<ScenarioOptions>(app, "scenario", "Print the built-in default scenario, or check a scenario file",
                            run_scenario, [](CLI::App& sub, ScenarioOptions& o) {
    CLI::Option* p = sub.add_flag("--print-default", o.print_default, "Print the built-in default as a TOML file");
    CLI::Option* c = sub.add_option("--check", o.check, "Load and validate FILE; print it back as read");
    p->excludes(c);
  });
  add_verb<SimulateOptions>(app, "simulate", "Run the firmware RK4 over a scenario and write its CSV (contract 2)",
                            run_simulate, [](CLI::App& sub, SimulateOptions& o) {
    sub.add_option("scenario", o.scenario, kScenarioHelp);
    sub.add_option("-o,--output", o.output, "CSV file to write (standard output when omitted)");
    sub.add_flag("-q,--quiet", o.quiet, "No progress bar");
  });
  add_verb<CompareOptions>(app, "compare", "Firmware RK4 in double and float against the high-accuracy reference",
                           run_compare, [](CLI::App& sub, CompareOptions& o) {
    sub.add_option("scenario", o.scenario, kScenarioHelp);
    sub.add_flag("--json", o.json, "Print one JSON object instead of the table");
    sub.add_option("--tolerance", o.tolerance, "Pass limit on the double run's max attitude error [rad]")
        ->capture_default_str();
    add_reference_outputs(sub, o, "compare");
  });
  add_verb<ConvergeOptions>(app, "converge", "Observed order of the firmware RK4 over halvings of the step",
                            run_converge, [](CLI::App& sub, ConvergeOptions& o) {
    sub.add_option("scenario", o.scenario, kScenarioHelp);
    sub.add_option("--halvings", o.halvings, "Number K of halvings of dt")->capture_default_str();
    sub.add_flag("--json", o.json, "Print one JSON object instead of the table");
    sub.add_option("--scalar", o.scalar, "Firmware scalar (default: the scenario's run.scalar)")
        ->check(CLI::IsMember({"double", "float"}));
    add_reference_outputs(sub, o, "converge");
  });
  add_verb<SettleOptions>(app, "settle", "Propagate until the satellite has settled (or the scenario's duration)",
                          run_settle, [](CLI::App& sub, SettleOptions& o) {
    sub.add_option("scenario", o.scenario, kScenarioHelp);
    sub.add_flag("--json", o.json, "Print one JSON object instead of the summary");
    sub.add_option("-o,--output", o.png, "Plot to write (NAME.png; the series goes to NAME.csv beside it)")->capture_default_str();
    add_no_plot(sub, o.plot, "Do not draw the plot");
    sub.add_flag("-q,--quiet", o.quiet, "No progress bar");
  });
  add_verb<FieldOptions>(app, "field", "The IGRF-14 geomagnetic field at one point and time", run_field,
                         [](CLI::App& sub, FieldOptions& o) {
    sub.add_option("--lat", o.lat_deg, "Latitude [deg], geodetic (WGS 84) unless --geocentric")->required();
    sub.add_option("--lon", o.lon_deg, "East longitude [deg]")->required();
    sub.add_option("--alt", o.alt_m,
                   "Altitude [m]: above the WGS 84 ellipsoid, or with --geocentric above the 6371.2 km sphere")
        ->required();
    sub.add_option("--date", o.date, "UTC time, ISO 8601: YYYY-MM-DD[THH:MM[:SS[.fff]]][Z], 1900-01-01 to 2030-01-01")
        ->required();
    sub.add_flag("--geocentric", o.geocentric, "Geocentric latitude, altitude and north-east-down axes");
    sub.add_option("--degree", o.degree, "Maximum degree N of the model, 1 to 13")
        ->check(CLI::Range(1, igrf14::max_degree))
        ->capture_default_str();
    sub.add_flag("--json", o.json, "Print one JSON object (north_nT, east_nT, down_nT, total_nT, ...)");
  });
  add_verb<EquilibriaOptions>(app, "equilibria", "Every relative equilibrium in the orbital frame and its stability",
                              run_equilibria, [](CLI::App& sub, EquilibriaOptions& o) {
    sub.add_option("scenario", o.scenario, kScenarioHelp);
    sub.add_flag("--json", o.json, "Print one JSON object instead of the table");
    sub.add_flag("--verify", o.verify, "Check each classification with the firmware RK4 from a 1e-3 rad offset");
    sub.add_option("--starts", o.starts, "First round of Newton starts on SO(3)")->capture_default_str();
    sub.add_option("--orbits", o.orbits, "Length of each --verify run in orbits")->capture_default_str();
  });
  add_verb<MapOptions>(app, "map", "Number of equilibria over paper 2's (m, n) plane (its Fig. 4)", run_map,
                       [](CLI::App& sub, MapOptions& o) {
    sub.add_option("-o,--output", o.png, "PNG to write (the CSV goes beside it)")->capture_default_str();
    sub.add_option("--resolution", o.resolution, "Cells along m and along n (64: about 4 s)")->capture_default_str();
    sub.add_option("--m-range", o.m_range, "Range of m")->expected(2)->capture_default_str();
    sub.add_option("--n-range", o.n_range, "Range of n")->expected(2)->capture_default_str();
    add_no_plot(sub, o.plot, "Do not draw the PNG");
  });
  add_verb<BranchesOptions>(app, "branches", "a11 of every equilibrium against n at fixed m (paper 2, Figs. 5-23)",
                            run_branches, [](CLI::App& sub, BranchesOptions& o) {
    sub.add_option("--m", o.m, "Paper 2's m = h1/(A - B)")->required();
    sub.add_option("-o,--output", o.png, "PNG to write (default out/branches_m<M>.png; the CSV goes beside it)");
    sub.add_option("--samples", o.samples, "Values of n")->capture_default_str();
    sub.add_option("--n-range", o.n_range, "Range of n")->expected(2)->capture_default_str();
    add_no_plot(sub, o.plot, "Do not draw the PNG");
  });
  const std::string mpi = campaign::MpiWorld::built_with_mpi()
                              ? "MPI: built with MPI; under mpirun or srun each rank takes its share of the runs."
                              : "MPI: not available (built without MPI): threads on one machine only.";
  add_verb<CampaignOptions>(app, "campaign",
                            "Run a Monte Carlo campaign over dispersions of a base scenario "
                            "(docs/campaigns.md). " + mpi,
                            run_campaign, [](CLI::App& sub, CampaignOptions& o) {
    sub.add_option("campaign", o.file, "Campaign file (TOML)")->required();
    sub.add_option("-o,--output", o.output, "Output directory (default out/campaign); with --rerun, the run's CSV");
    CLI::Option* threads =
        sub.add_option("--threads", o.threads, "Worker threads (default: one per core; one per rank under MPI)")
            ->check(CLI::Range(1u, 4096u));
    CLI::Option* resume =
        sub.add_flag("--resume", o.resume, "Run only what the output directory lacks (refused if the files changed)");
    CLI::Option* runs = sub.add_option("--runs", o.runs, "Only runs A to B-1, as A:B");
    // One run into one file: the options that select and spread a campaign's runs mean nothing there.
    sub.add_option("--rerun", o.rerun, "Run K again: its trajectory to -o FILE.csv, its summary row to stdout")
        ->excludes(runs)
        ->excludes(resume)
        ->excludes(threads);
    sub.add_flag("-q,--quiet", o.quiet, "No progress bar");
    sub.add_flag("--no-plot", o.no_plot, "Do not draw summary.png");
  });
}

/// The one line a command line CLI11 refused gets: the verb it was for and where that verb's options are
/// listed, or the unknown verb itself.
std::string parse_failure(const CLI::App& app, int argc, char** argv, const CLI::ParseError& e) {
  const std::vector<CLI::App*> verbs = app.get_subcommands();  // the verb that was recognised, if any
  if (!verbs.empty()) {
    const std::string verb = verbs.front()->get_name();
    return "attsim " + verb + ": " + e.what() + " (attsim " + verb + " --help lists its options)\n";
  }
  if (argc > 1 && argv[1][0] != '-')
    return std::string("attsim: unknown verb '") + argv[1] + "' (attsim --help lists the verbs)\n";
  return std::string("attsim: ") + e.what() + " (attsim --help lists the verbs)\n";
}

/// Sets the verbs up and runs the one the command line names; the process's exit status.
int run(int argc, char** argv) {
  CLI::App app{"attsim — attitude simulation harness: firmware RK4 runs, reference comparisons, convergence"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("attsim ") + host::version() + " (git " + host::git_revision() + ")",
                       "Print the version and the git revision built, and exit");
  add_verbs(app);
  int status = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != static_cast<int>(CLI::ExitCodes::Success)) {
      std::fputs(parse_failure(app, argc, argv, e).c_str(), stderr);
      return e.get_exit_code();
    }
    status = app.exit(e);  // --help and --version, which print and succeed
  } catch (const VerbExit& e) {
    return e.exit_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "attsim: %s\n", e.what());
    return 1;
  }
  // Success only if what was printed reached standard output (not so on a full disk or a closed pipe).
  if (status == 0 && (std::fflush(stdout) != 0 || std::ferror(stdout))) {
    std::fprintf(stderr, "attsim: writing to standard output failed (%s)\n", std::strerror(errno));
    return 1;
  }
  return status;
}

}  // namespace
}  // namespace attsim::cli

int main(int argc, char** argv) {
  attsim::cli::install_interrupt_handlers();
  try {
    return attsim::cli::run(argc, argv);
  } catch (...) {  // e.g. out of memory while the verbs are set up
    std::fprintf(stderr, "attsim: unexpected error while setting up the command line\n");
    return 1;
  }
}
