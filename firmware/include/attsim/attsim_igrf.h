/* attsim/attsim_igrf.h — the C API of the on-board IGRF-14 model (degree 13; C99 and C++).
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
     finite (nothing written). */                                                                     \
  attsim_status attsim_igrf_field_##S(const attsim_igrf_##S* model, const T r_E[3], T B_E[3]);

ATTSIM_DECLARE_IGRF_C_API(f, float, 106)
ATTSIM_DECLARE_IGRF_C_API(d, double, 210)

#undef ATTSIM_DECLARE_IGRF_C_API
/* NOLINTEND(bugprone-macro-parentheses) */

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_ATTSIM_IGRF_H */
