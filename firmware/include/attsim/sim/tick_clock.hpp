// attsim/sim/tick_clock.hpp — fixed-step time: an integer tick count, t = t0 + k·dt.
//
// Time is never accumulated by repeated addition, so it carries no drift however long the run;
// the only rounding is that of one multiply-add per step. The count is 32 bits (13.6 years at 10 Hz):
// its conversion is one instruction on a 32-bit FPU and needs no double-precision helper on any core.
#pragma once

#include <cstdint>

namespace attsim {

template <typename T> struct TickClock {
  T t0 = T(0);              //!< [s] time at tick 0
  T dt = T(0);              //!< [s] step
  std::uint32_t ticks = 0;  //!< [-] steps taken since t0

  static constexpr std::uint32_t max_ticks = 0xFFFFFFFFu;  //!< the last representable tick

  T time() const noexcept { return t0 + static_cast<T>(ticks) * dt; }  //!< [s] current time
};

}  // namespace attsim
