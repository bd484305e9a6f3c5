/* golden.h — the golden-vector check shared by the host generator and the target checkers (C99/C++).
 *
 * A scenario is a full attsim_params_<s> set up by golden_scenario_<s>(); golden_run_<s>() propagates it
 * through the public C API for GOLDEN_CHECKPOINTS × GOLDEN_STEPS_PER_CHECKPOINT steps and records
 * q_OB and omega_BN_B at each checkpoint. The host build runs both scalars and writes the expected
 * states and tolerances (golden_vectors_<s>.h, see golden_gen.cpp and docs/integration.md); each target
 * runs the same code and compares. Suffix _f: float, _d: double. Units as in attsim/attsim.h. */
#ifndef ATTSIM_TESTS_CROSS_GOLDEN_H
#define ATTSIM_TESTS_CROSS_GOLDEN_H

#include <stddef.h>
#include <stdint.h>

#include "attsim/attsim.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  GOLDEN_CHECKPOINTS = 4,             /* states recorded per scenario */
  GOLDEN_STEPS_PER_CHECKPOINT = 500,  /* steps of dt between checkpoints */
  GOLDEN_SCENARIO_COUNT = 7
};

/* Torque bits: a scenario's torques, and the ones golden_run_<s>() is asked to switch off. */
enum {
  GOLDEN_GRAVITY_GRADIENT = 1u,
  GOLDEN_MAGNET = 2u,
  GOLDEN_SHELL = 4u,
  GOLDEN_AERO = 8u
};

/* Scenario names and their torques, indexed by scenario. */
#define GOLDEN_SCENARIO_NAMES \
  { "gravity_gradient", "magnet_inclined", "shell_polar", "aero", "all_equatorial", "all_inclined", \
    "all_inclined_late" }
#define GOLDEN_SCENARIO_TORQUES {1u, 2u, 4u, 8u, 15u, 15u, 15u}

/* The state at one checkpoint. */
typedef struct golden_state_f {
  float q_OB[4];       /* [-] (w, x, y, z) */
  float omega_BN_B[3]; /* [rad/s] */
} golden_state_f;
typedef struct golden_state_d {
  double q_OB[4];       /* [-] (w, x, y, z) */
  double omega_BN_B[3]; /* [rad/s] */
} golden_state_d;

/* Largest allowed |target − host| of any quaternion and any rate component, per scenario. */
typedef struct golden_tolerance_f {
  float q_OB;       /* [-] */
  float omega_BN_B; /* [rad/s] */
} golden_tolerance_f;
typedef struct golden_tolerance_d {
  double q_OB;       /* [-] */
  double omega_BN_B; /* [rad/s] */
} golden_tolerance_d;

/* Fills p with scenario i (every field set explicitly); returns 0, or -1 for an unknown i. */
int golden_scenario_f(int i, attsim_params_f* p);
int golden_scenario_d(int i, attsim_params_d* p);

/* Runs scenario i with the torques in `disable` (GOLDEN_* bits) switched off, writing the state at each
 * checkpoint to out and folding every C API read-out (state, angles, time, energy, torques) into
 * *digest. `nudge` > 0 moves initial quaternion component (nudge − 1) % 4 by (nudge + 3) / 4 ulps away from zero
 * (the host's estimate of how far another rounding takes the result); targets run nudge = 0.
 * Returns ATTSIM_OK or the first error of the C API. */
attsim_status golden_run_f(int i, unsigned disable, unsigned nudge, golden_state_f out[GOLDEN_CHECKPOINTS],
                           uint32_t* digest);
attsim_status golden_run_d(int i, unsigned disable, unsigned nudge, golden_state_d out[GOLDEN_CHECKPOINTS],
                           uint32_t* digest);

/* FNV-1a (32 bit) of n bytes, continued from h; start with GOLDEN_DIGEST_INIT. */
#define GOLDEN_DIGEST_INIT 2166136261u
static inline uint32_t golden_digest(uint32_t h, const void* bytes, size_t n) {
  const unsigned char* b = (const unsigned char*)bytes;
  for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 16777619u;
  return h;
}

#ifdef __cplusplus
}
#endif

#endif /* ATTSIM_TESTS_CROSS_GOLDEN_H */
