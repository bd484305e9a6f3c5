/* attsim/attsim_igrf.h — the C API of the on-board IGRF-14 model (degree 13; C99 and C++), and of the
 * standard simulator flown in it (attsim_igrf_sim_*).
 *
 * The model lives in caller-provided storage (attsim_igrf_f / attsim_igrf_d): no allocation. Earth-fixed
 * axes E (E1 to the Greenwich meridian in the equator, E3 north); SI units: r_E [m], B_E [T]. The epoch
 * is a decimal year (year + seconds since 1 January 00:00 UTC / seconds in that year), 1900.0 to 2030.0;
 * its coefficients are formed once by attsim_igrf_init_*. Every function returns an attsim_status and,
 * on error, changes nothing (docs/field.md).
 *
 *   attsim_igrf_f model;  float r_E[3] = {6.9e6f, 0.0f, 0.0f}, B_E[3];
 *   if (attsim_igrf_init_f(&model, 2026.5f) != ATTSIM_OK) { ... }
 *   attsim_igrf_field_f(&model, r_E, B_E);
 */
#ifndef ATTSIM_ATTSIM_IGRF_H
#define ATTSIM_ATTSIM_IGRF_H

#include <stdint.h>

#include "attsim/attsim.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NOLINTBEGIN(bugprone-macro-parentheses): S is a name suffix and T a type, neither an expression. */
#define ATTSIM_DECLARE_IGRF_C_API(S, T, STORAGE_WORDS)                                                 \
  /* Opaque model storage; declare it anywhere (static, stack, struct member). */                     \
  typedef struct attsim_igrf_##S {                                                                    \
    union { uint64_t words[STORAGE_WORDS]; double align_d; void* align_p; } opaque;                   \
  } attsim_igrf_##S;                                                                                  \
  /* Forms the coefficients for decimal_year; ATTSIM_EPOCH_OUT_OF_RANGE outside 1900.0 to 2030.0. */ \
  attsim_status attsim_igrf_init_##S(attsim_igrf_##S* model, T decimal_year);                         \
  /* B_E [T] at the Earth-fixed position r_E [m]; ATTSIM_NON_FINITE_PARAMETER when r_E is zero or not \
     finite, ATTSIM_NON_FINITE_STATE when B_E would not be (near the centre), ATTSIM_NULL_ARGUMENT,  \
     ATTSIM_NOT_INITIALISED; nothing written unless ATTSIM_OK. */                                     \
  attsim_status attsim_igrf_field_##S(const attsim_igrf_##S* model, const T r_E[3], T B_E[3]);

ATTSIM_DECLARE_IGRF_C_API(f, float, 106)
ATTSIM_DECLARE_IGRF_C_API(d, double, 210)

#undef ATTSIM_DECLARE_IGRF_C_API

/* The standard simulator (attsim/attsim.h) flown in IGRF-14 of degree 13 instead of the aligned dipole:
   the field at every RK stage where the satellite is, from the orbit's node, the epoch and the Earth's
   rotation (docs/field.md). The standard parameters keep their meaning; their dipole field is not flown
   but is still validated (a zero field radius is refused as in the standard simulator);
   the functions mirror the standard ones with the prefix attsim_igrf_sim_. The Jacobi integral is not
   defined in this field: there is no energy read-out. */
#define ATTSIM_DECLARE_IGRF_SIM_C_API(S, T, STORAGE_WORDS)                                             \
  typedef struct attsim_igrf_sim_params_##S {                                                         \
    attsim_params_##S standard; /* body, orbit, torques, initial state, step */                       \
    T raan;                     /* [rad] right ascension of the ascending node (constant) */          \
    T epoch;                    /* [yr] decimal year (UTC) at t = 0, 1900.0 to 2030.0 */              \
    T era_at_epoch;             /* [rad] Earth rotation angle at t = 0 (UT1 taken as UTC) */          \
  } attsim_igrf_sim_params_##S;                                                                       \
  typedef struct attsim_igrf_sim_##S {                                                                \
    union { uint64_t words[STORAGE_WORDS]; double align_d; void* align_p; } opaque;                   \
  } attsim_igrf_sim_##S;                                                                              \
  /* The standard defaults; RAAN 0, epoch 2025.0, Earth rotation angle 0. */                          \
  attsim_status attsim_igrf_sim_params_default_##S(attsim_igrf_sim_params_##S* p);                    \
  /* As attsim_init, and ATTSIM_EPOCH_OUT_OF_RANGE outside 1900.0 to 2030.0 (storage untouched). */  \
  attsim_status attsim_igrf_sim_init_##S(attsim_igrf_sim_##S* sim, const attsim_igrf_sim_params_##S* p); \
  attsim_status attsim_igrf_sim_step_##S(attsim_igrf_sim_##S* sim, uint32_t n);                       \
  attsim_status attsim_igrf_sim_get_quaternion_##S(const attsim_igrf_sim_##S* sim, T q_OB[4]);        \
  attsim_status attsim_igrf_sim_get_rate_##S(const attsim_igrf_sim_##S* sim, T omega_BN_B[3]);        \
  attsim_status attsim_igrf_sim_get_time_##S(const attsim_igrf_sim_##S* sim, T* t);                   \
  /* B_B [T], the field in body axes at the current state: what an ideal magnetometer reads. */       \
  attsim_status attsim_igrf_sim_get_field_body_##S(const attsim_igrf_sim_##S* sim, T B_B[3]);

ATTSIM_DECLARE_IGRF_SIM_C_API(f, float, 152)
ATTSIM_DECLARE_IGRF_SIM_C_API(d, double, 296)

#undef ATTSIM_DECLARE_IGRF_SIM_C_API
/* NOLINTEND(bugprone-macro-parentheses) */

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_ATTSIM_IGRF_H */
