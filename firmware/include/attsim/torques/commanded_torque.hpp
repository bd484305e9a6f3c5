// attsim/torques/commanded_torque.hpp — an external body torque commanded between steps (reaction
// wheels or thrusters seen as a torque on the body, a test's disturbance).
//
//   M = tau_cmd            [N m], body axes
// Set between steps (Simulator::set_command_torque), held over every step until changed (zero-order
// hold). A zero command disables the model: the plant's steps are then exactly those without it. Does
// work on the body, so E (dynamics/jacobi_integral.hpp) is undefined while the command is nonzero.
#pragma once

#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

/// An external body torque commanded by flight software (a wheel, a thruster), held between steps.
template <typename T> struct CommandedTorque {
  bool enabled = false;                   //!< a nonzero command is held
  Vec3<T> tau_B = Vec3<T>::Zero();        //!< [N m] commanded torque, body axes

  static constexpr bool magnetic = false;      //!< reads nothing of the context
  static constexpr bool conservative = false;  //!< an input, not a potential

  /// tau_B [N m], body axes, whatever the stage.
  Vec3<T> torque(const TorqueContext<T>&) const noexcept { return tau_B; }

  /// non_finite_parameter unless tau_B is finite.
  Status validate() const noexcept { return all_finite(tau_B) ? Status::ok : Status::non_finite_parameter; }

  /// Holds the command tau [N m] (on when nonzero); non_finite_parameter and no change when it is not
  /// finite.
  Status command(const Vec3<T>& tau) noexcept {
    if (!all_finite(tau)) return Status::non_finite_parameter;
    tau_B = tau;
    enabled = !(tau(0) == T(0) && tau(1) == T(0) && tau(2) == T(0));
    return Status::ok;
  }
};

}  // namespace attsim
