/* attsim/attsim.h — the C API of the attsim firmware (C99 and C++).
 *
 * A simulator lives in caller-provided storage (attsim_sim_f / attsim_sim_d): no allocation ever.
 * Conventions: SI units; q_OB Hamilton, scalar first (w, x, y, z), v_O = q_OB ⊗ v_B ⊗ q_OB*;
 * omega_BN_B the absolute angular rate in body axes; angles (pitch α, yaw β, roll γ) in radians as in
 * attsim/math/angles.hpp. Every function returns an attsim_status (ATTSIM_OK = 0) and, on error,
 * changes nothing.
 *
 *   attsim_params_d p;  attsim_sim_d sim;  double q[4];
 *   attsim_params_default_d(&p);
 *   p.magnet_enabled = 1;  p.magnet_dipole[2] = 0.3;
 *   if (attsim_init_d(&sim, &p) != ATTSIM_OK) { ... }
 *   attsim_step_d(&sim, 600);
 *   attsim_get_quaternion_d(&sim, q);
 */
#ifndef ATTSIM_ATTSIM_H
#define ATTSIM_ATTSIM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes; the same values as attsim::Status. */
typedef enum attsim_status {
  ATTSIM_OK = 0,
  ATTSIM_NON_FINITE_PARAMETER,
  ATTSIM_NON_POSITIVE_INERTIA,
  ATTSIM_INERTIA_TRIANGLE_VIOLATED,
  ATTSIM_INVALID_TIME_STEP,
  ATTSIM_ORBIT_BELOW_SURFACE,
  ATTSIM_NON_POSITIVE_GRAVITY_CONSTANT,
  ATTSIM_NON_POSITIVE_FIELD_RADIUS,
  ATTSIM_INVALID_INITIAL_QUATERNION,
  ATTSIM_ZERO_SHELL_AXIS,
  ATTSIM_ASYMMETRIC_SUSCEPTIBILITY,
  ATTSIM_NEGATIVE_DRAG_FORCE,
  ATTSIM_NON_FINITE_STATE,
  ATTSIM_NULL_ARGUMENT,
  ATTSIM_NOT_INITIALISED,
  ATTSIM_SIMULATOR_FAULTED,
  ATTSIM_STEP_COUNT_TOO_LARGE,
  ATTSIM_ENERGY_UNDEFINED,
  ATTSIM_EPOCH_OUT_OF_RANGE,
  /* Not a status: a negative 32-bit enumerator gives the enum the range of int, so that any int a
     caller passes is a value of the type (attsim_status_name answers "unknown"). */
  ATTSIM_STATUS_INT_RANGE_ = -0x7FFFFFFF - 1
} attsim_status;

/* Lower-case name of a status ("non_positive_inertia"); "unknown" for any other value. */
const char* attsim_status_name(attsim_status s);

/* Declares the parameter, storage and telemetry types and the functions of one scalar type.
   NOLINTBEGIN(bugprone-macro-parentheses): S is a name suffix and T a type, neither an expression. */
#define ATTSIM_DECLARE_C_API(S, T, STORAGE_WORDS)                                                      \
  typedef struct attsim_params_##S {                                                                  \
    T inertia[3];               /* [kg m^2] principal moments A, B, C */                              \
    T orbit_radius;             /* [m] circular orbit radius */                                       \
    T inclination;              /* [rad] */                                                           \
    T arg_latitude0;            /* [rad] argument of latitude at t0 */                                \
    T mu;                       /* [m^3/s^2] gravitational parameter */                               \
    T field_equatorial;         /* [T] dipole equatorial surface field B_e */                         \
    T field_reference_radius;   /* [m] dipole reference radius */                                     \
    int gravity_gradient_enabled; /* 0 or 1 */                                                        \
    int magnet_enabled;         /* 0 or 1 */                                                          \
    T magnet_dipole[3];         /* [A m^2] permanent dipole, body axes */                             \
    int shell_enabled;          /* 0 or 1: induced magnetization k (B.e) e along shell_axis */       \
    T shell_k;                  /* [A m^2 / T] */                                                     \
    T shell_axis[3];            /* [-] any non-zero length */                                         \
    int aero_enabled;           /* 0 or 1 */                                                          \
    T drag_force;               /* [N] Q >= 0 */                                                      \
    T center_of_pressure[3];    /* [m] body axes */                                                   \
    T q_OB[4];                  /* [-] initial attitude (w, x, y, z); normalised by init */           \
    T omega_BN_B[3];            /* [rad/s] initial absolute rate, body axes */                        \
    T dt;                       /* [s] step */                                                        \
    T t0;                       /* [s] initial time */                                                \
  } attsim_params_##S;                                                                                \
  /* Opaque simulator storage; declare it anywhere (static, stack, struct member). */                \
  typedef struct attsim_sim_##S {                                                                     \
    union { uint64_t words[STORAGE_WORDS]; double align_d; void* align_p; } opaque;                   \
  } attsim_sim_##S;                                                                                   \
  /* Per-torque body-axis torques [N m] at the current state. */                                      \
  typedef struct attsim_torques_##S {                                                                 \
    T gravity_gradient[3];                                                                            \
    T magnet[3];                                                                                      \
    T shell[3];                                                                                       \
    T aero[3];                                                                                        \
    T total[3];                                                                                       \
  } attsim_torques_##S;                                                                               \
  /* Fills p with the reference satellite (3U CubeSat, 500 km equatorial, gravity gradient on). */     \
  attsim_status attsim_params_default_##S(attsim_params_##S* p);                                      \
  /* Validates p and initialises sim; on error sim is left as it was. */                              \
  attsim_status attsim_init_##S(attsim_sim_##S* sim, const attsim_params_##S* p);                     \
  /* Advances n steps (all or nothing); on error the state is unchanged. */                           \
  attsim_status attsim_step_##S(attsim_sim_##S* sim, uint32_t n);                                     \
  attsim_status attsim_get_quaternion_##S(const attsim_sim_##S* sim, T q_OB[4]);                      \
  attsim_status attsim_get_rate_##S(const attsim_sim_##S* sim, T omega_BN_B[3]);                      \
  attsim_status attsim_get_angles_##S(const attsim_sim_##S* sim, T angles[3]);                        \
  attsim_status attsim_get_time_##S(const attsim_sim_##S* sim, T* t);                                 \
  /* Jacobi integral [J]; ATTSIM_ENERGY_UNDEFINED on an inclined orbit with magnetic torques,        \
     ATTSIM_NON_FINITE_STATE (nothing written) when it overflows at this state. */                    \
  attsim_status attsim_get_energy_##S(const attsim_sim_##S* sim, T* energy);                          \
  /* Each torque at the current state; ATTSIM_NON_FINITE_STATE (nothing written) when one overflows. */ \
  attsim_status attsim_get_torques_##S(const attsim_sim_##S* sim, attsim_torques_##S* out);

ATTSIM_DECLARE_C_API(f, float, 48)
ATTSIM_DECLARE_C_API(d, double, 80)

#undef ATTSIM_DECLARE_C_API
/* NOLINTEND(bugprone-macro-parentheses) */

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_ATTSIM_H */
