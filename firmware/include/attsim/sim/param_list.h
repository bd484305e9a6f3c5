/* attsim/sim/param_list.h — the one list of simulator parameters (C99 and C++).
 *
 * ATTSIM_PARAM_LIST(X, T) calls X(type, name, dim, via, member, key, doc) once per field of the C
 * parameter struct, in struct order, with T the scalar of the struct being expanded:
 *   type    T, or int for a 0/1 switch
 *   name    the field of attsim_params_f / attsim_params_d (attsim/attsim.h)
 *   dim     [n] for a vector of n values, empty for one value
 *   via     COPY   the field is attsim::SimulatorParams<T>::member, one to one (bool for a switch,
 *                  Vec<n> for a vector): the C API converts it both ways, the host casts it between
 *                  scalars, and the fuzzer edits it, all from this line;
 *           SHELL  the field is one of the shell's (k, axis) pair, which make_shell turns into
 *                  shell.K (firmware/src/c_api_internal.hpp converts it and gives its C default by hand)
 *   member  the SimulatorParams<T> member it becomes (for SHELL, the member it ends up in)
 *   key     the scenario-file key the value is read from (host/scenario/README.md), as written for the
 *           first of a key's alternative forms; "" when scenario files do not set it
 *   doc     unit and meaning
 *
 * Adding a parameter: put its member (with its default and its check in validate()) in
 * SimulatorParams, add one X(...) line here, read and write its key in host/scenario
 * (scenario_loader.cpp, scenario_writer.cpp; the round-trip test over this list fails until both know
 * it), and document it (docs/model.md, host/scenario/README.md). A new line changes the layout of the C
 * struct, which is part of the ABI: add at the end of the group it belongs to and say so in the docs.
 */
#ifndef ATTSIM_SIM_PARAM_LIST_H
#define ATTSIM_SIM_PARAM_LIST_H

/* clang-format off */
#define ATTSIM_PARAM_LIST(X, T)                                                                              \
  X(T,   inertia,                  [3], COPY,  inertia,                 "satellite.inertia",                  \
    "[kg m^2] principal moments A, B, C")                                                                    \
  X(T,   orbit_radius,             ,    COPY,  orbit.radius,            "orbit.radius",                       \
    "[m] circular orbit radius")                                                                             \
  X(T,   inclination,              ,    COPY,  orbit.inclination,       "orbit.inclination_deg",              \
    "[rad] orbit inclination")                                                                               \
  X(T,   arg_latitude0,            ,    COPY,  orbit.arg_latitude0,     "orbit.arg_latitude_deg",             \
    "[rad] argument of latitude at t = 0: u(t) = u0 + w0 t, t the absolute time (t0 + k dt)")               \
  X(T,   mu,                       ,    COPY,  orbit.mu,                "orbit.mu",                           \
    "[m^3/s^2] gravitational parameter")                                                                     \
  X(T,   field_equatorial,         ,    COPY,  field.equatorial,        "field.equatorial_T",                 \
    "[T] dipole equatorial surface field B_e")                                                               \
  X(T,   field_reference_radius,   ,    COPY,  field.reference_radius,  "field.reference_radius",             \
    "[m] dipole reference radius")                                                                           \
  X(int, gravity_gradient_enabled, ,    COPY,  gravity_gradient.enabled, "torques.gravity_gradient",          \
    "0 or 1")                                                                                                \
  X(int, magnet_enabled,           ,    COPY,  magnet.enabled,          "torques.magnet.enabled",             \
    "0 or 1")                                                                                                \
  X(T,   magnet_dipole,            [3], COPY,  magnet.m_B,              "torques.magnet.dipole",              \
    "[A m^2] permanent dipole, body axes")                                                                   \
  X(int, shell_enabled,            ,    COPY,  shell.enabled,           "torques.shell.enabled",              \
    "0 or 1: induced magnetization k (B.e) e along shell_axis")                                              \
  X(T,   shell_k,                  ,    SHELL, shell.K,                 "torques.shell.k",                    \
    "[A m^2 / T] induced-magnetization coefficient")                                                         \
  X(T,   shell_axis,               [3], SHELL, shell.K,                 "torques.shell.axis",                 \
    "[-] shell axis, body axes, any non-zero length")                                                        \
  X(int, aero_enabled,             ,    COPY,  aero.enabled,            "torques.aero.enabled",               \
    "0 or 1")                                                                                                \
  X(T,   drag_force,               ,    COPY,  aero.force,              "torques.aero.force",                 \
    "[N] drag force Q >= 0")                                                                                 \
  X(T,   center_of_pressure,       [3], COPY,  aero.r_cp_B,             "torques.aero.center_of_pressure",    \
    "[m] centre of pressure from the centre of mass, body axes")                                             \
  X(T,   q_OB,                     [4], COPY,  q_OB,                    "initial.quaternion",                 \
    "[-] initial attitude (w, x, y, z); normalised by init")                                                 \
  X(T,   omega_BN_B,               [3], COPY,  omega_BN_B,              "initial.rate_abs",                   \
    "[rad/s] initial absolute rate, body axes")                                                              \
  X(T,   dt,                       ,    COPY,  dt,                      "run.step",                           \
    "[s] fixed step")                                                                                        \
  X(T,   t0,                       ,    COPY,  t0,                      "",                                   \
    "[s] time at tick 0")
/* clang-format on */

#endif /* ATTSIM_SIM_PARAM_LIST_H */
