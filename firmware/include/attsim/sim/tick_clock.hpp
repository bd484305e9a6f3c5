// attsim/sim/tick_clock.hpp — fixed-step time: an integer tick count, t = t0 + k·dt.
//
// Time is never accumulated by repeated addition, so it carries no drift however long the run;
// the only rounding is that of one multiply-add per step.
#pragma once

#include <cstdint>

namespace attsim {

template <typename T> struct TickClock {
  T t0 = T(0);              //!< [s] time at tick 0
  T dt = T(0);              //!< [s] step
  std::uint64_t ticks = 0;  //!< [-] steps taken since t0

  /// [s] current time. Below 2^32 ticks the count is converted through 32 bits: the same value, but one
  /// FPU instruction on a 32-bit core instead of a library call for the 64-bit conversion.
  T time() const noexcept {
    const T k = ticks <= 0xFFFFFFFFu ? static_cast<T>(static_cast<std::uint32_t>(ticks)) : static_cast<T>(ticks);
    return t0 + k * dt;
  }
};

}  // namespace attsim
