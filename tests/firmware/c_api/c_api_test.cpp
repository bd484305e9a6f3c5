// c_api_test.cpp — the C API's validation, read-out and misuse handling, float and double.
#include <cmath>
#include <cstring>

#include "attsim/attsim.h"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(CApi){};

TEST(CApi, ReadOutMatchesTheCppSimulator) {
  attsim_params_d p;
  attsim_params_default_d(&p);
  p.magnet_enabled = 1;
  p.magnet_dipole[2] = 0.1;
  p.shell_enabled = 1;
  p.shell_k = 150.0;
  p.aero_enabled = 1;
  p.drag_force = 1e-6;
  p.center_of_pressure[0] = 0.02;
  p.q_OB[0] = 2.0;  // non-unit: normalised
  p.q_OB[1] = 0.3;
  p.omega_BN_B[1] = 1e-3;
  attsim_sim_d sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_init_d(&sim, &p));
  LONGS_EQUAL(ATTSIM_OK, attsim_step_d(&sim, 500));

  attsim::SimulatorParams<double> cp;
  cp.magnet.enabled = true;
  cp.magnet.m_B = attsim::Vec3<double>(0, 0, 0.1);
  attsim::make_shell<double>(150.0, attsim::Vec3<double>(0, 0, 1), cp.shell);
  cp.aero.enabled = true;
  cp.aero.force = 1e-6;
  cp.aero.r_cp_B = attsim::Vec3<double>(0.02, 0, 0);
  cp.q_OB = attsim::Vec4<double>(2.0, 0.3, 0, 0);
  cp.omega_BN_B = attsim::Vec3<double>(0, 1e-3, 0);
  attsim::Simulator<double> ref;
  CHECK(ref.init(cp) == attsim::Status::ok);
  CHECK(ref.step(500) == attsim::Status::ok);

  double q[4], w[3], ang[3], t = 0, e = 0, e_ref = 0;
  attsim_torques_d tq;
  LONGS_EQUAL(ATTSIM_OK, attsim_get_quaternion_d(&sim, q));
  LONGS_EQUAL(ATTSIM_OK, attsim_get_rate_d(&sim, w));
  LONGS_EQUAL(ATTSIM_OK, attsim_get_angles_d(&sim, ang));
  LONGS_EQUAL(ATTSIM_OK, attsim_get_time_d(&sim, &t));
  LONGS_EQUAL(ATTSIM_OK, attsim_get_energy_d(&sim, &e));
  LONGS_EQUAL(ATTSIM_OK, attsim_get_torques_d(&sim, &tq));
  ref.energy(e_ref);
  for (int i = 0; i < 4; ++i) DOUBLES_EQUAL(ref.q_OB()(i), q[i], 0.0);
  for (int i = 0; i < 3; ++i) {
    DOUBLES_EQUAL(ref.omega_BN_B()(i), w[i], 0.0);
    DOUBLES_EQUAL(ref.angles()(i), ang[i], 0.0);
    DOUBLES_EQUAL(ref.torques().of<attsim::InducedMagnetization<double>>()(i), tq.shell[i], 0.0);
    DOUBLES_EQUAL(tq.gravity_gradient[i] + tq.magnet[i] + tq.shell[i] + tq.aero[i], tq.total[i], 1e-20);
  }
  DOUBLES_EQUAL(50.0, t, 1e-12);
  DOUBLES_EQUAL(e_ref, e, 0.0);
}

TEST(CApi, EveryMisuseReturnsItsCodeAndChangesNothing) {
  attsim_params_f p;
  attsim_sim_f sim;
  std::memset(&sim, 0, sizeof sim);
  float q[4] = {9, 9, 9, 9}, t = 0;
  attsim_torques_f tq;
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_params_default_f(nullptr));
  LONGS_EQUAL(ATTSIM_OK, attsim_params_default_f(&p));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_init_f(nullptr, &p));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_init_f(&sim, nullptr));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_step_f(&sim, 1));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_get_quaternion_f(&sim, q));
  DOUBLES_EQUAL(9.0, q[0], 0.0);
  LONGS_EQUAL(ATTSIM_OK, attsim_init_f(&sim, &p));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_get_quaternion_f(&sim, nullptr));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_get_time_f(&sim, nullptr));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_get_torques_f(nullptr, &tq));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_step_f(nullptr, 1));
  LONGS_EQUAL(ATTSIM_STEP_COUNT_TOO_LARGE, attsim_step_f(&sim, 0xFFFFFFFFu));
  LONGS_EQUAL(ATTSIM_OK, attsim_get_time_f(&sim, &t));
  DOUBLES_EQUAL(0.0, t, 0.0);
}

TEST(CApi, InitRejectsAZeroShellAxisAndKeepsThePreviousSimulator) {
  attsim_params_d p;
  attsim_params_default_d(&p);
  attsim_sim_d sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_init_d(&sim, &p));
  LONGS_EQUAL(ATTSIM_OK, attsim_step_d(&sim, 10));
  attsim_params_d bad = p;
  bad.shell_enabled = 1;
  bad.shell_k = 100.0;
  bad.shell_axis[0] = bad.shell_axis[1] = bad.shell_axis[2] = 0.0;
  LONGS_EQUAL(ATTSIM_ZERO_SHELL_AXIS, attsim_init_d(&sim, &bad));
  double t = 0;
  LONGS_EQUAL(ATTSIM_OK, attsim_get_time_d(&sim, &t));
  DOUBLES_EQUAL(1.0, t, 1e-12);
  bad = p;
  bad.inertia[0] = -1.0;
  LONGS_EQUAL(ATTSIM_NON_POSITIVE_INERTIA, attsim_init_d(&sim, &bad));
  bad = p;
  bad.q_OB[0] = 0.0;
  LONGS_EQUAL(ATTSIM_INVALID_INITIAL_QUATERNION, attsim_init_d(&sim, &bad));
}

TEST(CApi, StepAfterAFailureIsRefusedWithTheStateUnchanged) {
  attsim_params_d p;
  attsim_params_default_d(&p);
  p.omega_BN_B[0] = 1e160;
  attsim_sim_d sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_init_d(&sim, &p));
  double w0[3], w1[3];
  attsim_get_rate_d(&sim, w0);
  LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, attsim_step_d(&sim, 1));
  LONGS_EQUAL(ATTSIM_SIMULATOR_FAULTED, attsim_step_d(&sim, 1));
  attsim_get_rate_d(&sim, w1);
  CHECK(std::memcmp(w0, w1, sizeof w0) == 0);
}

TEST(CApi, EnergyIsReportedUndefinedOnAnInclinedMagneticCase) {
  attsim_params_f p;
  attsim_params_default_f(&p);
  p.inclination = 1.0f;
  p.magnet_enabled = 1;
  p.magnet_dipole[0] = 0.1f;
  attsim_sim_f sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_init_f(&sim, &p));
  float e = 0.0f;
  LONGS_EQUAL(ATTSIM_ENERGY_UNDEFINED, attsim_get_energy_f(&sim, &e));
}
