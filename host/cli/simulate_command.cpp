// simulate_command.cpp — `attsim simulate [SCENARIO] [-o FILE.csv] [--quiet]`: the firmware RK4 run.
//
// CSV columns (contract 2): cli/trajectory_csv.hpp.
// With -o the file appears whole or not at all (AtomicFile); on standard output the rows stream as they
// are computed, and a run that stops early (a firmware error, SIGINT/SIGTERM) says on stderr how many
// rows, up to which time, it wrote before it exits non-zero.
#include "cli/simulate_command.hpp"

#include <cstdio>
#include <string>

#include "cli/atomic_file.hpp"
#include "cli/cli_support.hpp"
#include "cli/firmware_run.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress_bar.hpp"
#include "cli/trajectory_csv.hpp"
#include "status_message.hpp"

namespace attsim::cli {
namespace {

/// What a run put on standard output so far, said truthfully when it stops early.
std::string stdout_written(std::uint64_t rows, double last_t) {
  if (rows == 0) return "standard output has the CSV header only";
  char buf[160];
  std::snprintf(buf, sizeof buf, "standard output has the CSV header and %llu row%s, up to t = %.9g s",
                static_cast<unsigned long long>(rows), rows == 1 ? "" : "s", last_t);
  return buf;
}

void simulate(const host::Scenario& s, const SimulateOptions& o) {
  AtomicFile file;  // with -o: removed unless committed, whatever ends the run
  std::FILE* out = stdout;
  const bool to_file = !o.output.empty();
  if (to_file) {
    if (!file.open(o.output)) fail("simulate", file.error());
    out = file.stream();
  }
  write_trajectory_header(out, s.passive.rods.enabled ? s.passive.rods.count : 0);
  std::uint64_t rows = 0;
  double last_t = 0;
  ProgressBar bar("simulate", !o.quiet);
  const FirmwareRunStatus r = run_firmware(
      s, s.run.scalar,
      [&](std::uint64_t, const host::RunReport& report) {
        write_trajectory_row(out, report);
        ++rows;
        last_t = report.t_s;
        return true;
      },
      [&](std::uint64_t done, std::uint64_t total) { bar.update(done, total); });
  bar.finish();
  // Standard output is flushed before anything is said about it, so that what is said is so.
  const bool stdout_ok = to_file || (std::fflush(stdout) == 0 && !std::ferror(stdout));
  const std::string written = to_file     ? "nothing was written (" + o.output + " is not created)"
                              : stdout_ok ? stdout_written(rows, last_t)
                                          : "writing to standard output failed; not every row reached it";
  if (r.interrupted) fail_if_interrupted("simulate", written);
  if (r.status != Status::ok) {
    char when[96] = "before the first report";
    if (rows > 0) {
      std::snprintf(when, sizeof when, "between the reports at t = %.9g s and t = %.9g s", last_t,
                    last_t + s.run.output_every);
    }
    fail("simulate", std::string("the firmware stopped ") + when + ": " + host::status_message(r.status) + " (" +
                         status_name(r.status) + "); " + written);
  }
  if (to_file) {
    fail_if_interrupted("simulate", written);
    if (!file.commit()) fail("simulate", file.error());
  } else if (!stdout_ok) {
    fail("simulate", written);
  }
}

}  // namespace

void run_simulate(const SimulateOptions& o) {
  simulate(load_scenario_or_fail("simulate", o.scenario), o);
}

}  // namespace attsim::cli
