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
 *
 * Storage: pass an attsim_sim_f / attsim_sim_d that is zeroed (static storage is; memset a local or a
 * struct member) or that a successful attsim_init_* initialised at this address. Zeroed storage is
 * reported ATTSIM_NOT_INITIALISED by every call but init, and so is a byte copy of an initialised
 * storage placed elsewhere (initialise each simulator itself); bytes saved from a storage and written
 * back into that same storage are the simulator they were (a checkpoint: the simulator holds values
 * only, no pointers). Storage holding arbitrary
 * bytes (an uninitialised local) is outside this contract: it is reported not initialised except
 * with a negligible chance that cannot be ruled out. A rejected attsim_init_* leaves the storage as
 * it was: a simulator initialised before keeps its state and its old parameters, so check the status.
 *
 * Threads: one simulator, one caller at a time (no two calls on the same storage may overlap).
 * Different simulators share nothing and may be used from different threads at once, as may
 * attsim_params_default_* and attsim_status_name; no function keeps global state.
 */
#ifndef ATTSIM_ATTSIM_H
#define ATTSIM_ATTSIM_H

#include <stdint.h>

#include "attsim/core/status_list.h"
#include "attsim/sim/param_list.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes, ATTSIM_OK = 0 then one per line of attsim/core/status_list.h (the values of
   attsim::Status). */
#define ATTSIM_STATUS_ENUMERATOR_(CNAME, name, message) ATTSIM_##CNAME,
typedef enum attsim_status {
  ATTSIM_STATUS_LIST(ATTSIM_STATUS_ENUMERATOR_)
  /* Not a status: a negative 32-bit enumerator gives the enum the range of int, so that any int a
     caller passes is a value of the type (attsim_status_name answers "unknown"). */
  ATTSIM_STATUS_INT_RANGE_ = -0x7FFFFFFF - 1
} attsim_status;
#undef ATTSIM_STATUS_ENUMERATOR_

/* Lower-case name of a status ("non_positive_inertia"); "unknown" for any other value. */
const char* attsim_status_name(attsim_status s);

/* One field of the parameter struct. */
#define ATTSIM_PARAM_FIELD_(type, name, dim, via, member, key, doc) type name dim;

/* Declares the parameter, storage and telemetry types and the functions of one scalar type.
   NOLINTBEGIN(bugprone-macro-parentheses): S is a name suffix and T a type, neither an expression. */
#define ATTSIM_DECLARE_C_API(S, T, STORAGE_WORDS)                                                      \
  /* The parameters, one field per line of attsim/sim/param_list.h (units and meaning there). */      \
  typedef struct attsim_params_##S {                                                                  \
    ATTSIM_PARAM_LIST(ATTSIM_PARAM_FIELD_, T)                                                         \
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
  /* q_OB (w, x, y, z), body to orbital axes, read out normalised. */                                 \
  attsim_status attsim_get_quaternion_##S(const attsim_sim_##S* sim, T q_OB[4]);                      \
  /* omega_BN_B [rad/s], the absolute rate in body axes. */                                           \
  attsim_status attsim_get_rate_##S(const attsim_sim_##S* sim, T omega_BN_B[3]);                      \
  /* (pitch, yaw, roll) [rad]: C_OB = R_Y(pitch) R_Z(yaw) R_X(roll) (docs/model.md). */               \
  attsim_status attsim_get_angles_##S(const attsim_sim_##S* sim, T angles[3]);                        \
  /* t [s] = t0 + steps taken x dt (the parameters' t0 and dt). */                                    \
  attsim_status attsim_get_time_##S(const attsim_sim_##S* sim, T* t);                                 \
  /* Jacobi integral [J]; ATTSIM_ENERGY_UNDEFINED on an inclined orbit with magnetic torques or while \
     a command is nonzero,                                                                            \
     ATTSIM_NON_FINITE_STATE (nothing written) when it overflows at this state. */                    \
  attsim_status attsim_get_energy_##S(const attsim_sim_##S* sim, T* energy);                          \
  /* Each torque at the current state; ATTSIM_NON_FINITE_STATE (nothing written) when one overflows.   \
     In attsim::firmware_closed_loop `total` also holds the commanded torques. */                     \
  attsim_status attsim_get_torques_##S(const attsim_sim_##S* sim, attsim_torques_##S* out);           \
  /* Magnetometer: the geomagnetic field B_B [T] in body axes at the current state and time           \
     (noiseless; whether or not a magnetic torque is on). */                                          \
  attsim_status attsim_get_field_body_##S(const attsim_sim_##S* sim, T B_B[3]);                       \
  /* Command inputs, defined in attsim::firmware_closed_loop only (libattsim_closed_loop.a). Each is    \
     held from the next attsim_step on until it is set again (zero-order hold) and evaluated at every \
     RK stage: the dipole m_B [A m^2] (magnetorquers, torque m_B x B_B with the stage's field) and the \
     external torque tau_B [N m], both in body axes. A zero command turns the input off (the steps are \
     then exactly those of the plant without it); a non-finite one is refused with                    \
     ATTSIM_NON_FINITE_PARAMETER and changes nothing. attsim_init clears both. While either is        \
     nonzero attsim_get_energy returns ATTSIM_ENERGY_UNDEFINED (E is then not an integral). */         \
  attsim_status attsim_set_command_dipole_##S(attsim_sim_##S* sim, const T m_B[3]);                   \
  attsim_status attsim_set_command_torque_##S(attsim_sim_##S* sim, const T tau_B[3]);

ATTSIM_DECLARE_C_API(f, float, 48)
ATTSIM_DECLARE_C_API(d, double, 80)

#undef ATTSIM_DECLARE_C_API
#undef ATTSIM_PARAM_FIELD_

/* The passive-magnetic set: the standard torques, hysteresis rods (flux densities integrated with the
   attitude) and eddy-current damping (docs/model.md, docs/integration.md). Its own parameter, storage
   and telemetry types; the functions mirror the standard ones with the prefix attsim_passive_. Rods
   with the same axis, loop and initial flux density share one evaluation at each RK stage (a redundant
   pair costs one rod; docs/performance.md). */
#define ATTSIM_ROD_CAPACITY 8 /* most rods of a passive simulator */

#define ATTSIM_DECLARE_PASSIVE_C_API(S, T, STORAGE_WORDS)                                              \
  /* One hysteresis rod. */                                                                           \
  typedef struct attsim_rod_##S {                                                                     \
    T axis[3];                  /* [-] rod axis, body axes, any non-zero length */                    \
    T volume;                   /* [m^3] V > 0 */                                                     \
    T coercivity;               /* [A/m] H_c > 0 */                                                   \
    T remanence;                /* [T] 0 < B_r < B_s */                                               \
    T saturation;               /* [T] B_s > 0 */                                                     \
    int has_initial_flux_density; /* 0: B(0) on the limb of the initial sign of dH/dt */              \
    T initial_flux_density;     /* [T] |B(0)| < B_s, when has_initial_flux_density is 1 */            \
  } attsim_rod_##S;                                                                                   \
  typedef struct attsim_passive_params_##S {                                                          \
    attsim_params_##S standard;   /* body, orbit, standard torques, initial state, step */           \
    int rods_enabled;             /* 0 or 1 */                                                        \
    int rod_count;                /* 0..ATTSIM_ROD_CAPACITY */                                        \
    attsim_rod_##S rods[ATTSIM_ROD_CAPACITY]; /* rods[0..rod_count) */                                \
    int eddy_enabled;             /* 0 or 1 */                                                        \
    T eddy_tensor[9];             /* [S m^4] M, row-major, symmetric positive semi-definite */        \
  } attsim_passive_params_##S;                                                                        \
  typedef struct attsim_passive_sim_##S {                                                             \
    union { uint64_t words[STORAGE_WORDS]; double align_d; void* align_p; } opaque;                   \
  } attsim_passive_sim_##S;                                                                           \
  /* Per-model body-axis torques [N m]; standard.total is the sum of every enabled model. */          \
  typedef struct attsim_passive_torques_##S {                                                         \
    attsim_torques_##S standard;                                                                      \
    T rods[3];                                                                                        \
    T eddy[3];                                                                                        \
  } attsim_passive_torques_##S;                                                                       \
  /* The standard defaults, rods and eddy currents off (rod axes x, eddy tensor zero). */             \
  attsim_status attsim_passive_params_default_##S(attsim_passive_params_##S* p);                      \
  /* Validates p (rods and eddy tensor included) and initialises sim; on error sim is left as it was. */\
  attsim_status attsim_passive_init_##S(attsim_passive_sim_##S* sim, const attsim_passive_params_##S* p); \
  /* Advances n steps (all or nothing); on error the state is unchanged. */                           \
  attsim_status attsim_passive_step_##S(attsim_passive_sim_##S* sim, uint32_t n);                     \
  /* As the standard read-outs: q_OB, omega_BN_B [rad/s], (pitch, yaw, roll) [rad], t [s]. */         \
  attsim_status attsim_passive_get_quaternion_##S(const attsim_passive_sim_##S* sim, T q_OB[4]);      \
  attsim_status attsim_passive_get_rate_##S(const attsim_passive_sim_##S* sim, T omega_BN_B[3]);      \
  attsim_status attsim_passive_get_angles_##S(const attsim_passive_sim_##S* sim, T angles[3]);        \
  attsim_status attsim_passive_get_time_##S(const attsim_passive_sim_##S* sim, T* t);                 \
  /* ATTSIM_ENERGY_UNDEFINED whenever the rods or eddy currents are on (they dissipate). */           \
  attsim_status attsim_passive_get_energy_##S(const attsim_passive_sim_##S* sim, T* energy);          \
  attsim_status attsim_passive_get_torques_##S(const attsim_passive_sim_##S* sim, attsim_passive_torques_##S* out); \
  /* Flux densities B_i [T] of rods 0..ATTSIM_ROD_CAPACITY-1 (0 past rod_count); *held: bit i set when \
     rod i had to be held inside (-B_s, B_s) by a step since init. */                                 \
  attsim_status attsim_passive_get_rods_##S(const attsim_passive_sim_##S* sim, T B[ATTSIM_ROD_CAPACITY], \
                                            uint32_t* held);

ATTSIM_DECLARE_PASSIVE_C_API(f, float, 136)
ATTSIM_DECLARE_PASSIVE_C_API(d, double, 264)

#undef ATTSIM_DECLARE_PASSIVE_C_API
/* NOLINTEND(bugprone-macro-parentheses) */

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_ATTSIM_H */
