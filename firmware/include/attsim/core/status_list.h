/* attsim/core/status_list.h — the one list of attsim status codes (C99 and C++).
 *
 * ATTSIM_STATUS_LIST(X) calls X(CNAME, name, message) once per status, in value order from 0:
 *   CNAME    upper-case suffix of the C enumerator ATTSIM_<CNAME> (attsim/attsim.h)
 *   name     the attsim::Status enumerator (attsim/core/status.hpp) and the string attsim_status_name
 *            returns ("non_positive_inertia")
 *   message  the English sentence the host tools print (host/src/status_message.hpp); a string
 *            literal that only host code expands, so it costs no flash on board
 *
 * Adding a status: append one X(...) line at the end (values are part of the C ABI: never reorder or
 * remove one), then say where it is returned in the docs. The C enum, the C++ enum, the names and the
 * host messages all follow from this line.
 *
 * The list is two parts: ATTSIM_STATUS_LIST_CORE, whose names every program with attsim_status_name
 * carries (firmware/src/status.cpp), then ATTSIM_STATUS_LIST_PASSIVE, the passive-magnetic models'
 * statuses, whose names only a program using those models links (firmware/src/status_passive.cpp).
 * A new status goes at the end of the passive part, or of the core part while the passive part is empty.
 */
#ifndef ATTSIM_CORE_STATUS_LIST_H
#define ATTSIM_CORE_STATUS_LIST_H

/* clang-format off */
#define ATTSIM_STATUS_LIST(X) ATTSIM_STATUS_LIST_CORE(X) ATTSIM_STATUS_LIST_PASSIVE(X)

#define ATTSIM_STATUS_LIST_CORE(X)                                                                         \
  X(OK, ok, "success")                                                                                     \
  X(NON_FINITE_PARAMETER, non_finite_parameter, "a parameter is NaN or infinite")                          \
  X(NON_POSITIVE_INERTIA, non_positive_inertia, "a principal moment of inertia is not positive")           \
  X(INERTIA_TRIANGLE_VIOLATED, inertia_triangle_violated,                                                  \
    "the principal moments violate the triangle inequality A + B >= C")                                    \
  X(INVALID_TIME_STEP, invalid_time_step, "the time step is not a positive finite number")                 \
  X(ORBIT_BELOW_SURFACE, orbit_below_surface, "the orbit radius is below the Earth's equatorial radius")   \
  X(NON_POSITIVE_GRAVITY_CONSTANT, non_positive_gravity_constant,                                          \
    "the gravitational parameter mu is not positive")                                                      \
  X(NON_POSITIVE_FIELD_RADIUS, non_positive_field_radius,                                                  \
    "the dipole field's reference radius is not positive")                                                 \
  X(INVALID_INITIAL_QUATERNION, invalid_initial_quaternion, "the initial quaternion is zero")              \
  X(ZERO_SHELL_AXIS, zero_shell_axis, "the induced-magnetization shell axis is the zero vector")           \
  X(ASYMMETRIC_SUSCEPTIBILITY, asymmetric_susceptibility, "the susceptibility tensor is not symmetric")    \
  X(NEGATIVE_DRAG_FORCE, negative_drag_force, "the drag force is negative")                                \
  X(NON_FINITE_STATE, non_finite_state,                                                                    \
    "a step or a read-out would produce a non-finite value; nothing was changed")                          \
  X(NULL_ARGUMENT, null_argument, "a required pointer argument is null")                                   \
  X(NOT_INITIALISED, not_initialised, "the simulator has not been initialised successfully")               \
  X(SIMULATOR_FAULTED, simulator_faulted, "a previous step failed; initialise the simulator again")        \
  X(STEP_COUNT_TOO_LARGE, step_count_too_large,                                                            \
    "the steps requested exceed the per-call limit or the tick counter's range")                           \
  X(ENERGY_UNDEFINED, energy_undefined,                                                                    \
    "the Jacobi integral is not defined here (an inclined orbit with magnetic torques, or a "              \
    "non-conservative model on)")                                                                          \
  X(EPOCH_OUT_OF_RANGE, epoch_out_of_range,                                                                \
    "the epoch is outside the field model's validity (IGRF-14: 1900.0 to 2030.0)")

#define ATTSIM_STATUS_LIST_PASSIVE(X)                                                                      \
  X(ZERO_ROD_AXIS, zero_rod_axis, "a hysteresis rod's axis is the zero vector")                            \
  X(NON_POSITIVE_ROD_VOLUME, non_positive_rod_volume, "a hysteresis rod's volume is not positive")         \
  X(NON_POSITIVE_ROD_COERCIVITY, non_positive_rod_coercivity,                                              \
    "a hysteresis rod's coercivity H_c is not positive")                                                   \
  X(NON_POSITIVE_ROD_SATURATION, non_positive_rod_saturation,                                              \
    "a hysteresis rod's saturation flux density B_s is not positive")                                      \
  X(INVALID_ROD_REMANENCE, invalid_rod_remanence,                                                          \
    "a hysteresis rod's remanence B_r is not between 0 and its saturation B_s (exclusive)")                \
  X(ROD_FLUX_DENSITY_OUT_OF_RANGE, rod_flux_density_out_of_range,                                          \
    "a hysteresis rod's initial flux density is not strictly inside (-B_s, B_s)")                          \
  X(TOO_MANY_RODS, too_many_rods, "the rod count is negative or above the rod set's capacity")             \
  X(ASYMMETRIC_EDDY_TENSOR, asymmetric_eddy_tensor, "the eddy-current damping tensor is not symmetric")    \
  X(INDEFINITE_EDDY_TENSOR, indefinite_eddy_tensor,                                                        \
    "the eddy-current damping tensor is not positive semi-definite")
/* clang-format on */

#endif /* ATTSIM_CORE_STATUS_LIST_H */
