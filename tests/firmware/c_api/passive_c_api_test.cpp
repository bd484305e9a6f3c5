// passive_c_api_test.cpp — the passive-magnetic C API runs the same simulator as C++ (bit for bit),
// reports bad rods and tensors by name and changes nothing then, and reads the rods' flux densities.
#include <cstring>

#include "attsim/attsim.h"
#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

namespace {

// Two rods in the spin plane and isotropic eddy damping on a body spinning about its major axis.
void fill(attsim_passive_params_d& p) {
  attsim_passive_params_default_d(&p);
  p.standard.inertia[0] = 0.01;
  p.standard.inertia[1] = 0.012;
  p.standard.inertia[2] = 0.02;
  p.standard.omega_BN_B[2] = 1.0;
  p.standard.dt = 0.005;
  p.rods_enabled = 1;
  p.rod_count = 2;
  for (int i = 0; i < 2; ++i) {
    attsim_rod_d& r = p.rods[i];
    r.axis[0] = i == 0 ? 1.0 : 0.0;
    r.axis[1] = i == 0 ? 0.0 : 1.0;
    r.axis[2] = 0.0;
    r.volume = 5e-7;
    r.coercivity = 1.59;
    r.remanence = 0.35;
    r.saturation = 0.73;
  }
  p.eddy_enabled = 1;
  p.eddy_tensor[0] = p.eddy_tensor[4] = p.eddy_tensor[8] = 1e3;
}

}  // namespace

TEST_GROUP(PassiveCApi){};

TEST(PassiveCApi, RunsTheSameSimulatorAsCppBitForBit) {
  attsim_passive_params_d c;
  fill(c);
  attsim_passive_sim_d sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_init_d(&sim, &c));
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_step_d(&sim, 2000));

  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(0.01, 0.012, 0.02);
  p.omega_BN_B = attsim::Vec3<double>(0, 0, 1.0);
  p.dt = 0.005;
  attsim::HysteresisRods<double> rods;
  rods.enabled = true;
  rods.count = 2;
  for (int i = 0; i < 2; ++i) {
    rods.rods[i].axis_B = i == 0 ? attsim::Vec3<double>(1, 0, 0) : attsim::Vec3<double>(0, 1, 0);
    rods.rods[i].volume = 5e-7;
    rods.rods[i].coercivity = 1.59;
    rods.rods[i].remanence = 0.35;
    rods.rods[i].saturation = 0.73;
  }
  attsim::EddyCurrentDamping<double> eddy;
  eddy.enabled = true;
  eddy.set_isotropic(1e3);
  attsim::Simulator<double, attsim::PassiveMagneticModels<double>> ref;
  CHECK(ref.init(p, rods, eddy) == attsim::Status::ok);
  CHECK(ref.step(2000) == attsim::Status::ok);

  double q[4], w[3], B[ATTSIM_ROD_CAPACITY];
  uint32_t held = 99;
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_get_quaternion_d(&sim, q));
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_get_rate_d(&sim, w));
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_get_rods_d(&sim, B, &held));
  for (int i = 0; i < 4; ++i) DOUBLES_EQUAL(ref.q_OB()(i), q[i], 0.0);
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(ref.omega_BN_B()(i), w[i], 0.0);
  DOUBLES_EQUAL(ref.state_of<attsim::HysteresisRods<double>>()[1], B[1], 0.0);
  DOUBLES_EQUAL(0.0, B[2], 0.0);
  LONGS_EQUAL(0, held);

  attsim_passive_torques_d t;
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_get_torques_d(&sim, &t));
  const auto tt = ref.torques();
  for (int i = 0; i < 3; ++i) {
    DOUBLES_EQUAL(tt.of<attsim::HysteresisRods<double>>()(i), t.rods[i], 0.0);
    DOUBLES_EQUAL(tt.of<attsim::EddyCurrentDamping<double>>()(i), t.eddy[i], 0.0);
    DOUBLES_EQUAL(tt.total(i), t.standard.total[i], 0.0);
  }
  double e = 0.0;
  LONGS_EQUAL(ATTSIM_ENERGY_UNDEFINED, attsim_passive_get_energy_d(&sim, &e));
}

TEST(PassiveCApi, BadRodsAndTensorsAreNamedAndChangeNothing) {
  attsim_passive_params_f c;
  attsim_passive_params_default_f(&c);
  c.rods_enabled = 1;
  c.rod_count = 1;
  c.rods[0].volume = 1e-7f;
  c.rods[0].coercivity = 1.59f;
  c.rods[0].remanence = 0.35f;
  c.rods[0].saturation = 0.73f;
  attsim_passive_sim_f sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_init_f(&sim, &c));
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_step_f(&sim, 5));
  attsim_passive_sim_f before;
  std::memcpy(&before, &sim, sizeof sim);
  attsim_passive_params_f bad = c;
  bad.rods[0].remanence = 0.8f;
  LONGS_EQUAL(ATTSIM_INVALID_ROD_REMANENCE, attsim_passive_init_f(&sim, &bad));
  bad = c;
  bad.rod_count = ATTSIM_ROD_CAPACITY + 1;
  LONGS_EQUAL(ATTSIM_TOO_MANY_RODS, attsim_passive_init_f(&sim, &bad));
  bad = c;
  bad.rods[0].axis[0] = 0.0f;
  LONGS_EQUAL(ATTSIM_ZERO_ROD_AXIS, attsim_passive_init_f(&sim, &bad));
  bad = c;
  bad.eddy_tensor[1] = 1.0f;
  LONGS_EQUAL(ATTSIM_ASYMMETRIC_EDDY_TENSOR, attsim_passive_init_f(&sim, &bad));
  bad.eddy_tensor[3] = 1.0f;  // [[0, 1, 0], [1, 0, 0], [0, 0, 0]]: eigenvalues ±1
  LONGS_EQUAL(ATTSIM_INDEFINITE_EDDY_TENSOR, attsim_passive_init_f(&sim, &bad));
  bad = c;
  bad.standard.dt = 0.0f;
  LONGS_EQUAL(ATTSIM_INVALID_TIME_STEP, attsim_passive_init_f(&sim, &bad));
  CHECK(std::memcmp(&before, &sim, sizeof sim) == 0);
  STRCMP_EQUAL("invalid_rod_remanence", attsim_status_name(ATTSIM_INVALID_ROD_REMANENCE));
}

TEST(PassiveCApi, MisuseIsReportedWithoutTouchingOutputs) {
  attsim_passive_sim_f zeroed;
  std::memset(&zeroed, 0, sizeof zeroed);
  float B[ATTSIM_ROD_CAPACITY] = {7.0f};
  uint32_t held = 5;
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_passive_step_f(&zeroed, 1));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_passive_get_rods_f(&zeroed, B, &held));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_passive_step_f(nullptr, 1));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_passive_init_f(&zeroed, nullptr));
  attsim_passive_params_f c;
  attsim_passive_params_default_f(&c);
  attsim_passive_sim_f sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_passive_init_f(&sim, &c));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_passive_get_rods_f(&sim, B, nullptr));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_passive_get_rods_f(&sim, nullptr, &held));
  DOUBLES_EQUAL(7.0, static_cast<double>(B[0]), 0.0);
  LONGS_EQUAL(5, held);
  // A standard storage is not a passive one, and the other way round.
  attsim_sim_f standard;
  std::memcpy(&standard, &sim, sizeof standard);
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_step_f(&standard, 1));
}
