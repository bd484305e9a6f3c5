/* golden_run.c — propagates one golden scenario through the public C API, compiled once per scalar
 * (golden_scalar.h). The same code runs on the host (to make the expected states) and on the targets. */
#include "golden_scalar.h"

/* x moved one unit in the last place away from zero. */
static golden_real next_away(golden_real x) {
  union {
    golden_real value;
    GOLDEN_S(golden_bits) bits;
  } u;
  u.value = x;
  u.bits += 1u;
  return u.value;
}

attsim_status GOLDEN_S(golden_run)(int i, unsigned disable, unsigned nudge, golden_state out[GOLDEN_CHECKPOINTS],
                                   uint32_t* digest) {
  static golden_sim sim; /* static storage, as flight software would hold it */
  golden_params p;
  if (GOLDEN_S(golden_scenario)(i, &p) != 0) return ATTSIM_NULL_ARGUMENT;
  if (disable & GOLDEN_GRAVITY_GRADIENT) p.gravity_gradient_enabled = 0;
  if (disable & GOLDEN_MAGNET) p.magnet_enabled = 0;
  if (disable & GOLDEN_SHELL) p.shell_enabled = 0;
  if (disable & GOLDEN_AERO) p.aero_enabled = 0;
  if (nudge > 0u) {
    golden_real* const q = &p.q_OB[(nudge - 1u) % 4u];
    for (unsigned k = 0; k < (nudge + 3u) / 4u; ++k) *q = next_away(*q);
  }

  attsim_status s = GOLDEN_S(attsim_init)(&sim, &p);
  if (s != ATTSIM_OK) return s;
  for (int k = 0; k < GOLDEN_CHECKPOINTS; ++k) {
    golden_real angles[3], t = 0, energy = 0;
    golden_torques torques;
    if ((s = GOLDEN_S(attsim_step)(&sim, GOLDEN_STEPS_PER_CHECKPOINT)) != ATTSIM_OK) return s;
    if ((s = GOLDEN_S(attsim_get_quaternion)(&sim, out[k].q_OB)) != ATTSIM_OK) return s;
    if ((s = GOLDEN_S(attsim_get_rate)(&sim, out[k].omega_BN_B)) != ATTSIM_OK) return s;
    if ((s = GOLDEN_S(attsim_get_angles)(&sim, angles)) != ATTSIM_OK) return s;
    if ((s = GOLDEN_S(attsim_get_time)(&sim, &t)) != ATTSIM_OK) return s;
    if ((s = GOLDEN_S(attsim_get_torques)(&sim, &torques)) != ATTSIM_OK) return s;
    /* Defined on the equatorial scenarios only; the status itself is part of the digest. */
    const int32_t energy_status = (int32_t)GOLDEN_S(attsim_get_energy)(&sim, &energy);
    *digest = golden_digest(*digest, &out[k], sizeof out[k]);
    *digest = golden_digest(*digest, angles, sizeof angles);
    *digest = golden_digest(*digest, &t, sizeof t);
    *digest = golden_digest(*digest, &torques, sizeof torques);
    *digest = golden_digest(*digest, &energy_status, sizeof energy_status);
    *digest = golden_digest(*digest, &energy, sizeof energy);
  }
  return ATTSIM_OK;
}
