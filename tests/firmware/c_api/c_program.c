/* c_program.c — a C99 flight-software-style caller of the attsim C API: the default satellite with a
 * magnet for one orbit in float and double; exits non-zero if anything is off. */
#include <math.h>
#include <stdio.h>

#include "attsim/attsim.h"

static attsim_sim_f sim_f; /* static storage, as on a microcontroller */
static attsim_sim_d sim_d;

int main(void) {
  attsim_params_f pf;
  attsim_params_d pd;
  float qf[4];
  double qd[4], ed0 = 0.0, ed1 = 0.0;
  attsim_status s;

  attsim_params_default_f(&pf);
  attsim_params_default_d(&pd);
  pf.magnet_enabled = pd.magnet_enabled = 1;
  pf.magnet_dipole[2] = 0.01f;
  pd.magnet_dipole[2] = 0.01;
  pf.omega_BN_B[0] = 1e-3f;
  pd.omega_BN_B[0] = 1e-3;

  if ((s = attsim_init_f(&sim_f, &pf)) != ATTSIM_OK || (s = attsim_init_d(&sim_d, &pd)) != ATTSIM_OK) {
    fprintf(stderr, "init: %s\n", attsim_status_name(s));
    return 1;
  }
  attsim_get_energy_d(&sim_d, &ed0);
  if ((s = attsim_step_f(&sim_f, 56770)) != ATTSIM_OK || (s = attsim_step_d(&sim_d, 56770)) != ATTSIM_OK) {
    fprintf(stderr, "step: %s\n", attsim_status_name(s));
    return 1;
  }
  attsim_get_quaternion_f(&sim_f, qf);
  attsim_get_quaternion_d(&sim_d, qd);
  attsim_get_energy_d(&sim_d, &ed1);
  {
    double dot = 0.0, norm = 0.0;
    int i;
    for (i = 0; i < 4; ++i) {
      dot += (double)qf[i] * qd[i];
      norm += qd[i] * qd[i];
    }
    printf("q_OB double = (%.9f, %.9f, %.9f, %.9f); float agrees to %.2e rad; E drift %.2e\n", qd[0], qd[1], qd[2],
           qd[3], 2.0 * acos(fmin(1.0, fabs(dot))), (ed1 - ed0) / fabs(ed0));
    if (fabs(norm - 1.0) > 1e-12 || 2.0 * acos(fmin(1.0, fabs(dot))) > 1e-2 || fabs((ed1 - ed0) / ed0) > 1e-9) return 1;
  }
  if (attsim_step_d(NULL, 1) != ATTSIM_NULL_ARGUMENT) return 1;
  return 0;
}
