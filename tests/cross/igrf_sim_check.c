/* igrf_sim_check.c — the standard simulator in IGRF-14 (attsim_igrf_sim_*, attsim/attsim_igrf.h) on a
 * target: its own budget row in make cross (text with the coefficient tables, state, the call-graph stack
 * of attsim_igrf_sim_step_*), and a run that must show what holds without a reference (the host suite
 * compares it with the C++ simulator bit for bit): the refusals change nothing, the time is the steps
 * taken, the attitude stays a unit quaternion, and the field read-out 500 km up lies within the Earth's
 * range there (15,000 to 60,000 nT) and turns as the satellite moves. Exit status 0 on success. */
#include <stdint.h>

#include "attsim/attsim_igrf.h"
#include "console.h"
#include "golden_scalar.h"

#define R(x) ((golden_real)(x))

static GOLDEN_S(attsim_igrf_sim) sim; /* static storage, as on a microcontroller; zero: not initialised */

static int field_in_range(const golden_real B[3]) {
  const golden_real b2 = B[0] * B[0] + B[1] * B[1] + B[2] * B[2];
  return b2 >= R(15000e-9) * R(15000e-9) && b2 <= R(60000e-9) * R(60000e-9);
}

int main(void) {
  GOLDEN_S(attsim_igrf_sim_params) p;
  golden_real B0[3], B1[3], q[4], t = R(0), n2;
  int ok = 1;
  ok &= GOLDEN_S(attsim_igrf_sim_step)(&sim, 1u) == ATTSIM_NOT_INITIALISED;
  ok &= GOLDEN_S(attsim_igrf_sim_params_default)(&p) == ATTSIM_OK;
  p.standard.inclination = R(0.9006); /* 51.6 degrees */
  p.standard.magnet_enabled = 1;
  p.standard.magnet_dipole[2] = R(0.3);
  p.raan = R(1.0);
  p.era_at_epoch = R(0.5);
  p.epoch = R(2031.0);
  ok &= GOLDEN_S(attsim_igrf_sim_init)(&sim, &p) == ATTSIM_EPOCH_OUT_OF_RANGE;
  ok &= GOLDEN_S(attsim_igrf_sim_step)(&sim, 1u) == ATTSIM_NOT_INITIALISED; /* the refusal wrote nothing */
  p.epoch = R(2026.5);
  ok &= GOLDEN_S(attsim_igrf_sim_init)(&sim, &p) == ATTSIM_OK;
  ok &= GOLDEN_S(attsim_igrf_sim_get_field_body)(&sim, B0) == ATTSIM_OK;
  ok &= GOLDEN_S(attsim_igrf_sim_step)(&sim, 600u) == ATTSIM_OK; /* one minute of 0.1 s steps */
  ok &= GOLDEN_S(attsim_igrf_sim_get_field_body)(&sim, B1) == ATTSIM_OK;
  ok &= GOLDEN_S(attsim_igrf_sim_get_quaternion)(&sim, q) == ATTSIM_OK;
  ok &= GOLDEN_S(attsim_igrf_sim_get_time)(&sim, &t) == ATTSIM_OK;
  n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  ok &= n2 > R(0.9999) && n2 < R(1.0001);
  ok &= t > R(59.99) && t < R(60.01);
  ok &= field_in_range(B0) && field_in_range(B1);
  ok &= B0[0] != B1[0] || B0[1] != B1[1] || B0[2] != B1[2];
  console_write(ok ? "attsim igrf sim check (" GOLDEN_SCALAR_NAME "): ok\n"
                   : "attsim igrf sim check (" GOLDEN_SCALAR_NAME "): FAILED\n");
  return ok ? 0 : 1;
}
