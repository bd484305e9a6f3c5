/* closed_loop_check.c — the closed-loop configuration (attsim::firmware_closed_loop) on a bare-metal
 * target, float: B-dot detumbling from (10, 5, 5) deg/s on a 500 km, 51.6 deg orbit, one dipole command
 * per second, 4000 s; passes when the rate ends below 0.5 deg/s, the energy is reported undefined while
 * a command is held, and a non-finite command is refused. It links every call of the closed-loop API,
 * so its image check gives that configuration's budget row (docs/integration.md). No printf, no heap. */
#include <stdint.h>

#include "attsim/attsim.h"
#include "console.h"

static attsim_sim_f sim; /* static storage, as on board */

static void put_u32(uint32_t v) {
  char s[11];
  int i = 10;
  s[i] = '\0';
  do {
    s[--i] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0u && i > 0);
  console_write(s + i);
}

int main(void) {
  const float deg = 0.0174532925f, k = 1.5e5f, m_max = 0.2f;
  attsim_params_f p;
  float B_prev[3], B[3], m[3], w[3], e, q[4], angles[3], t = 0.0f;
  float tau[3] = {0.0f, 0.0f, 0.0f}, bad[3] = {0.0f, 0.0f, 0.0f};
  attsim_torques_f torques;
  unsigned n, i, failures = 0;
  attsim_params_default_f(&p);
  p.gravity_gradient_enabled = 0;
  p.inclination = 51.6f * deg;
  p.omega_BN_B[0] = 10.0f * deg;
  p.omega_BN_B[1] = 5.0f * deg;
  p.omega_BN_B[2] = 5.0f * deg;
  if (attsim_init_f(&sim, &p) != ATTSIM_OK) return 2;
  if (attsim_set_command_torque_f(&sim, tau) != ATTSIM_OK) ++failures; /* zero: no input */
  attsim_get_field_body_f(&sim, B_prev);
  attsim_step_f(&sim, 10);
  for (n = 1; n < 4000u; ++n) {
    if (attsim_get_field_body_f(&sim, B) != ATTSIM_OK) return 3;
    for (i = 0; i < 3; ++i) {
      const float mi = -k * (B[i] - B_prev[i]);
      m[i] = mi > m_max ? m_max : (mi < -m_max ? -m_max : mi);
      B_prev[i] = B[i];
    }
    if (attsim_set_command_dipole_f(&sim, m) != ATTSIM_OK) return 4;
    if (attsim_step_f(&sim, 10) != ATTSIM_OK) return 5;
  }
  attsim_get_rate_f(&sim, w);
  if (attsim_get_energy_f(&sim, &e) != ATTSIM_ENERGY_UNDEFINED) ++failures;
  /* The rest of the API (as the golden checkers call it), so that the image holds all of it. */
  if (attsim_get_quaternion_f(&sim, q) != ATTSIM_OK || attsim_get_angles_f(&sim, angles) != ATTSIM_OK ||
      attsim_get_time_f(&sim, &t) != ATTSIM_OK || attsim_get_torques_f(&sim, &torques) != ATTSIM_OK)
    ++failures;
  if (!(t > 3999.0f && t < 4001.0f)) ++failures;
  bad[0] = w[0] / 0.0f * 0.0f; /* NaN without a library call */
  if (attsim_set_command_dipole_f(&sim, bad) != ATTSIM_NON_FINITE_PARAMETER) ++failures;
  {
    const float rate2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    const float limit = 0.5f * deg;
    if (!(rate2 < limit * limit)) ++failures;
    console_write("attsim closed-loop check (float): |w|^2 after 4000 s of B-dot = ");
    put_u32((uint32_t)(rate2 / (deg * deg) * 1e6f));
    console_write(" (deg/s)^2 x 1e-6 (limit 250000); ");
  }
  console_write(failures == 0u ? "PASS\n" : "FAIL\n");
  return failures == 0u ? 0 : 1;
}
