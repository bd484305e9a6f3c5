// attsim/torques/commanded_dipole.hpp — torque of a commanded magnetic dipole (magnetorquers).
//
//   M = m_cmd × B_B        [N m], m_cmd the commanded dipole [A m^2] in body axes, B_B the stage's field
// The command is set between steps (Simulator::set_command_dipole) and held over every step until it
// is changed (zero-order hold). A zero command disables the model, so the plant's steps are then
// exactly those of the plant without it. Not treated as conservative: a command that changes between
// steps does work that no potential accounts for, so E (dynamics/jacobi_integral.hpp) is undefined
// while the command is nonzero.
#pragma once

#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

/// A magnetorquer dipole commanded by flight software, held between steps (an input, not conservative).
template <typename T> struct CommandedDipole {
  bool enabled = false;                   //!< a nonzero command is held
  Vec3<T> m_B = Vec3<T>::Zero();          //!< [A m^2] commanded dipole, body axes

  static constexpr bool magnetic = true;       //!< reads the stage's field
  static constexpr bool conservative = false;  //!< the command is an input, not a potential

  /// m_B × B_B [N m], body axes, with the stage's field.
  Vec3<T> torque(const TorqueContext<T>& c) const noexcept { return m_B.cross(c.B_B); }

  /// non_finite_parameter unless m_B is finite.
  Status validate() const noexcept { return all_finite(m_B) ? Status::ok : Status::non_finite_parameter; }

  /// Holds the command m [A m^2] (on when nonzero); non_finite_parameter and no change when it is not
  /// finite.
  Status command(const Vec3<T>& m) noexcept {
    if (!all_finite(m)) return Status::non_finite_parameter;
    m_B = m;
    enabled = !(m(0) == T(0) && m(1) == T(0) && m(2) == T(0));
    return Status::ok;
  }
};

}  // namespace attsim
