// attsim/math/angle_reduction.hpp — an angle brought into [−π, π] without losing its accuracy, so that sin
// and cos never take the long-argument path (slower, and on newlib a deeper stack) however long the
// mission: the argument of latitude and the Earth's rotation angle grow without bound.
#pragma once

#include <cmath>

#include "attsim/core/constants.hpp"

namespace attsim {

/// u − 2πk in [−π, π] [rad] for the nearest whole k. 2π is split Cody–Waite style into 6.28125 (exact, 8
/// significant bits, so k·6.28125 is exact for |k| < 2^16 in float) and the rest.
template <typename T> inline T reduce_angle(T u) noexcept {
  const T k = std::floor(u * Constants<T>::inv_two_pi + T(0.5));  // a product, not u / 2π: k is rounded
  return (u - k * T(6.28125)) - k * T(1.9353071795864769253e-3);
}

}  // namespace attsim
