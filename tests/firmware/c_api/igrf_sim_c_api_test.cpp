// igrf_sim_c_api_test.cpp — the C API of the standard simulator in IGRF-14 (attsim_igrf_sim_*): the C++
// simulator it wraps, bit for bit, and refusals that change nothing.
#include <cmath>
#include <cstring>

#include "attsim/attsim_igrf.h"
#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

namespace {

/// The C API's defaults on a 51.6° orbit with the magnet on, a node, an epoch and an Earth angle.
template <typename P, typename T> void inclined_with_magnet(P& p) {
  p.standard.inclination = T(51.6 * M_PI / 180.0);
  p.standard.magnet_enabled = 1;
  p.standard.magnet_dipole[2] = T(0.3);
  p.standard.omega_BN_B[0] = T(0.01);
  p.raan = T(1.0);
  p.epoch = T(2026.5);
  p.era_at_epoch = T(0.5);
}

/// The same satellite as a C++ simulator (the C API's parameter conversion written out again).
template <typename T> attsim::Simulator<T, attsim::StandardModels<T>, attsim::IgrfField<T, 13>> cpp_twin() {
  attsim::SimulatorParams<T> p;
  p.orbit.inclination = T(51.6 * M_PI / 180.0);
  p.magnet.enabled = true;
  p.magnet.m_B = attsim::Vec3<T>(T(0), T(0), T(0.3));
  p.omega_BN_B(0) = T(0.01);
  attsim::IgrfFieldParams<T> f;
  f.raan = T(1.0);
  f.epoch = T(2026.5);
  f.era_at_epoch = T(0.5);
  attsim::Simulator<T, attsim::StandardModels<T>, attsim::IgrfField<T, 13>> sim;
  CHECK(sim.init(p, f) == attsim::Status::ok);
  return sim;
}

template <typename T, typename P, typename S, typename Default, typename Init, typename Step, typename Q,
          typename W, typename Time, typename Field>
void expect_twin(S& sim, Default params_default, Init init, Step step, Q get_q, W get_w, Time get_t, Field get_B) {
  P p;
  LONGS_EQUAL(ATTSIM_OK, params_default(&p));
  inclined_with_magnet<P, T>(p);
  LONGS_EQUAL(ATTSIM_OK, init(&sim, &p));
  auto twin = cpp_twin<T>();
  LONGS_EQUAL(ATTSIM_OK, step(&sim, 600));
  CHECK(twin.step(600) == attsim::Status::ok);
  T q[4], w[3], t, B[3];
  LONGS_EQUAL(ATTSIM_OK, get_q(&sim, q));
  LONGS_EQUAL(ATTSIM_OK, get_w(&sim, w));
  LONGS_EQUAL(ATTSIM_OK, get_t(&sim, &t));
  LONGS_EQUAL(ATTSIM_OK, get_B(&sim, B));
  for (int i = 0; i < 4; ++i) CHECK(q[i] == twin.q_OB()(i));
  for (int i = 0; i < 3; ++i) CHECK(w[i] == twin.omega_BN_B()(i) && B[i] == twin.field_body()(i));
  CHECK(t == twin.time());
  // The field 500 km up lies within the Earth's range there (15,000 to 60,000 nT).
  const double b = attsim::Vec3<double>(double(B[0]), double(B[1]), double(B[2])).norm();
  CHECK(b > 15000e-9 && b < 60000e-9);
}

}  // namespace

TEST_GROUP(IgrfSimCApi){};

TEST(IgrfSimCApi, StepsAreTheCppIgrfSimulatorsBitForBitInBothScalars) {
  static attsim_igrf_sim_d simd;
  expect_twin<double, attsim_igrf_sim_params_d>(simd, attsim_igrf_sim_params_default_d, attsim_igrf_sim_init_d,
                                                attsim_igrf_sim_step_d, attsim_igrf_sim_get_quaternion_d,
                                                attsim_igrf_sim_get_rate_d, attsim_igrf_sim_get_time_d,
                                                attsim_igrf_sim_get_field_body_d);
  static attsim_igrf_sim_f simf;
  expect_twin<float, attsim_igrf_sim_params_f>(simf, attsim_igrf_sim_params_default_f, attsim_igrf_sim_init_f,
                                               attsim_igrf_sim_step_f, attsim_igrf_sim_get_quaternion_f,
                                               attsim_igrf_sim_get_rate_f, attsim_igrf_sim_get_time_f,
                                               attsim_igrf_sim_get_field_body_f);
}

TEST(IgrfSimCApi, TheFieldIsNotTheDipoles) {
  static attsim_igrf_sim_d sim;
  attsim_igrf_sim_params_d p;
  attsim_igrf_sim_params_default_d(&p);
  inclined_with_magnet<attsim_igrf_sim_params_d, double>(p);
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_sim_init_d(&sim, &p));
  double B[3];
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_sim_get_field_body_d(&sim, B));
  attsim::SimulatorParams<double> d;
  d.orbit.inclination = 51.6 * M_PI / 180.0;
  attsim::Simulator<double> dipole;
  CHECK(dipole.init(d) == attsim::Status::ok);
  const attsim::Vec3<double> Bd = dipole.field_body();
  // The tilted, non-dipole field differs from the aligned dipole by far more than rounding here.
  CHECK((attsim::Vec3<double>(B[0], B[1], B[2]) - Bd).norm() > 0.05 * Bd.norm());
}

TEST(IgrfSimCApi, RefusalsNameTheProblemAndLeaveTheStorageAsItWas) {
  static attsim_igrf_sim_f sim;
  std::memset(&sim, 0, sizeof sim);
  attsim_igrf_sim_params_f p;
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_sim_params_default_f(nullptr));
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_sim_params_default_f(&p));
  DOUBLES_EQUAL(2025.0, p.epoch, 0.0);
  float q[4] = {9.0f, 9.0f, 9.0f, 9.0f}, t = 9.0f;
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_igrf_sim_step_f(&sim, 1));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_igrf_sim_get_quaternion_f(&sim, q));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_sim_init_f(nullptr, &p));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_sim_init_f(&sim, nullptr));
  p.epoch = 1899.5f;
  LONGS_EQUAL(ATTSIM_EPOCH_OUT_OF_RANGE, attsim_igrf_sim_init_f(&sim, &p));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_igrf_sim_step_f(&sim, 1));  // the refused init wrote nothing
  p.epoch = 2026.0f;
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_sim_init_f(&sim, &p));
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_sim_step_f(&sim, 10));
  static attsim_igrf_sim_f before;
  std::memcpy(&before, &sim, sizeof sim);
  p.epoch = 2030.5f;
  LONGS_EQUAL(ATTSIM_EPOCH_OUT_OF_RANGE, attsim_igrf_sim_init_f(&sim, &p));
  p.epoch = 2026.0f;
  p.raan = NAN;
  LONGS_EQUAL(ATTSIM_NON_FINITE_PARAMETER, attsim_igrf_sim_init_f(&sim, &p));
  p.raan = 0.0f;
  p.standard.inertia[0] = -1.0f;
  LONGS_EQUAL(ATTSIM_NON_POSITIVE_INERTIA, attsim_igrf_sim_init_f(&sim, &p));
  CHECK(std::memcmp(&before, &sim, sizeof sim) == 0);
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_sim_get_quaternion_f(&sim, nullptr));
  LONGS_EQUAL(ATTSIM_NULL_ARGUMENT, attsim_igrf_sim_get_time_f(&sim, nullptr));
  LONGS_EQUAL(ATTSIM_OK, attsim_igrf_sim_get_time_f(&sim, &t));
  DOUBLES_EQUAL(1.0, t, 1e-6);  // ten steps of the default 0.1 s
  // A byte copy elsewhere is not a simulator (the header holds the storage's address).
  static attsim_igrf_sim_f copy;
  std::memcpy(&copy, &sim, sizeof sim);
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_igrf_sim_step_f(&copy, 1));
}
