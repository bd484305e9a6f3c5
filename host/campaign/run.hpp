// run.hpp — one campaign run: the firmware over a scenario, with the run's metrics.
//
// The run is the on-board code (the scenario's simulator in its scalar, scenario/scenario_simulator.hpp), stepped report by
// report (every run.output_every). At each report, time 0 included, the settle tracker takes the angle
// between the criterion's body axis and its target and |omega_BO_B| (host/analysis/settling.hpp), and
// the Jacobi integral E is sampled where it is defined. With stop_when_settled the run ends at the
// first report that completes a settle window (its final values are then those of that report).
// A stop request (SIGINT/SIGTERM, cli/interrupt.hpp) is polled between step calls: the run then ends as
// interrupted.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "analysis/settling.hpp"
#include "campaign/campaign_spec.hpp"
#include "scenario/run_report.hpp"
#include "scenario/scenario.hpp"

namespace attsim::campaign {

/// How a run ended.
enum class RunStatus {
  ok,              //!< ran to its end (or to its settle time)
  invalid,         //!< the drawn scenario failed validation (detail: the loader's message)
  firmware_error,  //!< the simulator returned an error while stepping (detail: which, when)
  interrupted      //!< a stop was requested; not recorded
};

/// The status as written in summary.csv.
const char* run_status_name(RunStatus s) noexcept;

/// What one run produced.
struct RunOutcome {
  RunStatus status = RunStatus::ok;
  std::string detail;                  //!< why, when not ok
  host::SettleMetrics settle{};        //!< the settle tracker's metrics (when ok)
  std::optional<double> energy_drift;  //!< max |E − E0| / |E0| over the reports, where E is defined
  std::uint64_t steps = 0;             //!< steps taken
};

/// The settle criterion of a run: the [settle] keys given, the run's defaults for the others.
host::SettleCriterion settle_criterion(const SettleSpec& spec, const SimulatorParams<double>& p);

/// Running max |E − E0| / |E0|; undefined once any report lacks E.
class EnergyDrift {
 public:
  void add(bool defined, double e) noexcept;
  std::optional<double> drift() const noexcept;

 private:
  bool defined_ = true, first_ = true;
  double e0_ = 0.0, worst_ = 0.0;
};

/// `out` marked as a firmware error with status s at time t_s.
RunOutcome& firmware_failure(RunOutcome& out, Status s, double t_s);

/// Sees the simulator's report at every report of a run, time 0 included.
using ReportObserver = std::function<void(const host::RunReport& r)>;

/// Whether the run is to stop now (a campaign's stop flag, or the process's interrupt signal).
using StopRequest = std::function<bool()>;

/// Runs the scenario in its scalar on its simulator (scenario/scenario_simulator.hpp, compiled in run.cpp
/// only); `stop` (may be empty) is asked between step calls (scenario/step_span.hpp); `observe` (may be
/// empty) sees every report.
RunOutcome run_scenario(const host::Scenario& s, const SettleSpec& settle, const StopRequest& stop,
                        const ReportObserver& observe = {});

}  // namespace attsim::campaign
