/* bdot_test.c — a flight team's B-dot detumbling loop closed around the plant through the C API (C99):
 * m = −k ΔB_B/Δt from two magnetometer reads one control period apart, saturated per axis, commanded
 * every second. The plant: a 3U body on a 500 km, 51.6° orbit with no passive torque, so the commanded
 * dipole is the only torque and with k = 0 the kinetic energy is an integral (checked against RK4's
 * own accuracy by halving the step). Set ATTSIM_BDOT_TRACE=<file> to write the detumbling run's
 * rate against time (docs/figures/bdot_rate.py plots it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "attsim/attsim.h"
#include "support/bdot.h"

#include "CppUTest/TestHarness_c.h"

static const double kDeg = 3.14159265358979323846 / 180.0;
static const double kOrbit = 5676.98; /* [s] period of the 500 km orbit (2π / ω0) */
static const double kPeriod = 1.0;    /* [s] control period */
static const double kMaxDipole = 0.2; /* [A m^2] per magnetorquer */
static const double kGain = 1.5e5;    /* [A m^2 s / T] B-dot gain */

static attsim_sim_d sim; /* static storage, as on board */

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static double kinetic_energy(const double J[3], const double w[3]) {
  return 0.5 * (J[0] * w[0] * w[0] + J[1] * w[1] * w[1] + J[2] * w[2] * w[2]);
}

/* Initialises `into` as the plant with step dt. */
static void plant_in(attsim_sim_d* into, double dt) {
  attsim_params_d p;
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_params_default_d(&p));
  p.gravity_gradient_enabled = 0;
  p.inclination = 51.6 * kDeg;
  p.omega_BN_B[0] = 10.0 * kDeg;
  p.omega_BN_B[1] = 5.0 * kDeg;
  p.omega_BN_B[2] = 5.0 * kDeg;
  p.dt = dt;
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_init_d(into, &p));
}

static void plant(double dt) { plant_in(&sim, dt); }

/* Runs the loop for `periods` control periods of dt-steps; returns the first time [s] the rate is
 * below `threshold` [rad/s] (−1 if never) and the final rate in w_end. */
static double detumble(double gain, double dt, unsigned periods, double threshold, double w_end[3], FILE* trace) {
  double B_prev[3], B_now[3], m[3], w[3], t = 0.0, t_below = -1.0;
  const uint32_t steps = (uint32_t)(kPeriod / dt + 0.5);
  unsigned k;
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_get_field_body_d(&sim, B_prev));
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_step_d(&sim, steps));
  for (k = 1; k < periods; ++k) {
    CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_get_field_body_d(&sim, B_now));
    bdot_command(B_prev, B_now, kPeriod, gain, kMaxDipole, m);
    CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_set_command_dipole_d(&sim, m));
    CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_step_d(&sim, steps));
    B_prev[0] = B_now[0];
    B_prev[1] = B_now[1];
    B_prev[2] = B_now[2];
    attsim_get_rate_d(&sim, w);
    attsim_get_time_d(&sim, &t);
    if (t_below < 0.0 && norm3(w) < threshold) t_below = t;
    if (trace != NULL && k % 10 == 0) fprintf(trace, "%.1f,%.9e,%.9e,%.9e\n", t, w[0], w[1], w[2]);
  }
  attsim_get_rate_d(&sim, w_end);
  return t_below;
}

TEST_C(BdotDetumbling, TheRateFallsFromTwelveToBelowHalfADegreePerSecondWithinThreeOrbits) {
  double w[3], e;
  const unsigned periods = (unsigned)(3.0 * kOrbit / kPeriod);
  const char* path = getenv("ATTSIM_BDOT_TRACE");
  FILE* trace = path != NULL ? fopen(path, "w") : NULL;
  double t_below;
  plant(0.1);
  if (trace != NULL) fprintf(trace, "t_s,wx_rad_s,wy_rad_s,wz_rad_s\n");
  t_below = detumble(kGain, 0.1, periods, 0.5 * kDeg, w, trace);
  if (trace != NULL) fclose(trace);
  printf("\nmeasured: |w| below 0.5 deg/s at t = %.0f s (%.2f orbits); after 3 orbits %.3f deg/s\n", t_below,
         t_below / kOrbit, norm3(w) / kDeg);
  CHECK_C(t_below > 0.0);
  CHECK_C(norm3(w) < 0.5 * kDeg);
  /* A nonzero command is being held: E is not an integral. */
  CHECK_EQUAL_C_INT(ATTSIM_ENERGY_UNDEFINED, attsim_get_energy_d(&sim, &e));
}

/* With k = 0 every command is zero: the free rigid body, whose kinetic energy ½ ωᵀJω is an integral.
 * RK4's error in it falls 16-fold when dt is halved; round-off alone would not. */
TEST_C(BdotDetumbling, WithZeroGainTheKineticEnergyIsKeptToTheIntegratorsAccuracy) {
  const double J[3] = {0.03, 0.03, 0.006};
  const double w0[3] = {10.0 * kDeg, 5.0 * kDeg, 5.0 * kDeg};
  const double T0 = kinetic_energy(J, w0);
  double w[3], drift_coarse, drift_fine;
  const unsigned periods = (unsigned)(kOrbit / kPeriod);
  plant(0.1);
  detumble(0.0, 0.1, periods, 0.0, w, NULL);
  drift_coarse = fabs(kinetic_energy(J, w) - T0) / T0;
  plant(0.05);
  detumble(0.0, 0.05, periods, 0.0, w, NULL);
  drift_fine = fabs(kinetic_energy(J, w) - T0) / T0;
  printf("\nmeasured: k = 0, one orbit: relative kinetic-energy drift %.2e (dt 0.1 s), %.2e (dt 0.05 s)\n",
         drift_coarse, drift_fine);
  CHECK_C(drift_coarse < 1e-8);
  CHECK_C(drift_fine < drift_coarse / 8.0 || drift_fine < 1e-13);
}

TEST_C(BdotDetumbling, TheCommandInputsRefuseNonFiniteAndNullArguments) {
  double bad[3] = {0.0, 0.0, 0.0};
  double q0[4], q1[4];
  static attsim_sim_d twin; /* initialised in place: a byte copy of sim would be not_initialised */
  int i;
  plant(0.1);
  plant_in(&twin, 0.1);
  bad[1] = strtod("nan", NULL);
  CHECK_EQUAL_C_INT(ATTSIM_NON_FINITE_PARAMETER, attsim_set_command_dipole_d(&sim, bad));
  bad[1] = HUGE_VAL;
  CHECK_EQUAL_C_INT(ATTSIM_NON_FINITE_PARAMETER, attsim_set_command_torque_d(&sim, bad));
  CHECK_EQUAL_C_INT(ATTSIM_NULL_ARGUMENT, attsim_set_command_dipole_d(&sim, NULL));
  CHECK_EQUAL_C_INT(ATTSIM_NULL_ARGUMENT, attsim_set_command_torque_d(NULL, bad));
  CHECK_EQUAL_C_INT(ATTSIM_NULL_ARGUMENT, attsim_get_field_body_d(&sim, NULL));
  /* Nothing changed: the same steps as the untouched copy. */
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_step_d(&sim, 600));
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_step_d(&twin, 600));
  attsim_get_quaternion_d(&sim, q0);
  attsim_get_quaternion_d(&twin, q1);
  for (i = 0; i < 4; ++i) CHECK_EQUAL_C_REAL(q1[i], q0[i], 0.0);
}

/* The float API: the same law, fed the float magnetometer, detumbles the float plant. */
TEST_C(BdotDetumbling, TheFloatPlantDetumblesToo) {
  static attsim_sim_f sim_f;
  attsim_params_f p;
  float B_read[3], m[3], w[3];
  double B_prev[3], B_now[3], m_d[3];
  unsigned k, i;
  attsim_params_default_f(&p);
  p.gravity_gradient_enabled = 0;
  p.inclination = (float)(51.6 * kDeg);
  p.omega_BN_B[0] = (float)(10.0 * kDeg);
  p.omega_BN_B[1] = (float)(5.0 * kDeg);
  p.omega_BN_B[2] = (float)(5.0 * kDeg);
  CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_init_f(&sim_f, &p));
  attsim_get_field_body_f(&sim_f, B_read);
  for (i = 0; i < 3; ++i) B_prev[i] = B_read[i];
  attsim_step_f(&sim_f, 10);
  for (k = 1; k < (unsigned)(3.0 * kOrbit); ++k) {
    CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_get_field_body_f(&sim_f, B_read));
    for (i = 0; i < 3; ++i) B_now[i] = B_read[i];
    bdot_command(B_prev, B_now, kPeriod, kGain, kMaxDipole, m_d);
    for (i = 0; i < 3; ++i) {
      m[i] = (float)m_d[i];
      B_prev[i] = B_now[i];
    }
    CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_set_command_dipole_f(&sim_f, m));
    CHECK_EQUAL_C_INT(ATTSIM_OK, attsim_step_f(&sim_f, 10));
  }
  attsim_get_rate_f(&sim_f, w);
  CHECK_C(sqrtf(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) < (float)(0.5 * kDeg));
}
