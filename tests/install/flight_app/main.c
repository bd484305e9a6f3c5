/* main.c — a minimal flight-software caller: one orbit of the reference satellite with a magnet. */
#include <math.h>
#include <stdio.h>

#include "attsim/attsim.h"

static attsim_sim_f sim;

int main(void) {
  attsim_params_f p;
  float q[4];
  attsim_status s;
  attsim_params_default_f(&p);
  p.magnet_enabled = 1;
  p.magnet_dipole[2] = 0.3f;
  if ((s = attsim_init_f(&sim, &p)) != ATTSIM_OK || (s = attsim_step_f(&sim, 56770)) != ATTSIM_OK) {
    fprintf(stderr, "attsim: %s\n", attsim_status_name(s));
    return 1;
  }
  attsim_get_quaternion_f(&sim, q);
  printf("q_OB after one orbit: %.6f %.6f %.6f %.6f\n", q[0], q[1], q[2], q[3]);
  return fabsf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0f) < 1e-5f ? 0 : 1;
}
