// attsim/torques/gravity_gradient.hpp — gravity-gradient torque (both papers, docs/model.md §4).
//
//   M_gg = 3 ω0² Ẑ_B × (J Ẑ_B) = 3 ω0² ((C−B) a32 a33, (A−C) a33 a31, (B−A) a31 a32)     [N m]
//   potential (its term of the Jacobi integral): (3/2) ω0² Ẑ_Bᵀ J Ẑ_B                     [J]
#pragma once

#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

/// The gravity-gradient torque of a circular orbit (stateless, conservative; the body's J from the context).
template <typename T> struct GravityGradient {
  bool enabled = true;  //!< include this torque

  /// 3 ω0² Ẑ_B × (J Ẑ_B) [N m], body axes, in Euler's component form.
  Vec3<T> torque(const TorqueContext<T>& c) const noexcept {
    const Vec3<T>& z = c.Z_B;
    const T k = T(3) * c.omega0 * c.omega0;
    return Vec3<T>(k * (c.inertia(2) - c.inertia(1)) * z(1) * z(2),
                   k * (c.inertia(0) - c.inertia(2)) * z(2) * z(0),
                   k * (c.inertia(1) - c.inertia(0)) * z(0) * z(1));
  }

  /// (3/2) ω0² Ẑ_Bᵀ J Ẑ_B [J], its term of the Jacobi integral.
  T potential(const TorqueContext<T>& c) const noexcept {
    const Vec3<T>& z = c.Z_B;
    return T(1.5) * c.omega0 * c.omega0 *
           (c.inertia(0) * z(0) * z(0) + c.inertia(1) * z(1) * z(1) + c.inertia(2) * z(2) * z(2));
  }

  static constexpr bool magnetic = false;  //!< does not depend on the field

  static constexpr bool conservative = true;  //!< derives from potential()

  /// Always ok: the model has no parameters of its own (the inertia is validated with the body).
  Status validate() const noexcept { return Status::ok; }
};

}  // namespace attsim
