// plots.hpp — PNG plots drawn by the matplotlib scripts in host/plots/, run as /usr/bin/python3.
//
// Debian's python3-matplotlib is visible to /usr/bin/python3 only, so that interpreter is used
// explicitly (the environment variable ATTSIM_PYTHON names another one). Plots are optional: when the interpreter, matplotlib or the script is missing, or the
// script fails, the plot is skipped and a one-line note says why; the verb still succeeds.
#pragma once

#include <string>

namespace attsim::cli {

/// Runs host/plots/<script> with arguments (csv, png); true when png was written, else `note` says why.
/// The script's own output goes to stderr, so stdout stays clean for --json. A SIGINT or SIGTERM that
/// asks this process to stop (interrupt.hpp) is passed on to the script as SIGTERM, and the script is
/// waited for; the plot then counts as not drawn unless the script had finished it.
bool draw_plot(const std::string& script, const std::string& csv, const std::string& png, std::string& note);

/// draw_plot when `wanted`. When no plot is drawn and `png` exists, it is an earlier run's and no longer
/// matches the CSV beside it: one line on stderr says so ("attsim VERB: PNG is an earlier run's plot, not
/// redrawn"); the file is left as it is.
bool draw_plot_if(const std::string& verb, bool wanted, const std::string& script, const std::string& csv,
                  const std::string& png, std::string& note);

}  // namespace attsim::cli
