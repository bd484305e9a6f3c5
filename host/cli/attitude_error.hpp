// attitude_error.hpp — how far a firmware state is from the reference state, in long double.
//
// Attitude error angle θ of the rotation C_ref⁻¹ C_fw: for rotations ‖C_fw − C_ref‖_F = 2√2 |sin(θ/2)|,
// which keeps full relative accuracy for small θ (acos of the trace would not). The firmware's
// quaternion is turned into its matrix here, not by firmware code.
#pragma once

#include <cmath>

#include "attsim/core/types.hpp"
#include "reference/reference_model.hpp"
#include "reference/reference_propagator.hpp"

namespace attsim::cli {

namespace reference = host::reference;

using reference::Real;  //!< the reference scalar (long double)

/// Attitude error angle [rad] between q_OB (any non-zero norm) and the reference C_OB.
inline Real attitude_error_angle(const Vec4<Real>& q_OB, const Mat3<Real>& C_ref) {
  const reference::Mat<Real> a = reference::rotation_of_quaternion<Real>(q_OB(0), q_OB(1), q_OB(2), q_OB(3));
  Real sum = 0;
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) {
      const Real d = a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] - C_ref(i, j);
      sum += d * d;
    }
  const Real s = std::sqrt(sum) / (2 * std::sqrt(Real(2)));
  return 2 * std::asin(s < 1 ? s : Real(1));
}

/// Attitude error angle [rad] between two reference-style matrices (each orthonormal to round-off).
inline Real attitude_error_angle(const Mat3<Real>& C1, const Mat3<Real>& C2) {
  const Real s = (C1 - C2).norm() / (2 * std::sqrt(Real(2)));
  return 2 * std::asin(s < 1 ? s : Real(1));
}

}  // namespace attsim::cli
