/* golden_scenarios.c — the scenarios of the golden-vector check, compiled once per scalar
 * (golden_scalar.h). Every parameter is written here as a decimal literal converted to the scalar at
 * compile time, so host and targets start from the same bits. Each torque alone, then all together on
 * an equatorial orbit (Jacobi integral defined) and on an inclined one (field rotating in O: the
 * trigonometric path), also late in a mission (long argument reduction in sin/cos). 3U-CubeSat scale, 500–600 km circular orbits, dt = 0.5 s. */
#include "golden_scalar.h"

#define R(x) ((golden_real)(x))

static void set3(golden_real v[3], golden_real a, golden_real b, golden_real c) {
  v[0] = a;
  v[1] = b;
  v[2] = c;
}

/* A complete parameter set with every torque off. */
static void base(golden_params* p) {
  set3(p->inertia, R(0.03), R(0.025), R(0.008));
  p->orbit_radius = R(6878137.0); /* 500 km */
  p->inclination = R(0.0);
  p->arg_latitude0 = R(0.0);
  p->mu = R(3.986004418e14);
  p->field_equatorial = R(29404.8e-9);
  p->field_reference_radius = R(6371.2e3);
  p->gravity_gradient_enabled = 0;
  p->magnet_enabled = 0;
  set3(p->magnet_dipole, R(0.0), R(0.0), R(0.0));
  p->shell_enabled = 0;
  p->shell_k = R(0.0);
  set3(p->shell_axis, R(0.0), R(0.0), R(1.0));
  p->aero_enabled = 0;
  p->drag_force = R(0.0);
  set3(p->center_of_pressure, R(0.0), R(0.0), R(0.0));
  p->q_OB[0] = R(0.95); /* not unit: init normalises it */
  p->q_OB[1] = R(0.2);
  p->q_OB[2] = R(-0.15);
  p->q_OB[3] = R(0.18);
  set3(p->omega_BN_B, R(2.0e-4), R(1.3e-3), R(-1.0e-4));
  p->dt = R(0.5);
  p->t0 = R(0.0);
}

/* A permanent magnet of about `strength` [A m^2], mostly along body z. */
static void magnet(golden_params* p, golden_real strength) {
  p->magnet_enabled = 1;
  set3(p->magnet_dipole, R(0.15) * strength, R(-0.06) * strength, strength);
}

static void shell(golden_params* p) {
  p->shell_enabled = 1;
  p->shell_k = R(200.0);
  set3(p->shell_axis, R(0.1), R(0.2), R(1.0));
}

static void aero(golden_params* p) {
  p->aero_enabled = 1;
  p->drag_force = R(2.0e-6);
  set3(p->center_of_pressure, R(0.02), R(-0.01), R(0.03));
}

static void inclined(golden_params* p, golden_real inclination, golden_real u0) {
  p->inclination = inclination;
  p->arg_latitude0 = u0;
}

int GOLDEN_S(golden_scenario)(int i, golden_params* p) {
  base(p);
  switch (i) {
    case 0: /* gravity_gradient: triaxial body, equatorial */
      p->gravity_gradient_enabled = 1;
      return 0;
    case 1: /* magnet_inclined: permanent dipole, i = 51.6 deg (0.9005898940290741 rad), u0 = 0.5 rad */
      magnet(p, R(0.1));
      inclined(p, R(0.9005898940290741), R(0.5));
      return 0;
    case 2: /* shell_polar: induced magnetization, i = 97.4 deg (1.6999260117918216 rad), 600 km */
      shell(p);
      p->orbit_radius = R(6978137.0);
      inclined(p, R(1.6999260117918216), R(2.0));
      return 0;
    case 3: /* aero: drag at an offset centre of pressure, equatorial */
      aero(p);
      return 0;
    case 4: /* all_equatorial */
      p->gravity_gradient_enabled = 1;
      magnet(p, R(0.02)); /* weak enough for the others to matter */
      shell(p);
      aero(p);
      return 0;
    case 5: /* all_inclined: i = 51.6 deg, u0 = 1 rad */
      p->gravity_gradient_enabled = 1;
      magnet(p, R(0.02)); /* weak enough for the others to matter */
      shell(p);
      aero(p);
      inclined(p, R(0.9005898940290741), R(1.0));
      return 0;
    case 6: /* all_inclined_late: as all_inclined, 1e6 s (11.6 days) after t0 = 0 of the orbit, so that the
               argument of latitude (~1100 rad) takes libm's long argument reduction */
      p->gravity_gradient_enabled = 1;
      magnet(p, R(0.02)); /* weak enough for the others to matter */
      shell(p);
      aero(p);
      inclined(p, R(0.9005898940290741), R(1.0));
      p->t0 = R(1.0e6);
      return 0;
    default:
      return -1;
  }
}
