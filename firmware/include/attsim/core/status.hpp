// attsim/core/status.hpp — the error codes every fallible firmware call returns.
//
// Nothing in the firmware aborts on bad input: validation and stepping return a Status, and a
// function that fails leaves its outputs and the simulator state exactly as they were.
#pragma once

namespace attsim {

enum class Status : int {
  ok = 0,                        //!< success
  non_finite_parameter,          //!< a parameter is NaN or infinite
  non_positive_inertia,          //!< a principal moment of inertia is <= 0
  inertia_triangle_violated,     //!< A, B, C violate A + B >= C (and permutations)
  invalid_time_step,             //!< dt <= 0 or not finite
  orbit_below_surface,           //!< orbit radius below the Earth's equatorial radius
  non_positive_gravity_constant, //!< mu <= 0
  non_positive_field_radius,     //!< the dipole field's reference radius is <= 0
  invalid_initial_quaternion,    //!< initial q_OB is zero (or too small to normalise)
  zero_shell_axis,               //!< the induced-magnetization shell axis is the zero vector
  asymmetric_susceptibility,     //!< the susceptibility tensor K is not symmetric
  negative_drag_force,           //!< the drag force Q is < 0
  non_finite_state,              //!< a step (or read-out) would give a non-finite value (nothing changed)
  null_argument,                 //!< a required pointer argument is null (C API)
  not_initialised,               //!< the simulator was not successfully initialised (C API)
  simulator_faulted,             //!< a previous step failed; re-initialise before stepping again
  step_count_too_large,          //!< step(n) with n above the per-call limit or past the last tick
  energy_undefined,              //!< the Jacobi integral does not exist for this configuration
  epoch_out_of_range,            //!< the field model's epoch is outside its validity (IGRF: 1900–2030)
};

/// Number of distinct Status values (for tables and tests).
inline constexpr int status_count = static_cast<int>(Status::epoch_out_of_range) + 1;

/// A stable, lower-case identifier for each status, e.g. "non_positive_inertia"; "unknown" otherwise.
const char* status_name(Status s) noexcept;

}  // namespace attsim
