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
  zero_rod_axis,                 //!< a hysteresis rod's axis is the zero vector
  non_positive_rod_volume,       //!< a hysteresis rod's volume V is <= 0
  non_positive_rod_coercivity,   //!< a hysteresis rod's coercivity H_c is <= 0
  non_positive_rod_saturation,   //!< a hysteresis rod's saturation B_s is <= 0
  invalid_rod_remanence,         //!< a hysteresis rod's remanence is not in 0 < B_r < B_s
  rod_flux_density_out_of_range, //!< a hysteresis rod's initial flux density has |B(0)| >= B_s
  too_many_rods,                 //!< the rod count is negative or above the capacity
  asymmetric_eddy_tensor,        //!< the eddy-current damping tensor M is not symmetric
  indefinite_eddy_tensor,        //!< the eddy-current damping tensor M is not positive semi-definite
};

/// Number of distinct Status values (for tables and tests).
inline constexpr int status_count = static_cast<int>(Status::indefinite_eddy_tensor) + 1;

/// A stable, lower-case identifier for each status, e.g. "non_positive_inertia"; "unknown" otherwise
/// (also for the passive-magnetic models' statuses in a program that does not use those models).
const char* status_name(Status s) noexcept;

namespace detail {
/// The first of the passive-magnetic models' statuses (their names are in status_passive.cpp).
inline constexpr int first_passive_status = static_cast<int>(Status::zero_rod_axis);
/// Name of a passive-magnetic status (status_passive.cpp; weak here, so only programs that link it pay).
__attribute__((weak)) const char* passive_status_name(Status s) noexcept;
/// Called by the passive-magnetic models' validate(): links status_passive.cpp into their programs.
void link_passive_status_names() noexcept;
}  // namespace detail

}  // namespace attsim
