/* golden_scalar.h — selects the scalar type of a golden-check source compiled once per scalar:
 * define GOLDEN_SCALAR_FLOAT or GOLDEN_SCALAR_DOUBLE. GOLDEN_S(name) appends the scalar's suffix
 * (_f / _d), so GOLDEN_S(attsim_init)(...) is attsim_init_f(...) in a float build. */
#ifndef ATTSIM_TESTS_CROSS_GOLDEN_SCALAR_H
#define ATTSIM_TESTS_CROSS_GOLDEN_SCALAR_H

#include "golden.h"

#if defined(GOLDEN_SCALAR_FLOAT) == defined(GOLDEN_SCALAR_DOUBLE)
#error "define exactly one of GOLDEN_SCALAR_FLOAT, GOLDEN_SCALAR_DOUBLE"
#endif

#if defined(GOLDEN_SCALAR_FLOAT)
#define GOLDEN_S(name) name##_f
#define GOLDEN_SCALAR_NAME "float"
typedef float golden_real;
#else
#define GOLDEN_S(name) name##_d
#define GOLDEN_SCALAR_NAME "double"
typedef double golden_real;
#endif

typedef uint32_t golden_bits_f; /* an unsigned integer of the scalar's width */
typedef uint64_t golden_bits_d;
typedef GOLDEN_S(attsim_params) golden_params;
typedef GOLDEN_S(attsim_sim) golden_sim;
typedef GOLDEN_S(attsim_torques) golden_torques;
typedef GOLDEN_S(golden_state) golden_state;
typedef GOLDEN_S(golden_tolerance) golden_tolerance;

#endif /* ATTSIM_TESTS_CROSS_GOLDEN_SCALAR_H */
