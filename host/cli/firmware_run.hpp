// firmware_run.hpp — the firmware's RK4 simulator run over a scenario, reporting at every output time.
//
// The run is the on-board code exactly: Simulator<T> with the scenario's parameters rounded once to T
// (params_cast), stepped in blocks of steps_per_output(s) steps; the scenario's simulator is
// scenario/scenario_simulator.hpp's (the passive-magnetic set when it has rods or eddy currents). The sink,
// which must accept either simulator (a generic lambda), sees it at report k = 0, 1, …, n (time
// t0 + k · output_every; the simulator's own clock is t0 + ticks·dt in T). Between calls to step() the
// run polls interrupt_signal() and stops, reporting it, when a signal asked it to.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>

#include "attsim/sim/simulator.hpp"
#include "cli/interrupt.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_simulator.hpp"

namespace attsim::cli {

/// Steps per call to Simulator::step between two polls of interrupt_signal() (well under a second).
inline constexpr std::uint32_t kStepsPerInterruptPoll = 1u << 16;

/// Outcome of a firmware run.
struct FirmwareRunStatus {
  Status status = Status::ok;  //!< ok, or the firmware's error
  std::uint64_t report = 0;    //!< last report reached (on error or interrupt: the one at which it stopped)
  bool interrupted = false;    //!< a signal asked to stop (interrupt.hpp); status is then ok
};


/// run_firmware on a given simulator type Sim.
template <typename Sim, typename Sink, typename Progress>
FirmwareRunStatus run_firmware_with(const host::Scenario& s, Sink&& sink, Progress&& progress) {
  Sim sim;
  FirmwareRunStatus r;
  r.status = host::init_from(sim, s);
  if (r.status != Status::ok) return r;
  const std::uint64_t per = host::steps_per_output(s);
  const std::uint64_t total = host::total_steps(s);
  const std::uint64_t reports = total / per;
  // A sink that returns bool ends the run early by returning false (r.report then says where).
  const auto keep_going = [&](std::uint64_t k) {
    if constexpr (std::is_same_v<decltype(sink(k, sim)), bool>) {
      return sink(k, sim);
    } else {
      sink(k, sim);
      return true;
    }
  };
  if (!keep_going(0)) return r;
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
    const bool more = keep_going(k);
    progress(k * per, total);
    r.report = k;
    if (!more) return r;
  }
  return r;
}

/// Runs the scenario's simulator over s with dt = s.params.dt; sink(k, sim) at each report k, and
/// progress(done_steps, total_steps) after each block.
template <typename T, typename Sink, typename Progress>
FirmwareRunStatus run_firmware(const host::Scenario& s, Sink&& sink, Progress&& progress) {
  return host::with_scenario_simulator<T>(s, [&](auto tag) {
    return run_firmware_with<typename decltype(tag)::type>(s, sink, progress);
  });
}

/// run_firmware without progress reports.
template <typename T, typename Sink> FirmwareRunStatus run_firmware(const host::Scenario& s, Sink&& sink) {
  return run_firmware<T>(s, sink, [](std::uint64_t, std::uint64_t) {});
}

}  // namespace attsim::cli
