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

  T time() const noexcept { return t0 + static_cast<T>(ticks) * dt; }  //!< [s] current time
};

}  // namespace attsim
