// firmware_run.hpp — the firmware's RK4 simulator run over a scenario, reporting at every output time.
//
// The run is the on-board code exactly: Simulator<T> with the scenario's parameters rounded once to T
// (params_cast), stepped in blocks of steps_per_output(s) steps. The sink sees the simulator at report
// k = 0, 1, …, n (time t0 + k · output_every; the simulator's own clock is t0 + ticks·dt in T). Between
// calls to step() the run polls interrupt_signal() and stops, reporting it, when a signal asked it to.
#pragma once

#include <cstdint>
#include <string>

#include "attsim/sim/simulator.hpp"
#include "cli/interrupt.hpp"
#include "scenario/params_cast.hpp"
#include "scenario/scenario.hpp"

namespace attsim::cli {

/// Steps per call to Simulator::step between two polls of interrupt_signal() (well under a second).
inline constexpr std::uint32_t kStepsPerInterruptPoll = 1u << 16;

/// Outcome of a firmware run.
struct FirmwareRunStatus {
  Status status = Status::ok;  //!< ok, or the firmware's error
  std::uint64_t report = 0;    //!< report index at which it stopped (on error or interrupt)
  bool interrupted = false;    //!< a signal asked to stop (interrupt.hpp); status is then ok
};

/// Runs Simulator<T> over s with dt = s.params.dt; sink(k, sim) at each report k, and
/// progress(done_steps, total_steps) after each block.
template <typename T, typename Sink, typename Progress>
FirmwareRunStatus run_firmware(const host::Scenario& s, Sink&& sink, Progress&& progress) {
  Simulator<T> sim;
  FirmwareRunStatus r;
  r.status = sim.init(host::params_cast<T>(s.params));
  if (r.status != Status::ok) return r;
  const std::uint64_t per = host::steps_per_output(s);
  const std::uint64_t total = host::total_steps(s);
  const std::uint64_t reports = total / per;
  sink(std::uint64_t{0}, sim);
  for (std::uint64_t k = 1; k <= reports; ++k) {
    std::uint64_t left = per;
    while (left > 0) {
      if (interrupt_signal() != 0) {
        r.report = k;
        r.interrupted = true;
        return r;
      }
      const std::uint32_t n = static_cast<std::uint32_t>(left < kStepsPerInterruptPoll ? left : kStepsPerInterruptPoll);
      r.status = sim.step(n);
      if (r.status != Status::ok) {
        r.report = k;
        return r;
      }
      left -= n;
    }
    sink(k, sim);
    progress(k * per, total);
  }
  return r;
}

/// run_firmware without progress reports.
template <typename T, typename Sink> FirmwareRunStatus run_firmware(const host::Scenario& s, Sink&& sink) {
  return run_firmware<T>(s, sink, [](std::uint64_t, std::uint64_t) {});
}

}  // namespace attsim::cli
