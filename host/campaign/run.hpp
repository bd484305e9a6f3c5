// run.hpp — one campaign run: the firmware over a scenario, with the run's metrics.
//
// The run is the on-board code (the scenario's simulator in T, scenario/scenario_simulator.hpp), stepped report by
// report (every run.output_every). At each report, time 0 included, the settle tracker takes the angle
// between the criterion's body axis and its target and |omega_BO_B| (host/analysis/settling.hpp), and
// the Jacobi integral E is sampled where it is defined. With stop_when_settled the run ends at the
// first report that completes a settle window (its final values are then those of that report).
// A stop request (SIGINT/SIGTERM, cli/interrupt.hpp) is polled between reports: the run then ends as interrupted.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "analysis/settling.hpp"
#include "attsim/sim/simulator.hpp"
#include "campaign/campaign_spec.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_simulator.hpp"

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

/// Steps per Simulator::step call (the firmware's limit per call is larger).
inline constexpr std::uint64_t kStepsPerCall = 1u << 16;

/// run_scenario_as on a given simulator type Sim.
template <typename Sim, typename Sink>
RunOutcome run_scenario_with(const host::Scenario& s, const SettleSpec& settle, const std::atomic<bool>* stop, Sink&& sink) {
  using T = typename Sim::ModelSetType::Scalar;
  RunOutcome out;
  Sim sim;
  const Status init = host::init_from(sim, s);
  if (init != Status::ok) return firmware_failure(out, init, 0.0);
  const host::SettleCriterion criterion = settle_criterion(settle, s.params);
  host::SettleTracker tracker(criterion);
  EnergyDrift energy;
  const std::uint64_t per = host::steps_per_output(s);
  const std::uint64_t reports = host::total_steps(s) / per;
  for (std::uint64_t k = 0;; ++k) {
    sink(static_cast<const Sim&>(sim));
    tracker.add(double(sim.time()), host::settle_angle_rad(criterion, sim), host::relative_rate_norm(sim));
    T e = T(0);
    const bool defined = sim.energy(e) == Status::ok;
    energy.add(defined, double(e));
    if (k == reports || (settle.stop_when_settled && tracker.settled_for_window())) break;
    if (stop && stop->load(std::memory_order_relaxed)) {
      out.status = RunStatus::interrupted;
      return out;
    }
    for (std::uint64_t left = per; left > 0;) {
      const std::uint32_t n = static_cast<std::uint32_t>(left < kStepsPerCall ? left : kStepsPerCall);
      const Status st = sim.step(n);
      if (st != Status::ok) return firmware_failure(out, st, double(sim.time()));
      left -= n;
      out.steps += n;
    }
  }
  out.settle = tracker.metrics();
  out.energy_drift = energy.drift();
  return out;
}

/// Runs the scenario in scalar T on its simulator (scenario/scenario_simulator.hpp); `stop` (may be null)
/// is polled between reports; sink(sim) sees the simulator at every report, time 0 included.
template <typename T, typename Sink>
RunOutcome run_scenario_as(const host::Scenario& s, const SettleSpec& settle, const std::atomic<bool>* stop, Sink&& sink) {
  return host::with_scenario_simulator<T>(s, [&](auto tag) {
    return run_scenario_with<typename decltype(tag)::type>(s, settle, stop, sink);
  });
}

/// run_scenario_as in the scenario's scalar, without a sink.
RunOutcome run_scenario(const host::Scenario& s, const SettleSpec& settle, const std::atomic<bool>* stop);

}  // namespace attsim::campaign
