/* passive_check.c — the passive-magnetic C API on a target: its own budget row in make cross (text,
 * state and the call-graph stack of attsim_passive_step_*), and a run that must show what the physics
 * says. Two rods in the spin plane and eddy-current damping on a body spinning about its major axis in
 * a field held fixed (mu tiny: the orbital frame does not turn): over 100 s the rate must fall, the rods'
 * flux densities must stay inside (-B_s, B_s), and E must be reported undefined. Exit status 0 on success. */
#include <stdint.h>

#include "attsim/attsim.h"
#include "console.h"

#if defined(GOLDEN_SCALAR_FLOAT)
#define P(name) name##_f
typedef float real;
#else
#define P(name) name##_d
typedef double real;
#endif

static P(attsim_passive_sim) sim; /* static storage, as on a microcontroller */

int main(void) {
  P(attsim_passive_params) p;
  real w0[3], w1[3], B[ATTSIM_ROD_CAPACITY], e = (real)0;
  uint32_t held = 0u;
  int i, ok = 1;
  P(attsim_passive_params_default)(&p);
  p.standard.gravity_gradient_enabled = 0;
  p.standard.mu = (real)1e-30;
  p.standard.inertia[0] = (real)0.01;
  p.standard.inertia[1] = (real)0.012;
  p.standard.inertia[2] = (real)0.02;
  p.standard.omega_BN_B[2] = (real)2.0;
  p.standard.dt = (real)0.005;
  p.rods_enabled = 1;
  p.rod_count = 2;
  for (i = 0; i < 2; ++i) {
    p.rods[i].axis[0] = (real)(i == 0 ? 1 : 0);
    p.rods[i].axis[1] = (real)(i == 0 ? 0 : 1);
    p.rods[i].volume = (real)5e-7;
    p.rods[i].coercivity = (real)1.59;
    p.rods[i].remanence = (real)0.35;
    p.rods[i].saturation = (real)0.73;
  }
  p.eddy_enabled = 1;
  p.eddy_tensor[0] = p.eddy_tensor[4] = p.eddy_tensor[8] = (real)1e3;
  if (P(attsim_passive_init)(&sim, &p) != ATTSIM_OK || P(attsim_passive_get_rate)(&sim, w0) != ATTSIM_OK ||
      P(attsim_passive_step)(&sim, 20000u) != ATTSIM_OK || P(attsim_passive_get_rate)(&sim, w1) != ATTSIM_OK ||
      P(attsim_passive_get_rods)(&sim, B, &held) != ATTSIM_OK) {
    console_write("passive check: a call failed\n");
    return 1;
  }
  ok = ok && w1[2] < w0[2] && w1[2] > (real)0;
  for (i = 0; i < 2; ++i) ok = ok && B[i] < (real)0.73 && B[i] > (real)-0.73 && B[i] != (real)0;
  ok = ok && P(attsim_passive_get_energy)(&sim, &e) == ATTSIM_ENERGY_UNDEFINED;
  console_write(ok ? "passive check: ok\n" : "passive check: FAILED\n");
  return ok ? 0 : 1;
}
