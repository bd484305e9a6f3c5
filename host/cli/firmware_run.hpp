// firmware_run.hpp — the firmware's RK4 simulator run over a scenario, reporting at every output time.
//
// The run is the on-board code exactly: the scenario's simulator (scenario/scenario_simulator.hpp: the
// passive-magnetic set when it has rods or eddy currents, the IGRF field when it asks for it) in the scalar
// asked for, with the scenario's parameters rounded once to it, stepped in blocks of steps_per_output(s)
// steps. The sink sees the simulator's report (scenario/run_report.hpp) at report k = 0, 1, …, n (time
// t0 + k · output_every; the simulator's own clock is t0 + ticks·dt in its scalar). Between calls to
// step() the run polls interrupt_signal() and stops, reporting it, when a signal asked it to. The
// simulators are compiled in firmware_run.cpp only.
#pragma once

#include <cstdint>
#include <functional>

#include "attsim/core/status.hpp"
#include "scenario/run_report.hpp"
#include "scenario/scenario.hpp"

namespace attsim::cli {

/// Outcome of a firmware run.
struct FirmwareRunStatus {
  Status status = Status::ok;  //!< ok, or the firmware's error
  std::uint64_t report = 0;    //!< last report reached (on error or interrupt: the one at which it stopped)
  bool interrupted = false;    //!< a signal asked to stop (interrupt.hpp); status is then ok
};

/// Sees report k of the run; returning false ends the run there (FirmwareRunStatus::report says where).
using ReportSink = std::function<bool(std::uint64_t k, const host::RunReport& r)>;
/// Told (steps done, steps in all) after each block of steps.
using ProgressSink = std::function<void(std::uint64_t done, std::uint64_t total)>;

/// Runs the scenario's simulator in `scalar` over s with dt = s.params.dt.
FirmwareRunStatus run_firmware(const host::Scenario& s, host::Scalar scalar, const ReportSink& sink,
                               const ProgressSink& progress = {});

}  // namespace attsim::cli
