// step_span.hpp — the steps between two reports of a host run, taken in calls of a bounded size.
#pragma once

#include <cstdint>

#include "attsim/core/status.hpp"

namespace attsim::host {

/// Steps per Simulator::step call in the host's runs: few enough that a stop request between two calls
/// is seen well within a second, far below the firmware's own per-call limit.
inline constexpr std::uint32_t kStepsPerCall = 1u << 16;

/// What step_span did.
struct SpanResult {
  Status status = Status::ok;  //!< the first failing call's status (that call changed nothing), or ok
  bool stopped = false;        //!< stop() asked to end before a call
  std::uint64_t steps = 0;     //!< steps taken
};

/// Takes `count` steps of sim in calls of at most kStepsPerCall, asking stop() before each call.
template <typename Sim, typename Stop> SpanResult step_span(Sim& sim, std::uint64_t count, Stop stop) {
  SpanResult r;
  while (r.steps < count) {
    if (stop()) {
      r.stopped = true;
      return r;
    }
    const std::uint64_t left = count - r.steps;
    const auto n = static_cast<std::uint32_t>(left < kStepsPerCall ? left : kStepsPerCall);
    r.status = sim.step(n);
    if (r.status != Status::ok) return r;
    r.steps += n;
  }
  return r;
}

}  // namespace attsim::host
