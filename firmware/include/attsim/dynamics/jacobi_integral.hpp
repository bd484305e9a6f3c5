// attsim/dynamics/jacobi_integral.hpp — the Jacobi integral E of docs/model.md §5 (paper 1 eq. 1.6, paper 2 eq. 4).
//
//   E = ½ ω_relᵀ J ω_rel − ½ ω0² Ŷ_Bᵀ J Ŷ_B + Σ (potential of each enabled torque)      [J]
// It is conserved when every enabled model is conservative and the field is constant in the orbital frame
// (equatorial orbit) or no magnetic model is on; otherwise it is not an integral and
// jacobi_integral_defined() is false (jacobi_integral() then gives the value of the conservative part).
#pragma once

#include "attsim/dynamics/attitude_dynamics.hpp"

namespace attsim {

template <typename T, typename ModelSetT, typename FieldT>
inline bool jacobi_integral_defined(const AttitudeDynamics<T, ModelSetT, FieldT>& sys) noexcept {
  return sys.torques.all_enabled_conservative() &&
         (!sys.torques.any_magnetic_enabled() || sys.field.constant_in_orbit_frame());
}

/// E [J] at state x and time t (t only matters through the field, which E requires to be constant).
template <typename T, typename ModelSetT, typename FieldT>
inline T jacobi_integral(const AttitudeDynamics<T, ModelSetT, FieldT>& sys,
                         const typename AttitudeDynamics<T, ModelSetT, FieldT>::State& x, T t) noexcept {
  const auto c = sys.context(x, t);
  const Vec3<T> w_rel = sys.relative_rate(x, c);
  const T kinetic = T(0.5) * w_rel.dot(sys.inertia.cwiseProduct(w_rel));
  const T centrifugal = T(-0.5) * sys.omega0 * sys.omega0 * c.Y_B.dot(sys.inertia.cwiseProduct(c.Y_B));
  return kinetic + centrifugal + sys.torques.potential(c);
}

}  // namespace attsim
