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
 */
#ifndef ATTSIM_CORE_STATUS_LIST_H
#define ATTSIM_CORE_STATUS_LIST_H

/* clang-format off */
#define ATTSIM_STATUS_LIST(X)                                                                              \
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
    "the Jacobi integral is not defined for an inclined orbit with magnetic torques")                     \
  X(EPOCH_OUT_OF_RANGE, epoch_out_of_range,                                                                \
    "the epoch is outside the field model's validity (IGRF-14: 1900.0 to 2030.0)")
/* clang-format on */

#endif /* ATTSIM_CORE_STATUS_LIST_H */
