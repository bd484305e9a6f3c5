// run_limits.hpp — the most steps a firmware run can take, and why.
//
// The firmware's clock (attsim/sim/tick_clock.hpp) counts steps in a uint32: 2^32 − 1 ticks at most
// (13.6 years at 10 Hz), after which step() refuses with step_count_too_large. Its time is
// t0 + T(ticks)·dt in the run's scalar T: up to 2^digits(T) ticks (float: 2^24, 19.4 days at 10 Hz)
// T(ticks) is exact and t is within one rounding of the true time, but beyond it T(ticks) itself is
// rounded, so the clock skips or repeats whole steps. A run is held to the smaller of the two, so a
// scenario the loader accepts runs to its end with a clock that is right.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "attsim/sim/tick_clock.hpp"
#include "scenario/scenario.hpp"

namespace attsim::host {

/// Most steps a run in scalar T may take: min(2^32 − 1, 2^digits(T)).
template <typename T> constexpr std::uint64_t max_run_steps() noexcept {
  constexpr std::uint64_t ticks = TickClock<T>::max_ticks;
  constexpr int digits = std::numeric_limits<T>::digits;
  if constexpr (digits >= 64) {
    return ticks;
  } else {
    return (std::uint64_t{1} << digits) < ticks ? (std::uint64_t{1} << digits) : ticks;
  }
}

/// max_run_steps for the scalar s.
constexpr std::uint64_t max_run_steps(Scalar s) noexcept {
  return s == Scalar::float32 ? max_run_steps<float>() : max_run_steps<double>();
}

/// The limit and its reason, for an error message.
inline std::string run_limit_reason(Scalar s) {
  return s == Scalar::float32
             ? "2^24 = 16777216 steps, as far as float time t0 + ticks*dt tells steps apart (19.4 days at 10 Hz)"
             : "2^32 - 1 = 4294967295 steps, the range of the firmware's tick counter (13.6 years at 10 Hz)";
}

}  // namespace attsim::host
