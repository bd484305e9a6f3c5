// status_message.hpp — English descriptions of attsim::Status for the host tools' error lines.
//
// The firmware carries only the names (attsim::status_name); the sentences live here, on the host,
// so that they cost no flash on board. The switch has no default: -Wswitch flags a Status added to
// the firmware without a sentence here.
#pragma once

#include "attsim/core/status.hpp"

namespace attsim::host {

/// A one-line English description of s; "unknown status code" for a value outside the enum.
constexpr const char* status_message(Status s) noexcept {
  switch (s) {
    case Status::ok: return "success";
    case Status::non_finite_parameter: return "a parameter is NaN or infinite";
    case Status::non_positive_inertia: return "a principal moment of inertia is not positive";
    case Status::inertia_triangle_violated:
      return "the principal moments violate the triangle inequality A + B >= C";
    case Status::invalid_time_step: return "the time step is not a positive finite number";
    case Status::orbit_below_surface: return "the orbit radius is below the Earth's equatorial radius";
    case Status::non_positive_gravity_constant: return "the gravitational parameter mu is not positive";
    case Status::non_positive_field_radius: return "the dipole field's reference radius is not positive";
    case Status::invalid_initial_quaternion: return "the initial quaternion is zero";
    case Status::zero_shell_axis: return "the induced-magnetization shell axis is the zero vector";
    case Status::asymmetric_susceptibility: return "the susceptibility tensor is not symmetric";
    case Status::negative_drag_force: return "the drag force is negative";
    case Status::non_finite_state:
      return "a step or a read-out would produce a non-finite value; nothing was changed";
    case Status::null_argument: return "a required pointer argument is null";
    case Status::not_initialised: return "the simulator has not been initialised successfully";
    case Status::simulator_faulted: return "a previous step failed; initialise the simulator again";
    case Status::step_count_too_large:
      return "the steps requested exceed the per-call limit or the tick counter's range";
    case Status::energy_undefined:
      return "the Jacobi integral is not defined for an inclined orbit with magnetic torques";
    case Status::epoch_out_of_range:
      return "the epoch is outside the field model's validity (IGRF-14: 1900.0 to 2030.0)";
  }
  return "unknown status code";
}

}  // namespace attsim::host
