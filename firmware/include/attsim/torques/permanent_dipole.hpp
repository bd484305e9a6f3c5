// attsim/torques/permanent_dipole.hpp — torque of a permanent magnet in the geomagnetic field.
//
//   M = m × B_B            [N m], m the dipole moment in body axes [A m^2] (paper 1: I η)
//   potential: −m · B_B    [J]
#pragma once

#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

/// A permanent magnet fixed in the body (stateless, conservative).
template <typename T> struct PermanentDipole {
  bool enabled = false;                  //!< include this torque
  Vec3<T> m_B = Vec3<T>::Zero();         //!< [A m^2] dipole moment, body axes

  /// m_B × B_B [N m], body axes.
  Vec3<T> torque(const TorqueContext<T>& c) const noexcept { return m_B.cross(c.B_B); }

  /// −m_B · B_B [J], its term of the Jacobi integral.
  T potential(const TorqueContext<T>& c) const noexcept { return -m_B.dot(c.B_B); }

  static constexpr bool magnetic = true;  //!< depends on the field

  static constexpr bool conservative = true;  //!< derives from potential()

  /// non_finite_parameter unless m_B is finite.
  Status validate() const noexcept { return all_finite(m_B) ? Status::ok : Status::non_finite_parameter; }
};

}  // namespace attsim
