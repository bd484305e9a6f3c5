// attsim/math/mat3_times.hpp — a 3×3 matrix times a 3-vector, written out.
//
// For models that form A v at every RK stage (torques/induced_magnetization.hpp: K B_B;
// torques/eddy_current_damping.hpp: M dB_B/dt). As an Eigen product in a large right-hand side GCC may
// call the product out of line, which puts the stage's context through memory (docs/performance.md);
// written out it is nine products and six sums in registers, each row summed left to right as Eigen does.
#pragma once

#include "attsim/core/inline.hpp"
#include "attsim/core/types.hpp"

namespace attsim {

/// A v [units of A times units of v].
template <typename T> ATTSIM_ALWAYS_INLINE Vec3<T> mat3_times(const Mat3<T>& A, const Vec3<T>& v) noexcept {
  const T v0 = v(0), v1 = v(1), v2 = v(2);
  return Vec3<T>(A(0, 0) * v0 + A(0, 1) * v1 + A(0, 2) * v2, A(1, 0) * v0 + A(1, 1) * v1 + A(1, 2) * v2,
                 A(2, 0) * v0 + A(2, 1) * v1 + A(2, 2) * v2);
}

}  // namespace attsim
