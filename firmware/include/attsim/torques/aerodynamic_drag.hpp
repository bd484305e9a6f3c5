// attsim/torques/aerodynamic_drag.hpp — torque of the drag force at a centre of pressure (paper 2).
//
// A force of magnitude Q opposite to the orbital velocity (−X), applied at r_cp in body axes:
//   M = r_cp × (−Q X̂_B)        [N m]
//   potential: Q r_cp · X̂_B    [J]
// Assumptions (paper 2): force along −X only, no effect on the orbit, atmosphere rotation neglected.
#pragma once

#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

/// The drag force's torque about the centre of mass (a stateless, conservative model).
template <typename T> struct AerodynamicDrag {
  bool enabled = false;                  //!< include this torque
  T force = T(0);                        //!< [N] drag force magnitude Q >= 0
  Vec3<T> r_cp_B = Vec3<T>::Zero();      //!< [m] centre of pressure from the centre of mass, body axes

  /// r_cp × (−Q X̂_B) [N m], body axes.
  Vec3<T> torque(const TorqueContext<T>& c) const noexcept { return (-force) * r_cp_B.cross(c.X_B); }

  /// Q r_cp · X̂_B [J], its term of the Jacobi integral.
  T potential(const TorqueContext<T>& c) const noexcept { return force * r_cp_B.dot(c.X_B); }

  static constexpr bool magnetic = false;  //!< does not depend on the field

  static constexpr bool conservative = true;  //!< derives from potential()

  /// non_finite_parameter, negative_drag_force, or ok.
  Status validate() const noexcept {
    if (!is_finite(force) || !all_finite(r_cp_B)) return Status::non_finite_parameter;
    if (force < T(0)) return Status::negative_drag_force;
    return Status::ok;
  }
};

}  // namespace attsim
